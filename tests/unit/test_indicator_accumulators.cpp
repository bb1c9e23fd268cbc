// The shared helpers of dsc/accumulators.hpp: the suspect rule, connected
// components, sweep preparation, sensor divisors. Cases worked out by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "dsc/accumulators.hpp"
#include "dsc/error.hpp"

namespace dsc {
namespace {

using Mask = std::vector<std::uint8_t>;

TEST(SuspectRule, PositiveAndAtLeastTheThreshold) {
  EXPECT_FALSE(reaches(0.0, 0.0));  // no conflict is never suspect
  EXPECT_TRUE(reaches(1e-300, 0.0));
  EXPECT_TRUE(reaches(0.5, 0.5));  // exactly at the threshold
  EXPECT_FALSE(reaches(0.4999, 0.5));
  EXPECT_FALSE(reaches(0.5 - 1e-8, 0.5));  // far outside the 1e-9 relative slack
  // 19/20 against 0.05 + 18·0.05 (= 0.9500000000000001 in binary, not 0.95):
  const double t = 0.05 + 18 * 0.05;
  ASSERT_GT(t, 19.0 / 20.0);
  EXPECT_TRUE(reaches(19.0 / 20.0, t));
  EXPECT_FALSE(reaches(-1.0, -2.0));
}

TEST(SuspectRule, ThresholdMapWritesValuesOnSuspectCellsOnly) {
  const std::vector<double> f = {0.0, 0.3, 0.25, 0.2, -0.5};
  IndicatorMap m;
  threshold_map(
      f.size(), 0.25, [&](std::size_t i) { return f[i]; }, m);
  EXPECT_EQ(m.suspect, (Mask{0, 1, 1, 0, 0}));
  EXPECT_EQ(m.value, (std::vector<float>{0.0F, 0.3F, 0.25F, 0.0F, 0.0F}));
}

TEST(SuspectRule, ThresholdMapInsideTheLiveRangeClearsWhatWasWrittenBefore) {
  const std::vector<double> f = {1.0, 1.0, 0.0, 1.0, 0.0, 0.0, 1.0, 1.0};
  IndicatorMap m;
  threshold_map(
      f.size(), 0.5, [&](std::size_t i) { return f[i]; }, m);
  EXPECT_EQ(m.suspect, (Mask{1, 1, 0, 1, 0, 0, 1, 1}));
  EXPECT_EQ(m.nonzero, (CellRange{0, 8}));
  // Now only cells 2, 3, 4 can be > 0: f is read there only, the cells
  // written before outside are cleared, and the range says so.
  std::vector<std::size_t> read;
  threshold_map(
      f.size(), CellRange{2, 5}, 0.5,
      [&](std::size_t i) {
        read.push_back(i);
        return 2.0;
      },
      m);
  EXPECT_EQ(read, (std::vector<std::size_t>{2, 3, 4}));
  EXPECT_EQ(m.suspect, (Mask{0, 0, 1, 1, 1, 0, 0, 0}));
  EXPECT_EQ(m.value, (std::vector<float>{0.0F, 0.0F, 2.0F, 2.0F, 2.0F, 0.0F, 0.0F, 0.0F}));
  EXPECT_EQ(m.nonzero, (CellRange{2, 5}));
  // An empty range clears everything that was written.
  threshold_map(
      f.size(), CellRange{}, 0.5, [&](std::size_t) { return 2.0; }, m);
  EXPECT_EQ(m.suspect, Mask(8, 0));
  EXPECT_TRUE(m.nonzero.empty());
  // A map resized to a new size starts with the whole range.
  IndicatorMap fresh;
  fresh.resize(3);
  EXPECT_EQ(fresh.nonzero, (CellRange{0, 3}));
}

TEST(ConnectedComponents, OneRowRaster) {
  std::vector<std::uint32_t> scratch;
  Mask m = {1, 1, 0, 1, 1};
  EXPECT_EQ(keep_large_regions(m, 5, 1, 8, 2, scratch), 4U);  // two regions of exactly 2
  EXPECT_EQ(m, (Mask{1, 1, 0, 1, 1}));
  EXPECT_EQ(keep_large_regions(m, 5, 1, 8, 3, scratch), 0U);
  EXPECT_EQ(m, (Mask{0, 0, 0, 0, 0}));
}

TEST(ConnectedComponents, DiagonalIsConnectedOnlyWithEightNeighbours) {
  // 3 × 3, the main diagonal (0,0), (1,1), (2,2): indices 0, 4, 8.
  const Mask diag = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  std::vector<std::uint32_t> scratch;
  Mask m = diag;
  EXPECT_EQ(keep_large_regions(m, 3, 3, 8, 3, scratch), 3U);
  EXPECT_EQ(m, diag);
  m = diag;
  EXPECT_EQ(keep_large_regions(m, 3, 3, 4, 2, scratch), 0U);
  m = diag;
  EXPECT_EQ(keep_large_regions(m, 3, 3, 4, 1, scratch), 3U);  // size 1 keeps everything
  m = diag;
  EXPECT_EQ(keep_large_regions(m, 3, 3, 4, 0, scratch), 3U);
}

TEST(ConnectedComponents, NoWrapAcrossRows) {
  // 3 × 2: (2,0) is index 2 and (0,1) is index 3 — adjacent in memory, not in the grid.
  Mask m = {0, 0, 1, 1, 0, 0};
  std::vector<std::uint32_t> scratch;
  EXPECT_EQ(keep_large_regions(m, 3, 2, 8, 2, scratch), 0U);
  EXPECT_EQ(m, (Mask{0, 0, 0, 0, 0, 0}));
}

TEST(ConnectedComponents, NonzeroIsSetAndResultIsZeroOrOne) {
  // A U shape of 5 cells on 3 × 2 (row 0: 7 0 9, row 1: 1 1 1) and min size 5.
  Mask m = {1, 1, 1, 7, 0, 9};
  std::vector<std::uint32_t> scratch;
  EXPECT_EQ(keep_large_regions(m, 3, 2, 4, 5, scratch), 5U);
  EXPECT_EQ(m, (Mask{1, 1, 1, 1, 0, 1}));
}

TEST(ConnectedComponents, BadConnectivityIsAPluginError) {
  Mask m = {1};
  std::vector<std::uint32_t> scratch;
  EXPECT_THROW((void)keep_large_regions(m, 1, 1, 6, 1, scratch), PluginError);
}

TEST(Sweeps, PreparedSweepFromContextOrDefault) {
  const ParamSpec magnitude = swept_param("magnitude", 0.5, 2.0, 0.5, 0.0, 10.0, "", "m");
  IndicatorContext ctx;
  EXPECT_EQ(prepared_sweep(ctx, 1, 2, magnitude), (std::vector<double>{0.5, 1.0, 1.5, 2.0}));
  ctx.sweep = {{0.1}, {0.7, 0.3}};
  EXPECT_EQ(prepared_sweep(ctx, 1, 2, magnitude), (std::vector<double>{0.7, 0.3}));
  ctx.sweep = {{0.1}};
  EXPECT_THROW((void)prepared_sweep(ctx, 1, 2, magnitude), ConfigError);
  ctx.sweep = {{0.1}, {}};
  EXPECT_THROW((void)prepared_sweep(ctx, 1, 2, magnitude), ConfigError);
}

TEST(Sweeps, FindLevelToleratesDecimalRounding) {
  const std::vector<double> levels = {0.5, 0.1 + 0.2, 2.0};
  EXPECT_EQ(find_level(levels, 0.3, "p", "magnitude"), 1U);
  EXPECT_EQ(find_level(levels, 2.0, "p", "magnitude"), 2U);
  try {
    (void)find_level(levels, 1.0, "p", "magnitude");
    FAIL() << "no exception";
  } catch (const PluginError& e) {
    EXPECT_NE(std::string(e.what()).find("magnitude = 1"), std::string::npos) << e.what();
  }
}

TEST(SensorDivisors, OnePerSensorAndPositive) {
  IndicatorContext ctx;
  ctx.sensors = {SensorTraits{15.0, 1.0, 2.0, 10.0, 0.0}, SensorTraits{0.5, 5.0, 37.5, 8.0, 0.0}};
  EXPECT_EQ(sensor_divisors(ctx, SensorTrait::kAngularResolutionDeg, "x"),
            (std::vector<double>{15.0, 0.5}));
  EXPECT_EQ(sensor_divisors(ctx, SensorTrait::kRangeResolutionCm, "x"),
            (std::vector<double>{1.0, 5.0}));
  EXPECT_EQ(sensor_divisors(ctx, SensorTrait::kUpdateRateHz, "x"),
            (std::vector<double>{2.0, 37.5}));
  ctx.sensors[1].update_rate_hz = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW((void)sensor_divisors(ctx, SensorTrait::kUpdateRateHz, "x"), DataError);
  ctx.sensors[1].angular_resolution_deg = -1.0;
  EXPECT_THROW((void)sensor_divisors(ctx, SensorTrait::kAngularResolutionDeg, "x"), DataError);
}

// An update of `cell` with conflict `con` and the cell's update ordinal.
CellUpdate numbered(std::uint32_t cell, double con, std::uint32_t ordinal) {
  CellUpdate u;
  u.cell = cell;
  u.con = con;
  u.ordinal = ordinal;
  return u;
}

TEST(Accumulators, LastRunAndAtLeastCounts) {
  // LastRun on one cell: 0.2, 0.4 (run, mean 0.3), 0 (closed, kept), 0.6 (new run).
  acc::LastRun run;
  run.reset(1);
  std::uint32_t ordinal = 0;
  for (double con : {0.2, 0.4, 0.0}) {
    const CellUpdate u = numbered(0, con, ++ordinal);
    run.observe(std::span<const CellUpdate>(&u, 1));
  }
  EXPECT_DOUBLE_EQ(run.mean(0), 0.3);
  const CellUpdate u = numbered(0, 0.6, ++ordinal);
  run.observe(std::span<const CellUpdate>(&u, 1));
  EXPECT_DOUBLE_EQ(run.mean(0), 0.6);

  // AtLeastCounts, levels 1.0 and 0.5 (any order): Con 0.5, 1.0, 0.2 on
  // cell 1; the update counts come from the caller (3 and 0).
  acc::AtLeastCounts at;
  const std::vector<double> levels = {1.0, 0.5};
  const std::vector<std::uint32_t> counts = {0, 3};
  at.reset(2, levels, counts);
  const std::vector<CellUpdate> us = {numbered(1, 0.5, 1), numbered(1, 1.0, 2),
                                      numbered(1, 0.2, 3)};
  at.observe(us);
  EXPECT_EQ(at.updates(1), 3U);
  EXPECT_EQ(at.at_least(1, 0), 1U);  // Con ≥ 1.0
  EXPECT_EQ(at.at_least(1, 1), 2U);  // Con ≥ 0.5
  EXPECT_EQ(at.updates(0), 0U);
  EXPECT_EQ(at.conflicted(), (CellRange{1, 2}));
  // A level of 0 is reached by every update, observed or not.
  const std::vector<double> with_zero = {0.0, 0.5};
  at.reset(2, with_zero, counts);
  at.observe(std::span<const CellUpdate>(us).first(1));  // the updates 2, 3 left out
  EXPECT_EQ(at.at_least(1, 0), 3U);
  EXPECT_EQ(at.at_least(1, 1), 1U);
  EXPECT_EQ(at.conflicted(), (CellRange{0, 2}));
}

// LastRun by ordinals, worked by hand on one cell whose 7 updates have Con
// 0.2, 0.4, 0 (quiet), 0.6, 0.8, 0, 0 — ordinals 1 to 7. Observed only the
// conflicting ones (ordinals 1, 2, 4, 5): 2 = 1 + 1 extends the run {0.2, 0.4}
// (mean 0.3); 4 ≠ 2 + 1, the quiet update 3 broke it: new run {0.6}; 5 = 4 + 1:
// {0.6, 0.8}, mean 0.7, kept after the quiet updates 6 and 7. Every update
// observed gives the same bits.
TEST(Accumulators, LastRunIsBrokenByUnobservedQuietUpdates) {
  const std::vector<double> cons = {0.2, 0.4, 0.0, 0.6, 0.8, 0.0, 0.0};
  std::vector<CellUpdate> all;
  for (std::size_t i = 0; i < cons.size(); ++i) {
    all.push_back(numbered(0, cons[i], static_cast<std::uint32_t>(i + 1)));
  }
  acc::LastRun eventful;
  eventful.reset(1);
  acc::LastRun every;
  every.reset(1);
  for (std::size_t i = 0; i < all.size(); ++i) {
    const std::span<const CellUpdate> one(&all[i], 1);
    every.observe(one);
    if (all[i].con > 0.0) eventful.observe(one);
    if (i == 1) {
      EXPECT_DOUBLE_EQ(eventful.mean(0), 0.3);
    }
    if (i == 3) {
      EXPECT_DOUBLE_EQ(eventful.mean(0), 0.6);
    }
    EXPECT_EQ(eventful.mean(0), every.mean(0)) << "after update " << i + 1;
  }
  EXPECT_EQ(eventful[0].length, 2U);
  EXPECT_EQ(eventful[0].last, 5U);
  EXPECT_EQ(eventful.mean(0), (0.0 + 0.6 + 0.8) / 2.0);
}

// conflicted(): the smallest cell range holding every cell whose function can
// be > 0 — the cells with an update of Con > 0 (AtLeastCounts: Con ≥ its
// smallest level; EventCount: an event). Quiet updates do not widen it.
TEST(Accumulators, ConflictedRangeHoldsTheCellsWithConflict) {
  UpdateCounter counter;
  counter.reset(20);
  const auto batch = [&counter](const std::vector<std::pair<std::uint32_t, double>>& cells_cons) {
    std::vector<CellUpdate> us;
    for (const auto& [cell, con] : cells_cons) {
      CellUpdate u;
      u.cell = cell;
      u.con = con;
      us.push_back(u);
    }
    counter.number(us);
    return us;
  };
  const auto quiet = batch({{1, 0.0}, {19, 0.0}});
  const auto mixed = batch({{7, 0.0}, {3, 0.5}, {9, 0.2}, {15, 0.0}});

  acc::ConSum sum;
  sum.reset(20);
  sum.observe(quiet);
  EXPECT_TRUE(sum.conflicted().empty());
  sum.observe(mixed);
  EXPECT_EQ(sum.conflicted(), (CellRange{3, 10}));
  EXPECT_DOUBLE_EQ(sum[3], 0.5);
  EXPECT_EQ(sum[7], 0.0);
  sum.reset(20);
  EXPECT_TRUE(sum.conflicted().empty());

  acc::ConMax max;
  max.reset(20);
  max.observe(mixed);
  EXPECT_EQ(max.conflicted(), (CellRange{3, 10}));

  acc::UpdateCounts counts;
  counts.reset(20, counter.counts());
  counts.observe(quiet);
  counts.observe(mixed);
  EXPECT_EQ(counts.conflicted(), (CellRange{3, 10}));
  EXPECT_EQ(counts[19].updates, 1U);  // quiet updates are still counted (the counter)

  acc::ConSumCount mean;
  mean.reset(20, counter.counts());
  mean.observe(mixed);
  EXPECT_EQ(mean.conflicted(), (CellRange{3, 10}));

  acc::LastRun run;
  run.reset(20);
  run.observe(mixed);
  EXPECT_EQ(run.conflicted(), (CellRange{3, 10}));

  acc::AtLeastCounts at;
  const std::vector<double> levels = {1.0, 0.5};
  at.reset(20, levels, counter.counts());
  at.observe(batch({{4, 0.2}, {6, 0.5}, {12, 0.49}}));  // only Con ≥ 0.5 counts
  EXPECT_EQ(at.conflicted(), (CellRange{6, 7}));

  acc::EventCount events;
  events.reset(20);
  events.observe_if(mixed, [](const CellUpdate& u) { return u.con > 0.3; });
  EXPECT_EQ(events.conflicted(), (CellRange{3, 4}));
  EXPECT_EQ(events[9], 0U);
}

}  // namespace
}  // namespace dsc
