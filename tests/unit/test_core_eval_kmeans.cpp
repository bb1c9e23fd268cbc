// Exact 1-D k-means and the degraded threshold (kmeans.hpp): by hand and
// against brute force over every split into three intervals.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include "dsc/eval/kmeans.hpp"

namespace dsc::eval {
namespace {

using V = std::vector<double>;

TEST(CoreEvalKmeans, ThreeSeparatedGroups) {
  const V xs = {100.0, 1.0, 10.2, 0.9, 101.0, 9.8, 1.1, 99.0, 10.0, 100.5};
  const auto c = kmeans_1d(xs, 3);
  ASSERT_EQ(c.size(), 3U);
  EXPECT_EQ(c[0].lo, 0.9);
  EXPECT_EQ(c[0].hi, 1.1);
  EXPECT_EQ(c[0].size, 3U);
  EXPECT_NEAR(c[0].mean, 1.0, 1e-14);
  EXPECT_EQ(c[1].lo, 9.8);
  EXPECT_EQ(c[1].hi, 10.2);
  EXPECT_EQ(c[1].size, 3U);
  EXPECT_NEAR(c[1].mean, 10.0, 1e-14);
  EXPECT_EQ(c[2].lo, 99.0);
  EXPECT_EQ(c[2].hi, 101.0);
  EXPECT_EQ(c[2].size, 4U);
  EXPECT_NEAR(c[2].mean, 100.125, 1e-13);
  // The largest cluster is the top one: no threshold.
  EXPECT_FALSE(degraded_threshold(c));
}

TEST(CoreEvalKmeans, FewerDistinctValuesThanK) {
  const auto two = kmeans_1d(V{7, 5, 5, 7, 5}, 3);
  ASSERT_EQ(two.size(), 2U);
  EXPECT_EQ(two[0].lo, 5.0);
  EXPECT_EQ(two[0].hi, 5.0);
  EXPECT_EQ(two[0].mean, 5.0);
  EXPECT_EQ(two[0].size, 3U);
  EXPECT_EQ(two[1].mean, 7.0);
  EXPECT_EQ(two[1].size, 2U);
  const auto one = kmeans_1d(V{0.1, 0.1, 0.1}, 3);
  ASSERT_EQ(one.size(), 1U);
  EXPECT_EQ(one[0].mean, 0.1);  // exactly
  EXPECT_EQ(one[0].size, 3U);
  EXPECT_TRUE(kmeans_1d(V{}, 3).empty());
  // k = 1: everything; k = n: each value alone.
  const auto all = kmeans_1d(V{3, 1, 2}, 1);
  ASSERT_EQ(all.size(), 1U);
  EXPECT_EQ(all[0].mean, 2.0);
  EXPECT_EQ(kmeans_1d(V{3, 1, 2}, 5).size(), 3U);
}

// {0, 1, 2}, k = 2: {0}|{1, 2} and {0, 1}|{2} both have Σ(x − mean)² = 0.5;
// the smallest first boundary wins: {0}|{1, 2}.
// Equal values share a cluster: {1, 1, 2, 3, 3}, k = 2: a split between the two
// 3s is not offered; {1, 1}|{2, 3, 3} (0 + 0.667) beats {1, 1, 2}|{3, 3} (0.667 + 0)
// only by the tie rule — both 2/3.
TEST(CoreEvalKmeans, TiesTakeTheSmallestFirstBoundary) {
  const auto c = kmeans_1d(V{2, 0, 1}, 2);
  ASSERT_EQ(c.size(), 2U);
  EXPECT_EQ(c[0].size, 1U);
  EXPECT_EQ(c[1].lo, 1.0);
  const auto d = kmeans_1d(V{3, 1, 3, 2, 1}, 2);
  ASSERT_EQ(d.size(), 2U);
  EXPECT_EQ(d[0].hi, 1.0);
  EXPECT_EQ(d[0].size, 2U);
  EXPECT_EQ(d[1].size, 3U);
}

double ssq(const V& s, std::size_t b, std::size_t e) {  // two-pass, [b, e)
  double m = 0.0;
  for (std::size_t i = b; i < e; ++i) m += s[i];
  m /= static_cast<double>(e - b);
  double q = 0.0;
  for (std::size_t i = b; i < e; ++i) q += (s[i] - m) * (s[i] - m);
  return q;
}

// Brute force: every split of the sorted values into [0, b1), [b1, b2),
// [b2, n) at positions between distinct values; the least Σ ssq, and among
// splits within 1e-9 of it the smallest (b1, b2). The DP must give that split
// (its clusters' sizes) and the same sum within 1e-9.
TEST(CoreEvalKmeans, MatchesBruteForceOverAllThreeWaySplits) {
  std::mt19937 rng(5);
  int checked = 0;
  for (int trial = 0; trial < 600; ++trial) {
    const std::size_t n = 3 + static_cast<std::size_t>(trial) % 10;  // 3..12
    V xs(n);
    if (trial % 2 == 0) {
      std::uniform_real_distribution<double> u(0.0, 1000.0);
      for (auto& v : xs) v = u(rng);
    } else {
      std::uniform_int_distribution<int> u(0, 5);  // many ties
      for (auto& v : xs) v = u(rng);
    }
    V s = xs;
    std::sort(s.begin(), s.end());
    double best = std::numeric_limits<double>::infinity();
    std::size_t best1 = 0, best2 = 0;
    for (int pass = 0; pass < 2; ++pass) {  // pass 0: the least sum; pass 1: the first near it
      for (std::size_t b1 = 1; b1 < n; ++b1) {
        if (s[b1 - 1] == s[b1]) continue;
        for (std::size_t b2 = b1 + 1; b2 < n; ++b2) {
          if (s[b2 - 1] == s[b2]) continue;
          const double q = ssq(s, 0, b1) + ssq(s, b1, b2) + ssq(s, b2, n);
          if (pass == 0) {
            best = std::min(best, q);
          } else if (best1 == 0 && q <= best + 1e-9 * (1.0 + best)) {
            best1 = b1;
            best2 = b2;
          }
        }
      }
    }
    const auto c = kmeans_1d(xs, 3);
    if (best1 == 0) {  // fewer than three distinct values
      EXPECT_LT(c.size(), 3U);
      continue;
    }
    ASSERT_EQ(c.size(), 3U) << "trial " << trial;
    EXPECT_EQ(c[0].size, best1) << "trial " << trial;
    EXPECT_EQ(c[1].size, best2 - best1) << "trial " << trial;
    EXPECT_EQ(c[2].size, n - best2) << "trial " << trial;
    const double q = ssq(s, 0, c[0].size) + ssq(s, c[0].size, c[0].size + c[1].size) +
                     ssq(s, c[0].size + c[1].size, n);
    EXPECT_NEAR(q, best, 1e-9 * (1.0 + best)) << "trial " << trial;
    EXPECT_EQ(c[0].lo, s[0]);
    EXPECT_EQ(c[2].hi, s[n - 1]);
    double middle = 0.0;
    for (std::size_t i = best1; i < best2; ++i) middle += s[i];
    EXPECT_NEAR(c[1].mean, middle / static_cast<double>(best2 - best1), 1e-9);
    ++checked;
  }
  EXPECT_GT(checked, 400);
}

// Clusters (sizes 50, 5, 3): the largest is the first; threshold midway between
// its top 10 and the next cluster's bottom 30: 20.
TEST(CoreEvalKmeans, DegradedThresholdByHand) {
  const std::vector<Cluster> c = {
      {0.0, 10.0, 4.0, 50}, {30.0, 40.0, 35.0, 5}, {100.0, 120.0, 110.0, 3}};
  EXPECT_EQ(*degraded_threshold(c), 20.0);
  // Largest in the middle: between it (hi 40) and the top (lo 100): 70.
  const std::vector<Cluster> mid = {
      {0.0, 10.0, 4.0, 5}, {30.0, 40.0, 35.0, 50}, {100.0, 120.0, 110.0, 3}};
  EXPECT_EQ(*degraded_threshold(mid), 70.0);
  // Equal sizes: the lower one.
  const std::vector<Cluster> tie = {
      {0.0, 10.0, 4.0, 5}, {30.0, 40.0, 35.0, 5}, {100.0, 120.0, 110.0, 1}};
  EXPECT_EQ(*degraded_threshold(tie), 20.0);
  // Largest at the top, a single cluster, none: no threshold.
  const std::vector<Cluster> top = {
      {0.0, 10.0, 4.0, 1}, {30.0, 40.0, 35.0, 2}, {100.0, 120.0, 110.0, 5}};
  EXPECT_FALSE(degraded_threshold(top));
  EXPECT_FALSE(degraded_threshold(std::vector<Cluster>{{1.0, 2.0, 1.5, 4}}));
  EXPECT_FALSE(degraded_threshold(std::vector<Cluster>{}));
}

// The paper's use: many accurate grids with small Error, a few bad ones.
TEST(CoreEvalKmeans, ThresholdOfAClusteringOfErrorScores) {
  V xs;
  for (int i = 0; i < 40; ++i) xs.push_back(100.0 + i);     // 100..139
  for (int i = 0; i < 8; ++i) xs.push_back(400.0 + 5 * i);  // 400..435
  for (int i = 0; i < 3; ++i) xs.push_back(900.0 + i);      // 900..902
  const auto c = kmeans_1d(xs, 3);
  ASSERT_EQ(c.size(), 3U);
  EXPECT_EQ(c[0].size, 40U);
  EXPECT_EQ(*degraded_threshold(c), (139.0 + 400.0) / 2);
}

TEST(CoreEvalKmeans, BadInputThrows) {
  EXPECT_THROW((void)kmeans_1d(V{1, 2}, 0), std::invalid_argument);
  EXPECT_THROW((void)kmeans_1d(V{1, std::nan("")}, 3), std::invalid_argument);
}

}  // namespace
}  // namespace dsc::eval
