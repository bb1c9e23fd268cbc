// Otsu's level and binarization (core/include/dsc/eval/binarize.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include "dsc/eval/binarize.hpp"

namespace dsc::eval {
namespace {

constexpr float bin_edge(int b) { return static_cast<float>(b) / 256.0F; }

TEST(CoreEvalBinarize, BinsAreClosedOnTheRight) {
  EXPECT_EQ(otsu_bin(0.0F), 0);
  EXPECT_EQ(otsu_bin(bin_edge(1)), 0);  // (0, 1/256] is bin 0
  EXPECT_EQ(otsu_bin(std::nextafter(bin_edge(1), 1.0F)), 1);
  EXPECT_EQ(otsu_bin(0.5F), 127);  // (127/256, 128/256]
  EXPECT_EQ(otsu_bin(std::nextafter(0.5F, 1.0F)), 128);
  EXPECT_EQ(otsu_bin(1.0F), 255);
  EXPECT_EQ(otsu_bin(7.0F), 255);
  EXPECT_EQ(otsu_bin(-0.25F), 0);
  EXPECT_EQ(otsu_bin(std::numeric_limits<float>::infinity()), 255);
  EXPECT_THROW((void)otsu_bin(std::numeric_limits<float>::quiet_NaN()), std::invalid_argument);
}

// Histogram: bin 0 × 6, bin 2 × 2, bin 5 × 4 (n = 12, Σ bin = 0 + 4 + 20 = 24).
// ω0·ω1·(μ0 − μ1)² for the two splits that separate non-empty bins:
//   {0} | {2, 5}:  ω0 = 6/12, μ0 = 0,   ω1 = 6/12, μ1 = 24/6 = 4:
//                  0.5 · 0.5 · 16    = 4
//   {0, 2} | {5}:  ω0 = 8/12, μ0 = 0.5, ω1 = 4/12, μ1 = 5:
//                  (2/3)(1/3)(4.5)²  = 4.5   <- the maximum
// Every b in 2..4 gives that split; the lowest, b = 2, is taken: level 3/256.
TEST(CoreEvalBinarize, OtsuOnAKnownBimodalHistogram) {
  // Values on the right bin edges stay in their bin: 1/256 in bin 0, 3/256 in
  // bin 2, 6/256 in bin 5.
  const std::vector<float> values = {0.0F,        0.0F,       bin_edge(1), 0.0F,
                                     bin_edge(1), 0.0F,       2.5F / 256,  bin_edge(3),
                                     bin_edge(6), 5.5F / 256, bin_edge(6), 5.25F / 256};
  const std::vector<std::uint8_t> mask(values.size(), 1);
  const double level = otsu_level(values, mask);
  EXPECT_EQ(level, 3.0 / 256);
  std::vector<std::uint8_t> out = {9, 9};  // resized and overwritten
  binarize(values, mask, level, out);
  const std::vector<std::uint8_t> expected = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1};
  EXPECT_EQ(out, expected);
}

// Three equal bins 0, 1, 2 (one cell each): {0}|{1,2} and {0,1}|{2} both give
// (1/3)(2/3)(1.5)² = 0.5: the tie goes to the lowest b = 0, level 1/256.
TEST(CoreEvalBinarize, TiesTakeTheLowestLevel) {
  const std::vector<float> values = {0.0F, 1.5F / 256, 2.5F / 256};
  const std::vector<std::uint8_t> mask(3, 1);
  EXPECT_EQ(otsu_level(values, mask), 1.0 / 256);
  // Two bins far apart: every b between them ties; b = 10 is taken.
  const std::vector<float> two = {10.5F / 256, 10.5F / 256, 200.5F / 256};
  EXPECT_EQ(otsu_level(two, mask), 11.0 / 256);
}

TEST(CoreEvalBinarize, SingleBinEmptyMaskAndNoCellsHaveNoUpperClass) {
  // 0.3 and 0.299 both in bin 76 (76.8 and 76.5 rounded up, minus 1).
  const std::vector<float> values = {0.3F, 0.299F, 0.3F};
  ASSERT_EQ(otsu_bin(0.3F), otsu_bin(0.299F));
  EXPECT_EQ(otsu_level(values, std::vector<std::uint8_t>{1, 1, 1}), 1.0);
  EXPECT_EQ(otsu_level(values, std::vector<std::uint8_t>{0, 0, 0}), 1.0);
  EXPECT_EQ(otsu_level(std::vector<float>{}, std::vector<std::uint8_t>{}), 1.0);
  std::vector<std::uint8_t> out;
  binarize(values, std::vector<std::uint8_t>{1, 1, 1}, 1.0, out);
  EXPECT_EQ(out, (std::vector<std::uint8_t>{0, 0, 0}));
}

// The bimodal case again, plus unmasked cells at 0.9 that would make their
// own class if counted (then the best split is {0,2,5}|{230}).
TEST(CoreEvalBinarize, MaskExcludesCells) {
  std::vector<float> values = {0.0F,       0.0F,       0.0F,       0.0F,
                               0.0F,       0.0F,       2.5F / 256, 2.5F / 256,
                               5.5F / 256, 5.5F / 256, 5.5F / 256, 5.5F / 256};
  std::vector<std::uint8_t> mask(values.size(), 1);
  for (int i = 0; i < 20; ++i) {
    values.push_back(0.9F);
    mask.push_back(0);
  }
  EXPECT_EQ(otsu_level(values, mask), 3.0 / 256);
  std::vector<std::uint8_t> all(values.size(), 1);
  EXPECT_EQ(otsu_level(values, all), 6.0 / 256);  // the 0.9 cells counted
  std::vector<std::uint8_t> out;
  binarize(values, mask, 3.0 / 256, out);
  for (std::size_t i = 0; i < values.size(); ++i) {
    EXPECT_EQ(out[i], i >= 8 && i < 12 ? 1 : 0) << i;  // masked-out 0.9 cells stay 0
  }
}

// Otsu's level splits exactly at a bin edge: binarize() with it highlights the
// masked cells of the bins above the level's bin, also for values exactly on
// bin edges (k/256) — they were the case where floor() bins disagreed.
TEST(CoreEvalBinarize, LevelSelectsExactlyTheUpperBins) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> step(0, 512);
  std::uniform_int_distribution<int> coin(0, 3);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<float> values(300);
    std::vector<std::uint8_t> mask(values.size());
    for (std::size_t i = 0; i < values.size(); ++i) {
      values[i] = static_cast<float>(step(rng)) / 512.0F;  // many on bin edges
      mask[i] = coin(rng) != 0 ? 1 : 0;
    }
    const double level = otsu_level(values, mask);
    ASSERT_LT(level, 1.0);
    const int b = static_cast<int>(std::lround(level * 256)) - 1;
    std::vector<std::uint8_t> out;
    binarize(values, mask, level, out);
    for (std::size_t i = 0; i < values.size(); ++i) {
      const bool upper = mask[i] != 0 && otsu_bin(values[i]) > b;
      ASSERT_EQ(out[i] != 0, upper) << "trial " << trial << " value " << values[i];
    }
  }
}

TEST(CoreEvalBinarize, SizeMismatchThrows) {
  const std::vector<float> values = {0.1F, 0.2F};
  const std::vector<std::uint8_t> mask = {1};
  std::vector<std::uint8_t> out;
  EXPECT_THROW((void)otsu_level(values, mask), std::invalid_argument);
  EXPECT_THROW(binarize(values, mask, 0.5, out), std::invalid_argument);
  const std::vector<float> nan = {std::numeric_limits<float>::quiet_NaN()};
  EXPECT_THROW((void)otsu_level(nan, std::vector<std::uint8_t>{1}), std::invalid_argument);
  EXPECT_EQ(otsu_level(nan, std::vector<std::uint8_t>{0}), 1.0);  // NaN not masked: unread
}

}  // namespace
}  // namespace dsc::eval
