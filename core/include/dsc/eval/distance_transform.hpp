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

// Reusable scratch for squared_distance_transform(): after the first call
// for a given size it allocates nothing.
class DistanceTransform {
 public:
  // out[y·width + x] = min over set pixels q of |(x, y) − q|², computed over
  // the sub-rectangle `rect` of the raster only (pixels outside it are
  // neither read nor written; set pixels outside it are ignored), exactly.
  // Pixels with no set pixel in `rect` get +infinity. `mask` and `out` have
  // width·height entries (std::invalid_argument otherwise).
  void squared(std::span<const std::uint8_t> mask, int width, int height, RasterRect rect,
               std::span<float> out);

  // The same over the whole raster.
  void squared(std::span<const std::uint8_t> mask, int width, int height, std::span<float> out);

 private:
  std::vector<float> f_, d_, z_;
  std::vector<int> v_;
  std::vector<float> column_;
};

}  // namespace dsc::eval
