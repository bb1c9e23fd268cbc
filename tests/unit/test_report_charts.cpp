// The report's SVG writer and charts: escaping, what each chart draws for
// given data (counted in the SVG text), undefined values skipped.
#include <gtest/gtest.h>

#include <string>

#include "dsc/report/charts.hpp"
#include "dsc/report/svg.hpp"

namespace dsc::report {
namespace {

std::size_t count(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}

TEST(ReportSvg, EscapesTextAndFormatsNumbers) {
  EXPECT_EQ(xml_escape("a<b & \"c\" 'd'>"), "a&lt;b &amp; &quot;c&quot; &#39;d&#39;&gt;");
  EXPECT_EQ(num(1.0), "1");
  EXPECT_EQ(num(2.3456), "2.35");
  EXPECT_EQ(num(-0.001), "0");
  Svg svg(10, 20);
  svg.title("tip <1>").rect(1, 2, 3, 4, R"(fill="red")").text(0, 0, "x&y");
  const std::string s = svg.str();
  EXPECT_NE(s.find(R"(viewBox="0 0 10 20")"), std::string::npos);
  EXPECT_NE(s.find("<title>tip &lt;1&gt;</title>"), std::string::npos);
  EXPECT_NE(s.find(">x&amp;y</text>"), std::string::npos);
}

TEST(ReportCharts, TestFigureDrawsOneBarPerDefinedMean) {
  TestFigure f{std::string("figure"), std::string("r"), {}, {}, {}, {}, {}, {}, {}};
  f.categories = {"a", "b", "c"};
  f.mean = {0.5, std::nullopt, -0.2};
  f.variance = {0.1, std::nullopt, 0.0};
  f.best = {0.7, std::nullopt, 0.1};
  f.paper_mean = {0.4, 0.3, std::nullopt};
  f.paper_variance = {0.0, 0.0, std::nullopt};
  f.paper_best = {0.6, 0.5, std::nullopt};
  const std::string s = test_figure(f);
  // Bars: ours for a and c, the paper's for a and b; plus 2 legend boxes.
  EXPECT_EQ(count(s, "<rect"), 4U + 2U);
  EXPECT_EQ(count(s, R"(fill="#1f77b4")"), 2U + 1U);  // ours + legend
  EXPECT_EQ(count(s, "<circle"), 2U);                 // best of a and c
  EXPECT_EQ(count(s, "paper (right axis)"), 0U);      // same scale
  f.paper_mean = {4e-3, 3e-3, std::nullopt};
  f.paper_best = {6e-3, 5e-3, std::nullopt};
  EXPECT_EQ(count(test_figure(f), "paper (right axis)"), 1U);  // 100× smaller: own axis
}

TEST(ReportCharts, ScatterLineAndHeatMapDrawTheirData) {
  Scatter sc;
  sc.groups = {"g0", "g1"};
  sc.points = {{1, 2, 0}, {2, 3, 1}, {3, 1, 1}};
  const std::string s = scatter(sc);
  EXPECT_EQ(count(s, "<circle"), 3U);
  EXPECT_EQ(count(s, palette(1)), 2U);

  LineChart c;
  c.x = {1, 2, 3};
  c.lines = {Line{"a", {1.0, std::nullopt, 3.0}, false}, Line{"b", {5.0, 6.0, 7.0}, true}};
  const std::string l = line_chart(c);
  EXPECT_EQ(count(l, "<circle"), 5U);  // the undefined value is skipped
  EXPECT_EQ(count(l, "<polyline"), 2U);

  HeatMap h;
  h.x = {1, 2, 3};
  h.y = {10, 20};
  h.values = {0.0, 0.5, 1.0, std::nullopt, 0.25, 0.75};
  const std::string m = heat_map(h);
  EXPECT_EQ(count(m, "<rect"), 6U);
  EXPECT_EQ(count(m, "#cccccc"), 1U);  // the undefined cell
  EXPECT_EQ(count(m, "#3163ff"), 1U);  // the lowest value: blue
  EXPECT_EQ(count(m, "#ff3027"), 1U);  // the highest: red
}

TEST(ReportCharts, GroupedBarsOnePerDefinedValue) {
  GroupedBars g;
  g.categories = {"a", "b"};
  g.series = {"A", "B"};
  g.values = {{1.0, 2.0}, {std::nullopt, 3.0}};
  EXPECT_EQ(count(grouped_bars(g), "<rect"), 3U + 2U);  // 3 bars + 2 legend boxes
}

}  // namespace
}  // namespace dsc::report
