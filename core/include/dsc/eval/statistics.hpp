// The statistics of the paper's estimation and classification tests
// (docs/design.md §5, paper §3.3 and §5). Pure functions of value series; sums are
// taken in double in index order, so results are deterministic.
#pragma once

#include <cstddef>
#include <optional>
#include <span>

namespace dsc::eval {

// Mean and population variance (Σ(x − μ)²/n, two passes) of xs. Empty:
// nullopt. A constant series has mean exactly its value and variance exactly
// 0 (Σx/n alone can miss the value by an ulp, leaving a variance of ~1e-34).
struct MeanVariance {
  double mean = 0.0;
  double variance = 0.0;
};
[[nodiscard]] std::optional<MeanVariance> mean_variance(std::span<const double> xs);

// Pearson's r of paired series (same size, std::invalid_argument otherwise):
// r = Σ(x − x̄)(y − ȳ) / sqrt(Σ(x − x̄)² · Σ(y − ȳ)²), clamped to [−1, 1].
// nullopt when n < 2 or either series is constant (all values equal: r
// undefined).
[[nodiscard]] std::optional<double> pearson(std::span<const double> x, std::span<const double> y);

// Lag-1 autocorrelation of a series made of several runs (time series) laid
// end to end: run k holds xs[run_starts[k], run_starts[k+1]) (run_starts[0]
// == 0, ascending; the last run ends at xs.size()). Each run is centred on its
// own mean; r1 = Σ_runs Σ_t d_t·d_{t+1} / Σ_runs Σ_t d_t² — numerator over
// consecutive pairs within a run only (never across runs), denominator over
// every sample. A constant run contributes exactly 0 to both sums. Empty runs
// (equal consecutive starts) are allowed. nullopt when the denominator is 0
// (every run constant) or no run has two samples. run_starts not starting
// at 0, decreasing, or past xs.size(): std::invalid_argument (run_starts may
// be empty only when xs is).
[[nodiscard]] std::optional<double> lag1_autocorrelation(std::span<const double> xs,
                                                         std::span<const std::size_t> run_starts);

// Meko's effective sample size for the correlation of two autocorrelated
// series (Meko 2005; Dawdy & Matalas 1964): N' = ⌊N(1 − r1·r2)/(1 + r1·r2)⌋,
// and N' = N when r1 ≤ 0 or r2 ≤ 0 (or either is undefined). Computed in
// double as ⌊n·(1 − p)/(1 + p)⌋, p = r1·r2 (p > 1 is taken as 1: N' = 0).
[[nodiscard]] std::size_t meko_effective_n(std::size_t n, std::optional<double> r1,
                                           std::optional<double> r2);

// Two-sided p of the t test of a correlation r with n_eff samples:
// t = r·sqrt((n_eff − 2)/(1 − r²)), Student's t with n_eff − 2 degrees of
// freedom (Boost.Math): p = 2·P(T > |t|). |r| = 1 gives p = 0. nullopt when
// n_eff < 3. |r| > 1 or NaN: std::invalid_argument.
[[nodiscard]] std::optional<double> correlation_p(double r, std::size_t n_eff);

// Fisher's linear discriminant of two classes (paper Eq. 5):
// (μ1 − μ2)² / (σ1² + σ2²), σ² the population variances of the classes.
// (The paper writes σ for the variance; this is the usual Fisher ratio.)
// nullopt when a class is empty or both variances are 0 (undefined).
[[nodiscard]] std::optional<double> fisher_discriminant(std::span<const double> class1,
                                                        std::span<const double> class2);

// Rates of the rule "score > 0 means degraded" (paper §5):
//   fp = #(normal with score > 0) / #normal, fn = #(degraded with score <= 0) / #degraded;
// each nullopt when its class is empty. A NaN score is not > 0: a normal
// sample with it is no false positive, a degraded one is a false negative
// (fn counts "not score > 0", which is score <= 0 for every other value).
struct ErrorRates {
  std::optional<double> false_positive;
  std::optional<double> false_negative;
};
[[nodiscard]] ErrorRates positive_score_rates(std::span<const double> normal_scores,
                                              std::span<const double> degraded_scores);

}  // namespace dsc::eval
