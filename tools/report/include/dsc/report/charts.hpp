// Charts of the report (docs/report.md) as plain functions of their data:
// each returns an inline <svg> element. Undefined values (nullopt) are
// skipped, never drawn as 0.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace dsc::report {

using Values = std::vector<std::optional<double>>;

// The colour of group i of a categorical palette (8 colours, then repeats).
[[nodiscard]] const char* palette(std::size_t i) noexcept;

// Figures 2(b), 3(b), 4(b) of the paper: per category (indicator) a bar =
// mean over its points, an error bar = ±σ², and a line = best; the paper's
// values as a second, lighter series beside. When the paper's values are on
// another scale (their largest magnitude differs from ours by more than 20×)
// they get their own axis on the right, labelled so.
struct TestFigure {
  std::string title;
  std::string y_label;
  std::vector<std::string> categories;
  Values mean, variance, best;
  Values paper_mean, paper_variance, paper_best;
};
[[nodiscard]] std::string test_figure(const TestFigure& f);

// A scatter plot; each point belongs to a group (colour and legend entry).
struct ScatterPoint {
  double x = 0.0, y = 0.0;
  std::size_t group = 0;
};
struct Scatter {
  std::string title, x_label, y_label;
  std::vector<std::string> groups;
  std::vector<ScatterPoint> points;
  double width = 260, height = 200;
};
[[nodiscard]] std::string scatter(const Scatter& s);

// Lines over a common x axis (e.g. r over a sweep, Error over the samples).
// A series with right_axis = true is scaled on its own axis on the right.
struct Line {
  std::string label;
  Values y;
  bool right_axis = false;
};
struct LineChart {
  std::string title, x_label, y_label, y2_label;
  std::vector<double> x;
  std::vector<Line> lines;
  double width = 260, height = 180;
};
[[nodiscard]] std::string line_chart(const LineChart& c);

// A heat map of values over a grid of two parameters (rows = y values,
// columns = x values; values[row · columns + column]); colour from blue
// (lowest) through white to red (highest), undefined cells grey.
struct HeatMap {
  std::string title, x_label, y_label;
  std::vector<double> x, y;
  Values values;
  double width = 260, height = 200;
};
[[nodiscard]] std::string heat_map(const HeatMap& h);

}  // namespace dsc::report

namespace dsc::report {

// Bars of several series per category (e.g. one folder each in compare).
struct GroupedBars {
  std::string title, y_label;
  std::vector<std::string> categories;
  std::vector<std::string> series;
  std::vector<Values> values;  // values[series][category]
};
[[nodiscard]] std::string grouped_bars(const GroupedBars& g);

}  // namespace dsc::report
