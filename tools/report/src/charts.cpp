#include "dsc/report/charts.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "dsc/report/svg.hpp"

namespace dsc::report {

namespace {

constexpr std::array<const char*, 8> kPalette = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e",
                                                 "#9467bd", "#8c564b", "#e377c2", "#17becf"};

// A linear axis from lo to hi mapped to pixels [p0, p1], with "nice" ticks.
struct Axis {
  double lo = 0.0, hi = 1.0, p0 = 0.0, p1 = 1.0;
  [[nodiscard]] double at(double v) const { return p0 + (v - lo) / (hi - lo) * (p1 - p0); }
  [[nodiscard]] std::vector<double> ticks() const {
    const double span = hi - lo;
    const double raw = span / 5.0;
    const double mag = std::pow(10.0, std::floor(std::log10(raw)));
    double step = mag;
    for (const double m : {1.0, 2.0, 5.0, 10.0}) {
      step = m * mag;
      if (step >= raw) break;
    }
    std::vector<double> t;
    for (double v = std::ceil(lo / step) * step; v <= hi + step * 1e-9; v += step) {
      t.push_back(std::abs(v) < step * 1e-9 ? 0.0 : v);
    }
    return t;
  }
};

// The range of the defined values, widened to include 0 when asked, and to a
// non-empty interval.
Axis axis_for(const std::vector<double>& values, bool include_zero, double p0, double p1) {
  Axis a;
  a.p0 = p0;
  a.p1 = p1;
  if (values.empty()) return a;
  a.lo = *std::min_element(values.begin(), values.end());
  a.hi = *std::max_element(values.begin(), values.end());
  if (include_zero) {
    a.lo = std::min(a.lo, 0.0);
    a.hi = std::max(a.hi, 0.0);
  }
  if (a.hi - a.lo < 1e-300) {
    const double pad = std::abs(a.hi) > 0 ? std::abs(a.hi) * 0.1 : 1.0;
    a.lo -= pad;
    a.hi += pad;
  }
  const double pad = (a.hi - a.lo) * 0.05;
  if (!(include_zero && a.lo == 0.0)) a.lo -= pad;
  if (!(include_zero && a.hi == 0.0)) a.hi += pad;
  return a;
}

std::string tick_label(double v) {
  const double a = std::abs(v);
  if (a != 0.0 && (a < 1e-2 || a >= 1e4)) return fmt::format("{:.1E}", v);
  return fmt::format("{:.3g}", v);
}

// Vertical axis with ticks, labels and light grid lines across [x0, x1].
void draw_y_axis(Svg& svg, const Axis& a, double x0, double x1, bool right,
                 const std::string& label, const char* colour = "#333") {
  const double x = right ? x1 : x0;
  svg.line(x, a.p0, x, a.p1, fmt::format(R"(stroke="{}")", colour));
  for (const double t : a.ticks()) {
    const double y = a.at(t);
    if (!right) svg.line(x0, y, x1, y, R"(stroke="#e4e4e4")");
    svg.line(x, y, right ? x + 4 : x - 4, y, fmt::format(R"(stroke="{}")", colour));
    svg.text(right ? x + 6 : x - 6, y + 3.5, tick_label(t), fmt::format(R"(fill="{}")", colour),
             right ? "start" : "end");
  }
  const double mid = (a.p0 + a.p1) / 2;
  const double lx = right ? x1 + 44 : x0 - 44;
  svg.text(lx, mid, label,
           fmt::format(R"x(fill="{}" transform="rotate(-90 {} {})")x", colour, num(lx), num(mid)),
           "middle");
}

std::vector<double> defined(std::initializer_list<const Values*> series) {
  std::vector<double> out;
  for (const Values* s : series) {
    for (const auto& v : *s) {
      if (v && std::isfinite(*v)) out.push_back(*v);
    }
  }
  return out;
}

double max_abs(const std::vector<double>& v) {
  double m = 0.0;
  for (const double x : v) m = std::max(m, std::abs(x));
  return m;
}

// The layout of a test figure, in pixels: the plot's left edge and top, its
// height, the room below it for the category labels, one category's width.
constexpr double kTestLeft = 70, kTestTop = 44, kTestPlotH = 220, kTestBottomLabels = 110;
constexpr double kTestGroupW = 46;
constexpr double kTestBarW = 14;  // one bar; ours at +8 in the group, the paper's beside it

// The values the first `n` bars of one series reach: each mean, mean ± σ²
// (when σ² is given) and best, where given.
std::vector<double> bar_extent(std::size_t n, const Values& mean, const Values& variance,
                               const Values& best) {
  std::vector<double> out;
  for (std::size_t i = 0; i < n; ++i) {
    if (mean[i]) {
      out.push_back(*mean[i]);
      if (variance[i]) {
        out.push_back(*mean[i] + *variance[i]);
        out.push_back(*mean[i] - *variance[i]);
      }
    }
    if (best[i]) out.push_back(*best[i]);
  }
  return out;
}

// The vertical axes of a test figure: ours (including 0), and the paper's,
// which is its own right-hand axis (ours scaled, zeros aligned) when the two
// series' largest magnitudes differ by more than 20×, else ours.
struct TestAxes {
  Axis ours;
  Axis paper;
  bool own_axis = false;
};
TestAxes test_axes(const TestFigure& f) {
  const std::size_t n = f.categories.size();
  const std::vector<double> ours = bar_extent(n, f.mean, f.variance, f.best);
  const std::vector<double> paper = bar_extent(n, f.paper_mean, f.paper_variance, f.paper_best);
  const double mo = max_abs(ours), mp = max_abs(paper);
  TestAxes axes;
  axes.own_axis = !paper.empty() && mo > 0 && mp > 0 && (mo / mp > 20 || mp / mo > 20);
  std::vector<double> shared = ours;
  if (!axes.own_axis) shared.insert(shared.end(), paper.begin(), paper.end());
  axes.ours = axis_for(shared, true, kTestTop + kTestPlotH, kTestTop);
  axes.paper = axes.ours;
  if (axes.own_axis) {
    const double s = mp / std::max(std::abs(axes.ours.lo), std::abs(axes.ours.hi)) * 1.05;
    axes.paper.lo = axes.ours.lo * s;
    axes.paper.hi = axes.ours.hi * s;
  }
  return axes;
}

// A bar from 0 to the mean `m` at `x` on axis `a`, with a ±σ² whisker when
// `v` is given and the tooltip `tip`; nothing without a mean.
void draw_bar(Svg& svg, const Axis& a, double x, const std::optional<double>& m,
              const std::optional<double>& v, const char* fill, const std::string& tip) {
  if (!m) return;
  const double bw = kTestBarW;
  const double y0 = a.at(0.0), y1 = a.at(*m);
  svg.title(tip).rect(x, std::min(y0, y1), bw, std::abs(y1 - y0), fill);
  if (v) {
    const double cx = x + bw / 2;
    const double ya_hi = a.at(*m + *v), ya_lo = a.at(*m - *v);
    svg.line(cx, ya_hi, cx, ya_lo, R"(stroke="#222")");
    svg.line(cx - 3, ya_hi, cx + 3, ya_hi, R"(stroke="#222")");
    svg.line(cx - 3, ya_lo, cx + 3, ya_lo, R"(stroke="#222")");
  }
}

// The polyline points ("x,y " each) through our and the paper's best values.
struct BestLines {
  std::string ours;
  std::string paper;
};

// Category `i` of `f`: our bar, the paper's bar beside it, the rotated
// label below the plot; its best values are appended to `lines`.
void draw_category(Svg& svg, const TestFigure& f, const TestAxes& axes, std::size_t i,
                   BestLines& lines) {
  const double gx = kTestLeft + static_cast<double>(i) * kTestGroupW;
  const double bx = gx + 8, bw = kTestBarW;  // ours; the paper's bar at bx + bw + 2
  const auto fmt_opt = [](const std::optional<double>& v) {
    return v ? tick_label(*v) : std::string("—");
  };
  draw_bar(svg, axes.ours, bx, f.mean[i], f.variance[i], R"(fill="#1f77b4")",
           f.categories[i] + ": mean " + fmt_opt(f.mean[i]) + ", σ² " + fmt_opt(f.variance[i]) +
               ", best " + fmt_opt(f.best[i]));
  draw_bar(svg, axes.paper, bx + bw + 2, f.paper_mean[i], f.paper_variance[i], R"(fill="#aec7e8")",
           f.categories[i] + " (paper): mean " + fmt_opt(f.paper_mean[i]) + ", σ² " +
               fmt_opt(f.paper_variance[i]) + ", best " + fmt_opt(f.paper_best[i]));
  if (f.best[i]) lines.ours += num(bx + bw / 2) + "," + num(axes.ours.at(*f.best[i])) + " ";
  if (f.paper_best[i]) {
    lines.paper += num(bx + bw + 2 + bw / 2) + "," + num(axes.paper.at(*f.paper_best[i])) + " ";
  }
  const double lx = gx + kTestGroupW / 2, ly = kTestTop + kTestPlotH + 8;
  svg.text(lx, ly, f.categories[i],
           fmt::format(R"x(transform="rotate(45 {} {})")x", num(lx), num(ly)), "start");
}

// The legend of a test figure, below the title: mean ± σ², paper, best,
// paper's best.
void draw_test_legend(Svg& svg) {
  const double lx = kTestLeft, ly = 24;
  svg.rect(lx, ly, 10, 10, R"(fill="#1f77b4")").text(lx + 13, ly + 9, "mean ± σ²");
  svg.rect(lx + 75, ly, 10, 10, R"(fill="#aec7e8")").text(lx + 88, ly + 9, "paper");
  svg.line(lx + 125, ly + 5, lx + 140, ly + 5, R"(stroke="#d62728" stroke-width="2")")
      .text(lx + 143, ly + 9, "best");
  svg.line(lx + 175, ly + 5, lx + 190, ly + 5,
           R"(stroke="#ff9896" stroke-width="1.5" stroke-dasharray="4 2")")
      .text(lx + 193, ly + 9, "paper");
}

}  // namespace

const char* palette(std::size_t i) noexcept { return kPalette[i % kPalette.size()]; }

std::string test_figure(const TestFigure& f) {
  const double left = kTestLeft, top = kTestTop, plot_h = kTestPlotH;
  const std::size_t n = f.categories.size();
  const double plot_w = std::max(1.0, static_cast<double>(n)) * kTestGroupW;
  const TestAxes axes = test_axes(f);
  const Axis& ya = axes.ours;
  const double right = axes.own_axis ? 70 : 20;
  Svg svg(left + plot_w + right, top + plot_h + kTestBottomLabels);
  svg.text(left, 16, f.title, R"(font-weight="bold" font-size="12")");
  draw_y_axis(svg, ya, left, left + plot_w, false, f.y_label);
  if (axes.own_axis) {
    draw_y_axis(svg, axes.paper, left, left + plot_w, true, "paper (right axis)", "#888");
  }
  svg.line(left, ya.at(0.0), left + plot_w, ya.at(0.0), R"(stroke="#333")");

  BestLines lines;
  for (std::size_t i = 0; i < n; ++i) draw_category(svg, f, axes, i, lines);
  if (!lines.paper.empty()) {
    svg.polyline(lines.paper, R"(stroke="#ff9896" stroke-width="1.5" stroke-dasharray="4 2")");
  }
  if (!lines.ours.empty()) svg.polyline(lines.ours, R"(stroke="#d62728" stroke-width="2")");
  for (std::size_t i = 0; i < n; ++i) {
    const double bx = left + static_cast<double>(i) * kTestGroupW + 8;
    if (f.best[i]) svg.circle(bx + 7, ya.at(*f.best[i]), 2.5, R"(fill="#d62728")");
  }
  draw_test_legend(svg);
  return svg.str();
}

std::string scatter(const Scatter& s) {
  const double left = 52, top = 22, right = 10, bottom = 34;
  std::vector<double> xs, ys;
  for (const ScatterPoint& p : s.points) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) continue;
    xs.push_back(p.x);
    ys.push_back(p.y);
  }
  const Axis xa = axis_for(xs, false, left, s.width - right);
  const Axis ya = axis_for(ys, false, s.height - bottom, top);
  Svg svg(s.width, s.height);
  svg.text(left, 13, s.title, R"(font-weight="bold")");
  draw_y_axis(svg, ya, left, s.width - right, false, s.y_label);
  svg.line(left, s.height - bottom, s.width - right, s.height - bottom, R"(stroke="#333")");
  for (const double t : xa.ticks()) {
    svg.line(xa.at(t), s.height - bottom, xa.at(t), s.height - bottom + 4, R"(stroke="#333")");
    svg.text(xa.at(t), s.height - bottom + 14, tick_label(t), "", "middle");
  }
  svg.text((left + s.width - right) / 2, s.height - 4, s.x_label, "", "middle");
  for (const ScatterPoint& p : s.points) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) continue;
    svg.circle(xa.at(p.x), ya.at(p.y), 2.2,
               fmt::format(R"(fill="{}" fill-opacity="0.75")", palette(p.group)));
  }
  return svg.str();
}

std::string line_chart(const LineChart& c) {
  const bool has_right =
      std::any_of(c.lines.begin(), c.lines.end(), [](const Line& l) { return l.right_axis; });
  const double left = 52, top = 22, right = has_right ? 56 : 10, bottom = 34;
  std::vector<double> l_values, r_values;
  for (const Line& l : c.lines) {
    for (const auto& v : l.y) {
      if (v && std::isfinite(*v)) (l.right_axis ? r_values : l_values).push_back(*v);
    }
  }
  const Axis xa = axis_for(c.x, false, left, c.width - right);
  const Axis ya = axis_for(l_values, false, c.height - bottom, top);
  const Axis yr = axis_for(r_values, false, c.height - bottom, top);
  Svg svg(c.width, c.height);
  svg.text(left, 13, c.title, R"(font-weight="bold")");
  draw_y_axis(svg, ya, left, c.width - right, false, c.y_label);
  if (has_right) draw_y_axis(svg, yr, left, c.width - right, true, c.y2_label, "#d62728");
  svg.line(left, c.height - bottom, c.width - right, c.height - bottom, R"(stroke="#333")");
  for (const double t : xa.ticks()) {
    svg.line(xa.at(t), c.height - bottom, xa.at(t), c.height - bottom + 4, R"(stroke="#333")");
    svg.text(xa.at(t), c.height - bottom + 14, tick_label(t), "", "middle");
  }
  svg.text((left + c.width - right) / 2, c.height - 4, c.x_label, "", "middle");
  for (std::size_t k = 0; k < c.lines.size(); ++k) {
    const Line& l = c.lines[k];
    const Axis& a = l.right_axis ? yr : ya;
    const char* colour = l.right_axis ? "#d62728" : palette(k);
    std::string pts;
    for (std::size_t i = 0; i < l.y.size() && i < c.x.size(); ++i) {
      if (!l.y[i] || !std::isfinite(*l.y[i])) continue;
      pts += num(xa.at(c.x[i])) + "," + num(a.at(*l.y[i])) + " ";
      svg.circle(xa.at(c.x[i]), a.at(*l.y[i]), 1.8, fmt::format(R"(fill="{}")", colour));
    }
    if (!pts.empty()) {
      svg.title(l.label).polyline(pts, fmt::format(R"(stroke="{}" stroke-width="1.5")", colour));
    }
  }
  return svg.str();
}

std::string heat_map(const HeatMap& h) {
  const double left = 52, top = 22, right = 10, bottom = 34;
  const std::vector<double> vals = defined({&h.values});
  const double lo = vals.empty() ? 0.0 : *std::min_element(vals.begin(), vals.end());
  const double hi = vals.empty() ? 1.0 : *std::max_element(vals.begin(), vals.end());
  const std::size_t nx = h.x.size(), ny = h.y.size();
  const double cw = (h.width - left - right) / static_cast<double>(std::max<std::size_t>(1, nx));
  const double ch = (h.height - top - bottom) / static_cast<double>(std::max<std::size_t>(1, ny));
  Svg svg(h.width, h.height);
  svg.text(left, 13, h.title, R"(font-weight="bold")");
  for (std::size_t r = 0; r < ny; ++r) {
    for (std::size_t col = 0; col < nx; ++col) {
      const auto& v = h.values[r * nx + col];
      std::string fill = "#cccccc";
      if (v && std::isfinite(*v)) {
        const double t = hi > lo ? (*v - lo) / (hi - lo) : 0.5;  // 0 blue, 0.5 white, 1 red
        const auto mix = [](double a, double b, double u) {
          return static_cast<int>(std::lround(a + (b - a) * u));
        };
        const int red = t < 0.5 ? mix(49, 255, t * 2) : 255;
        const int green = t < 0.5 ? mix(99, 255, t * 2) : mix(255, 48, (t - 0.5) * 2);
        const int blue = t < 0.5 ? 255 : mix(255, 39, (t - 0.5) * 2);
        fill = fmt::format("#{:02x}{:02x}{:02x}", red, green, blue);
      }
      const double x = left + static_cast<double>(col) * cw;
      const double y = h.height - bottom - static_cast<double>(r + 1) * ch;
      svg.title(fmt::format("{} = {}, {} = {}: {}", h.x_label, tick_label(h.x[col]), h.y_label,
                            tick_label(h.y[r]), v ? tick_label(*v) : std::string("undefined")))
          .rect(x, y, cw + 0.3, ch + 0.3, fmt::format(R"(fill="{}")", fill));
    }
  }
  for (std::size_t col = 0; col < nx; col += std::max<std::size_t>(1, nx / 5)) {
    svg.text(left + (static_cast<double>(col) + 0.5) * cw, h.height - bottom + 12,
             tick_label(h.x[col]), "", "middle");
  }
  for (std::size_t r = 0; r < ny; ++r) {
    svg.text(left - 4, h.height - bottom - (static_cast<double>(r) + 0.5) * ch + 3.5,
             tick_label(h.y[r]), "", "end");
  }
  svg.text((left + h.width - right) / 2, h.height - 4,
           h.x_label + fmt::format("   (blue {} … red {})", tick_label(lo), tick_label(hi)), "",
           "middle");
  svg.text(12, (top + h.height - bottom) / 2, h.y_label,
           fmt::format(R"x(transform="rotate(-90 12 {})")x", num((top + h.height - bottom) / 2)),
           "middle");
  return svg.str();
}

}  // namespace dsc::report

namespace dsc::report {

std::string grouped_bars(const GroupedBars& g) {
  const double left = 70, top = 40, plot_h = 200, bottom_labels = 110;
  const std::size_t n = g.categories.size(), m = std::max<std::size_t>(1, g.series.size());
  const double bw = 12, group_w = static_cast<double>(m) * (bw + 2) + 14;
  const double plot_w = std::max(1.0, static_cast<double>(n)) * group_w;
  std::vector<double> all;
  for (const Values& v : g.values) {
    for (const auto& x : v) {
      if (x && std::isfinite(*x)) all.push_back(*x);
    }
  }
  const Axis ya = axis_for(all, true, top + plot_h, top);
  Svg svg(std::max(460.0, left + plot_w + 20), top + plot_h + bottom_labels);
  svg.text(left, 16, g.title, R"(font-weight="bold" font-size="12")");
  draw_y_axis(svg, ya, left, left + plot_w, false, g.y_label);
  svg.line(left, ya.at(0.0), left + plot_w, ya.at(0.0), R"(stroke="#333")");
  for (std::size_t c = 0; c < n; ++c) {
    const double gx = left + static_cast<double>(c) * group_w + 7;
    for (std::size_t s = 0; s < g.values.size(); ++s) {
      const auto& v = g.values[s][c];
      if (!v || !std::isfinite(*v)) continue;
      const double x = gx + static_cast<double>(s) * (bw + 2);
      const double y0 = ya.at(0.0), y1 = ya.at(*v);
      svg.title(g.categories[c] + ", " + g.series[s] + ": " + tick_label(*v))
          .rect(x, std::min(y0, y1), bw, std::abs(y1 - y0),
                fmt::format(R"(fill="{}")", palette(s)));
    }
    const double lx = gx + group_w / 2 - 7, ly = top + plot_h + 8;
    svg.text(lx, ly, g.categories[c],
             fmt::format(R"x(transform="rotate(45 {} {})")x", num(lx), num(ly)), "start");
  }
  double lx = left;
  for (std::size_t s = 0; s < g.series.size(); ++s) {
    svg.rect(lx, 22, 10, 10, fmt::format(R"(fill="{}")", palette(s)))
        .text(lx + 13, 31, g.series[s]);
    lx += 20 + 7.0 * static_cast<double>(g.series[s].size());
  }
  return svg.str();
}

}  // namespace dsc::report
