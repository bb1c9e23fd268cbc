#include "dsc/eval/baddeley.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <limits>
#include <stdexcept>

namespace dsc::eval {

namespace {

// Index of the first byte != 0 of p[0, n), or n: 64 bytes per test.
std::size_t first_set(const std::uint8_t* p, std::size_t n) {
  std::size_t i = 0;
  for (; i + 64 <= n; i += 64) {
    std::uint64_t w[8];
    std::memcpy(w, p + i, sizeof w);
    if ((w[0] | w[1] | w[2] | w[3] | w[4] | w[5] | w[6] | w[7]) != 0) break;
  }
  for (; i < n; ++i) {
    if (p[i] != 0) return i;
  }
  return n;
}

// Index of the last byte != 0 of p[0, n), or n if none.
std::size_t last_set(const std::uint8_t* p, std::size_t n) {
  std::size_t e = n;  // p[e, n) is all 0
  for (; e >= 64; e -= 64) {
    std::uint64_t w[8];
    std::memcpy(w, p + e - 64, sizeof w);
    if ((w[0] | w[1] | w[2] | w[3] | w[4] | w[5] | w[6] | w[7]) != 0) break;
  }
  while (e > 0) {
    if (p[--e] != 0) return e;
  }
  return n;
}

// Bounding box of the set pixels of an image (empty if none): the first and
// last set byte give the rows, the rows between them the columns.
// Only the bytes [begin, end) are read: the caller knows every set byte lies
// there.
RasterRect bounding_box(std::span<const std::uint8_t> img, int width, std::size_t begin,
                        std::size_t end) {
  end = std::min(end, img.size());
  if (end <= begin) return RasterRect{};
  const std::size_t n = end - begin;
  const std::size_t found = first_set(img.data() + begin, n);
  if (found == n) return RasterRect{};
  const std::size_t first = begin + found;
  const std::size_t last = begin + last_set(img.data() + begin, n);
  const auto w = static_cast<std::size_t>(width);
  const int y0 = static_cast<int>(first / w), y1 = static_cast<int>(last / w) + 1;
  std::size_t x0 = w, x1 = 0;
  for (int y = y0; y < y1; ++y) {
    const std::uint8_t* row = img.data() + static_cast<std::size_t>(y) * w;
    const std::size_t f = first_set(row, w);
    if (f == w) continue;
    x0 = std::min(x0, f);
    x1 = std::max(x1, last_set(row, w) + 1);
  }
  return RasterRect{static_cast<int>(x0), y0, static_cast<int>(x1), y1};
}

bool same_box(RasterRect a, RasterRect b) {
  return a.x0 == b.x0 && a.y0 == b.y0 && a.x1 == b.x1 && a.y1 == b.y1;
}

// min(d, c) for a squared distance d² (exact integer, or +∞).
inline double cut(float d2, double c) { return std::min(std::sqrt(static_cast<double>(d2)), c); }

// The images are equal as sets inside `box` (outside it both are empty).
bool same_set(const std::uint8_t* a, const std::uint8_t* b, int width, RasterRect box) {
  for (int y = box.y0; y < box.y1; ++y) {
    const std::size_t row = static_cast<std::size_t>(y) * static_cast<std::size_t>(width);
    for (int x = box.x0; x < box.x1; ++x) {
      const std::size_t i = row + static_cast<std::size_t>(x);
      if ((a[i] != 0) != (b[i] != 0)) return false;
    }
  }
  return true;
}

}  // namespace

void Baddeley::set_reference(std::span<const std::uint8_t> a, int width, int height, double c,
                             BaddeleyX x) {
  if (width < 0 || height < 0) throw std::invalid_argument("Baddeley: negative raster size");
  if (!(c > 0.0) || !std::isfinite(c)) {
    throw std::invalid_argument("Baddeley: the cut-off c must be positive and finite");
  }
  const std::size_t cells = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  if (a.size() != cells) throw std::invalid_argument("Baddeley: A needs width·height entries");
  width_ = width;
  height_ = height;
  c_ = c;
  x_ = x;
  a_.assign(a.begin(), a.end());
  da_.resize(cells);
  db_.resize(cells);
  a_box_ = bounding_box(a, width, 0, a.size());
  if (!a_box_.empty()) {
    dt_.squared(a, width, height, std::span<float>(da_));
  } else {
    std::fill(da_.begin(), da_.end(), std::numeric_limits<float>::infinity());
  }
  all_b_empty_sum_ = 0.0;
  if (x_ == BaddeleyX::kAll) {
    for (std::size_t i = 0; i < cells; ++i) {
      const double t = cut(da_[i], c_) - c_;
      all_b_empty_sum_ += t * t;
    }
  }
}

double Baddeley::delta2(std::span<const std::uint8_t> b) { return delta2(b, 0, b.size()); }

double Baddeley::delta2(std::span<const std::uint8_t> b, std::size_t set_begin,
                        std::size_t set_end) {
  const std::size_t cells = static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_);
  if (b.size() != cells) throw std::invalid_argument("Baddeley: B needs width·height entries");
  const RasterRect b_box = bounding_box(b, width_, set_begin, set_end);
  const bool a_empty = a_box_.empty(), b_empty = b_box.empty();

  if (x_ == BaddeleyX::kUnion) {
    if (b_empty && a_empty) return 0.0;
    // One empty: X is the other's pixels, each term (0 − c)², Δ² = c.
    if (b_empty || a_empty) return c_;
  } else {
    if (b_empty) {
      return cells == 0 ? 0.0 : std::sqrt(all_b_empty_sum_ / static_cast<double>(cells));
    }
  }
  if (same_box(b_box, a_box_) && same_set(a_.data(), b.data(), width_, a_box_)) return 0.0;

  const std::size_t stride = static_cast<std::size_t>(width_);
  double sum = 0.0;
  if (x_ == BaddeleyX::kUnion) {
    RasterRect u = b_box;
    if (!a_empty) {
      u = RasterRect{std::min(u.x0, a_box_.x0), std::min(u.y0, a_box_.y0),
                     std::max(u.x1, a_box_.x1), std::max(u.y1, a_box_.y1)};
    }
    // d(x, B) is needed for x ∈ A \ B only (it is 0 on B): flag their rows.
    const auto box_w = static_cast<std::size_t>(u.x1 - u.x0);
    rows_.resize(static_cast<std::size_t>(u.y1 - u.y0));
    bool any_row = false;
    for (int y = u.y0; y < u.y1; ++y) {
      const std::size_t row = static_cast<std::size_t>(y) * stride + static_cast<std::size_t>(u.x0);
      const std::uint8_t* ar = a_.data() + row;
      const std::uint8_t* br = b.data() + row;
      std::uint8_t flag = 0;
      for (std::size_t x = 0; x < box_w; ++x) {
        flag |= static_cast<std::uint8_t>((ar[x] != 0) & (br[x] == 0));  // vectorizes
      }
      rows_[static_cast<std::size_t>(y - u.y0)] = flag;
      any_row = any_row || flag != 0;
    }
    if (any_row) {
      dt_.squared(b, width_, height_, u, std::span<const std::uint8_t>(rows_),
                  std::span<float>(db_));
    }
    std::size_t n = 0;
    for (int y = u.y0; y < u.y1; ++y) {
      const std::size_t row = static_cast<std::size_t>(y) * stride;
      for (int x = u.x0; x < u.x1; ++x) {
        const std::size_t i = row + static_cast<std::size_t>(x);
        const bool in_b = b[i] != 0;
        if (a_[i] == 0 && !in_b) continue;
        ++n;
        // min(d(x, B), c) is 0 on B (db_ is not written in rows without A \ B).
        const double t = cut(da_[i], c_) - (in_b ? 0.0 : cut(db_[i], c_));
        sum += t * t;
      }
    }
    return std::sqrt(sum / static_cast<double>(n));
  }

  dt_.squared(b, width_, height_, std::span<float>(db_));
  const double c2 = c_ * c_;
  for (std::size_t i = 0; i < cells; ++i) {
    const float da = da_[i], db = db_[i];
    // Equal distances, or both at least c: the term is exactly 0.
    if (da == db || (static_cast<double>(da) >= c2 && static_cast<double>(db) >= c2)) continue;
    const double t = cut(da, c_) - cut(db, c_);
    sum += t * t;
  }
  return std::sqrt(sum / static_cast<double>(cells));
}

double baddeley_delta2(std::span<const std::uint8_t> a, std::span<const std::uint8_t> b, int width,
                       int height, double c, BaddeleyX x) {
  Baddeley m;
  m.set_reference(a, width, height, c, x);
  return m.delta2(b);
}

}  // namespace dsc::eval
