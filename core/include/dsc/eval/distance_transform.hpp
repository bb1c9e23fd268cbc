// Exact Euclidean distance transform in linear time (Felzenszwalb &
// Huttenlocher, "Distance transforms of sampled functions", Theory of
// Computing 8, 2012): for every pixel of a width × height raster, the squared
// Euclidean distance (in pixels²) to the nearest set pixel. Used by
// Baddeley's Δ² (baddeley.hpp).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace dsc::eval {

// Rasters are row-major, index y·width + x (the grid's cell index).
struct RasterRect {
  int x0 = 0, y0 = 0;  // first column and row
  int x1 = 0, y1 = 0;  // one past the last column and row
  [[nodiscard]] bool empty() const noexcept { return x1 <= x0 || y1 <= y0; }
};

// Reusable scratch for the transform: after the first call for a given size
// it allocates nothing.
//
// Method: a column pass (two sweeps over the rows: the vertical distance to
// the nearest set pixel of the column) and, per row, the lower envelope of
// the parabolas (x − q)² + g(q) (Felzenszwalb & Huttenlocher 2012, §2.1). All
// arithmetic is in integers (the envelope's intersections are compared as
// fractions), so the result is exact; it is stored as float, exact for
// squared distances below 2^24 (rasters up to 2896 pixels on the diagonal).
// Time O(area of the rectangle).
class DistanceTransform {
 public:
  // out[y·width + x] = min over set pixels q of |(x, y) − q|², computed over
  // the sub-rectangle `rect` of the raster only (pixels outside it are
  // neither read nor written; set pixels outside it are ignored), exactly.
  // Pixels with no set pixel in `rect` get +infinity. A pixel is set when
  // mask[i] != 0. `mask` and `out` have width·height entries, width, height
  // >= 0 and `rect` lies inside the raster (std::invalid_argument otherwise);
  // an empty `rect` writes nothing.
  void squared(std::span<const std::uint8_t> mask, int width, int height, RasterRect rect,
               std::span<float> out);

  // The same, but writes only the rows y of `rect` with rows[y − rect.y0] != 0
  // (rows.size() == rect height, std::invalid_argument otherwise); the other
  // rows of `out` are not written. Their values are exact all the same (the
  // column pass covers the whole rectangle); the per-row envelope, most of
  // the cost, runs for the selected rows only.
  void squared(std::span<const std::uint8_t> mask, int width, int height, RasterRect rect,
               std::span<const std::uint8_t> rows, std::span<float> out);

  // The same over the whole raster.
  void squared(std::span<const std::uint8_t> mask, int width, int height, std::span<float> out);

  // The same into a vector, resized to width·height (its storage reused).
  void squared(std::span<const std::uint8_t> mask, int width, int height, std::vector<float>& out);

 private:
  void column_pass(std::span<const std::uint8_t> mask, int width, RasterRect rect);
  void row_pass(int y, int w, float* out_row);

  std::vector<std::int32_t> g_;        // squared column distances of the rectangle, or kNone
  std::vector<std::int32_t> down_;     // one row: rows down to the nearest set pixel below
  std::vector<std::int32_t> v_;        // envelope: columns of its parabolas
  std::vector<std::int64_t> zn_, zd_;  // envelope: left intersections as fractions zn/zd
};

}  // namespace dsc::eval
