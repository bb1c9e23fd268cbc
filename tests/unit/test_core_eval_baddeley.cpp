// Baddeley's Δ² (paper Eq. 6; baddeley.hpp): hand-worked cases and the class
// against a brute force that measures every distance directly (O(n²)).
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <new>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "dsc/eval/baddeley.hpp"

// Every allocation of this test program is counted, so that a test can
// check that warmed-up Δ² calls allocate nothing. (GCC 12 reports the
// replaced operator delete's free() of memory from the replaced operator
// new's malloc() as mismatched where it inlines both: a false positive.)
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif
namespace {
std::atomic<std::size_t> g_allocations{0};
}  // namespace

void* operator new(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace dsc::eval {
namespace {

using Image = std::vector<std::uint8_t>;

// Eq. 6 term by term: d(x, I) from the list of I's set pixels (+∞ if none),
// X in row-major order, the sum in double in that order.
double brute_delta2(const Image& a, const Image& b, int width, int height, double c,
                    BaddeleyX mode) {
  auto pixels = [&](const Image& img) {
    std::vector<std::pair<int, int>> p;
    for (int y = 0; y < height; ++y) {
      for (int x = 0; x < width; ++x) {
        if (img[static_cast<std::size_t>(y * width + x)] != 0) p.emplace_back(x, y);
      }
    }
    return p;
  };
  const auto pa = pixels(a), pb = pixels(b);
  auto dist = [&](const std::vector<std::pair<int, int>>& p, int x, int y) {
    long best = -1;
    for (const auto& [qx, qy] : p) {
      const long d = long{x - qx} * (x - qx) + long{y - qy} * (y - qy);
      if (best < 0 || d < best) best = d;
    }
    return best < 0 ? std::numeric_limits<double>::infinity()
                    : std::sqrt(static_cast<double>(best));
  };
  double sum = 0.0;
  std::size_t n = 0;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const std::size_t i = static_cast<std::size_t>(y * width + x);
      if (mode == BaddeleyX::kUnion && a[i] == 0 && b[i] == 0) continue;
      ++n;
      const double t = std::min(dist(pa, x, y), c) - std::min(dist(pb, x, y), c);
      sum += t * t;
    }
  }
  return n == 0 ? 0.0 : std::sqrt(sum / static_cast<double>(n));
}

Image pixels_at(int width, int height, std::initializer_list<std::pair<int, int>> set) {
  Image img(static_cast<std::size_t>(width * height), 0);
  for (const auto& [x, y] : set) img[static_cast<std::size_t>(y * width + x)] = 1;
  return img;
}

constexpr BaddeleyX kU = BaddeleyX::kUnion;
constexpr BaddeleyX kAll = BaddeleyX::kAll;

TEST(CoreEvalBaddeley, IdenticalImagesGiveZero) {
  const Image a = pixels_at(5, 4, {{0, 0}, {3, 2}, {4, 3}});
  Image b = a;
  for (auto& v : b) v = v != 0 ? 255 : 0;  // the same set, other byte values
  for (const BaddeleyX mode : {kU, kAll}) {
    EXPECT_EQ(baddeley_delta2(a, a, 5, 4, 100.0, mode), 0.0);
    EXPECT_EQ(baddeley_delta2(a, b, 5, 4, 100.0, mode), 0.0);
  }
}

// A = {(0, 0)}, B = {(1, 0)}: X = both pixels; at (0, 0) (0 − 1)², at (1, 0)
// (1 − 0)²: Δ² = sqrt((1 + 1)/2) = 1. Whole 2 × 1 raster: the same two terms.
// Diagonal neighbours: each term (0 − √2)² = 2, Δ² = √2.
TEST(CoreEvalBaddeley, TwoSinglePixelsOneApart) {
  const Image a = pixels_at(2, 1, {{0, 0}});
  const Image b = pixels_at(2, 1, {{1, 0}});
  EXPECT_EQ(baddeley_delta2(a, b, 2, 1), 1.0);
  EXPECT_EQ(baddeley_delta2(a, b, 2, 1, 100.0, kAll), 1.0);
  const Image a2 = pixels_at(3, 3, {{0, 0}});
  const Image b2 = pixels_at(3, 3, {{1, 1}});
  EXPECT_DOUBLE_EQ(baddeley_delta2(a2, b2, 3, 3), std::sqrt(2.0));
}

// delta2(b, begin, end): B's set pixels are looked for in [begin, end) only.
// A = (0, 0), B = (1, 1) on 3 × 3 (index 4): Δ² = √2 with any range holding
// index 4; a range without it sees B empty (kUnion: Δ² = c).
TEST(CoreEvalBaddeley, SetRangeOfB) {
  const Image a = pixels_at(3, 3, {{0, 0}});
  const Image b = pixels_at(3, 3, {{1, 1}});
  Baddeley m;
  m.set_reference(a, 3, 3, 100.0, BaddeleyX::kUnion);
  EXPECT_DOUBLE_EQ(m.delta2(b), std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(m.delta2(b, 3, 6), std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(m.delta2(b, 4, 5), std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(m.delta2(b, 0, 100), std::sqrt(2.0));  // end clamped to the raster
  EXPECT_EQ(m.delta2(b, 5, 9), 100.0);
  EXPECT_EQ(m.delta2(b, 4, 4), 100.0);
}

// One image empty: X is the other's pixels, each term (0 − c)²: Δ² = c.
// Both empty: 0 (both modes).
TEST(CoreEvalBaddeley, EmptyImages) {
  const Image a = pixels_at(6, 5, {{1, 1}, {4, 3}});
  const Image none(30, 0);
  EXPECT_EQ(baddeley_delta2(a, none, 6, 5), 100.0);
  EXPECT_EQ(baddeley_delta2(none, a, 6, 5), 100.0);
  EXPECT_EQ(baddeley_delta2(a, none, 6, 5, 2.5), 2.5);
  EXPECT_EQ(baddeley_delta2(none, none, 6, 5), 0.0);
  EXPECT_EQ(baddeley_delta2(none, none, 6, 5, 100.0, kAll), 0.0);
  EXPECT_EQ(baddeley_delta2(Image{}, Image{}, 0, 0), 0.0);
  EXPECT_EQ(baddeley_delta2(Image{}, Image{}, 0, 0, 100.0, kAll), 0.0);
}

// A = {(0, 0)}, B = {(10, 0)} on 11 × 1, X = union: d = 10 is cut to c.
//   c = 100: terms (0 − 10)², (10 − 0)²  -> Δ² = 10
//   c = 3:   terms (0 − 3)², (3 − 0)²    -> Δ² = 3
TEST(CoreEvalBaddeley, CutOffBites) {
  const Image a = pixels_at(11, 1, {{0, 0}});
  const Image b = pixels_at(11, 1, {{10, 0}});
  EXPECT_EQ(baddeley_delta2(a, b, 11, 1, 100.0), 10.0);
  EXPECT_EQ(baddeley_delta2(a, b, 11, 1, 3.0), 3.0);
}

// 3 × 1 raster, A = {(0, 0)}, B = {(2, 0)}:
//   d(x, A) = 0, 1, 2;  d(x, B) = 2, 1, 0
//   kAll, c = 100: terms 4, 0, 4 -> sqrt(8/3)
//   kAll, c = 1.5: cut 0, 1, 1.5 and 1.5, 1, 0: terms 2.25, 0, 2.25 -> sqrt(1.5)
//   kUnion, c = 100: X = {0, 2}: terms 4, 4 -> 2
// A empty, kAll, c = 100: d(x, A) = c; B = {(2, 0)}: terms (100 − 2)², (100 − 1)², (100 − 0)²
// B empty, kAll (the kept sum): terms (0 − 100)², (1 − 100)², (2 − 100)²: the same.
TEST(CoreEvalBaddeley, WholeRasterByHand) {
  const Image a = pixels_at(3, 1, {{0, 0}});
  const Image b = pixels_at(3, 1, {{2, 0}});
  const Image none(3, 0);
  EXPECT_DOUBLE_EQ(baddeley_delta2(a, b, 3, 1, 100.0, kAll), std::sqrt(8.0 / 3.0));
  EXPECT_DOUBLE_EQ(baddeley_delta2(a, b, 3, 1, 1.5, kAll), std::sqrt(1.5));
  EXPECT_EQ(baddeley_delta2(a, b, 3, 1, 100.0, kU), 2.0);
  const double empty_side = std::sqrt((98.0 * 98.0 + 99.0 * 99.0 + 100.0 * 100.0) / 3.0);
  EXPECT_DOUBLE_EQ(baddeley_delta2(none, b, 3, 1, 100.0, kAll), empty_side);
  EXPECT_DOUBLE_EQ(baddeley_delta2(a, none, 3, 1, 100.0, kAll), empty_side);
}

Image random_image(int width, int height, double density, std::mt19937& rng) {
  std::bernoulli_distribution set(density);
  Image img(static_cast<std::size_t>(width * height));
  for (auto& v : img) v = set(rng) ? 1 : 0;
  return img;
}

// A few pixels of `img` moved by one step, some dropped, some added.
Image perturb(const Image& img, int width, int height, std::mt19937& rng) {
  Image out(img.size(), 0);
  std::uniform_int_distribution<int> step(-1, 1), pct(0, 99);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      if (img[static_cast<std::size_t>(y * width + x)] == 0) {
        if (pct(rng) == 0) out[static_cast<std::size_t>(y * width + x)] = 1;
        continue;
      }
      if (pct(rng) < 10) continue;
      const int nx = std::clamp(x + step(rng), 0, width - 1);
      const int ny = std::clamp(y + step(rng), 0, height - 1);
      out[static_cast<std::size_t>(ny * width + nx)] = 1;
    }
  }
  return out;
}

// The class (A's transform once, B's over the union's box, early outs)
// equals the brute force bit for bit: the same terms (distances from exact
// integer squared distances) summed in the same order. One instance serves
// every raster and B, so stale scratch would show.
TEST(CoreEvalBaddeley, ClassMatchesBruteForceOnRandomMasks) {
  std::mt19937 rng(2024);
  Baddeley metric;
  struct Size {
    int w, h;
  };
  int compared = 0;
  for (const Size s :
       {Size{1, 1}, Size{1, 9}, Size{8, 1}, Size{5, 7}, Size{30, 20}, Size{64, 48}}) {
    for (const BaddeleyX mode : {kU, kAll}) {
      for (const double c : {100.0, 3.0, 1.5, 0.5}) {
        for (const double density : {0.0, 0.01, 0.05, 0.3}) {
          const Image a = random_image(s.w, s.h, density, rng);
          metric.set_reference(a, s.w, s.h, c, mode);
          std::vector<Image> bs = {random_image(s.w, s.h, 0.02, rng),
                                   random_image(s.w, s.h, 0.2, rng), perturb(a, s.w, s.h, rng), a,
                                   Image(a.size(), 0)};
          // B confined to a corner (a union box smaller than the raster).
          Image corner(a.size(), 0);
          corner[0] = 1;
          bs.push_back(corner);
          for (const Image& b : bs) {
            const double want = brute_delta2(a, b, s.w, s.h, c, mode);
            ASSERT_EQ(metric.delta2(b), want)
                << s.w << "x" << s.h << " c " << c << " density " << density << " mode "
                << (mode == kU ? "union" : "all");
            EXPECT_EQ(baddeley_delta2(a, b, s.w, s.h, c, mode), want);
            ++compared;
          }
        }
      }
    }
  }
  EXPECT_EQ(compared, 6 * 2 * 4 * 4 * 6);
}

// Once an instance has seen a raster size, set_reference() (same size) and
// delta2() allocate nothing, for every kind of B and both modes.
TEST(CoreEvalBaddeley, WarmedUpCallsDoNotAllocate) {
  std::mt19937 rng(8);
  const int w = 60, h = 40;
  const Image a1 = random_image(w, h, 0.03, rng), a2 = random_image(w, h, 0.1, rng);
  const std::vector<Image> bs = {random_image(w, h, 0.01, rng), random_image(w, h, 0.3, rng),
                                 perturb(a1, w, h, rng), a1, Image(a1.size(), 0)};
  Baddeley metric;
  Image whole(a1.size(), 1);  // the largest A ∪ B box: warms the scratch up fully
  const std::size_t cold = g_allocations.load();
  for (const BaddeleyX mode : {kU, kAll}) {
    metric.set_reference(a1, w, h, 100.0, mode);
    (void)metric.delta2(whole);
  }
  const std::size_t before = g_allocations.load();
  ASSERT_GT(before, cold);  // the counter sees the library's allocations
  double sum = 0.0;
  for (const BaddeleyX mode : {kU, kAll}) {
    for (const Image* a : {&a1, &a2}) {
      metric.set_reference(*a, w, h, 100.0, mode);
      for (const Image& b : bs) sum += metric.delta2(b);
    }
  }
  EXPECT_EQ(g_allocations.load(), before);
  EXPECT_GT(sum, 0.0);
}

TEST(CoreEvalBaddeley, BadArgumentsThrow) {
  Baddeley metric;
  const Image a(12, 0);
  EXPECT_THROW(metric.set_reference(a, 3, 3, 100.0, kU), std::invalid_argument);
  EXPECT_THROW(metric.set_reference(a, 4, 3, 0.0, kU), std::invalid_argument);
  EXPECT_THROW(metric.set_reference(a, 4, 3, -1.0, kU), std::invalid_argument);
  EXPECT_THROW(metric.set_reference(a, 4, 3, std::numeric_limits<double>::infinity(), kU),
               std::invalid_argument);
  metric.set_reference(a, 4, 3, 100.0, kU);
  EXPECT_THROW((void)metric.delta2(Image(11, 0)), std::invalid_argument);
}

}  // namespace
}  // namespace dsc::eval
