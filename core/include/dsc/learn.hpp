// Honest thresholds (docs/learning.md): each indicator's parameter point is
// chosen on some of the samples and tested on the others. The samples are
// split into folds by a column of the runs (leave one environment, run or
// sensor set out); in each fold the point is chosen on the training samples by
// the test's criterion — the analysis' Best (dsc/analysis.hpp): largest r
// (|r| for a bounded indicator), largest FLD, smallest mean Δ² — and, for
// classification, a score threshold too; both are then applied, unchanged, to
// the held-out samples. What they achieve there, beside the in-sample Best, is
// what a user would get in an environment the indicator was not tuned in.
//
// Pure functions of a SampleTable; formatting and files are in
// learn_files.cpp.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "dsc/analysis.hpp"
#include "dsc/eval/statistics.hpp"
#include "dsc/sample_table.hpp"

namespace dsc {

// The column of the runs that defines the folds: TableRun::entry
// (environment), TableRun::name (run) or TableRun::sensors (sensor).
enum class FoldBy { kEnvironment, kRun, kSensor };
[[nodiscard]] std::string_view to_string(FoldBy by) noexcept;
// "environment" | "run" | "sensor"; nullopt otherwise.
[[nodiscard]] std::optional<FoldBy> try_parse_fold_by(std::string_view text) noexcept;

struct LearnOptions {
  FoldBy by = FoldBy::kEnvironment;
  // The tests to learn for, in this order (default: all three).
  std::vector<EvalTest> tests = {EvalTest::kEstimation, EvalTest::kIsolation,
                                 EvalTest::kClassification};
  // The degraded rule (AnalysisOptions): Error >= this; nullopt: k-means. The
  // flags are computed once over every sample — they are the truth the
  // choices are judged by, not something learned — so a sample has the same
  // label in every fold and in the in-sample analysis.
  std::optional<double> error_threshold = 300.0;
  // Only this aggregation; nullopt: every aggregation of the table.
  std::optional<ScoreAggregation> score;
  int jobs = 0;  // worker threads; 0: all cores. The result is the same for any value.
};

// One fold: the held-out samples are those whose run has `held_out` in the
// fold column; the training samples are all the others. Both lists hold only
// samples with an Error, in table order.
struct Fold {
  std::string held_out;
  std::vector<std::size_t> train, test;
  std::size_t train_degraded = 0, test_degraded = 0;
};

// The folds of a table: one per distinct value of the `by` column among the
// runs that have samples with an Error, in order of first appearance.
// Throws DataError when no sample has an Error (no truth) and ConfigError
// when the column has fewer than two such values.
[[nodiscard]] std::vector<Fold> make_folds(const SampleTable& table, FoldBy by,
                                           const std::vector<std::optional<bool>>& degraded);

// The classification threshold: among the distinct (non-NaN) training scores
// t, the one whose rule "score > t means degraded" has the smallest balanced
// error rate (fp + fn)/2 on the training samples (fp = normal with score > t
// over normal, fn = degraded with score <= t over degraded); ties go to the
// smallest t. nullopt when a class is empty or there is no non-NaN score.
[[nodiscard]] std::optional<double> choose_threshold(std::span<const double> normal,
                                                     std::span<const double> degraded);

// The rates of "score > threshold means degraded" (a NaN score is never > t).
[[nodiscard]] eval::ErrorRates threshold_rates(std::span<const double> normal,
                                               std::span<const double> degraded, double threshold);

// One fold × indicator × aggregation × test: the choice on the training
// samples and what it achieves on the held-out ones.
struct LearnedChoice {
  std::size_t fold = 0;
  std::size_t indicator = 0;
  std::size_t score = 0;  // index into SampleTable::scores
  EvalTest test = EvalTest::kEstimation;
  std::optional<std::size_t> point;  // the indicator's point; none: undefined at every point
  std::optional<double> threshold;   // classification: choose_threshold() at the point
  // The test's statistic at the point, training and held-out. Estimation of
  // a bounded indicator is *oriented*: the training value is |r| and the
  // held-out value sign(r_train)·r_test, the correlation in the direction
  // learned — a sign that flips on the held-out samples counts against it.
  std::optional<double> train_value, test_value;
  double direction = 1.0;  // that sign(r_train) (−1 or 1); 1 for every other choice
  // Every statistic on the held-out samples at the point (plain, not
  // oriented), and the held-out rates of the threshold (classification).
  std::optional<double> test_r, test_fld, test_delta2;
  std::optional<double> test_fp_rate, test_fn_rate;
};

// One indicator × aggregation × test over the folds.
struct LearnedSummary {
  std::size_t indicator = 0;
  std::size_t score = 0;
  EvalTest test = EvalTest::kEstimation;
  std::size_t folds = 0;    // folds
  std::size_t defined = 0;  // folds with a held-out value
  // Over the folds with a held-out value: mean, population standard
  // deviation, smallest and largest.
  std::optional<double> test_mean, test_sd, test_min, test_max;
  // Pooled over the folds: every held-out sample once, each scored at the
  // point chosen without it (for a bounded indicator's estimation, times
  // that fold's sign), then the test's statistic over all of them together
  // — Pearson r against Error, FLD of the two classes, mean Δ². This is the
  // figure comparable with the in-sample Best, which also pools every
  // sample; pooled_n counts the samples (those of folds with a point).
  std::optional<double> pooled;
  std::size_t pooled_n = 0;
  // Classification: the held-out rates of the learned thresholds pooled over
  // the folds (false positives of every fold / normal held-out samples of
  // every fold with a threshold; likewise fn), and (fp + fn)/2.
  std::optional<double> fp_rate, fn_rate, balanced_error;
  // The in-sample Best over every sample (summary.csv; |r| for a bounded
  // indicator's estimation, to compare with the oriented held-out value), its
  // point, and the optimism: how much better it is than the pooled held-out
  // figure (in-sample − pooled; for Δ², pooled − in-sample), so > 0 means
  // the in-sample figure flatters.
  std::optional<double> in_sample_best;
  std::optional<std::size_t> in_sample_point;
  std::optional<double> optimism;
  // Stability: the point chosen most often (ties: the smallest index), in how
  // many folds, and how many distinct points were chosen.
  std::optional<std::size_t> modal_point;
  std::size_t modal_count = 0;
  std::size_t distinct_points = 0;
  // 1 = best held out among the indicators, 0: no pooled value. Estimation
  // and isolation: by the pooled value (largest r — oriented for bounded
  // indicators —, smallest Δ²); classification: by the pooled balanced
  // error (smallest), ties by the larger pooled FLD. Then by name.
  std::size_t rank = 0;
};

struct Learning {
  LearnOptions options;
  Analysis in_sample;  // analyze() over every sample with the same rule
  std::vector<Fold> folds;
  std::vector<std::size_t> scores;  // the aggregations learned (table indices)
  // fold-major: for each fold, each aggregation, each indicator, each test.
  std::vector<LearnedChoice> choices;
  // for each aggregation, each test, each indicator.
  std::vector<LearnedSummary> summary;
};

// Everything above. Throws what make_folds() throws.
[[nodiscard]] Learning learn(const SampleTable& table, const LearnOptions& options);

// learned.csv and learned.md (docs/learning.md), each written to a temporary
// name in `dir` and renamed. Throws DataError naming a file that cannot be
// written.
void write_learning(const std::filesystem::path& dir, const SampleTable& table,
                    const Learning& learning);

// learned.md: the folds, per aggregation and test the held-out table ranked
// by held-out mean, and the stability table.
[[nodiscard]] std::string format_learning(const SampleTable& table, const Learning& learning);

// The held-out classification of an analysis: leave one environment out,
// classification only, the analysis' rule and aggregations; nullopt when
// fewer than two environments have samples with an Error. What summary.md,
// the run's output and report.html show.
[[nodiscard]] std::optional<Learning> held_out_classification(const SampleTable& table,
                                                              const Analysis& analysis);

// One paragraph (plain text): Gambino's in-sample figures at threshold 2.0,
// the points chosen without each fold, its held-out rates and rank, and
// whether Gambino at 2.0 is still best when chosen honestly. Empty without a
// gambino indicator or a classification test in `learning`.
[[nodiscard]] std::string gambino_held_out_text(const SampleTable& table, const Learning& learning,
                                                std::size_t score_slot);

// The held-out classification section of summary.md and of the run's output
// (leave one environment out, the analysis' rule): empty when the table has
// fewer than two environments with an Error. One table per analysed
// aggregation, and a paragraph on Gambino at threshold 2.0.
[[nodiscard]] std::string format_held_out_section(const SampleTable& table,
                                                  const Analysis& analysis);

}  // namespace dsc
