// total and the three normalized totals (angular_resolution, range_resolution,
// update_rate), loaded from their .so files. Expected values worked out by
// hand in the comments.
#include <gtest/gtest.h>

#include "dsc/error.hpp"
#include "test_indicator_support.hpp"

namespace dsc {
namespace {

using test::context;
using test::evaluate;
using test::make;
using test::update;

TEST(IndicatorTotal, NoUpdatesNothingSuspectEvenAtThresholdZero) {
  auto ind = make("total");
  ind->reset(context(3, 2));
  for (double t : {0.0, 0.25, 5.0}) {
    const IndicatorMap m = evaluate(*ind, {t});
    ASSERT_EQ(m.value.size(), 6U);
    EXPECT_EQ(test::suspect_count(m), 0U) << "threshold " << t;
    for (float v : m.value) EXPECT_EQ(v, 0.0F);
  }
}

TEST(IndicatorTotal, SumOfConWithThresholdInclusive) {
  auto ind = make("total");
  ind->reset(context(4, 1));
  // cell 1: one update, Con 0.25            -> Σ = 0.25
  // cell 2: 0.125 + 0.25 + 0.125            -> Σ = 0.5 (dyadic: exact)
  // cell 3: two quiet updates (Con 0)       -> Σ = 0, never suspect
  const std::vector<CellUpdate> batch1 = {update(1, 0.25), update(2, 0.125), update(3, 0.0)};
  const std::vector<CellUpdate> batch2 = {update(2, 0.25), update(2, 0.125), update(3, 0.0)};
  ind->observe(batch1);
  ind->observe(batch2);

  IndicatorMap m = evaluate(*ind, {0.25});  // exactly cell 1's sum: suspect (>=)
  EXPECT_EQ(m.suspect, (std::vector<std::uint8_t>{0, 1, 1, 0}));
  EXPECT_EQ(m.value, (std::vector<float>{0.0F, 0.25F, 0.5F, 0.0F}));

  m = evaluate(*ind, {0.5});  // exactly cell 2's sum
  EXPECT_EQ(m.suspect, (std::vector<std::uint8_t>{0, 0, 1, 0}));
  EXPECT_EQ(m.value, (std::vector<float>{0.0F, 0.0F, 0.5F, 0.0F}));

  m = evaluate(*ind, {0.75});
  EXPECT_EQ(test::suspect_count(m), 0U);

  m = evaluate(*ind, {0.0});  // threshold 0: only cells with some conflict
  EXPECT_EQ(m.suspect, (std::vector<std::uint8_t>{0, 1, 1, 0}));
}

TEST(IndicatorTotal, ResetClearsState) {
  auto ind = make("total");
  ind->reset(context(2, 1));
  const std::vector<CellUpdate> u = {update(0, 3.0)};
  ind->observe(u);
  EXPECT_EQ(test::suspect_count(evaluate(*ind, {1.0})), 1U);
  ind->reset(context(2, 1));
  EXPECT_EQ(test::suspect_count(evaluate(*ind, {1.0})), 0U);
}

TEST(IndicatorTotal, DecimalSweepValueReachesEqualSum) {
  // The 19th default threshold is 0.25 + 18·0.25 = 4.75 (exact), the 3rd of
  // angular_resolution 0.025 + 2·0.025 = 0.075 which is not 0.075 in binary;
  // a sum that equals it on paper must be suspect (the 1e-9 relative slack).
  auto ind = make("angular_resolution");
  ind->reset(context(1, 1, {SensorTraits{1.0, 1.0, 10.0, 8.0, 0.0}}));
  const std::vector<CellUpdate> u = {update(0, 0.075)};
  ind->observe(u);
  const double t = test::sweep_value("angular_resolution", "threshold", 2);
  EXPECT_NEAR(t, 0.075, 1e-15);
  EXPECT_EQ(test::suspect_count(evaluate(*ind, {t})), 1U);
  EXPECT_EQ(test::suspect_count(evaluate(*ind, {0.1})), 0U);
}

// Two sensors with different traits:
//   s0: angular 1.0 deg, range 1 cm, rate 5 Hz
//   s1: angular 0.5 deg, range 5 cm, rate 40 Hz
// cell 0 gets Con 0.5 from s0 and Con 0.25 from s1; cell 1 gets Con 0.25 from s1 only.
class NormalizedTwoSensors : public ::testing::Test {
 protected:
  IndicatorContext ctx = context(
      2, 1, {SensorTraits{1.0, 1.0, 5.0, 8.0, 0.0}, SensorTraits{0.5, 5.0, 40.0, 8.0, 0.0}});
  std::vector<CellUpdate> updates = {update(0, 0.5, 0), update(0, 0.25, 1), update(1, 0.25, 1)};

  IndicatorMap run(const std::string& name, double threshold) {
    auto ind = make(name);
    ind->reset(ctx);
    ind->observe(updates);
    return evaluate(*ind, {threshold});
  }
};

TEST_F(NormalizedTwoSensors, AngularResolutionDividesEachUpdateByItsSensor) {
  // cell 0: 0.5/1.0 + 0.25/0.5 = 1.0  (dividing both by s1's 0.5 would give 1.5)
  // cell 1: 0.25/0.5 = 0.5
  IndicatorMap m = run("angular_resolution", 0.5);
  EXPECT_EQ(m.suspect, (std::vector<std::uint8_t>{1, 1}));
  EXPECT_FLOAT_EQ(m.value[0], 1.0F);
  EXPECT_FLOAT_EQ(m.value[1], 0.5F);
  m = run("angular_resolution", 1.0);
  EXPECT_EQ(m.suspect, (std::vector<std::uint8_t>{1, 0}));
  m = run("angular_resolution", 1.1);
  EXPECT_EQ(test::suspect_count(m), 0U);
}

TEST_F(NormalizedTwoSensors, RangeResolutionInCentimetres) {
  // cell 0: 0.5/1 + 0.25/5 = 0.55;  cell 1: 0.25/5 = 0.05
  IndicatorMap m = run("range_resolution", 0.5);
  EXPECT_EQ(m.suspect, (std::vector<std::uint8_t>{1, 0}));
  EXPECT_FLOAT_EQ(m.value[0], 0.55F);
  EXPECT_EQ(m.value[1], 0.0F);
  EXPECT_EQ(test::suspect_count(run("range_resolution", 0.6)), 0U);
  EXPECT_EQ(run("range_resolution", 0.05).suspect, (std::vector<std::uint8_t>{1, 1}));
}

TEST_F(NormalizedTwoSensors, UpdateRateInHertz) {
  // cell 0: 0.5/5 + 0.25/40 = 0.1 + 0.00625 = 0.10625;  cell 1: 0.00625
  IndicatorMap m = run("update_rate", 0.1);
  EXPECT_EQ(m.suspect, (std::vector<std::uint8_t>{1, 0}));
  EXPECT_FLOAT_EQ(m.value[0], 0.10625F);
  EXPECT_EQ(test::suspect_count(run("update_rate", 0.125)), 0U);
}

TEST(IndicatorRangeResolution, EqualsTotalAtOneCentimetre) {
  // docs/design.md §4: with both sensors at 1 cm range resolution, range_resolution == total.
  const IndicatorContext ctx = context(
      3, 1, {SensorTraits{15.0, 1.0, 2.0, 10.0, 0.0}, SensorTraits{0.5, 1.0, 37.5, 8.0, 0.0}});
  const std::vector<CellUpdate> u = {update(0, 0.3, 0), update(0, 0.7, 1), update(1, 2.5, 1),
                                     update(2, 0.1, 0)};
  auto total = make("total");
  auto range = make("range_resolution");
  total->reset(ctx);
  range->reset(ctx);
  total->observe(u);
  range->observe(u);
  for (double t : {0.25, 1.0, 2.5}) {
    const IndicatorMap a = evaluate(*total, {t});
    const IndicatorMap b = evaluate(*range, {t});
    EXPECT_EQ(a.suspect, b.suspect);
    EXPECT_EQ(a.value, b.value);
  }
}

TEST(IndicatorNormalized, NonPositiveTraitIsADataError) {
  const IndicatorContext ctx = context(1, 1, {SensorTraits{1.0, 0.0, 0.0, 8.0, 0.0}});
  auto range = make("range_resolution");
  EXPECT_THROW(range->reset(ctx), DataError);
  auto rate = make("update_rate");
  EXPECT_THROW(rate->reset(ctx), DataError);
  auto angular = make("angular_resolution");
  EXPECT_NO_THROW(angular->reset(ctx));  // its trait (1 deg) is fine
  try {
    range->reset(ctx);
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("range_resolution_cm"), std::string::npos) << e.what();
  }
}

TEST(IndicatorNormalized, UpdateFromUnknownSensorIsADataError) {
  auto ind = make("angular_resolution");
  ind->reset(context(1, 1));  // one sensor
  const std::vector<CellUpdate> u = {update(0, 0.5, 1)};
  EXPECT_THROW(ind->observe(u), DataError);
}

}  // namespace
}  // namespace dsc
