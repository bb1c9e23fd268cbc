#include "dsc/eval/statistics.hpp"

#include <algorithm>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <stdexcept>

namespace dsc::eval {

namespace {

bool constant(std::span<const double> xs) {
  return std::all_of(xs.begin(), xs.end(), [&](double v) { return v == xs.front(); });
}

double mean_of(std::span<const double> xs) {
  double sum = 0.0;
  for (double v : xs) sum += v;
  return sum / static_cast<double>(xs.size());
}

}  // namespace

std::optional<MeanVariance> mean_variance(std::span<const double> xs) {
  if (xs.empty()) return std::nullopt;
  if (constant(xs)) return MeanVariance{xs.front(), 0.0};
  MeanVariance mv;
  mv.mean = mean_of(xs);
  double ss = 0.0;
  for (double v : xs) {
    const double d = v - mv.mean;
    ss += d * d;
  }
  mv.variance = ss / static_cast<double>(xs.size());
  return mv;
}

std::optional<double> pearson(std::span<const double> x, std::span<const double> y) {
  if (x.size() != y.size()) throw std::invalid_argument("pearson: series of different sizes");
  if (x.size() < 2 || constant(x) || constant(y)) return std::nullopt;
  const double mx = mean_of(x), my = mean_of(y);
  double sxx = 0.0, syy = 0.0, sxy = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double dx = x[i] - mx, dy = y[i] - my;
    sxx += dx * dx;
    syy += dy * dy;
    sxy += dx * dy;
  }
  if (sxx == 0.0 || syy == 0.0) return std::nullopt;  // not reached for finite input
  return std::clamp(sxy / std::sqrt(sxx * syy), -1.0, 1.0);
}

std::optional<double> lag1_autocorrelation(std::span<const double> xs,
                                           std::span<const std::size_t> run_starts) {
  if (run_starts.empty()) {
    if (xs.empty()) return std::nullopt;
    throw std::invalid_argument("lag1_autocorrelation: no run start");
  }
  if (run_starts.front() != 0) {
    throw std::invalid_argument("lag1_autocorrelation: the first run must start at 0");
  }
  for (std::size_t k = 0; k < run_starts.size(); ++k) {
    if ((k > 0 && run_starts[k] < run_starts[k - 1]) || run_starts[k] > xs.size()) {
      throw std::invalid_argument(
          "lag1_autocorrelation: run starts must be ascending and within the series");
    }
  }
  double num = 0.0, den = 0.0;
  bool pair = false;
  for (std::size_t k = 0; k < run_starts.size(); ++k) {
    const std::size_t begin = run_starts[k];
    const std::size_t end = k + 1 < run_starts.size() ? run_starts[k + 1] : xs.size();
    const std::span<const double> run = xs.subspan(begin, end - begin);
    if (run.size() >= 2) pair = true;
    if (run.size() < 2 || constant(run)) continue;  // deviations all 0
    const double m = mean_of(run);
    for (std::size_t t = 0; t < run.size(); ++t) {
      const double d = run[t] - m;
      den += d * d;
      if (t + 1 < run.size()) num += d * (run[t + 1] - m);
    }
  }
  if (!pair || den == 0.0) return std::nullopt;
  return num / den;
}

std::size_t meko_effective_n(std::size_t n, std::optional<double> r1, std::optional<double> r2) {
  if (!r1 || !r2 || !(*r1 > 0.0) || !(*r2 > 0.0)) return n;
  const double p = std::min(*r1 * *r2, 1.0);
  const double n_eff = std::floor(static_cast<double>(n) * (1.0 - p) / (1.0 + p));
  return static_cast<std::size_t>(n_eff);
}

std::optional<double> correlation_p(double r, std::size_t n_eff) {
  if (!(std::fabs(r) <= 1.0)) {
    throw std::invalid_argument("correlation_p: |r| must be at most 1");
  }
  if (n_eff < 3) return std::nullopt;
  if (std::fabs(r) == 1.0) return 0.0;
  const auto df = static_cast<double>(n_eff - 2);
  const double t = r * std::sqrt(df / (1.0 - r * r));
  const boost::math::students_t dist(df);
  const double p = 2.0 * boost::math::cdf(boost::math::complement(dist, std::fabs(t)));
  return std::min(p, 1.0);
}

std::optional<double> fisher_discriminant(std::span<const double> class1,
                                          std::span<const double> class2) {
  const auto a = mean_variance(class1);
  const auto b = mean_variance(class2);
  if (!a || !b) return std::nullopt;
  const double var = a->variance + b->variance;
  if (var == 0.0) return std::nullopt;
  const double d = a->mean - b->mean;
  return d * d / var;
}

ErrorRates positive_score_rates(std::span<const double> normal_scores,
                                std::span<const double> degraded_scores) {
  ErrorRates rates;
  if (!normal_scores.empty()) {
    const auto fp =
        std::count_if(normal_scores.begin(), normal_scores.end(), [](double s) { return s > 0.0; });
    rates.false_positive = static_cast<double>(fp) / static_cast<double>(normal_scores.size());
  }
  if (!degraded_scores.empty()) {
    const auto fn = std::count_if(degraded_scores.begin(), degraded_scores.end(),
                                  [](double s) { return !(s > 0.0); });
    rates.false_negative = static_cast<double>(fn) / static_cast<double>(degraded_scores.size());
  }
  return rates;
}

}  // namespace dsc::eval
