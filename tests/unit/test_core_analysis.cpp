// The analysis over a hand-made sample table: per-point statistics, the
// Best of bounded and unbounded indicators, N = points where a statistic is
// defined, the degraded rule, and the groups. Values worked out by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "dsc/analysis.hpp"

namespace dsc {
namespace {

// Two runs of three samples; Errors run 0: 100, 200, 400; run 1: 150, 350, 500.
// Threshold 300: samples 2, 4, 5 degraded.
// Indicator "a" (unbounded), 3 points: p0 score = Error/100 (r = 1),
//   p1 constant 0 (r and FLD undefined), p2 score = −Error/100 (r = −1).
// Indicator "b" (bounded), 2 points: p0 score = −Error/100 (r = −1),
//   p1 score = 0, 0, 1, 0, 1, 1 (the degraded flags: r > 0, < 1).
SampleTable table() {
  SampleTable t;
  t.name = "hand";
  t.scores = {ScoreAggregation::kMeanSuspect};
  t.runs.resize(2);
  t.runs[0].name = "narrow-s1-laser";
  t.runs[0].entry = "narrow";
  t.runs[0].sensors = "laser";
  t.runs[1].name = "wide-s1-laser";
  t.runs[1].entry = "wide";
  t.runs[1].sensors = "laser";
  TableIndicator a;
  a.name = "a";
  a.plugin = "a";
  a.swept = {"threshold"};
  a.sweep = {{1.0, 2.0, 3.0}};
  TableIndicator b = a;
  b.name = "b";
  b.plugin = "b";
  b.bounded = true;
  b.sweep = {{0.5, 0.6}};
  t.indicators = {a, b};
  const double errors[] = {100, 200, 400, 150, 350, 500};
  for (int s = 0; s < 6; ++s) {
    TableSample smp;
    smp.run = s < 3 ? 0 : 1;
    smp.index = s % 3;
    smp.error = errors[s];
    t.samples.push_back(smp);
  }
  t.allocate();
  const double flags[] = {0, 0, 1, 0, 1, 1};
  for (std::size_t s = 0; s < 6; ++s) {
    t.score(s, 0, 0) = errors[s] / 100.0;
    t.score(s, 1, 0) = 0.0;
    t.score(s, 2, 0) = -errors[s] / 100.0;
    t.score(s, 3, 0) = -errors[s] / 100.0;
    t.score(s, 4, 0) = flags[s];
    for (std::size_t p = 0; p < 5; ++p) t.delta2(s, p) = static_cast<double>(p + s);
  }
  return t;
}

const TestSummary& summary(const Analysis& a, std::size_t indicator, EvalTest test) {
  for (const TestSummary& s : a.summary) {
    if (s.indicator == indicator && s.test == test) return s;
  }
  ADD_FAILURE() << "no summary";
  return a.summary.front();
}

TEST(Analysis, DegradedFlagsAndGroups) {
  const Analysis a = analyze(table(), AnalysisOptions{});
  ASSERT_TRUE(a.threshold);
  EXPECT_EQ(*a.threshold, 300.0);
  ASSERT_EQ(a.degraded.size(), 6U);
  const bool expected[] = {false, false, true, false, true, true};
  for (std::size_t s = 0; s < 6; ++s) EXPECT_EQ(a.degraded[s], expected[s]) << s;
  ASSERT_EQ(a.groups.size(), 2U);
  EXPECT_EQ(a.groups[0].environment, "narrow");
  EXPECT_EQ(a.groups[0].runs, 1U);
  EXPECT_EQ(a.groups[0].samples, 3U);
  EXPECT_EQ(a.groups[0].degraded, 1U);
  EXPECT_DOUBLE_EQ(*a.groups[0].mean_error, 700.0 / 3.0);
  EXPECT_EQ(a.groups[1].degraded, 2U);
  EXPECT_DOUBLE_EQ(*a.groups[1].mean_error, 1000.0 / 3.0);
  // Bonferroni over the table's 5 points.
  EXPECT_DOUBLE_EQ(a.alpha_bonferroni, 0.01);
}

TEST(Analysis, PointStatisticsByHand) {
  const Analysis a = analyze(table(), AnalysisOptions{});
  ASSERT_EQ(a.points.size(), 5U);
  const PointStats& p0 = a.points[0];
  EXPECT_EQ(p0.n, 6U);
  ASSERT_TRUE(p0.r);
  EXPECT_NEAR(*p0.r, 1.0, 1e-12);
  // The Error series' lag-1 autocorrelation within runs is negative
  // (run 0: d = −133.3, −33.3, 166.7 → pairs sum −1111.1; run 1 −277.8), so
  // Meko's N' = N.
  EXPECT_EQ(p0.n_eff, 6U);
  ASSERT_TRUE(p0.p);
  EXPECT_EQ(*p0.p, 0.0);  // |r| = 1
  EXPECT_TRUE(p0.significant_bonferroni);
  // FLD: normal 1, 2, 1.5 (μ 1.5, σ² 1/6); degraded 4, 3.5, 5 (μ 25/6,
  // σ² 7/18): (8/3)² / (1/6 + 7/18) = (64/9)/(10/18) = 12.8.
  ASSERT_TRUE(p0.fld);
  EXPECT_NEAR(*p0.fld, 12.8, 1e-12);
  EXPECT_EQ(*p0.fp_rate, 1.0);  // every normal sample has score > 0
  EXPECT_EQ(*p0.fn_rate, 0.0);
  // Δ² of point 0 = sample index: mean of 0..5 = 2.5.
  EXPECT_DOUBLE_EQ(*p0.delta2_mean, 2.5);

  const PointStats& p1 = a.points[1];  // constant score
  EXPECT_FALSE(p1.r);
  EXPECT_FALSE(p1.p);
  EXPECT_FALSE(p1.fld);
  EXPECT_EQ(*p1.fp_rate, 0.0);
  EXPECT_EQ(*p1.fn_rate, 1.0);
  EXPECT_DOUBLE_EQ(*p1.delta2_mean, 3.5);
}

TEST(Analysis, BestAndNOverPoints) {
  const Analysis a = analyze(table(), AnalysisOptions{});
  // a, estimation: r defined at p0 (1) and p2 (−1): N 2 of 3, mean 0,
  // population variance 1, best = largest r = 1 at p0.
  const TestSummary& ae = summary(a, 0, EvalTest::kEstimation);
  EXPECT_EQ(ae.n, 2U);
  EXPECT_EQ(ae.n_points, 3U);
  EXPECT_NEAR(*ae.mean, 0.0, 1e-12);
  EXPECT_NEAR(*ae.variance, 1.0, 1e-12);
  EXPECT_NEAR(*ae.best, 1.0, 1e-12);
  EXPECT_EQ(*ae.best_point, 0U);
  EXPECT_TRUE(ae.best_significant_bonferroni);
  // a, isolation: Δ² defined everywhere (N 3); means 2.5, 3.5, 4.5; best =
  // smallest.
  const TestSummary& ai = summary(a, 0, EvalTest::kIsolation);
  EXPECT_EQ(ai.n, 3U);
  EXPECT_DOUBLE_EQ(*ai.best, 2.5);
  EXPECT_EQ(*ai.best_point, 0U);
  EXPECT_DOUBLE_EQ(*ai.mean, 3.5);
  EXPECT_NEAR(*ai.variance, 2.0 / 3.0, 1e-12);
  // a, classification: FLD at p0 and p2 (the same separation, 12.8), N 2.
  const TestSummary& ac = summary(a, 0, EvalTest::kClassification);
  EXPECT_EQ(ac.n, 2U);
  EXPECT_NEAR(*ac.best, 12.8, 1e-12);
  EXPECT_EQ(*ac.best_point, 0U);  // ties keep the first point
  // b is bounded: best = largest |r|, i.e. −1 at p0, not p1's positive r.
  const TestSummary& be = summary(a, 1, EvalTest::kEstimation);
  EXPECT_EQ(be.n, 2U);
  EXPECT_NEAR(*be.best, -1.0, 1e-12);
  EXPECT_EQ(*be.best_point, 0U);
  // p1 of b: r of the flags 0,0,1,0,1,1 with the Errors, against the
  // textbook formula Σdx·dy / sqrt(Σdx²·Σdy²) computed here:
  const PointStats& bp1 = a.points[4];
  ASSERT_TRUE(bp1.r);
  const double e[] = {100, 200, 400, 150, 350, 500};
  const double f[] = {0, 0, 1, 0, 1, 1};
  double me = 0, mf = 0;
  for (int i = 0; i < 6; ++i) {
    me += e[i] / 6;
    mf += f[i] / 6;
  }
  double sef = 0, see = 0, sff = 0;
  for (int i = 0; i < 6; ++i) {
    sef += (e[i] - me) * (f[i] - mf);
    see += (e[i] - me) * (e[i] - me);
    sff += (f[i] - mf) * (f[i] - mf);
  }
  EXPECT_NEAR(*bp1.r, sef / std::sqrt(see * sff), 1e-12);
  EXPECT_GT(*bp1.r, 0.8);
}

TEST(Analysis, UnboundedIndicatorKeepsTheLargestSignedR) {
  SampleTable t = table();
  t.indicators[1].bounded = false;
  const Analysis a = analyze(t, AnalysisOptions{});
  const TestSummary& be = summary(a, 1, EvalTest::kEstimation);
  EXPECT_EQ(*be.best_point, 1U);  // the positive r, not the −1
  EXPECT_GT(*be.best, 0.8);
}

TEST(Analysis, KmeansRuleAndOtherThresholds) {
  // Errors with three obvious groups, the largest (4 samples) lowest:
  // {10, 11, 12, 13}, {100}, {200} → threshold midway 13 … 100 = 56.5.
  SampleTable t = table();
  const double errors[] = {10, 11, 100, 12, 13, 200};
  for (std::size_t s = 0; s < 6; ++s) t.samples[s].error = errors[s];
  AnalysisOptions o;
  o.error_threshold.reset();
  const Analysis a = analyze(t, o);
  ASSERT_TRUE(a.threshold);
  EXPECT_DOUBLE_EQ(*a.threshold, 56.5);
  EXPECT_EQ(a.clusters.size(), 3U);
  EXPECT_EQ(a.degraded[2], true);
  EXPECT_EQ(a.degraded[5], true);
  EXPECT_EQ(a.degraded[4], false);
  // A fixed threshold above every Error: no degraded sample, FLD undefined.
  o.error_threshold = 1e6;
  const Analysis none = analyze(t, o);
  EXPECT_FALSE(none.points[0].fld);
  EXPECT_FALSE(none.points[0].fn_rate);
  EXPECT_EQ(summary(none, 0, EvalTest::kClassification).n, 0U);
}

TEST(Analysis, OneScoreOfSeveral) {
  SampleTable t = table();
  t.scores = {ScoreAggregation::kMeanSuspect, ScoreAggregation::kMeanGrid};
  t.allocate();
  for (std::size_t s = 0; s < 6; ++s) {
    for (std::size_t p = 0; p < 5; ++p) t.score(s, p, 1) = static_cast<double>(s * p);
  }
  AnalysisOptions o;
  EXPECT_EQ(analyze(t, o).points.size(), 10U);
  o.score = ScoreAggregation::kMeanGrid;
  const Analysis a = analyze(t, o);
  ASSERT_EQ(a.points.size(), 5U);
  EXPECT_EQ(a.points[0].score, 1U);
  EXPECT_FALSE(a.points[0].r);  // s·0 = 0: constant
  ASSERT_TRUE(a.points[1].r);   // s·1 = 0..5 against the Errors
}

TEST(Analysis, TablesAreAlphabeticalWithThePapersValues) {
  SampleTable t = table();
  t.indicators[0].name = "zeta";
  t.indicators[0].plugin = "gambino";
  const std::string md = format_tables(t, analyze(t, AnalysisOptions{}));
  const auto b = md.find("| b |");
  const auto z = md.find("| zeta |");
  ASSERT_NE(b, std::string::npos);
  ASSERT_NE(z, std::string::npos);
  EXPECT_LT(b, z);
  // zeta is a gambino: its row carries the paper's Table 2(a) values.
  EXPECT_NE(md.find("| 0.331 | 0.090 | 0.765* | 20 |"), std::string::npos) << md;
  EXPECT_NE(md.find("1.000**"), std::string::npos);  // our best r, Bonferroni-significant
}

}  // namespace
}  // namespace dsc
