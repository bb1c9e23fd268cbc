// Honest thresholds over hand-made sample tables: the folds (no held-out
// sample in training), the threshold rule, each test's choice on the
// training samples and its held-out value, the summaries over folds, thread
// invariance, and bad input. Values worked out by hand in the comments.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <set>

#include "dsc/error.hpp"
#include "dsc/learn.hpp"

namespace dsc {
namespace {

// Four runs of which three have truth: A (sonar), B (laser), C (sonar), each
// 4 samples with Errors 100, 200, 400, 500 (threshold 300: the last two
// degraded); D (laser) 2 samples without truth.
// Indicator a (unbounded), 2 points:
//   a0 = Error/100 + (0.5, −0.5, 0.5, −0.5) in every environment: scores
//        1.5, 1.5, 4.5, 4.5 — r = 900/sqrt(9·100000) = 3/√10 on any union;
//   a1 = Error/100 in A and B (r = 1), 6 − Error/100 in C (r = −1).
//   Δ²: a0 5 everywhere; a1 3 in A and B, 9 in C.
// Indicator b (bounded), 1 point: −Error/100 (r = −1 everywhere).
// Indicator c (unbounded), 2 points (normal | degraded scores):
//   c0 = 0, 1 | 3, 4 everywhere: FLD (3.5 − 0.5)²/(0.25 + 0.25) = 18;
//   c1 = 0, 0.5 | 3.5, 4 in A and B (FLD 3.5²/0.125 = 98), 2, 3 | 1, 2 in C.
SampleTable table() {
  SampleTable t;
  t.name = "hand";
  t.scores = {ScoreAggregation::kMeanSuspect};
  const char* envs[] = {"A", "B", "C", "D"};
  const char* sensors[] = {"sonar", "laser", "sonar", "laser"};
  for (int r = 0; r < 4; ++r) {
    TableRun run;
    run.entry = envs[r];
    run.sensors = sensors[r];
    run.name = std::string(envs[r]) + "-s1-" + sensors[r];
    run.has_truth = r < 3;
    t.runs.push_back(run);
  }
  TableIndicator a;
  a.name = a.plugin = "a";
  a.swept = {"threshold"};
  a.sweep = {{1.0, 2.0}};
  TableIndicator b = a;
  b.name = b.plugin = "b";
  b.bounded = true;
  b.sweep = {{1.0}};
  TableIndicator c = a;
  c.name = c.plugin = "c";
  t.indicators = {a, b, c};
  const double errors[] = {100, 200, 400, 500};
  for (std::size_t r = 0; r < 4; ++r) {
    for (int s = 0; s < (r < 3 ? 4 : 2); ++s) {
      TableSample smp;
      smp.run = r;
      smp.index = s;
      if (r < 3) smp.error = errors[s];
      t.samples.push_back(smp);
    }
  }
  t.allocate();
  const double wobble[] = {0.5, -0.5, 0.5, -0.5};
  const double c0[] = {0, 1, 3, 4};
  const double c1_ab[] = {0, 0.5, 3.5, 4};
  const double c1_c[] = {2, 3, 1, 2};
  for (std::size_t s = 0; s < 12; ++s) {
    const bool in_c = s >= 8;
    const double e = errors[s % 4] / 100.0;
    t.score(s, 0, 0) = e + wobble[s % 4];
    t.score(s, 1, 0) = in_c ? 6.0 - e : e;
    t.score(s, 2, 0) = -e;
    t.score(s, 3, 0) = c0[s % 4];
    t.score(s, 4, 0) = in_c ? c1_c[s % 4] : c1_ab[s % 4];
    t.delta2(s, 0) = 5.0;
    t.delta2(s, 1) = in_c ? 9.0 : 3.0;
  }
  return t;
}

std::vector<std::optional<bool>> flags(const SampleTable& t) {
  std::vector<std::optional<bool>> d(t.samples.size());
  for (std::size_t s = 0; s < t.samples.size(); ++s) {
    if (t.samples[s].error) d[s] = *t.samples[s].error >= 300.0;
  }
  return d;
}

// Pearson's r by the textbook formula.
double textbook_r(const std::vector<double>& x, const std::vector<double>& y) {
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    mx += x[i] / static_cast<double>(x.size());
    my += y[i] / static_cast<double>(y.size());
  }
  double sxy = 0, sxx = 0, syy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
    syy += (y[i] - my) * (y[i] - my);
  }
  return sxy / std::sqrt(sxx * syy);
}

const LearnedChoice& choice(const Learning& l, std::size_t fold, std::size_t indicator,
                            EvalTest test) {
  for (const LearnedChoice& c : l.choices) {
    if (c.fold == fold && c.indicator == indicator && c.test == test) return c;
  }
  ADD_FAILURE() << "no choice";
  return l.choices.front();
}

const LearnedSummary& summary(const Learning& l, std::size_t indicator, EvalTest test) {
  for (const LearnedSummary& s : l.summary) {
    if (s.indicator == indicator && s.test == test) return s;
  }
  ADD_FAILURE() << "no summary";
  return l.summary.front();
}

TEST(LearnFolds, NoHeldOutSampleInTraining) {
  const SampleTable t = table();
  for (const FoldBy by : {FoldBy::kEnvironment, FoldBy::kRun, FoldBy::kSensor}) {
    const std::vector<Fold> folds = make_folds(t, by, flags(t));
    // D has no truth: never a fold, never a sample of one.
    ASSERT_EQ(folds.size(), by == FoldBy::kSensor ? 2U : 3U) << to_string(by);
    for (const Fold& f : folds) {
      const auto key = [&](std::size_t s) {
        const TableRun& run = t.runs[t.samples[s].run];
        return by == FoldBy::kEnvironment ? run.entry : by == FoldBy::kRun ? run.name : run.sensors;
      };
      std::set<std::size_t> seen;
      for (const std::size_t s : f.test) {
        EXPECT_EQ(key(s), f.held_out);
        seen.insert(s);
      }
      for (const std::size_t s : f.train) {
        EXPECT_NE(key(s), f.held_out) << "held-out sample " << s << " in training";
        EXPECT_EQ(seen.count(s), 0U);
        seen.insert(s);
      }
      // Together: every sample with an Error, once.
      EXPECT_EQ(seen.size(), 12U);
      EXPECT_LT(*seen.rbegin(), 12U);
      EXPECT_TRUE(std::is_sorted(f.train.begin(), f.train.end()));
      EXPECT_EQ(f.train_degraded + f.test_degraded, 6U);
    }
  }
  const std::vector<Fold> env = make_folds(t, FoldBy::kEnvironment, flags(t));
  EXPECT_EQ(env[0].held_out, "A");
  EXPECT_EQ(env[2].held_out, "C");
  EXPECT_EQ(env[2].test, (std::vector<std::size_t>{8, 9, 10, 11}));
  EXPECT_EQ(env[2].train.size(), 8U);
  const std::vector<Fold> sensor = make_folds(t, FoldBy::kSensor, flags(t));
  EXPECT_EQ(sensor[0].held_out, "sonar");
  EXPECT_EQ(sensor[0].test.size(), 8U);  // A and C
  EXPECT_EQ(sensor[1].test, (std::vector<std::size_t>{4, 5, 6, 7}));
}

TEST(LearnFolds, BadInput) {
  SampleTable t = table();
  // Only A keeps its truth: a single environment.
  for (std::size_t s = 4; s < t.samples.size(); ++s) t.samples[s].error.reset();
  try {
    (void)make_folds(t, FoldBy::kEnvironment, flags(t));
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "--by environment: the folder has a single environment with truth ('A'); "
                  "leave-one-out needs at least two"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW((void)learn(t, LearnOptions{}), ConfigError);
  for (TableSample& s : t.samples) s.error.reset();
  try {
    (void)learn(t, LearnOptions{});
    FAIL() << "no error";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("no sample has an Error"), std::string::npos) << e.what();
  }
}

TEST(LearnThreshold, SmallestBalancedErrorTiesToTheSmallest) {
  // normal 0, 0, 1; degraded 0.5, 3, 4. Candidates and (fp + fn)/2:
  // t = 0: fp 1/3, fn 0 → 1/6; t = 0.5: 1/3, 1/3 → 1/3; t = 1: 0, 1/3 →
  // 1/6; t = 3: 0, 2/3; t = 4: 0, 1. Tie of 0 and 1: the smaller.
  EXPECT_EQ(choose_threshold(std::vector<double>{0, 0, 1}, std::vector<double>{0.5, 3, 4}), 0.0);
  // Separable: the largest normal score.
  EXPECT_EQ(choose_threshold(std::vector<double>{2, 1}, std::vector<double>{4, 3}), 2.0);
  // A NaN degraded score is always missed and is no candidate: t = 1 gives
  // fp 0, fn 1/2 (1/4); t = 5: fn 1 (1/2).
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(choose_threshold(std::vector<double>{1}, std::vector<double>{nan, 5}), 1.0);
  EXPECT_FALSE(choose_threshold(std::vector<double>{}, std::vector<double>{1}));
  EXPECT_FALSE(choose_threshold(std::vector<double>{1}, std::vector<double>{}));
  EXPECT_FALSE(choose_threshold(std::vector<double>{nan}, std::vector<double>{nan}));
  const eval::ErrorRates r =
      threshold_rates(std::vector<double>{0, 1, 2}, std::vector<double>{1, 3}, 1.0);
  EXPECT_DOUBLE_EQ(*r.false_positive, 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(*r.false_negative, 0.5);
}

TEST(Learn, EstimationChoiceAndOptimismByHand) {
  const Learning l = learn(table(), LearnOptions{});
  ASSERT_EQ(l.folds.size(), 3U);
  const double r0 = 3.0 / std::sqrt(10.0);
  // Without C (fold 2): a1 (r 1) beats a0 (3/√10); held out, a1 has r −1.
  const LearnedChoice& c = choice(l, 2, 0, EvalTest::kEstimation);
  EXPECT_EQ(c.point, 1U);
  EXPECT_NEAR(*c.train_value, 1.0, 1e-12);
  EXPECT_NEAR(*c.test_value, -1.0, 1e-12);
  // Without A: on B ∪ C a1's covariances cancel (r 0): a0, held-out r0.
  const LearnedChoice& a = choice(l, 0, 0, EvalTest::kEstimation);
  EXPECT_EQ(a.point, 0U);
  EXPECT_NEAR(*a.test_value, r0, 1e-12);
  EXPECT_NEAR(*a.test_r, r0, 1e-12);
  EXPECT_DOUBLE_EQ(*a.test_delta2, 5.0);
  EXPECT_FALSE(a.threshold);  // only classification chooses a threshold
  const LearnedSummary& s = summary(l, 0, EvalTest::kEstimation);
  EXPECT_EQ(s.defined, 3U);
  EXPECT_NEAR(*s.test_mean, (2.0 * r0 - 1.0) / 3.0, 1e-12);
  EXPECT_NEAR(*s.test_min, -1.0, 1e-12);
  EXPECT_NEAR(*s.test_max, r0, 1e-12);
  // In-sample: a1 over A ∪ B ∪ C has r = 1000/sqrt(30·300000) = 1/3 < r0.
  EXPECT_EQ(s.in_sample_point, 0U);
  EXPECT_NEAR(*s.in_sample_best, r0, 1e-12);
  // Pooled: A and B at a0 (1.5, 1.5, 4.5, 4.5), C at a1 (5, 4, 2, 1).
  const std::vector<double> scores = {1.5, 1.5, 4.5, 4.5, 1.5, 1.5, 4.5, 4.5, 5, 4, 2, 1};
  const std::vector<double> errors = {100, 200, 400, 500, 100, 200, 400, 500, 100, 200, 400, 500};
  EXPECT_EQ(s.pooled_n, 12U);
  EXPECT_NEAR(*s.pooled, textbook_r(scores, errors), 1e-12);
  EXPECT_NEAR(*s.optimism, r0 - textbook_r(scores, errors), 1e-12);
  EXPECT_EQ(s.modal_point, 0U);
  EXPECT_EQ(s.modal_count, 2U);
  EXPECT_EQ(s.distinct_points, 2U);
}

TEST(Learn, BoundedEstimationIsOriented) {
  const Learning l = learn(table(), LearnOptions{});
  // b: r = −1 in training and held out: |r| 1 and sign(−1)·(−1) = 1.
  for (std::size_t f = 0; f < 3; ++f) {
    const LearnedChoice& c = choice(l, f, 1, EvalTest::kEstimation);
    EXPECT_NEAR(*c.train_value, 1.0, 1e-12);
    EXPECT_NEAR(*c.test_value, 1.0, 1e-12);
    EXPECT_NEAR(*c.test_r, -1.0, 1e-12);  // the plain r
  }
  const LearnedSummary& s = summary(l, 1, EvalTest::kEstimation);
  EXPECT_NEAR(*s.in_sample_best, 1.0, 1e-12);  // |−1|
  EXPECT_NEAR(*s.pooled, 1.0, 1e-12);          // −score, oriented: +Error/100
  EXPECT_NEAR(*s.optimism, 0.0, 1e-12);
  EXPECT_EQ(s.modal_count, 3U);
  EXPECT_EQ(s.rank, 1U);  // held-out 1: the best of the three
}

TEST(Learn, ClassificationPointThresholdAndRatesByHand) {
  const Learning l = learn(table(), LearnOptions{});
  // Without C: c1 (FLD 98) beats c0 (18); threshold on normal 0, 0.5, 0, 0.5
  // and degraded 3.5, 4, 3.5, 4: t = 0 has fp 1/2 (1/4), t = 0.5 separates.
  // Held out (C): normal 2, 3 > 0.5 → fp 1; degraded 1, 2 > 0.5 → fn 0;
  // FLD (2.5 − 1.5)²/(0.25 + 0.25) = 2.
  const LearnedChoice& c = choice(l, 2, 2, EvalTest::kClassification);
  EXPECT_EQ(c.point, 1U);
  EXPECT_NEAR(*c.train_value, 98.0, 1e-9);
  EXPECT_EQ(*c.threshold, 0.5);
  EXPECT_NEAR(*c.test_value, 2.0, 1e-12);
  EXPECT_EQ(*c.test_fp_rate, 1.0);
  EXPECT_EQ(*c.test_fn_rate, 0.0);
  // Without A: c1 over B ∪ C has FLD 1.25²/(2·1.421875) ≈ 0.55 < 18: c0,
  // threshold 1, held out perfect.
  const LearnedChoice& a = choice(l, 0, 2, EvalTest::kClassification);
  EXPECT_EQ(a.point, 0U);
  EXPECT_NEAR(*a.train_value, 18.0, 1e-9);
  EXPECT_EQ(*a.threshold, 1.0);
  EXPECT_NEAR(*a.test_value, 18.0, 1e-9);
  EXPECT_EQ(*a.test_fp_rate, 0.0);
  EXPECT_EQ(*a.test_fn_rate, 0.0);
  const LearnedSummary& s = summary(l, 2, EvalTest::kClassification);
  EXPECT_NEAR(*s.test_mean, 38.0 / 3.0, 1e-9);
  // Pooled rates: 2 false positives (C's normal) of 6 normal, no miss.
  EXPECT_NEAR(*s.fp_rate, 1.0 / 3.0, 1e-12);
  EXPECT_EQ(*s.fn_rate, 0.0);
  EXPECT_NEAR(*s.balanced_error, 1.0 / 6.0, 1e-12);
  // Pooled FLD: normal 0, 1, 0, 1, 2, 3 (μ 7/6, σ² 41/36), degraded 3, 4, 3,
  // 4, 1, 2 (μ 17/6, σ² 41/36): (10/6)²/(82/36) = 100/82.
  EXPECT_NEAR(*s.pooled, 100.0 / 82.0, 1e-12);
  // In-sample: c1 over all has FLD (3 − 1)²/(1.25 + 1.25) = 1.6: Best c0, 18.
  EXPECT_EQ(s.in_sample_point, 0U);
  EXPECT_NEAR(*s.in_sample_best, 18.0, 1e-9);
  EXPECT_NEAR(*s.optimism, 18.0 - 100.0 / 82.0, 1e-9);
  // Ranked by balanced error: c (1/6) first; a and b (1/2 each: their
  // scores fall with Error in C, or everywhere) tie, broken by the pooled
  // FLD: b's −Error/100 is 18 pooled too, a1 pooled (normal 1, 2, 1, 2, 5, 4;
  // degraded 4, 5, 4, 5, 2, 1) much less.
  EXPECT_EQ(s.rank, 1U);
  EXPECT_NEAR(*summary(l, 1, EvalTest::kClassification).pooled, 18.0, 1e-9);
  EXPECT_EQ(summary(l, 1, EvalTest::kClassification).rank, 2U);
  EXPECT_EQ(summary(l, 0, EvalTest::kClassification).rank, 3U);
}

TEST(Learn, IsolationChoosesTheSmallestTrainingDelta2) {
  const Learning l = learn(table(), LearnOptions{});
  // Without C: a1 (3) beats a0 (5); held out 9. Without A or B: a1's mean
  // over the others is (4·3 + 4·9)/8 = 6 > 5: a0, held out 5.
  EXPECT_EQ(choice(l, 2, 0, EvalTest::kIsolation).point, 1U);
  EXPECT_DOUBLE_EQ(*choice(l, 2, 0, EvalTest::kIsolation).test_value, 9.0);
  EXPECT_EQ(choice(l, 0, 0, EvalTest::kIsolation).point, 0U);
  EXPECT_DOUBLE_EQ(*choice(l, 1, 0, EvalTest::kIsolation).test_value, 5.0);
  const LearnedSummary& s = summary(l, 0, EvalTest::kIsolation);
  EXPECT_NEAR(*s.test_mean, 19.0 / 3.0, 1e-12);
  // In-sample a1 = 60/12 = 5 ties a0: the first point.
  EXPECT_EQ(s.in_sample_point, 0U);
  EXPECT_NEAR(*s.pooled, 19.0 / 3.0, 1e-12);
  EXPECT_NEAR(*s.optimism, 19.0 / 3.0 - 5.0, 1e-12);  // pooled − Best for Δ²
  // b and c have no Δ² at all: no point, no value, no rank.
  const LearnedSummary& b = summary(l, 1, EvalTest::kIsolation);
  EXPECT_EQ(b.defined, 0U);
  EXPECT_FALSE(b.test_mean);
  EXPECT_EQ(b.rank, 0U);
  EXPECT_EQ(s.rank, 1U);
}

TEST(Learn, TestsAndRuleOptions) {
  LearnOptions o;
  o.tests = {EvalTest::kClassification};
  o.error_threshold = 450.0;  // only the 500s degraded
  const Learning l = learn(table(), o);
  EXPECT_EQ(l.choices.size(), 3U * 3U);
  EXPECT_EQ(l.summary.size(), 3U);
  EXPECT_EQ(l.folds[0].train_degraded, 2U);
  EXPECT_EQ(l.folds[0].test_degraded, 1U);
  EXPECT_EQ(*l.in_sample.threshold, 450.0);
  o.error_threshold.reset();  // k-means
  EXPECT_FALSE(learn(table(), o).in_sample.clusters.empty());
}

// A larger random table: the same result for 1, 2 and 4 threads.
TEST(Learn, IdenticalForAnyThreadCount) {
  SampleTable t;
  t.name = "random";
  t.scores = {ScoreAggregation::kMeanSuspect, ScoreAggregation::kMeanGrid};
  for (int i = 0; i < 4; ++i) {
    TableIndicator ind;
    ind.name = ind.plugin = "i" + std::to_string(i);
    ind.bounded = i == 1;
    ind.swept = {"threshold"};
    ind.sweep = {{0.5, 1.0, 1.5, 2.0, 2.5}};
    t.indicators.push_back(ind);
  }
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, 1.0);
  for (std::size_t r = 0; r < 12; ++r) {
    TableRun run;
    run.name = "r" + std::to_string(r);
    run.entry = "e" + std::to_string(r % 4);
    run.sensors = r % 2 ? "laser" : "sonar";
    t.runs.push_back(run);
    for (int s = 0; s < 6; ++s) {
      TableSample smp;
      smp.run = r;
      smp.index = s;
      smp.error = 300.0 + 120.0 * noise(rng);
      t.samples.push_back(smp);
    }
  }
  t.allocate();
  for (std::size_t s = 0; s < t.samples.size(); ++s) {
    for (std::size_t p = 0; p < t.point_count(); ++p) {
      for (std::size_t k = 0; k < 2; ++k)
        t.score(s, p, k) = *t.samples[s].error / 100.0 + noise(rng);
      t.delta2(s, p) = 10.0 + noise(rng);
    }
  }
  LearnOptions o;
  o.jobs = 1;
  const Learning one = learn(t, o);
  const std::string md = format_learning(t, one);
  for (const int jobs : {2, 4}) {
    o.jobs = jobs;
    const Learning many = learn(t, o);
    EXPECT_EQ(format_learning(t, many), md);
    ASSERT_EQ(many.choices.size(), one.choices.size());
    for (std::size_t i = 0; i < one.choices.size(); ++i) {
      EXPECT_EQ(many.choices[i].point, one.choices[i].point);
      EXPECT_EQ(many.choices[i].threshold, one.choices[i].threshold);
      EXPECT_EQ(many.choices[i].test_value, one.choices[i].test_value);
    }
  }
  EXPECT_EQ(one.choices.size(), 4U * 2U * 4U * 3U);  // folds × scores × indicators × tests
}

TEST(Learn, HeldOutSectionNeedsTwoEnvironments) {
  SampleTable t = table();
  const Analysis a = analyze(t, AnalysisOptions{});
  const std::string md = format_held_out_section(t, a);
  EXPECT_NE(md.find("## Held-out classification (leave one environment out)"), std::string::npos);
  EXPECT_NE(md.find("| 1 | c | 1.27E1 |"), std::string::npos) << md;
  EXPECT_EQ(md.find("chosen honestly"), std::string::npos);  // no gambino
  // c as a gambino (its points are thresholds 1 and 2): the paragraph, once.
  // Without C the point was threshold 2 (c1), else threshold 1 (c0).
  t.indicators[2].plugin = "gambino";
  const std::string g = format_held_out_section(t, a);
  const std::string title = "**Gambino at 2.0, chosen honestly (leave one environment out).** ";
  const auto at = g.find(title);
  ASSERT_NE(at, std::string::npos) << g;
  EXPECT_EQ(g.find("Gambino at 2.0, chosen honestly (", at + title.size()), std::string::npos) << g;
  EXPECT_NE(g.find("threshold 2.0 in 1 of 3 folds"), std::string::npos) << g;
  EXPECT_NE(g.find("So Gambino is still the best indicator when chosen honestly, but not at 2.0."),
            std::string::npos)
      << g;
  const std::optional<Learning> held = held_out_classification(t, a);
  ASSERT_TRUE(held);
  EXPECT_EQ(gambino_held_out_text(t, *held, 0).rfind("In-sample, threshold 2.0 has FLD", 0), 0U);
  for (std::size_t s = 4; s < t.samples.size(); ++s) t.samples[s].error.reset();
  EXPECT_EQ(format_held_out_section(t, analyze(t, AnalysisOptions{})), "");
  EXPECT_FALSE(held_out_classification(t, analyze(t, AnalysisOptions{})));
}

}  // namespace
}  // namespace dsc
