// The paper's three tests over a sample table (analysis.hpp,
// docs/evaluation.md).
#include "dsc/analysis.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "dsc/eval/statistics.hpp"

namespace dsc {

std::string_view to_string(EvalTest test) noexcept {
  switch (test) {
    case EvalTest::kEstimation:
      return "estimation";
    case EvalTest::kIsolation:
      return "isolation";
    case EvalTest::kClassification:
      return "classification";
  }
  return "?";
}

namespace {

// The degraded flag of every sample, and the threshold used.
void classify(const SampleTable& table, Analysis& a) {
  std::vector<double> errors;
  for (const TableSample& s : table.samples) {
    if (s.error) errors.push_back(*s.error);
  }
  if (a.options.error_threshold) {
    a.threshold = a.options.error_threshold;
  } else {
    a.clusters = eval::kmeans_1d(errors, 3);
    a.threshold = eval::degraded_threshold(a.clusters);
  }
  a.degraded.resize(table.samples.size());
  for (std::size_t s = 0; s < table.samples.size(); ++s) {
    const auto& e = table.samples[s].error;
    if (e) a.degraded[s] = a.threshold.has_value() && *e >= *a.threshold;
  }
}

void group(const SampleTable& table, Analysis& a) {
  std::vector<double> sums;
  std::vector<std::size_t> last_run;
  for (std::size_t s = 0; s < table.samples.size(); ++s) {
    const TableRun& run = table.runs[table.samples[s].run];
    auto it = std::find_if(a.groups.begin(), a.groups.end(), [&](const GroupSummary& g) {
      return g.environment == run.entry && g.sensors == run.sensors;
    });
    if (it == a.groups.end()) {
      GroupSummary fresh;
      fresh.environment = run.entry;
      fresh.sensors = run.sensors;
      a.groups.push_back(std::move(fresh));
      sums.push_back(0.0);
      last_run.push_back(static_cast<std::size_t>(-1));
      it = a.groups.end() - 1;
    }
    const auto g = static_cast<std::size_t>(it - a.groups.begin());
    if (last_run[g] != table.samples[s].run) {
      last_run[g] = table.samples[s].run;
      ++it->runs;
    }
    ++it->samples;
    if (const auto& e = table.samples[s].error) {
      ++it->with_error;
      sums[g] += *e;
      if (a.degraded[s].value_or(false)) ++it->degraded;
    }
  }
  for (std::size_t g = 0; g < a.groups.size(); ++g) {
    if (a.groups[g].with_error > 0) {
      a.groups[g].mean_error = sums[g] / static_cast<double>(a.groups[g].with_error);
    }
  }
}

// The samples of a subset that have an Error, where each run begins within
// that list, and their Errors.
struct PointInputs {
  std::vector<std::size_t> with_error;
  std::vector<std::size_t> starts;
  std::vector<double> errors;
  std::optional<double> error_r1;
};

PointInputs point_inputs(const SampleTable& table, std::span<const std::size_t> subset) {
  PointInputs in;
  for (const std::size_t s : subset) {
    if (!table.samples[s].error) continue;
    if (in.with_error.empty() || table.samples[in.with_error.back()].run != table.samples[s].run) {
      in.starts.push_back(in.with_error.size());
    }
    in.with_error.push_back(s);
    in.errors.push_back(*table.samples[s].error);
  }
  if (in.starts.empty()) in.starts.push_back(0);
  in.error_r1 = eval::lag1_autocorrelation(in.errors, in.starts);
  return in;
}

PointStats point_stats(const SampleTable& table, const std::vector<std::optional<bool>>& flags,
                       double alpha, double alpha_bonferroni, const PointInputs& in,
                       std::size_t point, std::size_t k, std::vector<double>& scores,
                       std::vector<double>& normal, std::vector<double>& degraded) {
  PointStats ps;
  ps.point = point;
  ps.score = k;
  ps.n = in.with_error.size();
  scores.clear();
  normal.clear();
  degraded.clear();
  double d2_sum = 0.0;
  std::size_t d2_n = 0;
  for (const std::size_t s : in.with_error) {
    const double v = table.score(s, point, k);
    scores.push_back(v);
    (flags[s].value_or(false) ? degraded : normal).push_back(v);
    const double d2 = table.delta2(s, point);
    if (!std::isnan(d2)) {
      d2_sum += d2;
      ++d2_n;
    }
  }
  ps.r = eval::pearson(scores, in.errors);
  ps.n_eff =
      eval::meko_effective_n(ps.n, eval::lag1_autocorrelation(scores, in.starts), in.error_r1);
  if (ps.r) {
    ps.p = eval::correlation_p(*ps.r, ps.n_eff);
    ps.significant = ps.p && *ps.p < alpha;
    ps.significant_bonferroni = ps.p && *ps.p < alpha_bonferroni;
  }
  ps.fld = eval::fisher_discriminant(normal, degraded);
  const eval::ErrorRates rates = eval::positive_score_rates(normal, degraded);
  ps.fp_rate = rates.false_positive;
  ps.fn_rate = rates.false_negative;
  if (d2_n > 0) ps.delta2_mean = d2_sum / static_cast<double>(d2_n);
  return ps;
}

}  // namespace

std::optional<double> statistic(const PointStats& ps, EvalTest test) {
  switch (test) {
    case EvalTest::kEstimation:
      return ps.r;
    case EvalTest::kIsolation:
      return ps.delta2_mean;
    case EvalTest::kClassification:
      return ps.fld;
  }
  return std::nullopt;
}

double best_key(double value, EvalTest test, bool bounded) {
  if (test == EvalTest::kIsolation) return -value;
  if (test == EvalTest::kEstimation && bounded) return std::abs(value);
  return value;
}

std::vector<PointStats> point_statistics(const SampleTable& table,
                                         std::span<const std::size_t> subset,
                                         const std::vector<std::optional<bool>>& degraded,
                                         std::size_t k, double alpha, double alpha_bonferroni) {
  const PointInputs in = point_inputs(table, subset);
  std::vector<double> scores, normal, bad;
  std::vector<PointStats> out;
  out.reserve(table.point_count());
  for (std::size_t g = 0; g < table.point_count(); ++g) {
    out.push_back(
        point_stats(table, degraded, alpha, alpha_bonferroni, in, g, k, scores, normal, bad));
  }
  return out;
}

TestSummary summarize_points(const SampleTable& table, std::span<const PointStats> points,
                             std::size_t indicator, EvalTest test) {
  const TableIndicator& ind = table.indicators[indicator];
  TestSummary t;
  t.indicator = indicator;
  t.test = test;
  t.score = points.empty() ? 0 : points.front().score;
  t.n_points = ind.point_count();
  std::vector<double> values;
  for (std::size_t p = 0; p < t.n_points; ++p) {
    const PointStats& ps = points[table.offset(indicator) + p];
    const std::optional<double> v = statistic(ps, test);
    if (!v) continue;
    values.push_back(*v);
    // Ties keep the first point.
    if (!t.best || best_key(*v, test, ind.bounded) > best_key(*t.best, test, ind.bounded)) {
      t.best = *v;
      t.best_point = p;
      t.best_significant = ps.significant;
      t.best_significant_bonferroni = ps.significant_bonferroni;
    }
  }
  t.n = values.size();
  if (const auto mv = eval::mean_variance(values)) {
    t.mean = mv->mean;
    t.variance = mv->variance;
  }
  if (test != EvalTest::kEstimation) t.best_significant = t.best_significant_bonferroni = false;
  return t;
}

Analysis analyze(const SampleTable& table, const AnalysisOptions& options) {
  Analysis a;
  a.options = options;
  a.alpha_bonferroni =
      options.alpha / static_cast<double>(std::max<std::size_t>(1, table.point_count()));
  classify(table, a);
  group(table, a);
  for (std::size_t k = 0; k < table.scores.size(); ++k) {
    if (!options.score || table.scores[k] == *options.score) a.scores.push_back(k);
  }
  std::vector<std::size_t> all(table.samples.size());
  std::iota(all.begin(), all.end(), 0);
  for (const std::size_t k : a.scores) {
    std::vector<PointStats> points =
        point_statistics(table, all, a.degraded, k, options.alpha, a.alpha_bonferroni);
    for (std::size_t i = 0; i < table.indicators.size(); ++i) {
      for (const EvalTest test :
           {EvalTest::kEstimation, EvalTest::kIsolation, EvalTest::kClassification}) {
        a.summary.push_back(summarize_points(table, points, i, test));
      }
    }
    a.points.insert(a.points.end(), points.begin(), points.end());
  }
  return a;
}

}  // namespace dsc
