// report.html (report.hpp, docs/report.md).
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <sstream>

#include "dsc/error.hpp"
#include "dsc/learn.hpp"
#include "dsc/paper_values.hpp"
#include "dsc/report/charts.hpp"
#include "dsc/report/report.hpp"
#include "dsc/report/svg.hpp"
#include "page.hpp"

namespace fs = std::filesystem;

namespace dsc::report {

namespace {

constexpr EvalTest kTests[] = {EvalTest::kEstimation, EvalTest::kIsolation,
                               EvalTest::kClassification};

const char* figure_name(EvalTest t) {
  switch (t) {
    case EvalTest::kEstimation:
      return "Figure 2(b) — estimation: Pearson r";
    case EvalTest::kIsolation:
      return "Figure 3(b) — isolation: Baddeley Δ²";
    case EvalTest::kClassification:
      break;
  }
  return "Figure 4(b) — classification: FLD";
}

TestFigure make_figure(const SampleTable& t, const Analysis& a, std::size_t k, EvalTest test) {
  TestFigure f;
  f.title = std::string(figure_name(test)) + " (" + std::string(to_string(t.scores[k])) + ")";
  f.y_label = test == EvalTest::kEstimation ? "r" : test == EvalTest::kIsolation ? "Δ²" : "FLD";
  for (const std::size_t i : alphabetical_indicators(t)) {
    const TestSummary* s = find_summary(a, k, i, test);
    f.categories.push_back(t.indicators[i].name);
    f.mean.push_back(s ? s->mean : std::nullopt);
    f.variance.push_back(s ? s->variance : std::nullopt);
    f.best.push_back(s ? s->best : std::nullopt);
    const auto p = paper_row(t.indicators[i].plugin, test);
    f.paper_mean.push_back(p ? std::optional<double>(p->mean) : std::nullopt);
    f.paper_variance.push_back(p ? std::optional<double>(p->variance) : std::nullopt);
    f.paper_best.push_back(p ? std::optional<double>(p->best) : std::nullopt);
  }
  return f;
}

std::string test_table_html(const SampleTable& t, const Analysis& a, std::size_t k, EvalTest test) {
  std::string s =
      "<table><tr><th>indicator</th><th>mean</th><th>σ²</th><th>best</th><th>best point</th>"
      "<th>N</th><th>points</th><th class=paper>paper mean</th><th class=paper>paper σ²</th>"
      "<th class=paper>paper best</th><th class=paper>paper N</th></tr>\n";
  for (const std::size_t i : alphabetical_indicators(t)) {
    const TestSummary* ts = find_summary(a, k, i, test);
    if (ts == nullptr) continue;
    const TableIndicator& ind = t.indicators[i];
    const auto p = paper_row(ind.plugin, test);
    s += fmt::format(
        "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}{}</td><td>{}</td><td>{}</td><td>{}</td>",
        html_escape(ind.name), format_statistic(ts->mean, test),
        format_variance(ts->variance, test), format_statistic(ts->best, test),
        significance_stars(ts->best_significant, ts->best_significant_bonferroni),
        ts->best_point ? html_escape(ind.point_label(*ts->best_point)) : "—", ts->n, ts->n_points);
    if (p) {
      s += fmt::format(
          "<td class=paper>{}</td><td class=paper>{}</td><td class=paper>{}{}</td>"
          "<td class=paper>{}</td></tr>\n",
          format_statistic(p->mean, test), format_variance(p->variance, test),
          format_statistic(p->best, test), significance_stars(p->stars >= 1, p->stars >= 2), p->n);
    } else {
      s += "<td class=paper></td><td class=paper></td><td class=paper></td><td "
           "class=paper></td></tr>\n";
    }
  }
  return s + "</table>\n";
}

std::string rate(const std::optional<double>& v) {
  return v ? fmt::format("{:.0f} %", 100.0 * *v) : "—";
}

// The held-out classification (learn.hpp, docs/learning.md): per aggregation
// the indicators ranked by the balanced error of the point and threshold
// chosen without each environment, and the Gambino paragraph.
std::string held_out_html(const SampleTable& t, const Learning& l) {
  std::string envs;
  for (const Fold& f : l.folds) envs += (envs.empty() ? "" : ", ") + f.held_out;
  std::string s = fmt::format(
      "<p>The Best above picks each indicator's point on the samples it reports on. Here the "
      "point (largest FLD) and a score threshold (smallest training balanced error, score &gt; t "
      "means degraded) are chosen on every environment but one and applied to the one left out "
      "({}). fp, fn: over every held-out sample; pooled FLD: every held-out sample at the point "
      "chosen without it, comparable with the in-sample Best. <code>dsconflict learn</code> "
      "(docs/learning.md) has the other tests.</p>\n",
      html_escape(envs));
  for (std::size_t kk = 0; kk < l.scores.size(); ++kk) {
    const std::size_t k = l.scores[kk];
    s += fmt::format("<h3>Conflict score <code>{}</code></h3>\n", to_string(t.scores[k]));
    s += "<table><tr><th>rank</th><th>indicator</th><th>fp</th><th>fn</th><th>balanced "
         "error</th><th>pooled held-out FLD</th><th>in-sample Best FLD</th><th>same point</th>"
         "<th>chosen without each environment</th></tr>\n";
    std::vector<const LearnedSummary*> rows;
    for (const LearnedSummary& x : l.summary) {
      if (x.score == k && x.test == EvalTest::kClassification) rows.push_back(&x);
    }
    std::stable_sort(
        rows.begin(), rows.end(), [](const LearnedSummary* a, const LearnedSummary* b) {
          return (a->rank == 0 ? SIZE_MAX : a->rank) < (b->rank == 0 ? SIZE_MAX : b->rank);
        });
    for (const LearnedSummary* x : rows) {
      std::string chosen;
      for (const LearnedChoice& c : l.choices) {
        if (c.score != k || c.indicator != x->indicator || c.test != EvalTest::kClassification) {
          continue;
        }
        chosen += fmt::format("{}{}: {}", chosen.empty() ? "" : "; ", l.folds[c.fold].held_out,
                              c.point ? t.indicators[x->indicator].point_label(*c.point) : "—");
        if (c.threshold) chosen += fmt::format(" (&gt; {:.4g})", *c.threshold);
      }
      s += fmt::format(
          "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td>"
          "<td>{}/{}</td><td>{}</td></tr>\n",
          x->rank == 0 ? "—" : std::to_string(x->rank),
          html_escape(t.indicators[x->indicator].name), rate(x->fp_rate), rate(x->fn_rate),
          rate(x->balanced_error), format_statistic(x->pooled, EvalTest::kClassification),
          format_statistic(x->in_sample_best, EvalTest::kClassification), x->modal_count, x->folds,
          chosen);
    }
    s += "</table>\n";
    const std::string g = gambino_held_out_text(t, l, kk);
    if (!g.empty()) s += "<p class=findings>" + html_escape(g) + "</p>\n";
  }
  return s;
}

std::string groups_html(const Analysis& a) {
  std::string s =
      "<table><tr><th>environment</th><th>sensors</th><th>runs</th><th>samples</th>"
      "<th>degraded</th><th>mean Error</th></tr>\n";
  for (const GroupSummary& g : a.groups) {
    s +=
        fmt::format("<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
                    html_escape(g.environment), html_escape(g.sensors), g.runs, g.samples,
                    g.with_error ? fmt::format("{}/{}", g.degraded, g.with_error) : "—",
                    g.mean_error ? fmt::format("{:.1f}", *g.mean_error) : "—");
  }
  return s + "</table>\n";
}

// Group index (environment × sensor) of every sample.
std::vector<std::size_t> sample_groups(const SampleTable& t, const Analysis& a) {
  std::vector<std::size_t> out;
  for (const TableSample& s : t.samples) {
    const TableRun& r = t.runs[s.run];
    std::size_t g = 0;
    while (g < a.groups.size() &&
           !(a.groups[g].environment == r.entry && a.groups[g].sensors == r.sensors)) {
      ++g;
    }
    out.push_back(g);
  }
  return out;
}

std::string estimation_detail(const SampleTable& t, const Analysis& a, std::size_t k) {
  std::vector<std::string> group_names;
  for (const GroupSummary& g : a.groups) group_names.push_back(g.environment + " × " + g.sensors);
  const std::vector<std::size_t> groups = sample_groups(t, a);
  std::string s = "<div class=legend>";
  for (std::size_t g = 0; g < group_names.size(); ++g) {
    s += fmt::format("<span><i style=\"background:{}\"></i>{}</span>", palette(g),
                     html_escape(group_names[g]));
  }
  s += "</div>\n<div class=grid>";
  for (const std::size_t i : alphabetical_indicators(t)) {
    const TableIndicator& ind = t.indicators[i];
    const TestSummary* ts = find_summary(a, k, i, EvalTest::kEstimation);
    std::string cell = "<figure class=card>";
    if (ts != nullptr && ts->best_point) {
      Scatter sc;
      sc.title = ind.name + " at " + ind.point_label(*ts->best_point);
      sc.x_label = "Error";
      sc.y_label = "conflict score";
      sc.groups = group_names;
      const std::size_t g = t.offset(i) + *ts->best_point;
      for (std::size_t smp = 0; smp < t.samples.size(); ++smp) {
        if (!t.samples[smp].error) continue;
        sc.points.push_back(ScatterPoint{*t.samples[smp].error, t.score(smp, g, k), groups[smp]});
      }
      cell += scatter(sc);
    } else {
      cell += "<p>" + html_escape(ind.name) + ": r undefined at every point</p>";
    }
    // r over the sweep.
    if (ind.sweep.size() == 1) {
      LineChart c;
      c.title = "r over " + ind.swept[0];
      c.x_label = ind.swept[0];
      c.y_label = "r";
      c.x = ind.sweep[0];
      Line l{"r", {}, false};
      for (std::size_t p = 0; p < ind.point_count(); ++p) {
        const PointStats* ps = find_point(a, k, t.offset(i) + p);
        l.y.push_back(ps ? ps->r : std::nullopt);
      }
      c.lines.push_back(std::move(l));
      cell += line_chart(c);
    } else if (ind.sweep.size() == 2) {
      HeatMap h;
      h.title = "r over " + ind.swept[1] + " × " + ind.swept[0];
      h.x_label = ind.swept[1];
      h.y_label = ind.swept[0];
      h.x = ind.sweep[1];
      h.y = ind.sweep[0];
      // Point p = row (first parameter) · columns + column (second, fastest).
      for (std::size_t p = 0; p < ind.point_count(); ++p) {
        const PointStats* ps = find_point(a, k, t.offset(i) + p);
        h.values.push_back(ps ? ps->r : std::nullopt);
      }
      cell += heat_map(h);
    }
    s += cell + "</figure>\n";
  }
  return s + "</div>\n";
}

// The indicator with the best (largest |r| if bounded, else largest) r.
std::optional<std::pair<std::size_t, std::size_t>> best_estimator(const SampleTable& t,
                                                                  const Analysis& a,
                                                                  std::size_t k) {
  std::optional<std::pair<std::size_t, std::size_t>> best;
  double key = -1e300;
  for (std::size_t i = 0; i < t.indicators.size(); ++i) {
    const TestSummary* ts = find_summary(a, k, i, EvalTest::kEstimation);
    if (ts == nullptr || !ts->best) continue;
    const double v = best_key(*ts->best, EvalTest::kEstimation, t.indicators[i].bounded);
    if (v > key) {
      key = v;
      best = std::make_pair(i, *ts->best_point);
    }
  }
  return best;
}

std::string runs_html(const fs::path& dir, const SampleTable& t, const Analysis& a, std::size_t k) {
  const auto best = best_estimator(t, a, k);
  std::string s;
  if (best) {
    const TableIndicator& ind = t.indicators[best->first];
    s += fmt::format(
        "<p>Error (blue, left axis) and the conflict score of the best estimator, "
        "{} at {} (red, right axis), over each run's samples. Pictures: the DS grid "
        "(R = mO, G = mE, B = mΘ), the truth map, the error image and the conflict "
        "maps (docs/maps.md); click for the full picture.</p>\n",
        html_escape(ind.name), html_escape(ind.point_label(best->second)));
  }
  s += "<div class=grid>";
  for (std::size_t r = 0; r < t.runs.size(); ++r) {
    const TableRun& run = t.runs[r];
    LineChart c;
    c.title = run.name;
    c.x_label = "travel (m)";
    c.y_label = "Error";
    c.y2_label = "score";
    Line err{"Error", {}, false};
    Line score{"score", {}, true};
    for (std::size_t smp = 0; smp < t.samples.size(); ++smp) {
      if (t.samples[smp].run != r) continue;
      c.x.push_back(t.samples[smp].distance_m);
      err.y.push_back(t.samples[smp].error);
      if (best) score.y.push_back(t.score(smp, t.offset(best->first) + best->second, k));
    }
    c.lines.push_back(std::move(err));
    if (best) c.lines.push_back(std::move(score));
    std::string cell = "<figure class=card>" + line_chart(c) + "<div class=thumbs>";
    const fs::path run_dir = fs::path("runs") / run.name;
    // The run's pictures: grid, truth, error image, then every conflict map
    // (default point, best point, output.maps_at points) in name order.
    std::vector<std::string> pictures = {"grid.png", "truth.png", "error.png"};
    std::vector<std::string> maps;
    std::error_code list_ec;
    for (const auto& e : fs::directory_iterator(dir / run_dir, list_ec)) {
      const std::string name = e.path().filename().string();
      if (name.rfind("conflict_", 0) == 0 && e.path().extension() == ".png") maps.push_back(name);
    }
    std::sort(maps.begin(), maps.end());
    pictures.insert(pictures.end(), maps.begin(), maps.end());
    for (const std::string& p : pictures) {
      std::error_code ec;
      if (!fs::exists(dir / run_dir / p, ec)) continue;
      const std::string href = html_escape((run_dir / p).generic_string());
      cell += fmt::format(
          "<a href=\"{0}\" title=\"{1}\"><img src=\"{0}\" alt=\"{1}\" "
          "loading=lazy></a>",
          href, html_escape(p));
    }
    s += cell + "</div></figure>\n";
  }
  return s + "</div>\n";
}

std::string manifest_html(const nlohmann::json& m, const std::string& config_text) {
  std::string s =
      "<table><tr><th>indicator</th><th>plugin</th><th>version</th><th>points</th>"
      "<th>bounded</th><th>file</th></tr>\n";
  for (const auto& p : m.value("indicators", nlohmann::json::array())) {
    s +=
        fmt::format("<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
                    html_escape(p.value("name", "")), html_escape(p.value("plugin", "")),
                    html_escape(p.value("version", "")), p.value("points", 0),
                    p.value("bounded", false) ? "yes" : "no", html_escape(p.value("path", "")));
  }
  s += "</table>\n<table><tr><th>sensor</th><th>plugin</th><th>version</th><th>file</th></tr>\n";
  for (const auto& p : m.value("sensors", nlohmann::json::array())) {
    s += fmt::format("<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
                     html_escape(p.value("name", "")), html_escape(p.value("plugin", "")),
                     html_escape(p.value("version", "")), html_escape(p.value("path", "")));
  }
  double seconds = 0.0;
  std::size_t runs = 0;
  for (const auto& r : m.value("runs", nlohmann::json::array())) {
    seconds += r.value("seconds", 0.0);
    ++runs;
  }
  const auto build = m.value("build", nlohmann::json::object());
  s += fmt::format(
      "</table>\n<p>dsconflict {}, {} build, compiler {}. {} runs took {:.1f} s in all "
      "(sum of the runs' wall times; they run in parallel).</p>\n",
      html_escape(m.value("dsconflict_version", "?")), html_escape(build.value("type", "?")),
      html_escape(build.value("compiler", "?")), runs, seconds);
  s += "<details><summary>config.yaml</summary><pre>" + html_escape(config_text) +
       "</pre></details>\n";
  return s;
}

}  // namespace

std::string report_html(const fs::path& dir, const SampleTable& t, const Analysis& a,
                        const nlohmann::json& manifest, const std::string& config_text) {
  std::string body = fmt::format("<h1>{}</h1>\n<p>{}</p>\n", html_escape(t.name),
                                 html_escape(rule_description(t, a)));
  body += "<nav>" + std::string("<a href=\"#groups\">Samples</a>");
  for (const std::size_t k : a.scores) {
    const std::string name(to_string(t.scores[k]));
    body += fmt::format(" · <a href=\"#tests-{0}\">Tests ({0})</a>", name);
  }
  const std::optional<Learning> held = held_out_classification(t, a);
  if (held) body += " · <a href=\"#held-out\">Held out</a>";
  body +=
      " · <a href=\"#estimation\">Estimation detail</a> · <a href=\"#runs\">Runs</a> · "
      "<a href=\"#manifest\">Manifest</a></nav>\n";
  body += "<h2 id=groups>Samples by environment and sensor</h2>\n" + groups_html(a);
  for (const std::size_t k : a.scores) {
    const std::string name(to_string(t.scores[k]));
    body += fmt::format(
        "<h2 id=\"tests-{0}\">The three tests — conflict score <code>{0}</code></h2>\n", name);
    body += "<p class=findings>" + html_escape(findings_paragraph(t, a, k)) + "</p>\n";
    for (const EvalTest test : kTests) {
      body += "<figure class=test>" + test_figure(make_figure(t, a, k, test)) + "</figure>\n";
      body += test_table_html(t, a, k, test);
    }
  }
  if (held) {
    body += "<h2 id=held-out>Held-out classification (leave one environment out)</h2>\n" +
            held_out_html(t, *held);
  }
  const std::size_t k0 = a.scores.empty() ? 0 : a.scores.front();
  if (!a.scores.empty()) {
    body += fmt::format(
        "<h2 id=estimation>Estimation detail (<code>{}</code>)</h2>\n<p>Per "
        "indicator: Error against conflict score at its best point, one dot per "
        "sample; and r over its sweep.</p>\n",
        to_string(t.scores[k0]));
    body += estimation_detail(t, a, k0);
    body += "<h2 id=runs>Runs</h2>\n" + runs_html(dir, t, a, k0);
  }
  body += "<h2 id=manifest>Manifest</h2>\n" + manifest_html(manifest, config_text);
  return page(t.name + " — dsconflict report", body);
}

void write_report(const fs::path& dir, const SampleTable& table, const Analysis& analysis,
                  const fs::path& file) {
  const fs::path mfile = dir / "manifest.json";
  std::ifstream in(mfile);
  if (!in) throw DataError(Location{mfile.string()}, "cannot read");
  nlohmann::json manifest;
  try {
    manifest = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw DataError(Location{mfile.string()}, std::string("not valid JSON: ") + e.what());
  }
  std::ifstream cin(dir / "config.yaml");
  std::stringstream config;
  config << cin.rdbuf();
  write_page(file.empty() ? dir / "report.html" : file,
             report_html(dir, table, analysis, manifest, config.str()));
}

}  // namespace dsc::report
