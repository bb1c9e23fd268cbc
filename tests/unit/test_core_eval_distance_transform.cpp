// Exact squared Euclidean distance transform (distance_transform.hpp) against
// brute force: for each pixel, the minimum of dx² + dy² over every set pixel.
#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <random>
#include <span>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "dsc/eval/distance_transform.hpp"

namespace dsc::eval {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kUntouched = -7.0F;  // sentinel for pixels outside the rectangle

// Brute force restricted to `rect`: set pixels outside it are ignored, pixels
// outside it keep kUntouched.
std::vector<float> brute_force(const std::vector<std::uint8_t>& mask, int width, RasterRect rect) {
  std::vector<std::pair<int, int>> set;
  for (int qy = rect.y0; qy < rect.y1; ++qy) {
    for (int qx = rect.x0; qx < rect.x1; ++qx) {
      if (mask[static_cast<std::size_t>(qy * width + qx)] != 0) set.emplace_back(qx, qy);
    }
  }
  std::vector<float> out(mask.size(), kUntouched);
  for (int y = rect.y0; y < rect.y1; ++y) {
    for (int x = rect.x0; x < rect.x1; ++x) {
      long best = -1;
      for (const auto& [qx, qy] : set) {
        const long d = long{x - qx} * (x - qx) + long{y - qy} * (y - qy);
        if (best < 0 || d < best) best = d;
      }
      out[static_cast<std::size_t>(y * width + x)] = best < 0 ? kInf : static_cast<float>(best);
    }
  }
  return out;
}

std::vector<std::uint8_t> random_mask(int width, int height, double density, std::mt19937& rng) {
  std::bernoulli_distribution set(density);
  std::vector<std::uint8_t> m(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
  for (auto& v : m) v = set(rng) ? static_cast<std::uint8_t>(1 + rng() % 255) : 0;  // any != 0
  return m;
}

void expect_equal(const std::vector<float>& got, const std::vector<float>& want,
                  const std::string& what) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    ASSERT_EQ(got[i], want[i]) << what << " pixel " << i;
  }
}

struct Size {
  int w, h;
};

TEST(CoreEvalDistanceTransform, MatchesBruteForceOnRandomMasks) {
  std::mt19937 rng(42);
  DistanceTransform dt;  // one instance for all sizes: scratch reuse
  const Size sizes[] = {{1, 1}, {1, 17}, {23, 1}, {7, 5}, {64, 48}, {100, 100}};
  for (const Size s : sizes) {
    for (const double density : {0.002, 0.02, 0.2, 0.7}) {
      if (density > 0.5 && s.w * s.h > 64 * 48) continue;  // brute force too slow under ASan
      const auto mask = random_mask(s.w, s.h, density, rng);
      std::vector<float> out(mask.size(), kUntouched);
      dt.squared(mask, s.w, s.h, out);
      expect_equal(
          out, brute_force(mask, s.w, RasterRect{0, 0, s.w, s.h}),
          std::to_string(s.w) + "x" + std::to_string(s.h) + " density " + std::to_string(density));
    }
  }
}

TEST(CoreEvalDistanceTransform, EmptyAndFullMasks) {
  DistanceTransform dt;
  for (const Size s : {Size{1, 1}, Size{1, 9}, Size{9, 1}, Size{7, 5}, Size{64, 48}}) {
    const std::size_t n = static_cast<std::size_t>(s.w * s.h);
    std::vector<float> out(n, kUntouched);
    dt.squared(std::vector<std::uint8_t>(n, 0), s.w, s.h, std::span<float>(out));
    for (float v : out) ASSERT_EQ(v, kInf);
    dt.squared(std::vector<std::uint8_t>(n, 1), s.w, s.h, std::span<float>(out));
    for (float v : out) ASSERT_EQ(v, 0.0F);
  }
  // A raster of no pixels.
  std::vector<float> none;
  dt.squared(std::vector<std::uint8_t>{}, 0, 5, std::span<float>(none));
}

// A worked case: one set pixel at (2, 1) of a 4 × 3 raster.
TEST(CoreEvalDistanceTransform, OnePixelByHand) {
  std::vector<std::uint8_t> mask(12, 0);
  mask[1 * 4 + 2] = 1;
  std::vector<float> out;
  DistanceTransform dt;
  dt.squared(mask, 4, 3, out);
  const std::vector<float> want = {5, 2, 1, 2,  //
                                   4, 1, 0, 1,  //
                                   5, 2, 1, 2};
  EXPECT_EQ(out, want);
}

TEST(CoreEvalDistanceTransform, SubRectanglesMatchRestrictedBruteForce) {
  std::mt19937 rng(3);
  DistanceTransform dt;
  const Size sizes[] = {{1, 1}, {1, 30}, {30, 1}, {7, 5}, {64, 48}, {100, 100}};
  for (const Size s : sizes) {
    for (int trial = 0; trial < 12; ++trial) {
      const auto mask = random_mask(s.w, s.h, trial % 3 == 0 ? 0.01 : 0.1, rng);
      std::uniform_int_distribution<int> px(0, s.w), py(0, s.h);
      int x0 = px(rng), x1 = px(rng), y0 = py(rng), y1 = py(rng);
      if (x0 > x1) std::swap(x0, x1);
      if (y0 > y1) std::swap(y0, y1);
      const RasterRect r{x0, y0, x1, y1};
      std::vector<float> out(mask.size(), kUntouched);
      dt.squared(mask, s.w, s.h, r, out);  // pixels outside r untouched
      expect_equal(out, brute_force(mask, s.w, r),
                   std::to_string(s.w) + "x" + std::to_string(s.h) + " rect " + std::to_string(x0) +
                       "," + std::to_string(y0) + "-" + std::to_string(x1) + "," +
                       std::to_string(y1));
    }
  }
}

// The row-selective form writes the selected rows of the rectangle, each
// equal to brute force, and leaves every other pixel untouched.
TEST(CoreEvalDistanceTransform, SelectedRowsOnly) {
  std::mt19937 rng(9);
  DistanceTransform dt;
  for (int trial = 0; trial < 40; ++trial) {
    const int w = 1 + trial % 37, h = 1 + (trial * 7) % 29;
    const auto mask = random_mask(w, h, trial % 4 == 0 ? 0.01 : 0.08, rng);
    std::uniform_int_distribution<int> px(0, w), py(0, h);
    int x0 = px(rng), x1 = px(rng), y0 = py(rng), y1 = py(rng);
    if (x0 > x1) std::swap(x0, x1);
    if (y0 > y1) std::swap(y0, y1);
    const RasterRect r{x0, y0, x1, y1};
    std::vector<std::uint8_t> rows(static_cast<std::size_t>(y1 - y0));
    for (auto& f : rows) f = rng() % 3 == 0 ? 1 : 0;
    std::vector<float> want = brute_force(mask, w, r);
    for (int y = y0; y < y1; ++y) {
      if (rows[static_cast<std::size_t>(y - y0)] != 0) continue;
      for (int x = x0; x < x1; ++x) want[static_cast<std::size_t>(y * w + x)] = kUntouched;
    }
    std::vector<float> out(mask.size(), kUntouched);
    if (r.empty()) rows.clear();
    dt.squared(mask, w, h, r, rows, out);
    expect_equal(out, want, "trial " + std::to_string(trial));
  }
  std::vector<std::uint8_t> mask(6, 1), two_rows(2, 1);
  std::vector<float> out(6);
  EXPECT_THROW(dt.squared(mask, 3, 2, RasterRect{0, 0, 3, 1}, two_rows, out),
               std::invalid_argument);
}

// Set pixels outside the rectangle do not count: the one set pixel at (0, 0)
// is outside [1, 3) × [0, 2), so every pixel inside is +∞.
TEST(CoreEvalDistanceTransform, SetPixelsOutsideTheRectangleAreIgnored) {
  const std::vector<std::uint8_t> mask = {1, 0, 0,  //
                                          0, 0, 0};
  std::vector<float> out(6, kUntouched);
  DistanceTransform dt;
  dt.squared(mask, 3, 2, RasterRect{1, 0, 3, 2}, out);
  const std::vector<float> want = {kUntouched, kInf, kInf, kUntouched, kInf, kInf};
  EXPECT_EQ(out, want);
}

TEST(CoreEvalDistanceTransform, BadArgumentsThrow) {
  DistanceTransform dt;
  std::vector<std::uint8_t> mask(6, 0);
  std::vector<float> out(6), short_out(5);
  EXPECT_THROW(dt.squared(mask, 3, 2, std::span<float>(short_out)), std::invalid_argument);
  EXPECT_THROW(dt.squared(mask, 2, 2, std::span<float>(out)), std::invalid_argument);
  EXPECT_THROW(dt.squared(mask, 3, 2, RasterRect{0, 0, 4, 2}, out), std::invalid_argument);
  EXPECT_THROW(dt.squared(mask, 3, 2, RasterRect{-1, 0, 2, 2}, out), std::invalid_argument);
  EXPECT_NO_THROW(dt.squared(mask, 3, 2, RasterRect{2, 1, 2, 1}, out));  // empty: no-op
}

}  // namespace
}  // namespace dsc::eval
