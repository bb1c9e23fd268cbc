// Statistics of the estimation and classification tests (statistics.hpp):
// hand-worked values and independent second methods.
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

#include "dsc/eval/statistics.hpp"

namespace dsc::eval {
namespace {

using V = std::vector<double>;
using Starts = std::vector<std::size_t>;

TEST(CoreEvalStatistics, MeanVarianceByHand) {
  // {1, 2, 3, 4}: mean 2.5, Σ(x − μ)² = 2.25 + 0.25 + 0.25 + 2.25 = 5, /4 = 1.25.
  const auto mv = mean_variance(V{1, 2, 3, 4});
  ASSERT_TRUE(mv);
  EXPECT_EQ(mv->mean, 2.5);
  EXPECT_EQ(mv->variance, 1.25);
  EXPECT_FALSE(mean_variance(V{}));
  // Constant: exactly the value and 0 (0.1 · 3 / 3 alone is 0.1 + 1 ulp).
  const auto c = mean_variance(V{0.1, 0.1, 0.1});
  ASSERT_TRUE(c);
  EXPECT_EQ(c->mean, 0.1);
  EXPECT_EQ(c->variance, 0.0);
}

// x = 1..5, y = 2, 4, 5, 4, 5: x̄ = 3, ȳ = 4, dx = −2 −1 0 1 2, dy = −2 0 1 0 1;
// Σdxdy = 4 + 0 + 0 + 0 + 2 = 6, Σdx² = 10, Σdy² = 6: r = 6/sqrt(60) = 0.774596669...
TEST(CoreEvalStatistics, PearsonByHand) {
  const auto r = pearson(V{1, 2, 3, 4, 5}, V{2, 4, 5, 4, 5});
  ASSERT_TRUE(r);
  EXPECT_NEAR(*r, 0.7745966692414834, 1e-15);
  // Perfect linear relations.
  EXPECT_DOUBLE_EQ(*pearson(V{1, 2, 3}, V{-2, -4, -6}), -1.0);
  EXPECT_DOUBLE_EQ(*pearson(V{1, 2, 3}, V{10, 20, 30}), 1.0);
}

// r = (1/n) Σ z_x·z_y with z = (v − mean)/σ, σ the population deviation.
TEST(CoreEvalStatistics, PearsonEqualsTheMeanProductOfZScores) {
  std::mt19937 rng(11);
  std::normal_distribution<double> g(0.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    const std::size_t n = 3 + static_cast<std::size_t>(trial) * 7;
    V x(n), y(n);
    for (std::size_t i = 0; i < n; ++i) {
      x[i] = 300.0 + 50.0 * g(rng);
      y[i] = 0.3 * x[i] + g(rng) * 20.0;
    }
    auto z = [](const V& v) {
      double m = 0.0;
      for (double e : v) m += e;
      m /= static_cast<double>(v.size());
      double s = 0.0;
      for (double e : v) s += (e - m) * (e - m);
      s = std::sqrt(s / static_cast<double>(v.size()));
      V out;
      for (double e : v) out.push_back((e - m) / s);
      return out;
    };
    const V zx = z(x), zy = z(y);
    double r = 0.0;
    for (std::size_t i = 0; i < n; ++i) r += zx[i] * zy[i];
    r /= static_cast<double>(n);
    const auto got = pearson(x, y);
    ASSERT_TRUE(got);
    EXPECT_NEAR(*got, r, 1e-12) << "n " << n;
  }
}

TEST(CoreEvalStatistics, PearsonUndefinedCases) {
  EXPECT_FALSE(pearson(V{1, 1, 1}, V{1, 2, 3}));
  EXPECT_FALSE(pearson(V{1, 2, 3}, V{0.1, 0.1, 0.1}));
  EXPECT_FALSE(pearson(V{1}, V{2}));
  EXPECT_FALSE(pearson(V{}, V{}));
  EXPECT_THROW((void)pearson(V{1, 2}, V{1, 2, 3}), std::invalid_argument);
}

// Runs [1, 2, 3] and [4, 8]:
//   run 1: mean 2, d = −1, 0, 1: pairs (−1)(0) + (0)(1) = 0, Σd² = 2
//   run 2: mean 6, d = −2, 2:    pair (−2)(2) = −4,          Σd² = 8
//   r1 = (0 − 4)/(2 + 8) = −0.4.
// A pair across the runs (3, 4) would add (1)(−2) = −2: −0.6.
// One run [1, 2, 3, 4]: mean 2.5, d = −1.5 −0.5 0.5 1.5: pairs 0.75 − 0.25 + 0.75 = 1.25,
// Σd² = 5: r1 = 0.25; a constant run or a run of one sample after it adds nothing.
TEST(CoreEvalStatistics, Lag1AutocorrelationWithinRunsByHand) {
  EXPECT_DOUBLE_EQ(*lag1_autocorrelation(V{1, 2, 3, 4, 8}, Starts{0, 3}), -0.4);
  EXPECT_DOUBLE_EQ(*lag1_autocorrelation(V{1, 2, 3, 4}, Starts{0}), 0.25);
  EXPECT_DOUBLE_EQ(*lag1_autocorrelation(V{1, 2, 3, 4, 5}, Starts{0, 4}), 0.25);
  EXPECT_DOUBLE_EQ(*lag1_autocorrelation(V{1, 2, 3, 4, 0.7, 0.7, 0.7}, Starts{0, 4}), 0.25);
  // An empty run (equal starts) is allowed.
  EXPECT_DOUBLE_EQ(*lag1_autocorrelation(V{1, 2, 3, 4, 8}, Starts{0, 3, 3}), -0.4);
}

TEST(CoreEvalStatistics, Lag1AutocorrelationUndefinedAndBadRuns) {
  EXPECT_FALSE(lag1_autocorrelation(V{2, 2, 5, 5}, Starts{0, 2}));  // every run constant
  EXPECT_FALSE(lag1_autocorrelation(V{1, 2, 3}, Starts{0, 1, 2}));  // no run of two
  EXPECT_FALSE(lag1_autocorrelation(V{}, Starts{}));
  EXPECT_FALSE(lag1_autocorrelation(V{}, Starts{0}));
  EXPECT_THROW((void)lag1_autocorrelation(V{1, 2}, Starts{}), std::invalid_argument);
  EXPECT_THROW((void)lag1_autocorrelation(V{1, 2}, Starts{1}), std::invalid_argument);
  EXPECT_THROW((void)lag1_autocorrelation(V{1, 2, 3}, Starts{0, 2, 1}), std::invalid_argument);
  EXPECT_THROW((void)lag1_autocorrelation(V{1, 2, 3}, Starts{0, 4}), std::invalid_argument);
}

// r1 = r2 = 0.5: N' = ⌊N · 0.75/1.25⌋ = ⌊0.6 N⌋.
TEST(CoreEvalStatistics, MekoEffectiveNByHand) {
  EXPECT_EQ(meko_effective_n(300, 0.5, 0.5), 180U);
  EXPECT_EQ(meko_effective_n(10, 0.5, 0.5), 6U);
  EXPECT_EQ(meko_effective_n(7, 0.5, 0.5), 4U);  // 4.2
  // r1·r2 = 0.8·0.5 = 0.4: ⌊100 · 0.6/1.4⌋ = ⌊42.857⌋ = 42.
  EXPECT_EQ(meko_effective_n(100, 0.8, 0.5), 42U);
  EXPECT_EQ(meko_effective_n(100, -0.3, 0.5), 100U);
  EXPECT_EQ(meko_effective_n(100, 0.5, -0.3), 100U);
  EXPECT_EQ(meko_effective_n(100, 0.0, 0.9), 100U);
  EXPECT_EQ(meko_effective_n(100, std::nullopt, 0.9), 100U);
  EXPECT_EQ(meko_effective_n(100, 0.9, std::nullopt), 100U);
  EXPECT_EQ(meko_effective_n(100, 1.0, 1.0), 0U);
}

// Two-sided p = 1 − 2∫_0^|t| f(s) ds, f the Student t density with ν degrees
// of freedom, by Simpson's rule on 20000 intervals (independent of Boost).
double simpson_p(double t, double nu) {
  const double log_k =
      std::lgamma((nu + 1) / 2) - std::lgamma(nu / 2) - 0.5 * std::log(nu * std::numbers::pi);
  auto f = [&](double s) { return std::exp(log_k - (nu + 1) / 2 * std::log1p(s * s / nu)); };
  const int n = 20000;
  const double h = std::fabs(t) / n;
  double sum = f(0.0) + f(std::fabs(t));
  for (int i = 1; i < n; ++i) sum += (i % 2 == 1 ? 4.0 : 2.0) * f(i * h);
  return 1.0 - 2.0 * sum * h / 3.0;
}

TEST(CoreEvalStatistics, CorrelationPAgainstKnownValuesAndIntegration) {
  // r = 0.5, n = 12: t = 0.5·sqrt(10/0.75) = 1.8257, ν = 10: p ≈ 0.0979.
  const auto p = correlation_p(0.5, 12);
  ASSERT_TRUE(p);
  EXPECT_NEAR(*p, 0.0979, 5e-5);
  EXPECT_NEAR(*p, simpson_p(0.5 * std::sqrt(10 / 0.75), 10), 1e-10);
  // ν = 1 is the Cauchy law: p = 1 − (2/π)·atan|t|; r = 0.5, n = 3:
  // t = 0.5·sqrt(1/0.75) = 1/√3, atan = π/6: p = 2/3.
  EXPECT_NEAR(*correlation_p(0.5, 3), 2.0 / 3.0, 1e-14);
  // ν = 2: p = 1 − |t|/sqrt(2 + t²); r = −0.6, n = 4: t = −0.6·sqrt(2/0.64) = −1.06066.
  const double t2 = 0.6 * std::sqrt(2 / 0.64);
  EXPECT_NEAR(*correlation_p(-0.6, 4), 1.0 - t2 / std::sqrt(2.0 + t2 * t2), 1e-14);
  for (const auto& [r, n] :
       {std::pair{0.3, std::size_t{50}}, std::pair{-0.8, std::size_t{5}},
        std::pair{0.765, std::size_t{150}}, std::pair{0.05, std::size_t{20}}}) {
    const double nu = static_cast<double>(n - 2);
    const double t = r * std::sqrt(nu / (1 - r * r));
    EXPECT_NEAR(*correlation_p(r, n), simpson_p(t, nu), 1e-10) << "r " << r << " n " << n;
  }
  EXPECT_EQ(*correlation_p(0.0, 30), 1.0);
}

TEST(CoreEvalStatistics, CorrelationPEdgeCases) {
  EXPECT_FALSE(correlation_p(0.5, 2));
  EXPECT_FALSE(correlation_p(0.5, 0));
  EXPECT_EQ(*correlation_p(1.0, 3), 0.0);
  EXPECT_EQ(*correlation_p(-1.0, 10), 0.0);
  EXPECT_THROW((void)correlation_p(1.5, 10), std::invalid_argument);
  EXPECT_THROW((void)correlation_p(std::nan(""), 10), std::invalid_argument);
}

// class 1 = {1, 2, 3}: μ = 2, σ² = 2/3; class 2 = {5, 7}: μ = 6, σ² = 1;
// FLD = (2 − 6)²/(2/3 + 1) = 16 · 3/5 = 9.6.
TEST(CoreEvalStatistics, FisherDiscriminantByHand) {
  EXPECT_NEAR(*fisher_discriminant(V{1, 2, 3}, V{5, 7}), 9.6, 1e-14);
  EXPECT_NEAR(*fisher_discriminant(V{5, 7}, V{1, 2, 3}), 9.6, 1e-14);
  // One constant class: {2, 2} (σ² 0) and {3, 5} (μ 4, σ² 1): (2 − 4)²/1 = 4.
  EXPECT_EQ(*fisher_discriminant(V{2, 2}, V{3, 5}), 4.0);
  EXPECT_FALSE(fisher_discriminant(V{2, 2}, V{3, 3, 3}));       // both constant
  EXPECT_FALSE(fisher_discriminant(V{0.1, 0.1}, V{0.3, 0.3}));  // constant, inexact means
  EXPECT_FALSE(fisher_discriminant(V{}, V{1, 2}));
  EXPECT_FALSE(fisher_discriminant(V{1, 2}, V{}));
}

// normal {0, 0.5, −1, 0}: one > 0: fp = 1/4; degraded {0, 2, 3}: one <= 0: fn = 1/3.
TEST(CoreEvalStatistics, PositiveScoreRatesByHand) {
  const ErrorRates r = positive_score_rates(V{0, 0.5, -1, 0}, V{0, 2, 3});
  ASSERT_TRUE(r.false_positive && r.false_negative);
  EXPECT_EQ(*r.false_positive, 0.25);
  EXPECT_EQ(*r.false_negative, 1.0 / 3.0);
  const ErrorRates e = positive_score_rates(V{}, V{1e-9});
  EXPECT_FALSE(e.false_positive);
  EXPECT_EQ(*e.false_negative, 0.0);
  const ErrorRates f = positive_score_rates(V{-2}, V{});
  EXPECT_EQ(*f.false_positive, 0.0);
  EXPECT_FALSE(f.false_negative);
}

}  // namespace
}  // namespace dsc::eval
