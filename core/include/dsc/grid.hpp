// Grid geometry in the ROS map_server convention.
//
// A grid of width × height square cells of side `resolution` metres. `origin`
// is the world position (metres) of the corner of cell (0, 0) that has the
// smallest x and y; x grows with the column, y with the row (row 0 is the
// bottom row, as in a ROS OccupancyGrid; PGM files store the top row first and
// the map I/O flips). Cells are addressed by a linear index y·width + x.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>

namespace dsc {

struct CellCoord {
  int x = 0;
  int y = 0;
  friend bool operator==(const CellCoord&, const CellCoord&) = default;
};

struct Point2 {
  double x = 0.0;
  double y = 0.0;
  // Declared here, before GridGeometry's defaulted == uses it (clang needs it
  // visible there).
  friend bool operator==(const Point2&, const Point2&) = default;
};

// A planar pose: position in metres, heading in radians (counter-clockwise
// from the world x axis; not necessarily wrapped).
struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;
};

// The pose `local` (given in the frame of `frame`) expressed in the world,
// with c = cos(frame.theta) and s = sin(frame.theta) computed by the caller
// (once for the many beams of a scan); the same bits as compose() below.
[[nodiscard]] inline Pose2 compose(const Pose2& frame, double c, double s,
                                   const Pose2& local) noexcept {
  return Pose2{frame.x + c * local.x - s * local.y, frame.y + s * local.x + c * local.y,
               frame.theta + local.theta};
}

// The pose `local` (given in the frame of `frame`) expressed in the world.
[[nodiscard]] inline Pose2 compose(const Pose2& frame, const Pose2& local) noexcept {
  return compose(frame, std::cos(frame.theta), std::sin(frame.theta), local);
}

class GridGeometry {
 public:
  GridGeometry() = default;
  GridGeometry(int width, int height, double resolution, Point2 origin);

  // A square grid of side ≥ size_m (rounded up to whole cells) whose centre is
  // `centre`: the paper's 28 m, 0.1016 m grid is 276 × 276 cells.
  static GridGeometry centered(double size_m, double resolution, Point2 centre);

  [[nodiscard]] int width() const noexcept { return width_; }
  [[nodiscard]] int height() const noexcept { return height_; }
  [[nodiscard]] double resolution() const noexcept { return resolution_; }
  [[nodiscard]] Point2 origin() const noexcept { return origin_; }
  [[nodiscard]] std::size_t cell_count() const noexcept {
    return static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_);
  }

  [[nodiscard]] bool contains(CellCoord c) const noexcept {
    return c.x >= 0 && c.y >= 0 && c.x < width_ && c.y < height_;
  }
  [[nodiscard]] std::uint32_t index(CellCoord c) const noexcept {
    return static_cast<std::uint32_t>(c.y) * static_cast<std::uint32_t>(width_) +
           static_cast<std::uint32_t>(c.x);
  }
  [[nodiscard]] CellCoord coord(std::uint32_t index) const noexcept {
    const auto w = static_cast<std::uint32_t>(width_);
    return CellCoord{static_cast<int>(index % w), static_cast<int>(index / w)};
  }

  // The cell that contains world point p (cells are half-open [lo, hi)), which
  // may lie outside the grid: check with contains(). A coordinate whose cell
  // number does not fit an int (|x| beyond ~2·10^9 cells) or is NaN gives
  // INT_MIN, which is outside every grid (converting it would be undefined).
  [[nodiscard]] CellCoord cell_of(Point2 p) const noexcept {
    return CellCoord{to_cell(std::floor((p.x - origin_.x) / resolution_)),
                     to_cell(std::floor((p.y - origin_.y) / resolution_))};
  }
  // The cell containing p, or nothing if p is outside the grid.
  [[nodiscard]] std::optional<std::uint32_t> index_of(Point2 p) const noexcept {
    const CellCoord c = cell_of(p);
    if (!contains(c)) return std::nullopt;
    return index(c);
  }
  // World position of the centre of cell c.
  [[nodiscard]] Point2 center(CellCoord c) const noexcept {
    return Point2{origin_.x + (c.x + 0.5) * resolution_, origin_.y + (c.y + 0.5) * resolution_};
  }

  friend bool operator==(const GridGeometry&, const GridGeometry&) = default;

 private:
  static int to_cell(double f) noexcept {
    constexpr double kLo = static_cast<double>(std::numeric_limits<int>::min());
    constexpr double kHi = static_cast<double>(std::numeric_limits<int>::max());
    return f >= kLo && f <= kHi ? static_cast<int>(f) : std::numeric_limits<int>::min();
  }

  int width_ = 0;
  int height_ = 0;
  double resolution_ = 1.0;
  Point2 origin_{};
};

}  // namespace dsc
