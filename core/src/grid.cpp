#include "dsc/grid.hpp"

#include <cmath>

#include "dsc/error.hpp"

namespace dsc {

GridGeometry::GridGeometry(int width, int height, double resolution, Point2 origin)
    : width_(width), height_(height), resolution_(resolution), origin_(origin) {
  if (width <= 0 || height <= 0) throw Error("grid size must be positive");
  if (!(resolution > 0.0) || !std::isfinite(resolution)) {
    throw Error("grid resolution must be a positive number of metres");
  }
  if (static_cast<double>(width) * static_cast<double>(height) > 4.0e9) {
    throw Error("grid has too many cells (more than 2^32)");
  }
}

GridGeometry GridGeometry::centered(double size_m, double resolution, Point2 centre) {
  if (!(size_m > 0.0) || !(resolution > 0.0)) {
    throw Error("grid size and resolution must be positive");
  }
  // Round up to whole cells, tolerating size_m being an exact multiple that
  // floating point puts a hair above it.
  const double cells = std::ceil(size_m / resolution - 1e-9);
  if (!(cells <= 65536.0)) {
    throw Error("grid of " + std::to_string(size_m) + " m at " + std::to_string(resolution) +
                " m per cell has more than 65536 cells per side");
  }
  const int n = static_cast<int>(cells);
  const double half = 0.5 * n * resolution;
  return GridGeometry(n, n, resolution, Point2{centre.x - half, centre.y - half});
}

}  // namespace dsc
