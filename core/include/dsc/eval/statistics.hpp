// The statistics of the paper's estimation and classification tests
// (DESIGN §5, paper §3.3 and §5). Pure functions of value series; sums are
// taken in double in index order, so results are deterministic.
#pragma once

#include <cstddef>
#include <optional>
#include <span>

namespace dsc::eval {

// Mean and population variance (Σ(x − μ)²/n) of xs. Empty: nullopt.
struct MeanVariance {
  double mean = 0.0;
  double variance = 0.0;
};
[[nodiscard]] std::optional<MeanVariance> mean_variance(std::span<const double> xs);

// Pearson's r of paired series (same size, std::invalid_argument otherwise).
// nullopt when n < 2 or either series is constant (r undefined).
[[nodiscard]] std::optional<double> pearson(std::span<const double> x, std::span<const double> y);

// Lag-1 autocorrelation of a series made of several runs (time series) laid
// end to end: run k holds xs[run_starts[k], run_starts[k+1]) (run_starts[0]
// == 0, ascending; the last run ends at xs.size()). Each run is centred on its
// own mean; r1 = Σ_runs Σ_t d_t·d_{t+1} / Σ_runs Σ_t d_t² — numerator over
// consecutive pairs within a run only (never across runs), denominator over
// every sample. nullopt when the denominator is 0 (every run constant) or no
// run has two samples.
[[nodiscard]] std::optional<double> lag1_autocorrelation(std::span<const double> xs,
                                                         std::span<const std::size_t> run_starts);

// Meko's effective sample size for the correlation of two autocorrelated
// series (Meko 2005; Dawdy & Matalas 1964): N' = ⌊N(1 − r1·r2)/(1 + r1·r2)⌋,
// and N' = N when r1 ≤ 0 or r2 ≤ 0 (or either is undefined).
[[nodiscard]] std::size_t meko_effective_n(std::size_t n, std::optional<double> r1,
                                           std::optional<double> r2);

// Two-sided p of the t test of a correlation r with n_eff samples:
// t = r·sqrt((n_eff − 2)/(1 − r²)), Student's t with n_eff − 2 degrees of
// freedom (Boost.Math). |r| = 1 gives p = 0. nullopt when n_eff < 3.
[[nodiscard]] std::optional<double> correlation_p(double r, std::size_t n_eff);

// Fisher's linear discriminant of two classes (paper Eq. 5):
// (μ1 − μ2)² / (σ1² + σ2²), σ² the population variances of the classes.
// nullopt when a class is empty or both variances are 0 (undefined).
[[nodiscard]] std::optional<double> fisher_discriminant(std::span<const double> class1,
                                                        std::span<const double> class2);

// Rates of the rule "score > 0 means degraded" (paper §5):
//   fp = #(normal with score > 0) / #normal, fn = #(degraded with score <= 0) / #degraded;
// each nullopt when its class is empty.
struct ErrorRates {
  std::optional<double> false_positive;
  std::optional<double> false_negative;
};
[[nodiscard]] ErrorRates positive_score_rates(std::span<const double> normal_scores,
                                              std::span<const double> degraded_scores);

}  // namespace dsc::eval
