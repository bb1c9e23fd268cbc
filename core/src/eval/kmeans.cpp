#include "dsc/eval/kmeans.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace dsc::eval {

namespace {

// Relative difference below which two costs count as equally good.
constexpr double kTieTolerance = 1e-12;

// Welford's running mean and Σ(x − mean)² of weighted values.
struct Running {
  double count = 0.0, mean = 0.0, ssq = 0.0;
  void add(double v, double weight) {
    if (count == 0.0) {  // exactly v (v·w/w can miss it by an ulp)
      count = weight;
      mean = v;
      return;
    }
    count += weight;
    const double d = v - mean;
    mean += d * weight / count;
    ssq += weight * d * (v - mean);
  }
};

}  // namespace

std::vector<Cluster> kmeans_1d(std::span<const double> xs, std::size_t k) {
  if (k == 0) throw std::invalid_argument("kmeans_1d: k must be at least 1");
  if (std::any_of(xs.begin(), xs.end(), [](double v) { return std::isnan(v); })) {
    throw std::invalid_argument("kmeans_1d: NaN value");
  }
  std::vector<Cluster> clusters;
  if (xs.empty()) return clusters;

  std::vector<double> sorted(xs.begin(), xs.end());
  std::sort(sorted.begin(), sorted.end());
  std::vector<double> value;       // distinct values, ascending
  std::vector<std::size_t> count;  // their multiplicities
  for (double v : sorted) {
    if (!value.empty() && value.back() == v) {
      ++count.back();
    } else {
      value.push_back(v);
      count.push_back(1);
    }
  }
  const std::size_t m = value.size();
  const std::size_t kk = std::min(k, m);

  // e[(c − 1)·(m + 1) + j] = E[c][j]; first[...] = the end i of the first
  // cluster of that optimum. E[c][m] is never needed for c >= 1 (unused).
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const std::size_t stride = m + 1;
  std::vector<double> e(kk * stride, kInf);
  std::vector<std::size_t> first(kk * stride, 0);
  std::vector<double> ssq(m);  // ssq[i] = Σ(x − mean)² of distinct values j..i
  for (std::size_t jj = m; jj-- > 0;) {
    Running run;
    for (std::size_t i = jj; i < m; ++i) {
      run.add(value[i], static_cast<double>(count[i]));
      ssq[i] = run.ssq;
    }
    e[jj] = ssq[m - 1];
    first[jj] = m - 1;
    for (std::size_t c = 2; c <= kk; ++c) {
      if (m - jj < c) break;  // fewer values than clusters
      const double* next = e.data() + (c - 2) * stride;
      double best = kInf;
      std::size_t best_i = jj;
      // The first cluster jj..i leaves m − i − 1 >= c − 1 values.
      for (std::size_t i = jj; i + c <= m; ++i) {
        const double cost = ssq[i] + next[i + 1];
        // Costs are >= 0; a later i must be better by more than the tie
        // tolerance (rounding must not break ties of equal real sums).
        if (i == jj || cost < best - kTieTolerance * best) {
          best = cost;
          best_i = i;
        }
      }
      e[(c - 1) * stride + jj] = best;
      first[(c - 1) * stride + jj] = best_i;
    }
  }

  clusters.reserve(kk);
  std::size_t j = 0;
  for (std::size_t c = kk; c >= 1; --c) {
    const std::size_t end = first[(c - 1) * stride + j];
    Running run;
    Cluster cl;
    cl.lo = value[j];
    cl.hi = value[end];
    for (std::size_t i = j; i <= end; ++i) {
      run.add(value[i], static_cast<double>(count[i]));
      cl.size += count[i];
    }
    cl.mean = run.mean;
    clusters.push_back(cl);
    j = end + 1;
  }
  return clusters;
}

std::optional<double> degraded_threshold(std::span<const Cluster> clusters) {
  if (clusters.empty()) return std::nullopt;
  std::size_t largest = 0;
  for (std::size_t i = 1; i < clusters.size(); ++i) {
    if (clusters[i].size > clusters[largest].size) largest = i;
  }
  if (largest + 1 >= clusters.size()) return std::nullopt;
  return (clusters[largest].hi + clusters[largest + 1].lo) / 2.0;
}

}  // namespace dsc::eval
