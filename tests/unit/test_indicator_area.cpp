// area, loaded from its .so: total's conflict map, connected regions of fewer
// than `size` cells removed. A 30 × 30 grid with hand-placed regions.
#include <gtest/gtest.h>

#include <algorithm>

#include "dsc/error.hpp"
#include "test_indicator_support.hpp"

namespace dsc {
namespace {

using test::context;
using test::evaluate;
using test::make;
using test::update;

constexpr int kW = 30;
constexpr int kH = 30;

std::uint32_t at(int x, int y) { return static_cast<std::uint32_t>(y * kW + x); }

void block(std::vector<CellUpdate>& u, int x0, int y0, int w, int h, double con) {
  for (int y = y0; y < y0 + h; ++y) {
    for (int x = x0; x < x0 + w; ++x) u.push_back(update(at(x, y), con));
  }
}

// R1: x 0–9, y 0–4: exactly 50 cells, Con 0.25 each (exactly the lowest threshold)
// R2: x 0–6, y 10–16: 49 cells, Con 0.25
// R3: two 5 × 5 blocks touching only at a corner, (4,24)–(5,25): x 0–4, y 20–24 and
//     x 5–9, y 25–29, Con 1.0: one 50-cell region with 8-connectivity, two of 25 with 4
// R4: column x = 29, y 0–29: 30 cells, Con 0.25. Cell (29, 0) is index 29 and (0, 1)
//     is index 30: neighbours in memory, not in the grid; R4 must not merge with R1.
std::vector<CellUpdate> regions() {
  std::vector<CellUpdate> u;
  block(u, 0, 0, 10, 5, 0.25);
  block(u, 0, 10, 7, 7, 0.25);
  block(u, 0, 20, 5, 5, 1.0);
  block(u, 5, 25, 5, 5, 1.0);
  block(u, 29, 0, 1, 30, 0.25);
  return u;
}

std::unique_ptr<Indicator> observed(int connectivity) {
  ParamValues fixed;
  fixed.set("connectivity", connectivity);
  auto ind = make("area", fixed);
  ind->reset(context(kW, kH));
  ind->observe(regions());
  return ind;
}

TEST(IndicatorArea, RegionOfExactlySizeCellsIsKept) {
  auto ind = observed(8);
  const IndicatorMap m = evaluate(*ind, {0.25, 50});
  // R1 (50) and R3 (50 with corners) kept; R2 (49) and R4 (30) removed.
  EXPECT_EQ(test::suspect_count(m), 100U);
  EXPECT_EQ(m.suspect[at(0, 0)], 1);
  EXPECT_EQ(m.suspect[at(9, 4)], 1);
  EXPECT_EQ(m.value[at(9, 4)], 0.25F);
  EXPECT_EQ(m.suspect[at(3, 13)], 0);  // R2
  EXPECT_EQ(m.value[at(3, 13)], 0.0F);
  EXPECT_EQ(m.suspect[at(29, 0)], 0);  // R4
  EXPECT_EQ(m.suspect[at(4, 24)], 1);
  EXPECT_EQ(m.suspect[at(5, 25)], 1);
  EXPECT_EQ(m.value[at(5, 25)], 1.0F);
}

// Conflict in rows 10–16 only: the regions are found in that band of the
// grid, and a map that held suspect cells everywhere before is cleared
// outside it.
TEST(IndicatorArea, ConflictInARowBandAndStaleCellsElsewhere) {
  auto ind = make("area");
  ind->reset(context(kW, kH));
  std::vector<CellUpdate> u;
  block(u, 0, 10, 7, 7, 0.25);  // 49 cells, rows 10–16
  block(u, 20, 12, 3, 1, 1.0);  // 3 cells, row 12
  ind->observe(u);
  IndicatorMap m;
  m.resize(kW * kH);
  std::fill(m.suspect.begin(), m.suspect.end(), std::uint8_t{1});
  std::fill(m.value.begin(), m.value.end(), 9.0F);
  ind->evaluate(ParamPoint{std::vector<double>{0.25, 49}}, m);
  EXPECT_EQ(test::suspect_count(m), 49U);
  EXPECT_EQ(m.suspect[at(0, 0)], 0);  // stale, outside the band
  EXPECT_EQ(m.value[at(29, 29)], 0.0F);
  EXPECT_EQ(m.suspect[at(21, 12)], 0);  // the 3-cell region is too small
  EXPECT_EQ(m.value[at(21, 12)], 0.0F);
  EXPECT_EQ(m.suspect[at(6, 16)], 1);
  EXPECT_EQ(m.nonzero, (CellRange{at(0, 10), at(6, 16) + 1}));
  ind->evaluate(ParamPoint{std::vector<double>{0.25, 3}}, m);
  EXPECT_EQ(test::suspect_count(m), 52U);
  EXPECT_EQ(m.value[at(21, 12)], 1.0F);
}

TEST(IndicatorArea, FourConnectivitySplitsCornerTouchingBlocks) {
  auto ind = observed(4);
  const IndicatorMap m = evaluate(*ind, {0.25, 50});
  EXPECT_EQ(test::suspect_count(m), 50U);  // R1 only
  EXPECT_EQ(m.suspect[at(4, 24)], 0);
  // Each block is 25 cells: kept at size 25.
  EXPECT_EQ(test::suspect_count(evaluate(*ind, {0.5, 25})), 50U);
}

TEST(IndicatorArea, SizeAndThresholdBothRemove) {
  auto ind = observed(8);
  EXPECT_EQ(test::suspect_count(evaluate(*ind, {0.25, 100})), 0U);
  EXPECT_EQ(test::suspect_count(evaluate(*ind, {0.25, 51})), 0U);
  // Threshold 0.5: only R3 (Con 1.0) is a candidate.
  IndicatorMap m = evaluate(*ind, {0.5, 50});
  EXPECT_EQ(test::suspect_count(m), 50U);
  EXPECT_EQ(m.suspect[at(0, 0)], 0);
  EXPECT_EQ(test::suspect_count(evaluate(*ind, {1.25, 50})), 0U);
  // size 30: every region is kept, 50 + 49 + 50 + 30 cells. size 60: none is, unless
  // R4 were wrongly merged across the row wrap with R1/R2 (80 or more cells).
  EXPECT_EQ(test::suspect_count(evaluate(*ind, {0.25, 30})), 50U + 49U + 50U + 30U);
  EXPECT_EQ(test::suspect_count(evaluate(*ind, {0.25, 60})), 0U);
}

TEST(IndicatorArea, NoUpdatesNothingSuspect) {
  auto ind = make("area");
  ind->reset(context(kW, kH));
  EXPECT_EQ(test::suspect_count(evaluate(*ind, {0.25, 50})), 0U);
  EXPECT_EQ(test::suspect_count(evaluate(*ind, {0.0, 0})), 0U);
}

TEST(IndicatorArea, DefaultConnectivityIsEightAndOthersAreRejected) {
  const PluginSchema& s = test::plugin("area").info->schema;
  ASSERT_EQ(s.params.size(), 3U);
  EXPECT_EQ(s.params[2].name, "connectivity");
  EXPECT_EQ(s.params[2].default_value, 8.0);
  ParamValues fixed;
  fixed.set("connectivity", 6);
  EXPECT_THROW((void)make("area", fixed), ConfigError);
}

}  // namespace
}  // namespace dsc
