// points.csv, summary.csv and summary.md of an analysis (analysis.hpp,
// docs/evaluation.md), and the tables the run prints.
#include <fmt/core.h>
#include <fmt/os.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "dsc/analysis.hpp"
#include "dsc/error.hpp"
#include "dsc/learn.hpp"
#include "dsc/paper_values.hpp"

namespace fs = std::filesystem;

namespace dsc {

std::string format_statistic(const std::optional<double>& v, EvalTest test) {
  if (!v) return "—";
  switch (test) {
    case EvalTest::kEstimation:
      return fmt::format("{:.3f}", *v);
    case EvalTest::kIsolation:
      return fmt::format("{:.2f}", *v);
    case EvalTest::kClassification:
      break;
  }
  if (*v == 0.0) return "0";
  std::string s = fmt::format("{:.2E}", *v);  // 1.83E-02
  const auto e = s.find('E');
  const int exp = std::stoi(s.substr(e + 1));
  return s.substr(0, e) + "E" + std::to_string(exp);
}

std::string format_variance(const std::optional<double>& v, EvalTest test) {
  if (!v) return "—";
  if (test == EvalTest::kClassification) return format_statistic(v, test);
  return test == EvalTest::kEstimation ? fmt::format("{:.3f}", *v) : fmt::format("{:.2f}", *v);
}

std::string significance_stars(bool significant, bool bonferroni) {
  return bonferroni ? "**" : significant ? "*" : "";
}

std::vector<std::size_t> alphabetical_indicators(const SampleTable& t) {
  std::vector<std::size_t> order(t.indicators.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return t.indicators[a].name < t.indicators[b].name;
  });
  return order;
}

const TestSummary* find_summary(const Analysis& a, std::size_t k, std::size_t indicator,
                                EvalTest test) noexcept {
  for (const TestSummary& s : a.summary) {
    if (s.score == k && s.indicator == indicator && s.test == test) return &s;
  }
  return nullptr;
}

const PointStats* find_point(const Analysis& a, std::size_t k, std::size_t global) noexcept {
  for (const PointStats& p : a.points) {
    if (p.score == k && p.point == global) return &p;
  }
  return nullptr;
}

std::string rule_description(const SampleTable& t, const Analysis& a) {
  std::string s;
  if (a.options.error_threshold) {
    s = fmt::format("A sample is *degraded* when its Error ≥ {} (fixed threshold).",
                    *a.options.error_threshold);
  } else if (a.threshold) {
    s = fmt::format(
        "A sample is *degraded* when its Error ≥ {:.1f}, the threshold of the 1-D "
        "k-means (k = 3) of the Errors: clusters",
        *a.threshold);
    for (const eval::Cluster& c : a.clusters) {
      s += fmt::format(" [{:.1f}, {:.1f}] ({} samples)", c.lo, c.hi, c.size);
    }
    s += ".";
  } else {
    s = "The k-means (k = 3) of the Errors put the largest cluster at the top: no sample is "
        "degraded.";
  }
  s += fmt::format(
      " Significance: * p < {} , ** p < {:.3G} (Bonferroni over {} points), two-sided "
      "t test with Meko's effective sample size.",
      a.options.alpha, a.alpha_bonferroni, t.point_count());
  return s;
}

namespace {

std::string group_block(const Analysis& a) {
  std::string s =
      "| environment | sensors | runs | samples | degraded | mean Error |\n"
      "|---|---|---|---|---|---|\n";
  for (const GroupSummary& g : a.groups) {
    const std::string degraded = g.with_error == 0
                                     ? "—"
                                     : fmt::format("{}/{} ({:.0f} %)", g.degraded, g.with_error,
                                                   100.0 * static_cast<double>(g.degraded) /
                                                       static_cast<double>(g.with_error));
    s +=
        fmt::format("| {} | {} | {} | {} | {} | {} |\n", g.environment, g.sensors, g.runs,
                    g.samples, degraded, g.mean_error ? fmt::format("{:.1f}", *g.mean_error) : "—");
  }
  return s;
}

std::string test_table(const SampleTable& t, const Analysis& a, std::size_t k, EvalTest test) {
  static constexpr const char* kTitles[] = {
      "Table 2(a) — estimation: Pearson r of conflict score and Error (best: largest r, largest "
      "|r| for bounded scores)",
      "Table 3(a) — isolation: Baddeley Δ² of conflict map and error image (best: smallest)",
      "Table 4(a) — classification: Fisher's linear discriminant, normal vs degraded (best: "
      "largest)"};
  std::string s = fmt::format("### {}\n\n", kTitles[static_cast<int>(test)]);
  s += "| indicator | mean | σ² | best | best point | N | points | paper mean | paper σ² | paper "
       "best | paper N |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const std::size_t i : alphabetical_indicators(t)) {
    const TestSummary* ts = find_summary(a, k, i, test);
    if (ts == nullptr) continue;
    const TableIndicator& ind = t.indicators[i];
    const std::string best =
        format_statistic(ts->best, test) +
        significance_stars(ts->best_significant, ts->best_significant_bonferroni);
    const std::string point = ts->best_point ? ind.point_label(*ts->best_point) : "—";
    const auto paper = paper_row(ind.plugin, test);
    std::string pm = "", pv = "", pb = "", pn = "";
    if (paper) {
      pm = format_statistic(paper->mean, test);
      pv = format_variance(paper->variance, test);
      pb = format_statistic(paper->best, test) +
           significance_stars(paper->stars >= 1, paper->stars >= 2);
      pn = std::to_string(paper->n);
    }
    s += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", ind.name,
                     format_statistic(ts->mean, test), format_variance(ts->variance, test), best,
                     point, ts->n, ts->n_points, pm, pv, pb, pn);
  }
  return s + "\n";
}

// The point of indicator `plugin` whose only swept value is `threshold`.
std::optional<std::size_t> point_at(const SampleTable& t, const std::string& plugin,
                                    double threshold, std::size_t& indicator) {
  for (std::size_t i = 0; i < t.indicators.size(); ++i) {
    const TableIndicator& ind = t.indicators[i];
    if (ind.plugin != plugin || ind.sweep.size() != 1) continue;
    for (std::size_t p = 0; p < ind.sweep[0].size(); ++p) {
      if (std::abs(ind.sweep[0][p] - threshold) < 1e-9) {
        indicator = i;
        return t.offset(i) + p;
      }
    }
  }
  return std::nullopt;
}

std::string pct(const std::optional<double>& v) {
  return v ? fmt::format("{:.0f} %", 100.0 * *v) : "undefined";
}

}  // namespace

std::string findings_paragraph(const SampleTable& t, const Analysis& a, std::size_t k) {
  std::string s;
  // Table 2 of the paper: sonar poor everywhere; laser good in narrow and
  // wide, poor in window. "Poor" here: at least half the samples degraded.
  const struct {
    const char* env;
    const char* sensor;
    bool poor;
  } kPattern[] = {{"narrow", "sonar", true},  {"wide", "sonar", true},  {"window", "sonar", true},
                  {"narrow", "laser", false}, {"wide", "laser", false}, {"window", "laser", true}};
  int matched = 0, found = 0;
  std::string misses;
  for (const auto& p : kPattern) {
    for (const GroupSummary& g : a.groups) {
      if (g.environment != p.env || g.sensors != p.sensor || g.with_error == 0) continue;
      ++found;
      const double frac = static_cast<double>(g.degraded) / static_cast<double>(g.with_error);
      if ((frac >= 0.5) == p.poor) {
        ++matched;
      } else {
        misses += fmt::format("{}{} {} is {} ({:.0f} % degraded)", misses.empty() ? "" : "; ",
                              p.sensor, p.env, p.poor ? "not poor" : "poor", 100.0 * frac);
      }
    }
  }
  if (found > 0) {
    s += fmt::format(
        "The paper's Table 2 sensing pattern (sonar poor in all three hallways; laser "
        "good in narrow and wide, poor in window; poor = at least half the samples "
        "degraded): {} of {} environment × sensor groups agree{}. ",
        matched, found, misses.empty() ? "" : " (" + misses + ")");
  } else {
    s += "The paper's hallway groups (narrow, wide, window × sonar, laser) are not in this "
         "experiment, so its Table 2 pattern is not checked. ";
  }
  // Gambino at threshold 2.0 (§5).
  std::size_t gi = 0;
  if (const auto g = point_at(t, "gambino", 2.0, gi)) {
    if (const PointStats* ps = find_point(a, k, *g)) {
      s += fmt::format(
          "Gambino at threshold 2.0: r = {} (paper 0.77), false positives {} (paper "
          "0 %), false negatives {} (paper 7 %). ",
          ps->r ? fmt::format("{:.2f}", *ps->r) : "undefined", pct(ps->fp_rate), pct(ps->fn_rate));
    }
  }
  // The best indicator of each test.
  const struct {
    EvalTest test;
    const char* paper;
  } kBest[] = {{EvalTest::kEstimation, "gambino (0.765)"},
               {EvalTest::kIsolation, "gambino and increase frequency (7.37)"},
               {EvalTest::kClassification, "maximum increase (1.95E-2)"}};
  for (const auto& b : kBest) {
    const TestSummary* best = nullptr;
    for (const TestSummary& ts : a.summary) {
      if (ts.score != k || ts.test != b.test || !ts.best) continue;
      const auto key = [&](const TestSummary& x) {
        return best_key(*x.best, b.test, t.indicators[x.indicator].bounded);
      };
      if (best == nullptr || key(ts) > key(*best)) best = &ts;
    }
    if (best != nullptr) {
      s += fmt::format("Best on {}: {} ({}; paper: {}). ", to_string(b.test),
                       t.indicators[best->indicator].name, format_statistic(best->best, b.test),
                       b.paper);
    }
  }
  return s;
}

namespace {

std::string runs_table(const SampleTable& t) {
  std::string s = "| run | m | scans | samples | Error (last sample) |";
  for (const TableIndicator& ind : t.indicators) s += " " + ind.name + " |";
  s += "\n|---|---|---|---|---|";
  for (std::size_t i = 0; i < t.indicators.size(); ++i) s += "---|";
  s += "\n";
  for (std::size_t r = 0; r < t.runs.size(); ++r) {
    const TableRun& run = t.runs[r];
    std::size_t n = 0;
    std::optional<double> last;
    for (const TableSample& smp : t.samples) {
      if (smp.run != r) continue;
      ++n;
      last = smp.error;
    }
    s += fmt::format("| {} | {:.2f} | {} | {} | {} |", run.name, run.distance_m, run.scans, n,
                     last ? fmt::format("{:.1f}", *last) : "—");
    for (const std::uint32_t v : run.final_suspect) s += fmt::format(" {} |", v);
    s += "\n";
  }
  s += "\nDefault points:";
  for (std::size_t i = 0; i < t.indicators.size(); ++i) {
    const TableIndicator& ind = t.indicators[i];
    s += fmt::format(" {} ({}){}", ind.name, ind.point_label(ind.default_point),
                     i + 1 == t.indicators.size() ? "." : ";");
  }
  return s + "\n";
}

template <typename F>
void write_file(const fs::path& file, F&& body) {
  try {
    auto out = fmt::output_file(file.string());
    body(out);
  } catch (const std::system_error& e) {
    throw DataError(Location{file.string()}, std::string("cannot write: ") + e.what());
  }
}

}  // namespace

std::string format_tables(const SampleTable& t, const Analysis& a) {
  std::string s =
      rule_description(t, a) + "\n\n## Samples by environment and sensor\n\n" + group_block(a);
  for (const std::size_t k : a.scores) {
    s += fmt::format("\n## Conflict score `{}`\n\n", to_string(t.scores[k]));
    s += "**Findings against the paper.** " + findings_paragraph(t, a, k) + "\n\n";
    for (const EvalTest test :
         {EvalTest::kEstimation, EvalTest::kIsolation, EvalTest::kClassification}) {
      s += test_table(t, a, k, test);
    }
  }
  return s;
}

void write_analysis(const fs::path& dir, const SampleTable& t, const Analysis& a) {
  write_file(dir / "points.csv", [&](fmt::ostream& out) {
    out.print(
        "indicator,point,score,n,r,p,n_eff,significant,significant_bonferroni,fld,fp_rate,"
        "fn_rate,delta2_mean\n");
    for (const PointStats& p : a.points) {
      const std::size_t i = t.indicator_of(p.point);
      const TableIndicator& ind = t.indicators[i];
      out.print("{},{},{},{},{},{},{},{},{},{},{},{},{}\n", csv_field(ind.name),
                csv_field(ind.point_label(p.point - t.offset(i))), to_string(t.scores[p.score]),
                p.n, csv_value(p.r), csv_value(p.p), p.n_eff, p.significant ? 1 : 0,
                p.significant_bonferroni ? 1 : 0, csv_value(p.fld), csv_value(p.fp_rate),
                csv_value(p.fn_rate), csv_value(p.delta2_mean));
    }
  });
  write_file(dir / "summary.csv", [&](fmt::ostream& out) {
    out.print("indicator,score,test,mean,variance,best,best_point,n,n_points\n");
    for (const TestSummary& s : a.summary) {
      const TableIndicator& ind = t.indicators[s.indicator];
      out.print("{},{},{},{},{},{},{},{},{}\n", csv_field(ind.name), to_string(t.scores[s.score]),
                to_string(s.test), csv_value(s.mean), csv_value(s.variance), csv_value(s.best),
                s.best_point ? csv_field(ind.point_label(*s.best_point)) : "", s.n, s.n_points);
    }
  });
  write_file(dir / "summary.md", [&](fmt::ostream& out) {
    out.print(
        "# {}\n\n{}{}\n## Runs\n\nSuspect cells per indicator at its default parameter "
        "point, final grid state of each run.\n\n{}",
        t.name, format_tables(t, a), format_held_out_section(t, a), runs_table(t));
  });
}

}  // namespace dsc
