// Thresholds chosen on some samples and tested on others (learn.hpp,
// docs/learning.md).
#include "dsc/learn.hpp"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>

#include "dsc/error.hpp"
#include "fork_join_annotation.hpp"

namespace dsc {

std::string_view to_string(FoldBy by) noexcept {
  switch (by) {
    case FoldBy::kEnvironment:
      return "environment";
    case FoldBy::kRun:
      return "run";
    case FoldBy::kSensor:
      return "sensor";
  }
  return "?";
}

std::optional<FoldBy> try_parse_fold_by(std::string_view text) noexcept {
  for (const FoldBy by : {FoldBy::kEnvironment, FoldBy::kRun, FoldBy::kSensor}) {
    if (text == to_string(by)) return by;
  }
  return std::nullopt;
}

namespace {

const std::string& fold_key(const TableRun& run, FoldBy by) {
  switch (by) {
    case FoldBy::kRun:
      return run.name;
    case FoldBy::kSensor:
      return run.sensors;
    case FoldBy::kEnvironment:
      break;
  }
  return run.entry;
}

const char* fold_noun(FoldBy by) {
  switch (by) {
    case FoldBy::kRun:
      return "run";
    case FoldBy::kSensor:
      return "sensor set";
    case FoldBy::kEnvironment:
      break;
  }
  return "environment";
}

}  // namespace

std::vector<Fold> make_folds(const SampleTable& table, FoldBy by,
                             const std::vector<std::optional<bool>>& degraded) {
  std::vector<std::string> values;
  std::vector<std::size_t> value_of(table.samples.size(), static_cast<std::size_t>(-1));
  for (std::size_t s = 0; s < table.samples.size(); ++s) {
    if (!table.samples[s].error) continue;
    const std::string& key = fold_key(table.runs[table.samples[s].run], by);
    auto it = std::find(values.begin(), values.end(), key);
    if (it == values.end()) it = values.insert(values.end(), key);
    value_of[s] = static_cast<std::size_t>(it - values.begin());
  }
  if (values.empty()) {
    throw DataError("no sample has an Error (no run of '" + table.name +
                    "' has a truth map): learning needs the truth to judge the choices");
  }
  if (values.size() < 2) {
    throw ConfigError(std::string("--by ") + std::string(to_string(by)) +
                      ": the folder has a single " + fold_noun(by) + " with truth ('" +
                      values.front() + "'); leave-one-out needs at least two");
  }
  std::vector<Fold> folds(values.size());
  for (std::size_t f = 0; f < folds.size(); ++f) folds[f].held_out = values[f];
  for (std::size_t s = 0; s < table.samples.size(); ++s) {
    if (value_of[s] == static_cast<std::size_t>(-1)) continue;
    const bool bad = degraded.at(s).value_or(false);
    for (std::size_t f = 0; f < folds.size(); ++f) {
      if (value_of[s] == f) {
        folds[f].test.push_back(s);
        folds[f].test_degraded += bad ? 1 : 0;
      } else {
        folds[f].train.push_back(s);
        folds[f].train_degraded += bad ? 1 : 0;
      }
    }
  }
  return folds;
}

eval::ErrorRates threshold_rates(std::span<const double> normal, std::span<const double> degraded,
                                 double threshold) {
  eval::ErrorRates r;
  if (!normal.empty()) {
    const auto fp =
        std::count_if(normal.begin(), normal.end(), [&](double v) { return v > threshold; });
    r.false_positive = static_cast<double>(fp) / static_cast<double>(normal.size());
  }
  if (!degraded.empty()) {
    const auto fn =
        std::count_if(degraded.begin(), degraded.end(), [&](double v) { return !(v > threshold); });
    r.false_negative = static_cast<double>(fn) / static_cast<double>(degraded.size());
  }
  return r;
}

std::optional<double> choose_threshold(std::span<const double> normal,
                                       std::span<const double> degraded) {
  if (normal.empty() || degraded.empty()) return std::nullopt;
  // Sweep the distinct values ascending: at candidate t, fp counts normal
  // scores > t and fn degraded scores <= t (NaN: never > t, so a NaN
  // degraded score is always a false negative, a NaN normal never a false
  // positive; it is no candidate).
  std::vector<double> n, d;
  for (double v : normal) {
    if (!std::isnan(v)) n.push_back(v);
  }
  for (double v : degraded) {
    if (!std::isnan(v)) d.push_back(v);
  }
  std::sort(n.begin(), n.end());
  std::sort(d.begin(), d.end());
  std::vector<double> candidates(n);
  candidates.insert(candidates.end(), d.begin(), d.end());
  std::sort(candidates.begin(), candidates.end());
  candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
  if (candidates.empty()) return std::nullopt;
  const double n_normal = static_cast<double>(normal.size());
  const double n_degraded = static_cast<double>(degraded.size());
  const double d_nan = static_cast<double>(degraded.size() - d.size());
  std::optional<double> best;
  double best_ber = 0.0;
  std::size_t in = 0, id = 0;  // normal / degraded non-NaN scores <= t
  for (const double t : candidates) {
    while (in < n.size() && n[in] <= t) ++in;
    while (id < d.size() && d[id] <= t) ++id;
    const double fp = static_cast<double>(n.size() - in) / n_normal;
    const double fn = (static_cast<double>(id) + d_nan) / n_degraded;
    const double ber = (fp + fn) / 2.0;
    if (!best || ber < best_ber) {  // strict: ties keep the smaller t
      best = t;
      best_ber = ber;
    }
  }
  return best;
}

namespace {

// The scores at global point g, aggregation k, of `samples`, split by class.
void class_scores(const SampleTable& table, const std::vector<std::optional<bool>>& degraded,
                  std::span<const std::size_t> samples, std::size_t g, std::size_t k,
                  std::vector<double>& normal, std::vector<double>& bad) {
  normal.clear();
  bad.clear();
  for (const std::size_t s : samples) {
    (degraded[s].value_or(false) ? bad : normal).push_back(table.score(s, g, k));
  }
}

LearnedChoice choose(const SampleTable& table, const Learning& l, std::size_t fold,
                     std::span<const PointStats> train, std::span<const PointStats> test,
                     std::size_t indicator, std::size_t k, EvalTest which) {
  LearnedChoice c;
  c.fold = fold;
  c.indicator = indicator;
  c.score = k;
  c.test = which;
  const TestSummary ts = summarize_points(table, train, indicator, which);
  c.point = ts.best_point;
  if (!c.point) return c;
  const std::size_t g = table.offset(indicator) + *c.point;
  const PointStats& tr = train[g];
  const PointStats& te = test[g];
  c.train_value = statistic(tr, which);
  c.test_value = statistic(te, which);
  if (which == EvalTest::kEstimation && table.indicators[indicator].bounded && c.train_value) {
    c.direction = *c.train_value < 0.0 ? -1.0 : 1.0;
    c.train_value = std::abs(*c.train_value);
    if (c.test_value) c.test_value = c.direction * *c.test_value;
  }
  c.test_r = te.r;
  c.test_fld = te.fld;
  c.test_delta2 = te.delta2_mean;
  if (which == EvalTest::kClassification) {
    std::vector<double> normal, bad;
    const Fold& f = l.folds[fold];
    class_scores(table, l.in_sample.degraded, f.train, g, k, normal, bad);
    c.threshold = choose_threshold(normal, bad);
    if (c.threshold) {
      class_scores(table, l.in_sample.degraded, f.test, g, k, normal, bad);
      const eval::ErrorRates r = threshold_rates(normal, bad, *c.threshold);
      c.test_fp_rate = r.false_positive;
      c.test_fn_rate = r.false_negative;
    }
  }
  return c;
}

LearnedSummary summarize_folds(const SampleTable& table, const Learning& l,
                               std::span<const LearnedChoice* const> choices, std::size_t indicator,
                               std::size_t k, EvalTest which) {
  LearnedSummary s;
  s.indicator = indicator;
  s.score = k;
  s.test = which;
  s.folds = choices.size();
  std::vector<double> values;
  std::map<std::size_t, std::size_t> counts;
  // The pooled series.
  std::vector<double> scores, errors, normal, bad;
  double d2_sum = 0.0;
  std::size_t d2_n = 0, fp = 0, fn = 0, n_normal = 0, n_bad = 0;
  for (const LearnedChoice* c : choices) {
    if (c->test_value) values.push_back(*c->test_value);
    if (!c->point) continue;
    ++counts[*c->point];
    const std::size_t g = table.offset(indicator) + *c->point;
    for (const std::size_t smp : l.folds[c->fold].test) {
      const double v = c->direction * table.score(smp, g, k);
      const bool is_bad = l.in_sample.degraded[smp].value_or(false);
      scores.push_back(v);
      errors.push_back(*table.samples[smp].error);
      (is_bad ? bad : normal).push_back(v);
      const double d2 = table.delta2(smp, g);
      if (!std::isnan(d2)) {
        d2_sum += d2;
        ++d2_n;
      }
      if (c->threshold) {
        const bool flagged = table.score(smp, g, k) > *c->threshold;
        if (is_bad) {
          ++n_bad;
          fn += flagged ? 0 : 1;
        } else {
          ++n_normal;
          fp += flagged ? 1 : 0;
        }
      }
    }
  }
  s.defined = values.size();
  if (const auto mv = eval::mean_variance(values)) {
    s.test_mean = mv->mean;
    s.test_sd = std::sqrt(mv->variance);
    s.test_min = *std::min_element(values.begin(), values.end());
    s.test_max = *std::max_element(values.begin(), values.end());
  }
  s.pooled_n = scores.size();
  switch (which) {
    case EvalTest::kEstimation:
      s.pooled = eval::pearson(scores, errors);
      break;
    case EvalTest::kIsolation:
      if (d2_n > 0) s.pooled = d2_sum / static_cast<double>(d2_n);
      break;
    case EvalTest::kClassification:
      s.pooled = eval::fisher_discriminant(normal, bad);
      break;
  }
  if (n_normal > 0) s.fp_rate = static_cast<double>(fp) / static_cast<double>(n_normal);
  if (n_bad > 0) s.fn_rate = static_cast<double>(fn) / static_cast<double>(n_bad);
  if (s.fp_rate && s.fn_rate) s.balanced_error = (*s.fp_rate + *s.fn_rate) / 2.0;
  s.distinct_points = counts.size();
  for (const auto& [point, n] : counts) {  // ascending point: ties keep the smallest
    if (n > s.modal_count) {
      s.modal_point = point;
      s.modal_count = n;
    }
  }
  for (const TestSummary& ts : l.in_sample.summary) {
    if (ts.score != k || ts.indicator != indicator || ts.test != which || !ts.best) continue;
    const bool orient = which == EvalTest::kEstimation && table.indicators[indicator].bounded;
    s.in_sample_best = orient ? std::abs(*ts.best) : *ts.best;
    s.in_sample_point = ts.best_point;
  }
  if (s.in_sample_best && s.pooled) {
    s.optimism = which == EvalTest::kIsolation ? *s.pooled - *s.in_sample_best
                                               : *s.in_sample_best - *s.pooled;
  }
  return s;
}

// Fills l.choices (needs l.in_sample, l.folds, l.scores): per fold ×
// aggregation × {training, held-out} every point's statistics, then per fold
// × aggregation × indicator × test the choice, on `options.jobs` threads.
// Every task writes only its own slot, so the result does not depend on the
// threads.
void choose_per_fold(const SampleTable& table, const LearnOptions& options, double alpha,
                     Learning& l) {
  const std::size_t n_folds = l.folds.size();
  const std::size_t n_scores = l.scores.size();
  const std::size_t n_ind = table.indicators.size();
  const std::size_t n_tests = options.tests.size();
  const double bonferroni = l.in_sample.alpha_bonferroni;
  std::vector<std::vector<PointStats>> stats(n_folds * n_scores * 2);
  l.choices.resize(n_folds * n_scores * n_ind * n_tests);
  const int threads = options.jobs > 0 ? options.jobs : tbb::this_task_arena::max_concurrency();
  tbb::task_arena arena(threads);
  // The bodies are named before fork(), so that building them is part of
  // what happens before the workers run (for ThreadSanitizer).
  using Annotation = detail::ForkJoinAnnotation;
  const auto point_stats = [&](std::size_t t) {
    const Annotation::Body annotated;
    const Fold& f = l.folds[t / (2 * n_scores)];
    const std::size_t k = l.scores[(t / 2) % n_scores];
    stats[t] = point_statistics(table, t % 2 == 0 ? f.train : f.test, l.in_sample.degraded, k,
                                alpha, bonferroni);
  };
  const auto choice = [&](std::size_t c) {
    const Annotation::Body annotated;
    const std::size_t test = c % n_tests;
    const std::size_t i = (c / n_tests) % n_ind;
    const std::size_t kk = (c / (n_tests * n_ind)) % n_scores;
    const std::size_t fold = c / (n_tests * n_ind * n_scores);
    const std::size_t base = (fold * n_scores + kk) * 2;
    l.choices[c] =
        choose(table, l, fold, stats[base], stats[base + 1], i, l.scores[kk], options.tests[test]);
  };
  arena.execute([&] {
    Annotation::fork();
    tbb::parallel_for(std::size_t{0}, stats.size(), point_stats);
    Annotation::join();
    Annotation::fork();
    tbb::parallel_for(std::size_t{0}, l.choices.size(), choice);
    Annotation::join();
  });
}

// Sets the rank of each summary of `group` (one aggregation and test, every
// indicator) that has a held-out value (learn.hpp: LearnedSummary::rank).
void rank_summaries(const SampleTable& table, EvalTest which, std::span<LearnedSummary> group) {
  std::vector<LearnedSummary*> ranked;
  for (LearnedSummary& x : group) {
    if (which == EvalTest::kClassification ? x.balanced_error.has_value() : x.pooled.has_value()) {
      ranked.push_back(&x);
    }
  }
  const auto pooled_key = [&](const LearnedSummary* x) {
    return x->pooled ? best_key(*x->pooled, which, false)
                     : -std::numeric_limits<double>::infinity();
  };
  std::stable_sort(
      ranked.begin(), ranked.end(), [&](const LearnedSummary* a, const LearnedSummary* b) {
        if (which == EvalTest::kClassification && *a->balanced_error != *b->balanced_error) {
          return *a->balanced_error < *b->balanced_error;
        }
        if (pooled_key(a) != pooled_key(b)) return pooled_key(a) > pooled_key(b);
        return table.indicators[a->indicator].name < table.indicators[b->indicator].name;
      });
  for (std::size_t r = 0; r < ranked.size(); ++r) ranked[r]->rank = r + 1;
}

// Fills l.summary (needs l.choices): for each aggregation, each test, each
// indicator the folds' choices summarized, then ranked per aggregation × test.
void summarize_choices(const SampleTable& table, const LearnOptions& options, Learning& l) {
  const std::size_t n_folds = l.folds.size();
  const std::size_t n_scores = l.scores.size();
  const std::size_t n_ind = table.indicators.size();
  const std::size_t n_tests = options.tests.size();
  for (std::size_t kk = 0; kk < n_scores; ++kk) {
    for (std::size_t test = 0; test < n_tests; ++test) {
      const std::size_t first = l.summary.size();
      for (std::size_t i = 0; i < n_ind; ++i) {
        std::vector<const LearnedChoice*> mine;
        for (std::size_t f = 0; f < n_folds; ++f) {
          mine.push_back(&l.choices[((f * n_scores + kk) * n_ind + i) * n_tests + test]);
        }
        l.summary.push_back(summarize_folds(table, l, mine, i, l.scores[kk], options.tests[test]));
      }
      rank_summaries(table, options.tests[test], std::span(l.summary).subspan(first));
    }
  }
}

}  // namespace

Learning learn(const SampleTable& table, const LearnOptions& options) {
  Learning l;
  l.options = options;
  AnalysisOptions ao;
  ao.error_threshold = options.error_threshold;
  ao.score = options.score;
  l.in_sample = analyze(table, ao);
  l.folds = make_folds(table, options.by, l.in_sample.degraded);
  l.scores = l.in_sample.scores;
  choose_per_fold(table, options, ao.alpha, l);
  summarize_choices(table, options, l);
  return l;
}

}  // namespace dsc
