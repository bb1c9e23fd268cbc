// The paper's three tests over a sample table (paper §3.3 and §5, docs/design.md §5,
// docs/evaluation.md): per indicator and parameter point, estimation
// (Pearson r of conflict score against Error, Meko-corrected significance),
// classification (FLD of the scores of normal and degraded samples, false
// positive and negative rates of "score > 0 means degraded") and isolation
// (mean Baddeley Δ² of the conflict maps against the error images); per
// indicator, Tables 2(a), 3(a), 4(a): mean, σ², best and N over its points.
//
// Reads only the SampleTable, so a result folder can be analysed again
// (`dsconflict analyze`) with another classification rule or score.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "dsc/eval/kmeans.hpp"
#include "dsc/sample_table.hpp"

namespace dsc {

enum class EvalTest { kEstimation, kIsolation, kClassification };
[[nodiscard]] std::string_view to_string(EvalTest test) noexcept;

struct AnalysisOptions {
  // A sample is degraded when Error >= this; nullopt: the threshold of the
  // 1-D k-means (k = 3) of all samples' Error (eval::degraded_threshold).
  std::optional<double> error_threshold = 300.0;
  // Analyse only this aggregation; nullopt: every aggregation of the table.
  std::optional<ScoreAggregation> score;
  double alpha = 0.05;  // significance level; Bonferroni: alpha / table.point_count()
};

// One indicator point under one aggregation (a row of points.csv).
struct PointStats {
  std::size_t point = 0;                // global point of the table
  std::size_t score = 0;                // index into SampleTable::scores
  std::size_t n = 0;                    // samples with an Error
  std::optional<double> r;              // Pearson r of conflict score and Error
  std::size_t n_eff = 0;                // Meko's effective sample size
  std::optional<double> p;              // two-sided p of r with n_eff
  bool significant = false;             // p < alpha
  bool significant_bonferroni = false;  // p < alpha / points
  std::optional<double> fld;            // Eq. 5, normal vs degraded scores
  std::optional<double> fp_rate, fn_rate;
  std::optional<double> delta2_mean;  // mean Δ² over samples with a truth map
};

// One indicator, one test, one aggregation (a row of summary.csv, a line of
// Tables 2a/3a/4a).
struct TestSummary {
  std::size_t indicator = 0;
  std::size_t score = 0;
  EvalTest test = EvalTest::kEstimation;
  std::size_t n = 0;                      // points where the statistic is defined
  std::size_t n_points = 0;               // points of the indicator
  std::optional<double> mean, variance;   // over the n points (population variance)
  std::optional<double> best;             // largest r (|r| if bounded), smallest Δ², largest FLD
  std::optional<std::size_t> best_point;  // the indicator's point index of the best
  bool best_significant = false;          // estimation: the best r's significance
  bool best_significant_bonferroni = false;
};

// Samples of one environment (run entry) with one sensor set.
struct GroupSummary {
  std::string environment;
  std::string sensors;
  std::size_t runs = 0;
  std::size_t samples = 0;
  std::size_t with_error = 0;  // samples with an Error
  std::size_t degraded = 0;
  std::optional<double> mean_error;
};

struct Analysis {
  AnalysisOptions options;
  std::optional<double> threshold;            // the degraded threshold used
  std::vector<eval::Cluster> clusters;        // k-means clusters (k-means rule only)
  std::vector<std::optional<bool>> degraded;  // per sample; none without Error
  std::vector<std::size_t> scores;            // the analysed aggregations (table indices)
  std::vector<PointStats> points;             // per analysed aggregation, every global point
  std::vector<TestSummary> summary;           // per analysed aggregation × indicator × test
  std::vector<GroupSummary> groups;           // in order of first appearance
  double alpha_bonferroni = 0.0;
};

[[nodiscard]] Analysis analyze(const SampleTable& table, const AnalysisOptions& options);

// The building blocks of analyze(), for analyses of a part of the samples
// (dsc/learn.hpp).
//
// The statistic of a test at a point: r (estimation), mean Δ² (isolation),
// FLD (classification).
[[nodiscard]] std::optional<double> statistic(const PointStats& point, EvalTest test);
// The key that the Best maximizes: r (|r| for a bounded indicator's
// estimation), −Δ², FLD.
[[nodiscard]] double best_key(double value, EvalTest test, bool bounded);
// The statistics of every global point under aggregation k (index into
// table.scores) over the samples `subset` (indices into table.samples,
// ascending; those without an Error are skipped), with `degraded` one flag per
// table sample. Meko's autocorrelations are taken within each run's stretch of
// the subset. analyze() is this over every sample.
[[nodiscard]] std::vector<PointStats> point_statistics(
    const SampleTable& table, std::span<const std::size_t> subset,
    const std::vector<std::optional<bool>>& degraded, std::size_t k, double alpha,
    double alpha_bonferroni);
// The summary of `indicator` and `test` from `points`, the statistics of every
// global point under one aggregation (as point_statistics() returns them):
// mean and σ² over the points where the statistic is defined; Best the
// largest best_key(), ties keeping the first point.
[[nodiscard]] TestSummary summarize_points(const SampleTable& table,
                                           std::span<const PointStats> points,
                                           std::size_t indicator, EvalTest test);

// points.csv, summary.csv and summary.md of an analysis (docs/evaluation.md).
// Throws DataError naming a file that cannot be written.
void write_analysis(const std::filesystem::path& dir, const SampleTable& table,
                    const Analysis& analysis);

// The three tables per aggregation with the paper's values beside ours, and
// the per-environment block: what the run prints at its end (Markdown; also
// the body of summary.md).
[[nodiscard]] std::string format_tables(const SampleTable& table, const Analysis& analysis);

// Formatting shared by summary.md, the report and compare.
// A statistic as the paper's tables print it: r with 3 decimals, Δ² with 2,
// FLD in E notation with 3 significant digits ("1.83E-2"); "—" if undefined.
[[nodiscard]] std::string format_statistic(const std::optional<double>& v, EvalTest test);
[[nodiscard]] std::string format_variance(const std::optional<double>& v, EvalTest test);
// "**" Bonferroni-significant, "*" significant, "" otherwise.
[[nodiscard]] std::string significance_stars(bool significant, bool bonferroni);
// Indicator indices in alphabetical order of their names (the paper's layout).
[[nodiscard]] std::vector<std::size_t> alphabetical_indicators(const SampleTable& table);
[[nodiscard]] const TestSummary* find_summary(const Analysis& a, std::size_t score,
                                              std::size_t indicator, EvalTest test) noexcept;
[[nodiscard]] const PointStats* find_point(const Analysis& a, std::size_t score,
                                           std::size_t global_point) noexcept;
// The classification rule and significance levels, one sentence each.
[[nodiscard]] std::string rule_description(const SampleTable& table, const Analysis& a);
// One paragraph: which of the paper's findings this analysis reproduces, with
// the numbers (aggregation `score`, a table index).
[[nodiscard]] std::string findings_paragraph(const SampleTable& table, const Analysis& a,
                                             std::size_t score);

}  // namespace dsc
