#include "dsc/eval/distance_transform.hpp"

#include <algorithm>
#include <cstddef>
#include <limits>
#include <stdexcept>

namespace dsc::eval {

namespace {

// "No set pixel in this column of the rectangle" (the column distance is
// +infinity). Row counts stay far below it, so kFar + rows never overflows.
constexpr std::int32_t kFar = std::int32_t{1} << 30;
constexpr std::int32_t kNone = -1;  // squared column distance: none

void check(std::size_t mask_size, std::size_t out_size, int width, int height, RasterRect rect) {
  if (width < 0 || height < 0) {
    throw std::invalid_argument("distance transform: negative raster size");
  }
  const std::size_t cells = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  if (mask_size != cells || out_size != cells) {
    throw std::invalid_argument("distance transform: mask and out need width·height entries");
  }
  if (!rect.empty() && (rect.x0 < 0 || rect.y0 < 0 || rect.x1 > width || rect.y1 > height)) {
    throw std::invalid_argument("distance transform: rectangle outside the raster");
  }
}

}  // namespace

void DistanceTransform::column_pass(std::span<const std::uint8_t> mask, int width,
                                    RasterRect rect) {
  const int h = rect.y1 - rect.y0;
  const auto uw = static_cast<std::size_t>(rect.x1 - rect.x0);
  const auto stride = static_cast<std::size_t>(width);
  const std::size_t area = uw * static_cast<std::size_t>(h);
  if (g_.size() < area) g_.resize(area);
  if (down_.size() < uw) down_.resize(uw);
  if (v_.size() < uw) {
    v_.resize(uw);
    zn_.resize(uw);
    zd_.resize(uw);
  }
  auto mask_row = [&](int y) {
    return mask.data() + static_cast<std::size_t>(rect.y0 + y) * stride +
           static_cast<std::size_t>(rect.x0);
  };
  // Sweep down: g = rows up to the nearest set pixel above (or at).
  {
    std::int32_t* g = g_.data();
    const std::uint8_t* m = mask_row(0);
    for (std::size_t x = 0; x < uw; ++x) g[x] = m[x] != 0 ? 0 : kFar;
    for (int y = 1; y < h; ++y) {
      const std::int32_t* above = g;
      g += uw;
      m = mask_row(y);
      for (std::size_t x = 0; x < uw; ++x) g[x] = m[x] != 0 ? 0 : above[x] + 1;
    }
  }
  // Sweep up: the nearer of above and below, squared (kNone if neither).
  std::int32_t* down = down_.data();
  for (int y = h - 1; y >= 0; --y) {
    std::int32_t* g = g_.data() + static_cast<std::size_t>(y) * uw;
    const std::uint8_t* m = mask_row(y);
    if (y == h - 1) {
      for (std::size_t x = 0; x < uw; ++x) down[x] = m[x] != 0 ? 0 : kFar;
    } else {
      for (std::size_t x = 0; x < uw; ++x) down[x] = m[x] != 0 ? 0 : down[x] + 1;
    }
    for (std::size_t x = 0; x < uw; ++x) {
      const std::int32_t d = std::min(g[x], down[x]);
      g[x] = d >= kFar ? kNone : d * d;
    }
  }
}

// out(x) = min_q (x − q)² + g(q) over the columns q with g(q) finite, by the
// lower envelope of these parabolas. The parabolas of q and p < q intersect
// at s = ((g(q) + q²) − (g(p) + p²)) / (2(q − p)), kept as the fraction zn/zd
// (zd > 0) and compared by cross-multiplication.
void DistanceTransform::row_pass(int y, int w, float* o) {
  constexpr float kInf = std::numeric_limits<float>::infinity();
  const std::int32_t* g = g_.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(w);
  std::int32_t* v = v_.data();
  std::int64_t* zn = zn_.data();
  std::int64_t* zd = zd_.data();
  int k = -1;  // index of the envelope's last parabola
  for (std::int32_t q = 0; q < w; ++q) {
    const std::int32_t gq = g[q];
    if (gq == kNone) continue;
    const std::int64_t hq = std::int64_t{gq} + std::int64_t{q} * q;
    std::int64_t num = 0, den = 1;
    while (k >= 0) {
      const std::int32_t p = v[k];
      num = hq - (std::int64_t{g[p]} + std::int64_t{p} * p);
      den = 2 * std::int64_t{q - p};
      // Pop p if the new intersection is at or left of p's own (num/den <= zn/zd).
      if (k > 0 && num * zd[k] <= zn[k] * den) {
        --k;
        continue;
      }
      break;
    }
    ++k;
    v[k] = q;
    zn[k] = num;  // unused for k == 0 (its left end is −∞)
    zd[k] = den;
  }
  if (k < 0) {
    std::fill(o, o + w, kInf);
    return;
  }
  int j = 0;
  for (std::int32_t x = 0; x < w; ++x) {
    // Advance while the next parabola's left end lies left of x.
    while (j < k && zn[j + 1] < std::int64_t{x} * zd[j + 1]) ++j;
    const std::int64_t dx = x - v[j];
    o[x] = static_cast<float>(dx * dx + g[v[j]]);
  }
}

void DistanceTransform::squared(std::span<const std::uint8_t> mask, int width, int height,
                                RasterRect rect, std::span<float> out) {
  check(mask.size(), out.size(), width, height, rect);
  if (rect.empty()) return;
  column_pass(mask, width, rect);
  const int w = rect.x1 - rect.x0;
  for (int y = 0; y < rect.y1 - rect.y0; ++y) {
    row_pass(y, w,
             out.data() + static_cast<std::size_t>(rect.y0 + y) * static_cast<std::size_t>(width) +
                 static_cast<std::size_t>(rect.x0));
  }
}

void DistanceTransform::squared(std::span<const std::uint8_t> mask, int width, int height,
                                RasterRect rect, std::span<const std::uint8_t> rows,
                                std::span<float> out) {
  check(mask.size(), out.size(), width, height, rect);
  if (rect.empty()) {
    if (!rows.empty()) throw std::invalid_argument("distance transform: one row flag per row");
    return;
  }
  if (rows.size() != static_cast<std::size_t>(rect.y1 - rect.y0)) {
    throw std::invalid_argument("distance transform: one row flag per row");
  }
  column_pass(mask, width, rect);
  const int w = rect.x1 - rect.x0;
  for (int y = 0; y < rect.y1 - rect.y0; ++y) {
    if (rows[static_cast<std::size_t>(y)] == 0) continue;
    row_pass(y, w,
             out.data() + static_cast<std::size_t>(rect.y0 + y) * static_cast<std::size_t>(width) +
                 static_cast<std::size_t>(rect.x0));
  }
}

void DistanceTransform::squared(std::span<const std::uint8_t> mask, int width, int height,
                                std::span<float> out) {
  squared(mask, width, height, RasterRect{0, 0, width, height}, out);
}

void DistanceTransform::squared(std::span<const std::uint8_t> mask, int width, int height,
                                std::vector<float>& out) {
  if (width < 0 || height < 0) {
    throw std::invalid_argument("distance transform: negative raster size");
  }
  out.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
  squared(mask, width, height, RasterRect{0, 0, width, height}, std::span<float>(out));
}

}  // namespace dsc::eval
