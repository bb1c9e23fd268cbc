// maximum_increase, average, average_sequence, frequency, increase_frequency,
// loaded from their .so files. Expected values worked out by hand in comments.
#include <gtest/gtest.h>

#include "dsc/error.hpp"
#include "test_indicator_support.hpp"

namespace dsc {
namespace {

using test::context;
using test::evaluate;
using test::make;
using test::update;

using Mask = std::vector<std::uint8_t>;

TEST(IndicatorMaximumIncrease, LargestSingleUpdate) {
  auto ind = make("maximum_increase");
  ind->reset(context(4, 1));
  // cell 0: Con 0.3, 1.2, 0.7 -> max 1.2
  // cell 1: one update, Con 0.1 (the lowest default threshold)
  // cell 2: quiet updates only -> 0;  cell 3: never updated -> 0
  const std::vector<CellUpdate> u = {update(0, 0.3), update(1, 0.1), update(0, 1.2),
                                     update(2, 0.0), update(0, 0.7), update(2, 0.0)};
  ind->observe(u);
  // Default threshold #12 is 0.1·12 = 1.2: exactly cell 0's max.
  const double t12 = test::sweep_value("maximum_increase", "threshold", 11);
  IndicatorMap m = evaluate(*ind, {t12});
  EXPECT_EQ(m.suspect, (Mask{1, 0, 0, 0}));
  EXPECT_FLOAT_EQ(m.value[0], 1.2F);
  m = evaluate(*ind, {1.3});
  EXPECT_EQ(test::suspect_count(m), 0U);
  m = evaluate(*ind, {test::sweep_value("maximum_increase", "threshold", 0)});
  EXPECT_EQ(m.suspect, (Mask{1, 1, 0, 0}));
  EXPECT_FLOAT_EQ(m.value[1], 0.1F);
  // Not the sum: Σ = 2.2 would reach 2.0; the max does not.
  EXPECT_EQ(test::suspect_count(evaluate(*ind, {2.0})), 0U);
}

TEST(IndicatorAverage, MeanConPerUpdate) {
  auto ind = make("average");
  const IndicatorContext ctx = context(4, 1);
  ind->reset(ctx);
  // cell 0: Con 0.1, 0.0, 0.2 -> (0.1 + 0 + 0.2)/3 = 0.1 (quiet updates count)
  // cell 1: one quiet update -> 0;  cell 2: one update Con 0.5 -> 0.5;  cell 3: none
  const std::vector<CellUpdate> u = {update(0, 0.1), update(0, 0.0), update(1, 0.0), update(0, 0.2),
                                     update(2, 0.5)};
  ind->observe(u);
  const double t01 = test::sweep_value("average", "threshold", 3);  // 0.025·4 = 0.1
  IndicatorMap m = evaluate(*ind, {t01});
  EXPECT_EQ(m.suspect, (Mask{1, 0, 1, 0}));
  EXPECT_FLOAT_EQ(m.value[0], 0.1F);
  EXPECT_FLOAT_EQ(m.value[2], 0.5F);
  m = evaluate(*ind, {0.125});
  EXPECT_EQ(m.suspect, (Mask{0, 0, 1, 0}));
  m = evaluate(*ind, {0.5});  // exactly cell 2's mean
  EXPECT_EQ(m.suspect, (Mask{0, 0, 1, 0}));
  // Without the quiet updates the means are the same: the counts hold them.
  test::expect_same_on_conflicting("average", ctx, *ind, u, {{t01}, {0.125}, {0.5}});
}

TEST(IndicatorAverageSequence, LastRunOfConflictingUpdates) {
  auto ind = make("average_sequence");
  const IndicatorContext ctx = context(5, 1);
  ind->reset(ctx);
  // cell 0: 0.4, 0.6, 0 (quiet), 0.2 -> the run {0.4, 0.6} is ended by the quiet
  //         update, the new run {0.2} replaces it: 0.2
  // cell 1: 0.4, 0.6, 0, 0 -> last run {0.4, 0.6} is kept after quiet updates: 0.5
  // cell 2: 0.3, 0, 0.1, 0.3 -> last run {0.1, 0.3}: 0.2 (all-conflict mean 0.7/3
  //         and all-update mean 0.7/4 would differ)
  // cell 3: quiet updates only -> 0;  cell 4: never updated -> 0
  const std::vector<CellUpdate> u = {update(0, 0.4), update(1, 0.4), update(2, 0.3), update(3, 0.0),
                                     update(0, 0.6), update(1, 0.6), update(2, 0.0), update(0, 0.0),
                                     update(1, 0.0), update(2, 0.1), update(0, 0.2), update(1, 0.0),
                                     update(2, 0.3), update(3, 0.0)};
  ind->observe(u);
  IndicatorMap m = evaluate(*ind, {0.2});
  EXPECT_EQ(m.suspect, (Mask{1, 1, 1, 0, 0}));
  EXPECT_FLOAT_EQ(m.value[0], 0.2F);
  EXPECT_FLOAT_EQ(m.value[1], 0.5F);
  EXPECT_FLOAT_EQ(m.value[2], 0.2F);
  m = evaluate(*ind, {0.25});
  EXPECT_EQ(m.suspect, (Mask{0, 1, 0, 0, 0}));
  m = evaluate(*ind, {0.5});
  EXPECT_EQ(m.suspect, (Mask{0, 1, 0, 0, 0}));
  EXPECT_EQ(test::suspect_count(evaluate(*ind, {0.55})), 0U);
  // Without the quiet updates the runs are told apart by ordinals alone.
  test::expect_same_on_conflicting("average_sequence", ctx, *ind, u,
                                   {{0.2}, {0.25}, {0.5}, {0.55}});
}

TEST(IndicatorAverageSequence, RunContinuesAcrossBatches) {
  auto ind = make("average_sequence");
  ind->reset(context(1, 1));
  // One run {0.1, 0.3} split over two observe() calls: mean 0.2, not 0.3.
  const std::vector<CellUpdate> a = {update(0, 0.1)};
  const std::vector<CellUpdate> b = {update(0, 0.3)};
  ind->observe(a);
  ind->observe(b);
  const IndicatorMap m = evaluate(*ind, {0.2});
  ASSERT_EQ(m.suspect, (Mask{1}));
  EXPECT_FLOAT_EQ(m.value[0], 0.2F);
  EXPECT_EQ(test::suspect_count(evaluate(*ind, {0.25})), 0U);
}

TEST(IndicatorFrequency, FractionOfConflictingUpdates) {
  auto ind = make("frequency");
  const IndicatorContext ctx = context(4, 1);
  ind->reset(ctx);
  // cell 0: 20 updates, 1 conflicting -> 0.05
  // cell 1: 20 updates, 19 conflicting -> 0.95
  // cell 2: one conflicting update -> 1.0;  cell 3: one quiet update -> 0
  std::vector<CellUpdate> u;
  for (int i = 0; i < 20; ++i) {
    u.push_back(update(0, i == 7 ? 0.01 : 0.0));
    u.push_back(update(1, i == 3 ? 0.0 : 1e-6));
  }
  u.push_back(update(2, 3.0));
  u.push_back(update(3, 0.0));
  ind->observe(u);
  IndicatorMap m = evaluate(*ind, {test::sweep_value("frequency", "threshold", 0)});  // 0.05
  EXPECT_EQ(m.suspect, (Mask{1, 1, 1, 0}));
  EXPECT_FLOAT_EQ(m.value[0], 0.05F);
  EXPECT_FLOAT_EQ(m.value[1], 0.95F);
  EXPECT_FLOAT_EQ(m.value[2], 1.0F);
  m = evaluate(*ind, {test::sweep_value("frequency", "threshold", 18)});  // 0.95: cell 1 exactly
  EXPECT_EQ(m.suspect, (Mask{0, 1, 1, 0}));
  m = evaluate(*ind, {0.1});
  EXPECT_EQ(m.suspect, (Mask{0, 1, 1, 0}));
  EXPECT_TRUE(test::plugin("frequency").info->schema.bounded);
  test::expect_same_on_conflicting("frequency", ctx, *ind, u, {{0.05}, {0.95}, {0.1}});
}

TEST(IndicatorIncreaseFrequency, FractionOfUpdatesReachingMagnitude) {
  auto ind = make("increase_frequency");
  const IndicatorContext ctx = context(3, 1);
  ind->reset(ctx);  // default sweep: magnitudes 0.5, 1.0, 1.5, 2.0
  // cell 0: Con 0.5, 1.0, 0.25, 2.0 (4 updates):
  //   ≥ 0.5: 3/4 = 0.75;  ≥ 1.0: 2/4 = 0.5;  ≥ 1.5: 1/4;  ≥ 2.0: 1/4
  // cell 1: Con 0.49 -> 0 at every magnitude;  cell 2: never updated
  const std::vector<CellUpdate> u = {update(0, 0.5), update(0, 1.0), update(1, 0.49),
                                     update(0, 0.25), update(0, 2.0)};
  ind->observe(u);
  IndicatorMap m = evaluate(*ind, {0.75, 0.5});
  EXPECT_EQ(m.suspect, (Mask{1, 0, 0}));
  EXPECT_FLOAT_EQ(m.value[0], 0.75F);
  EXPECT_EQ(test::suspect_count(evaluate(*ind, {0.8, 0.5})), 0U);
  m = evaluate(*ind, {0.5, 1.0});
  EXPECT_EQ(m.suspect, (Mask{1, 0, 0}));
  EXPECT_FLOAT_EQ(m.value[0], 0.5F);
  EXPECT_EQ(test::suspect_count(evaluate(*ind, {0.3, 1.5})), 0U);
  m = evaluate(*ind, {0.25, 2.0});
  EXPECT_EQ(m.suspect, (Mask{1, 0, 0}));
  EXPECT_FLOAT_EQ(m.value[0], 0.25F);
  EXPECT_EQ(test::suspect_count(evaluate(*ind, {0.05, 0.5})), 1U);  // cell 1 never
  EXPECT_TRUE(test::plugin("increase_frequency").info->schema.bounded);
  test::expect_same_on_conflicting("increase_frequency", ctx, *ind, u,
                                   {{0.75, 0.5}, {0.5, 1.0}, {0.25, 2.0}, {0.05, 0.5}});
}

TEST(IndicatorIncreaseFrequency, PreparesTheSweepOfTheContext) {
  auto ind = make("increase_frequency");
  IndicatorContext ctx = context(2, 1);
  ctx.sweep = {{0.05, 0.5}, {0.3, 0.49}};
  ind->reset(ctx);
  // cell 0: Con 0.49, 0.2 -> ≥ 0.3: 1/2;  ≥ 0.49: 1/2.  cell 1: Con 0.3 -> 1, then 0.
  const std::vector<CellUpdate> u = {update(0, 0.49), update(0, 0.2), update(1, 0.3)};
  ind->observe(u);
  IndicatorMap m = evaluate(*ind, {0.5, 0.3});
  EXPECT_EQ(m.suspect, (Mask{1, 1}));
  EXPECT_FLOAT_EQ(m.value[0], 0.5F);
  EXPECT_FLOAT_EQ(m.value[1], 1.0F);
  m = evaluate(*ind, {0.5, 0.49});
  EXPECT_EQ(m.suspect, (Mask{1, 0}));
  // A magnitude the indicator was not reset for cannot be answered without replay.
  EXPECT_THROW((void)evaluate(*ind, {0.5, 1.0}), PluginError);
  // A magnitude of 0 is reached by every update, quiet ones included: Con ≥ 0
  // (0.3 of cell 1, and the quiet one below, counted from the update counts).
  ctx.sweep = {{0.05, 0.5}, {0.0, 0.3}};
  ind->reset(ctx);
  const std::vector<CellUpdate> v = {update(1, 0.0)};
  ind->observe(u);
  ind->observe(test::conflicting(v));  // the quiet update not observed
  m = evaluate(*ind, {0.5, 0.0});
  EXPECT_EQ(m.suspect, (Mask{1, 1}));  // 2/2 and 2/2
  EXPECT_FLOAT_EQ(m.value[1], 1.0F);
  m = evaluate(*ind, {0.5, 0.3});
  EXPECT_EQ(m.suspect, (Mask{1, 1}));  // 1/2 and 1/2
  EXPECT_FLOAT_EQ(m.value[1], 0.5F);
  // A sweep with the wrong number of lists is a config error.
  ctx.sweep = {{0.5}};
  EXPECT_THROW(ind->reset(ctx), ConfigError);
}

}  // namespace
}  // namespace dsc
