#include "dsc/eval/baddeley.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>

namespace dsc::eval {

namespace {

// Set pixels of a row and their first and last column (when count > 0).
struct RowScan {
  std::size_t count = 0;
  int first = 0, last = -1;
};

RowScan scan_row(const std::uint8_t* row, int width) {
  RowScan r;
  std::uint8_t any = 0;
  for (int x = 0; x < width; ++x) any |= row[x];  // vectorizes
  if (any == 0) return r;
  int first = 0;
  while (row[first] == 0) ++first;
  int last = width - 1;
  while (row[last] == 0) --last;
  std::size_t count = 0;
  for (int x = first; x <= last; ++x) count += row[x] != 0 ? 1 : 0;
  r.count = count;
  r.first = first;
  r.last = last;
  return r;
}

// Bounding box and count of the set pixels of an image.
struct ImageScan {
  RasterRect box;  // empty when count == 0
  std::size_t count = 0;
};

ImageScan scan_image(std::span<const std::uint8_t> img, int width, int height) {
  ImageScan s;
  int x0 = width, x1 = 0, y0 = height, y1 = 0;
  for (int y = 0; y < height; ++y) {
    const RowScan r = scan_row(img.data() + static_cast<std::size_t>(y) * width, width);
    if (r.count == 0) continue;
    s.count += r.count;
    x0 = std::min(x0, r.first);
    x1 = std::max(x1, r.last + 1);
    if (y0 == height) y0 = y;
    y1 = y + 1;
  }
  if (s.count > 0) s.box = RasterRect{x0, y0, x1, y1};
  return s;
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
  const ImageScan s = scan_image(a, width, height);
  a_box_ = s.box;
  a_count_ = s.count;
  if (a_count_ > 0) {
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

double Baddeley::delta2(std::span<const std::uint8_t> b) {
  const std::size_t cells = static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_);
  if (b.size() != cells) throw std::invalid_argument("Baddeley: B needs width·height entries");
  const ImageScan sb = scan_image(b, width_, height_);

  if (x_ == BaddeleyX::kUnion) {
    if (sb.count == 0 && a_count_ == 0) return 0.0;
    // One empty: X is the other's pixels, each term (0 − c)², Δ² = c.
    if (sb.count == 0 || a_count_ == 0) return c_;
  } else {
    if (sb.count == 0) {
      return cells == 0 ? 0.0 : std::sqrt(all_b_empty_sum_ / static_cast<double>(cells));
    }
  }
  if (sb.count == a_count_ && sb.box.x0 == a_box_.x0 && sb.box.x1 == a_box_.x1 &&
      sb.box.y0 == a_box_.y0 && sb.box.y1 == a_box_.y1 &&
      same_set(a_.data(), b.data(), width_, a_box_)) {
    return 0.0;
  }

  const std::size_t stride = static_cast<std::size_t>(width_);
  double sum = 0.0;
  if (x_ == BaddeleyX::kUnion) {
    RasterRect u = sb.box;
    if (a_count_ > 0) {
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
