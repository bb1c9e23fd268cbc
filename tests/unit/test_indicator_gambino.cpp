// gambino, loaded from its .so. An update counts when (Shafer mO or mE before
// ≥ belief_level) and (Smets m∅ after − before ≥ increase); the count is
// thresholded. Cases worked out by hand below.
#include <gtest/gtest.h>

#include "test_indicator_support.hpp"

namespace dsc {
namespace {

using test::context;
using test::evaluate;
using test::make;

using Mask = std::vector<std::uint8_t>;

// An update that carries only the masses Gambino reads (Con = 0: Gambino does
// not look at Con).
CellUpdate masses(std::uint32_t cell, float o_before, float e_before, float phi_before,
                  float phi_after) {
  CellUpdate u;
  u.cell = cell;
  u.o_before = o_before;
  u.e_before = e_before;
  u.phi_before = phi_before;
  u.phi_after = phi_after;
  return u;
}

// cell 0:
//   a: mO 0.5 (exactly the level), m∅ 0.25 -> 0.35: rise 0.1 on paper; in float
//      0.35f − 0.25f = 0.09999999 — counted (the 1e-6 slack)      -> counts
//   b: mO 0.49, mE 0.3 (no firm belief), rise 0.2                 -> no
//   c: mE 0.7, rise 0.05 (too small)                              -> no
//   d: mE 0.6, rise 0.3                                           -> counts
//   count 2
// cell 1: mO 0.9, m∅ 0.2 -> 0.2999: rise 0.0999 < 0.1             -> count 0
// cell 2: mO 0.5, mE 0.5 both at the level, m∅ 0 -> 0.5           -> count 1
// cell 3: never updated                                           -> count 0
std::vector<CellUpdate> history() {
  return {masses(0, 0.5F, 0.1F, 0.25F, 0.35F),  masses(0, 0.49F, 0.3F, 0.35F, 0.55F),
          masses(0, 0.1F, 0.7F, 0.55F, 0.6F),   masses(0, 0.2F, 0.6F, 0.6F, 0.9F),
          masses(1, 0.9F, 0.0F, 0.2F, 0.2999F), masses(2, 0.5F, 0.5F, 0.0F, 0.5F)};
}

TEST(IndicatorGambino, CountsFirmBeliefWithRisingEmptySetMass) {
  auto ind = make("gambino");
  ind->reset(context(4, 1));
  ind->observe(history());
  IndicatorMap m = evaluate(*ind, {2.0});  // the paper's best threshold; cell 0 exactly
  EXPECT_EQ(m.suspect, (Mask{1, 0, 0, 0}));
  EXPECT_EQ(m.value[0], 2.0F);
  m = evaluate(*ind, {test::sweep_value("gambino", "threshold", 0)});  // 0.5
  EXPECT_EQ(m.suspect, (Mask{1, 0, 1, 0}));
  EXPECT_EQ(m.value, (std::vector<float>{2.0F, 0.0F, 1.0F, 0.0F}));
  m = evaluate(*ind, {1.0});
  EXPECT_EQ(m.suspect, (Mask{1, 0, 1, 0}));
  EXPECT_EQ(test::suspect_count(evaluate(*ind, {2.5})), 0U);
}

TEST(IndicatorGambino, NoUpdatesNothingSuspect) {
  auto ind = make("gambino");
  ind->reset(context(2, 2));
  EXPECT_EQ(test::suspect_count(evaluate(*ind, {0.0})), 0U);
  EXPECT_EQ(test::suspect_count(evaluate(*ind, {0.5})), 0U);
}

TEST(IndicatorGambino, FixedParametersChangeTheTest) {
  // belief_level 0.8: only mO 0.9 (cell 1, rise too small) is firm enough -> nothing.
  ParamValues strict;
  strict.set("belief_level", 0.8);
  auto a = make("gambino", strict);
  a->reset(context(4, 1));
  a->observe(history());
  EXPECT_EQ(test::suspect_count(evaluate(*a, {0.5})), 0U);

  // increase 0.05: cell 0's update c (rise exactly 0.05 on paper, 0.6f − 0.55f in
  // float) now counts too -> 3; cell 1's 0.0999 counts -> 1; cell 2 -> 1.
  ParamValues lenient;
  lenient.set("increase", 0.05);
  auto b = make("gambino", lenient);
  b->reset(context(4, 1));
  b->observe(history());
  const IndicatorMap m = evaluate(*b, {0.5});
  EXPECT_EQ(m.value, (std::vector<float>{3.0F, 1.0F, 1.0F, 0.0F}));
}

// rise: relative — the rise must be at least increase · m∅ before (and > 0):
//   cell 0: a 0.25 -> 0.35 (rise 0.1 ≥ 0.025) counts; b not firm; c 0.55 -> 0.6
//           (0.05 ≥ 0.055? no); d 0.6 -> 0.9 (0.3 ≥ 0.06) counts         -> 2
//   cell 1: 0.2 -> 0.2999 (0.0999 ≥ 0.02) counts (absolute: not)        -> 1
//   cell 2: 0 -> 0.5 (any positive rise from 0)                          -> 1
//   cell 3: a firm update whose m∅ does not rise (0.4 -> 0.4)           -> 0
TEST(IndicatorGambino, RelativeRiseCountsTenPercentOfThePreviousMass) {
  ParamValues relative;
  relative.set("rise", 1.0);
  auto ind = make("gambino", relative);
  ind->reset(context(4, 1));
  std::vector<CellUpdate> h = history();
  h.push_back(masses(3, 0.9F, 0.0F, 0.4F, 0.4F));
  ind->observe(h);
  const IndicatorMap m = evaluate(*ind, {0.5});
  EXPECT_EQ(m.value, (std::vector<float>{2.0F, 1.0F, 1.0F, 0.0F}));
  // The default (absolute) on the same history: cell 1 does not count.
  auto abs = make("gambino");
  abs->reset(context(4, 1));
  abs->observe(h);
  EXPECT_EQ(evaluate(*abs, {0.5}).value, (std::vector<float>{2.0F, 0.0F, 1.0F, 0.0F}));
}

TEST(IndicatorGambino, SchemaHasFixedBeliefLevelAndIncrease) {
  const PluginSchema& s = test::plugin("gambino").info->schema;
  ASSERT_EQ(s.params.size(), 4U);
  EXPECT_EQ(s.params[3].name, "rise");
  EXPECT_EQ(s.params[3].choices, (std::vector<std::string>{"absolute", "relative"}));
  EXPECT_EQ(s.params[0].name, "threshold");
  EXPECT_TRUE(s.params[0].swept);
  EXPECT_EQ(s.params[1].name, "belief_level");
  EXPECT_FALSE(s.params[1].swept);
  EXPECT_EQ(s.params[1].default_value, 0.5);
  EXPECT_EQ(s.params[2].name, "increase");
  EXPECT_FALSE(s.params[2].swept);
  EXPECT_EQ(s.params[2].default_value, 0.1);
}

}  // namespace
}  // namespace dsc
