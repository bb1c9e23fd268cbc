// Exact rasterization helpers shared by the sensor models (docs/design.md §3).
//
// Two primitives, both exact in the sense that they visit precisely the cells
// of a mathematical set (up to double rounding of coordinates), each at most
// once, with no per-cell allocation and no virtual call:
//
//  * for_each_cone_cell — the cells whose CENTRE lies in a circular sector
//    (apex a, axis angle φ, half-angle β, radius ρ): |c − a| ≤ ρ and the angle
//    between c − a and the axis is ≤ β. Candidates are the cells of the
//    sector's bounding box, narrowed per row by a padded analytic interval
//    (disk ∩ wedge); every candidate centre is then tested with the exact
//    predicate, so the result equals a brute-force test of every cell.
//
//  * walk_segment — Amanatides & Woo (1987) traversal: the cells whose
//    half-open square [x0, x1) × [y0, y1) the segment a + t·u, t ∈ [0, T],
//    crosses over a positive length, in order along the segment, with the
//    parameter interval [t_in, t_out] spent in each. Exact ties (the segment
//    passes through a cell corner) step diagonally, so a cell touched only at
//    a corner is not visited.
//
// Both clip to the grid: cells outside it are never reported. The masses a
// model gives those cells are the model's own (e.g. Murphy's sonar masses in
// sensors/sonar_cone/murphy_model.hpp).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>

#include "dsc/grid.hpp"

namespace dsc::raster {

// atan(x) for x ≥ 0 to within 2.3e-16 (the Cephes rational approximation with
// its two range reductions). About 3× faster than std::atan2 and used for
// every cell of a sonar cone.
[[nodiscard]] inline double atan_nonneg(double x) noexcept {
  constexpr double p0 = -8.750608600031904122785e-1;
  constexpr double p1 = -1.615753718733365076637e1;
  constexpr double p2 = -7.500855792314704667340e1;
  constexpr double p3 = -1.228866684490136173410e2;
  constexpr double p4 = -6.485021904942025371773e1;
  constexpr double q0 = 2.485846490142306297962e1;
  constexpr double q1 = 1.650270098316988542046e2;
  constexpr double q2 = 4.328810604912902668951e2;
  constexpr double q3 = 4.853903996359136964868e2;
  constexpr double q4 = 1.945506571482613964425e2;
  double y = 0.0;
  if (x > 2.41421356237309504880) {  // tan(3π/8)
    y = std::numbers::pi / 2.0;
    x = -1.0 / x;
  } else if (x > 0.66) {
    y = std::numbers::pi / 4.0;
    x = (x - 1.0) / (x + 1.0);
  }
  const double z = x * x;
  const double p = (((p0 * z + p1) * z + p2) * z + p3) * z + p4;
  const double q = ((((z + q0) * z + q1) * z + q2) * z + q3) * z + q4;
  return y + (x * z * p / q + x);
}

// The unsigned angle in [0, π] of a vector whose component along a unit axis
// is `along` and whose distance from the axis is `off` ≥ 0: atan2(off, along).
[[nodiscard]] inline double off_axis_angle(double off, double along) noexcept {
  if (along > 0.0) return atan_nonneg(off / along);
  if (along < 0.0) return std::numbers::pi - atan_nonneg(off / -along);
  return off > 0.0 ? std::numbers::pi / 2.0 : 0.0;  // the apex itself counts as on-axis
}

// A circular sector: apex, axis direction (radians, any value), half-angle β
// in [0, π] and radius ρ ≥ 0 (metres).
struct Sector {
  Point2 apex;
  double axis = 0.0;
  double half_angle = 0.0;
  double radius = 0.0;
};

// The exact membership predicate of a sector, shared by for_each_cone_cell
// and by callers that must decide membership of single cells identically.
struct SectorTest {
  explicit SectorTest(const Sector& s)
      : ax(s.apex.x),
        ay(s.apex.y),
        ux(std::cos(s.axis)),
        uy(std::sin(s.axis)),
        beta(s.half_angle),
        rho2(s.radius * s.radius) {}

  // For the offset (dx, dy) = c − apex: true iff inside; then r and alpha.
  [[nodiscard]] bool test(double dx, double dy, double& r, double& alpha) const noexcept {
    const double r2 = dx * dx + dy * dy;
    if (r2 > rho2) return false;
    const double along = dx * ux + dy * uy;
    const double off = std::fabs(ux * dy - uy * dx);
    alpha = off_axis_angle(off, along);
    if (alpha > beta) return false;
    r = std::sqrt(r2);
    return true;
  }
  // The same for the centre of cell (col, row) of g.
  [[nodiscard]] bool test_cell(const GridGeometry& g, long col, long row, double& r,
                               double& alpha) const noexcept {
    const double res = g.resolution();
    const double dx = g.origin().x + (static_cast<double>(col) + 0.5) * res - ax;
    const double dy = g.origin().y + (static_cast<double>(row) + 0.5) * res - ay;
    return test(dx, dy, r, alpha);
  }

  double ax, ay, ux, uy, beta, rho2;
};

// The axis-aligned bounding box of a sector, in world coordinates (metres).
struct SectorBox {
  double xmin, xmax, ymin, ymax;
};

// The bounding box of sector s (s.half_angle ≥ 0, finite apex and radius):
// the apex, both edge end points, and the extreme points of the arc in ±x,
// ±y that lie within the sector; the disk's box when β ≥ π/2.
[[nodiscard]] inline SectorBox sector_box(const Sector& s, const SectorTest& test) {
  const double rho = s.radius;
  const double beta = s.half_angle;
  const double ax = s.apex.x;
  const double ay = s.apex.y;
  SectorBox b{ax, ax, ay, ay};
  const auto extend = [&](double px, double py) {
    b.xmin = std::min(b.xmin, px);
    b.xmax = std::max(b.xmax, px);
    b.ymin = std::min(b.ymin, py);
    b.ymax = std::max(b.ymax, py);
  };
  if (beta >= std::numbers::pi / 2.0) {
    extend(ax - rho, ay - rho);
    extend(ax + rho, ay + rho);
    return b;
  }
  extend(ax + rho * std::cos(s.axis - beta), ay + rho * std::sin(s.axis - beta));
  extend(ax + rho * std::cos(s.axis + beta), ay + rho * std::sin(s.axis + beta));
  // Arc extremes: direction (dx, dy) of unit length is inside iff its angle
  // to the axis is ≤ β, i.e. its dot product with the axis is ≥ cos β.
  const double cb = std::cos(beta);
  if (test.ux >= cb) extend(ax + rho, ay);
  if (-test.ux >= cb) extend(ax - rho, ay);
  if (test.uy >= cb) extend(ax, ay + rho);
  if (-test.uy >= cb) extend(ax, ay - rho);
  return b;
}

// Calls f(index, r, alpha) for every grid cell whose centre c satisfies
// r = |c − apex| ≤ radius and alpha = angle(c − apex, axis) ≤ half_angle, in
// row-major order (rows bottom to top, columns left to right). alpha is in
// [0, π]; a centre exactly at the apex has alpha = 0.
template <class F>
void for_each_cone_cell(const GridGeometry& g, const Sector& s, F&& f) {
  const double rho = s.radius;
  const double beta = s.half_angle;
  if (!(rho >= 0.0) || !(beta >= 0.0) || !std::isfinite(rho)) return;
  if (!std::isfinite(s.apex.x) || !std::isfinite(s.apex.y) || !std::isfinite(s.axis)) return;
  const double res = g.resolution();
  const Point2 o = g.origin();
  const SectorTest test(s);
  const double ax = s.apex.x;
  const double ay = s.apex.y;
  const double rho2 = test.rho2;
  const auto [xmin, xmax, ymin, ymax] = sector_box(s, test);
  // Cells whose centres can lie in [min, max], padded by one cell so that
  // rounding never loses a candidate (the exact test below filters).
  const auto lo_index = [res](double v, double origin) {
    return static_cast<long>(std::ceil((v - origin) / res - 0.5)) - 1;
  };
  const auto hi_index = [res](double v, double origin) {
    return static_cast<long>(std::floor((v - origin) / res - 0.5)) + 1;
  };
  const long col_lo = std::max(0L, lo_index(xmin, o.x));
  const long col_hi = std::min(static_cast<long>(g.width()) - 1, hi_index(xmax, o.x));
  const long row_lo = std::max(0L, lo_index(ymin, o.y));
  const long row_hi = std::min(static_cast<long>(g.height()) - 1, hi_index(ymax, o.y));
  if (col_lo > col_hi || row_lo > row_hi) return;

  // Inward normals of the two edges of a convex wedge (β < π/2):
  // n1·d ≥ 0 and n2·d ≥ 0 for every d inside.
  const bool convex = beta < std::numbers::pi / 2.0;
  const double n1x = -std::sin(s.axis - beta), n1y = std::cos(s.axis - beta);
  const double n2x = std::sin(s.axis + beta), n2y = -std::cos(s.axis + beta);
  const auto width = static_cast<std::uint32_t>(g.width());

  for (long row = row_lo; row <= row_hi; ++row) {
    const double cy = o.y + (static_cast<double>(row) + 0.5) * res;
    const double dy = cy - ay;
    const double dy2 = dy * dy;
    if (dy2 > rho2) continue;
    // Padded candidate interval of dx on this row.
    const double h = std::sqrt(rho2 - dy2);
    double dx_lo = -h;
    double dx_hi = h;
    if (convex) {
      // n·(dx, dy) ≥ 0  ⇔  n.x·dx ≥ −n.y·dy.
      const auto clip = [&](double nx, double ny) {
        const double rhs = -ny * dy;
        if (nx > 1e-12) {
          dx_lo = std::max(dx_lo, rhs / nx);
        } else if (nx < -1e-12) {
          dx_hi = std::min(dx_hi, rhs / nx);
        }
      };
      clip(n1x, n1y);
      clip(n2x, n2y);
    }
    if (dx_lo > dx_hi + res) continue;
    const long c0 = std::max(col_lo, lo_index(ax + dx_lo, o.x));
    const long c1 = std::min(col_hi, hi_index(ax + dx_hi, o.x));
    const std::uint32_t row_base = static_cast<std::uint32_t>(row) * width;
    for (long col = c0; col <= c1; ++col) {
      double r = 0.0;
      double alpha = 0.0;
      if (test.test_cell(g, col, row, r, alpha)) {
        f(row_base + static_cast<std::uint32_t>(col), r, alpha);
      }
    }
  }
}

// An upper bound on the cells for_each_cone_cell can visit for radius ρ:
// the cells whose centres lie in the bounding square of the disk.
[[nodiscard]] inline std::size_t cone_cell_bound(const GridGeometry& g, double radius) {
  const double n = std::ceil(2.0 * radius / g.resolution()) + 3.0;
  const double cap = static_cast<double>(g.cell_count());
  return static_cast<std::size_t>(std::min(n * n, cap));
}

// One slab of the grid rectangle for the line p0 + t·(ux, uy): the
// parameter interval [ta, tb] of the line between the slab's two lines, or,
// for a component of 0 (parallel), whether the line lies outside the slab.
// clip() narrows [t0, t1] to it (t1 = −1 when parallel and outside).
struct GridSlab {
  bool parallel = false;
  bool outside = false;
  double ta = 0.0;
  double tb = 0.0;
  GridSlab() = default;
  GridSlab(double p, double u, double lo, double hi) noexcept {
    if (u == 0.0) {
      parallel = true;
      outside = p < lo || p >= hi;
      return;
    }
    ta = (lo - p) / u;
    tb = (hi - p) / u;
    if (ta > tb) std::swap(ta, tb);
  }
  void clip(double& t0, double& t1) const noexcept {
    if (parallel) {
      if (outside) t1 = -1.0;
      return;
    }
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
};

// Clips the parameter interval [t0, t1] of the segment p0 + t·(ux, uy) to
// the grid rectangle [x0, x1) × [y0, y1) by the slab method (a component of
// 0 is parallel: inside or outside the whole slab). Returns whether a part of
// positive length remains.
[[nodiscard]] inline bool clip_to_grid(const GridGeometry& g, Point2 p0, double ux, double uy,
                                       double& t0, double& t1) noexcept {
  const double res = g.resolution();
  const Point2 o = g.origin();
  GridSlab(p0.x, ux, o.x, o.x + g.width() * res).clip(t0, t1);
  GridSlab(p0.y, uy, o.y, o.y + g.height() * res).clip(t0, t1);
  return t1 > t0;
}

// The cell column (row) of coordinate v on an axis starting at `origin` with
// cells of `res` metres and `count` cells, clamped into [0, count − 1].
[[nodiscard]] inline long clamped_cell(double v, double origin, double res, int count) noexcept {
  const long c = static_cast<long>(std::floor((v - origin) / res));
  return std::clamp(c, 0L, static_cast<long>(count) - 1);
}

// Calls f(index, t_in, t_out) for every grid cell that the segment
// p0 + t·(ux, uy), t ∈ [0, t_end], crosses over a positive length, in order
// of increasing t. (ux, uy) must be a unit vector, so t is a distance in
// metres from p0. The segment is first clipped to the grid rectangle.
template <class F>
void walk_segment(const GridGeometry& g, Point2 p0, double ux, double uy, double t_end, F&& f) {
  if (!(t_end > 0.0) || !std::isfinite(t_end)) return;
  if (!std::isfinite(p0.x) || !std::isfinite(p0.y) || !std::isfinite(ux) || !std::isfinite(uy)) {
    return;
  }
  const double res = g.resolution();
  const Point2 o = g.origin();
  double t0 = 0.0;
  double t1 = t_end;
  if (!clip_to_grid(g, p0, ux, uy, t0, t1)) return;

  // Start cell: the one containing the (clipped) start point. If that point
  // lies exactly on a cell line and the segment moves towards smaller
  // indices, the first cell gets a zero-length interval and is skipped.
  long cx = clamped_cell(p0.x + t0 * ux, o.x, res, g.width());
  long cy = clamped_cell(p0.y + t0 * uy, o.y, res, g.height());

  const long step_x = ux > 0.0 ? 1 : (ux < 0.0 ? -1 : 0);
  const long step_y = uy > 0.0 ? 1 : (uy < 0.0 ? -1 : 0);
  constexpr double inf = std::numeric_limits<double>::infinity();
  const double inv_ux = step_x != 0 ? 1.0 / ux : 0.0;
  const double inv_uy = step_y != 0 ? 1.0 / uy : 0.0;
  // t at which the segment crosses the next vertical / horizontal cell line,
  // recomputed from the line's index at each step (no accumulated rounding):
  //   t_max_x = (o.x + line_x·res − p0.x) / ux,
  // line_x = cx + 1 when stepping right, cx when stepping left. line_x is kept
  // as a double; it is an integer far below 2^53, so stepping it by ±1 is
  // exact and t_max_x is bit for bit (o.x + double(line)·res − p0.x)·(1/ux).
  // An axis the segment does not move along has t_max = ∞ and is never
  // stepped: stepping x needs t_max_x ≤ t_max_y, i.e. t_max_x finite, since
  // the loop ends before stepping once min(t_max_x, t_max_y) ≥ t1 (finite).
  double line_x = static_cast<double>(cx + (step_x > 0 ? 1 : 0));
  double line_y = static_cast<double>(cy + (step_y > 0 ? 1 : 0));
  const auto crossing_x = [&] { return (o.x + line_x * res - p0.x) * inv_ux; };
  const auto crossing_y = [&] { return (o.y + line_y * res - p0.y) * inv_uy; };
  double t_max_x = step_x != 0 ? crossing_x() : inf;
  double t_max_y = step_y != 0 ? crossing_y() : inf;
  const auto step_line_x = static_cast<double>(step_x);
  const auto step_line_y = static_cast<double>(step_y);
  // cx and cy start inside the grid and move by ±1, so they leave it exactly
  // when they reach these values (rounding at the clipped end).
  const long stop_x = step_x > 0 ? static_cast<long>(g.width()) : -1;
  const long stop_y = step_y > 0 ? static_cast<long>(g.height()) : -1;
  // Linear cell index cy·width + cx, updated with the steps.
  const long width = static_cast<long>(g.width());
  const long step_index_y = step_y * width;
  long index = cy * width + cx;

  double t_in = t0;
  while (true) {
    const double t_next = std::min(t_max_x, t_max_y);
    const double t_out = std::min(t_next, t1);
    if (t_out > t_in) [[likely]]
      f(static_cast<std::uint32_t>(index), t_in, t_out);
    if (t_next >= t1) break;
    // Step to the next cell; on an exact tie step diagonally.
    if (t_max_x <= t_max_y) {
      const bool both = t_max_x == t_max_y;
      cx += step_x;
      index += step_x;
      line_x += step_line_x;
      t_max_x = crossing_x();
      if (cx == stop_x) break;
      if (both) {
        cy += step_y;
        index += step_index_y;
        line_y += step_line_y;
        t_max_y = crossing_y();
        if (cy == stop_y) break;
      }
    } else {
      cy += step_y;
      index += step_index_y;
      line_y += step_line_y;
      t_max_y = crossing_y();
      if (cy == stop_y) break;
    }
    t_in = t_next;
  }
}

// An upper bound on the cells walk_segment can visit for a segment of
// length L: |Δx|/res + |Δy|/res + 2 ≤ √2·L/res + 2, rounded up generously.
[[nodiscard]] inline std::size_t walk_cell_bound(const GridGeometry& g, double length) {
  return static_cast<std::size_t>(std::ceil(2.0 * length / g.resolution())) + 4U;
}

// The line p0 + t·(ux, uy) of a beam on a grid, prepared once for the
// SegmentCells of its parts: the slab intervals of clip_to_grid() (four
// divisions), 1/res, the major axis, the slope (one division) and the
// strides. A SegmentCells of [t_begin, t_end] on the line then costs a few
// multiplications and compares, and gives the same cells, bit for bit, as
// computing all of it for that segment alone. `g` must outlive the line,
// and the line its segments.
class BeamLine {
 public:
  BeamLine(const GridGeometry& g, Point2 p0, double ux, double uy) noexcept
      : g_(&g), p0_(p0), ux_(ux), uy_(uy) {
    valid_ = std::isfinite(p0.x) && std::isfinite(p0.y) && std::isfinite(ux) && std::isfinite(uy);
    if (!valid_) return;
    const double res = g.resolution();
    const Point2 o = g.origin();
    x_ = GridSlab(p0.x, ux, o.x, o.x + g.width() * res);
    y_ = GridSlab(p0.y, uy, o.y, o.y + g.height() * res);
    x_major_ = std::fabs(ux) >= std::fabs(uy);
    inv_res_ = 1.0 / res;
    u_major_ = x_major_ ? ux : uy;
    const double u_minor = x_major_ ? uy : ux;
    p_major_ = ((x_major_ ? p0.x : p0.y) - (x_major_ ? o.x : o.y)) * inv_res_;
    p_minor_ = ((x_major_ ? p0.y : p0.x) - (x_major_ ? o.y : o.x)) * inv_res_ + kOffset;
    slope_ = u_minor / u_major_;
    const long width = static_cast<long>(g.width());
    const long height = static_cast<long>(g.height());
    n_major_ = x_major_ ? width : height;
    n_minor_ = x_major_ ? height : width;
    stride_major_ = x_major_ ? 1 : width;
    stride_minor_ = x_major_ ? width : 1;
    step_major_ = u_major_ > 0.0 ? 1 : -1;
    step_minor_ = u_minor > 0.0 ? 1 : (u_minor < 0.0 ? -1 : 0);
  }

  // clip_to_grid(g, p0, ux, uy, t0, t1) on the prepared slabs: the same
  // operations in the same order.
  [[nodiscard]] bool clip(double& t0, double& t1) const noexcept {
    x_.clip(t0, t1);
    y_.clip(t0, t1);
    return t1 > t0;
  }

 private:
  friend class SegmentCells;
  // Minor coordinates are shifted by kOffset cells so that they are positive
  // on and near the grid, where truncation is floor.
  static constexpr double kOffset = 1024.0;

  const GridGeometry* g_;
  Point2 p0_;
  double ux_, uy_;
  bool valid_ = false;  // p0 and u finite
  GridSlab x_, y_;      // clip_to_grid()'s slabs, prepared
  bool x_major_ = true;
  double inv_res_ = 0.0, u_major_ = 0.0, p_major_ = 0.0, p_minor_ = 0.0, slope_ = 0.0;
  long n_major_ = 0, n_minor_ = 0;
  long stride_major_ = 1, stride_minor_ = 1, step_major_ = 1, step_minor_ = 0;
};

// The cells that the segment p0 + t·(ux, uy), t ∈ [t_begin, t_end] with
// 0 ≤ t_begin and (ux, uy) a unit vector, crosses over a positive length — the set walk_segment
// visits — without the intervals, computed column by column: the fast walk of the laser model.
//
// Let the major axis be the one the segment moves along faster (x if
// |ux| ≥ |uy|) and measure coordinates in cells from the grid origin. The
// segment crosses one major column per unit of major coordinate; in a column
// it enters at minor coordinate v_in and leaves at v_out (|v_out − v_in| ≤ 1),
// so it covers the rows [⌊v_in⌋, ⌈v_out⌉ − 1] moving up, [⌊v_out⌋, ⌈v_in⌉ − 1]
// moving down, ⌊v_in⌋ moving along the major axis: one or two cells (three
// only when the segment passes within rounding of two corners). The minor
// coordinate at the boundary line L is v = P_minor + (L − P_major)·slope, one
// monotone formula for every boundary and both ends, so rows never go back.
// Each column is computed from its two boundary values alone — no decision
// depends on the previous step — and its one or two cells are written without
// a branch (both slots, then advance by the count). The branchy step-by-step
// walk loses most of its time to mispredicting which axis steps next.
//
// Equal to walk_segment's cells in exact arithmetic; the two compute the same
// geometry with different roundings, so they can differ only where the
// segment passes within ~1e-12 cells of a cell corner or line (tested on
// random segments: identical). When an end of the clipped segment rounds to
// a cell outside the grid (it ends on the grid's edge), the cells come from
// walk_segment instead (uses_walk()), and so do they when the segment ends
// exactly on the grid's edge line: nothing outside the grid is ever reported.
class SegmentCells {
 public:
  // The segment [t_begin, t_end] of a prepared line (BeamLine).
  SegmentCells(const BeamLine& line, double t_begin, double t_end) noexcept : line_(&line) {
    if (!(t_end > t_begin) || !std::isfinite(t_begin) || !std::isfinite(t_end)) return;
    if (!line.valid_) return;
    double t0 = t_begin;
    double t1 = t_end;
    if (!line.clip(t0, t1)) return;
    t0_ = t0;
    t1_ = t1;
    const BeamLine& l = line;
    const long step_major = l.step_major_;
    const long step_minor = l.step_minor_;

    // Major coordinates of the ends; the first and last column.
    const double m0 = l.p_major_ + t0 * l.u_major_ * l.inv_res_;
    const double m1 = l.p_major_ + t1 * l.u_major_ * l.inv_res_;
    const auto floor_long = [](double v) {
      const long i = static_cast<long>(v);
      return i - (v < static_cast<double>(i) ? 1L : 0L);
    };
    const auto below = [&](double v) {  // ⌈v⌉ − 1
      const long f = floor_long(v);
      return f - (v == static_cast<double>(f) ? 1L : 0L);
    };
    first_col_ = step_major > 0 ? floor_long(m0) : below(m0);
    const long last_col = step_major > 0 ? below(m1) : floor_long(m1);
    columns_ = (last_col - first_col_) * step_major + 1;
    if (columns_ <= 0) return;
    // Minor coordinates (offset) of the ends, by the boundary formula.
    v_first_ = l.p_minor_ + (m0 - l.p_major_) * l.slope_;
    v_last_ = l.p_minor_ + (m1 - l.p_major_) * l.slope_;
    const Rows first = rows_of(v_first_);
    const Rows last = rows_of(v_last_);
    const long row_first = step_minor < 0 ? first.floor - first.on_line : first.floor;
    const long row_last = step_minor > 0 ? last.floor - last.on_line : last.floor;
    const long offset = static_cast<long>(BeamLine::kOffset);
    const long n_major = l.n_major_;
    const long n_minor = l.n_minor_;
    const bool inside = first_col_ >= 0 && first_col_ < n_major && last_col >= 0 &&
                        last_col < n_major && row_first >= offset && row_first < offset + n_minor &&
                        row_last >= offset && row_last < offset + n_minor;
    // Rows are monotone along the segment, so with both end rows on the grid
    // every row is — except when the end lies exactly on the grid's edge row
    // line it moves towards: then the column entered at that line (a beam
    // leaving through an edge corner) would start on the row beyond it.
    const bool ends_on_edge = (step_minor < 0 && v_last_ == static_cast<double>(offset)) ||
                              (step_minor > 0 && v_last_ == static_cast<double>(offset + n_minor));
    if (!inside || ends_on_edge) {
      // The clipped segment ends on the grid's edge and an end rounded
      // outside, or lies on its edge line: take walk_segment's cells
      // (clipped by index).
      fallback_ = true;
      walk_segment(*l.g_, l.p0_, l.ux_, l.uy_, t1_, [&](std::uint32_t, double, double t_out) {
        if (t_out > t0_) ++bound_;
      });
      if (bound_ > 0) ++bound_;
      return;
    }
    // One cell per column plus one per row change (rows are monotone); a
    // step through a cell corner changes row and column with one cell.
    bound_ = static_cast<std::size_t>(columns_ + std::abs(row_last - row_first)) + 1;
  }

  // An upper bound on the slots emit() writes: the cells + 1.
  [[nodiscard]] std::size_t bound() const noexcept { return bound_; }
  // The end of the segment after clipping to the grid (t_end unless the
  // segment leaves the grid first); meaningful when bound() > 0.
  [[nodiscard]] double clipped_end() const noexcept { return t1_; }
  // True when the cells come from walk_segment (an end on the grid's edge).
  [[nodiscard]] bool uses_walk() const noexcept { return fallback_; }

  // Calls put(k, cell) for k = 0 … n − 1 in order along the segment (cell =
  // linear index) and returns n, the number of cells. put may also be called
  // with k = n and a meaningless cell, so the destination needs n + 1 ≤
  // bound() slots.
  template <class Put>
  std::size_t emit(Put&& put) const {
    if (bound_ == 0) return 0;
    if (fallback_) {
      std::size_t k = 0;
      const BeamLine& l = *line_;
      walk_segment(*l.g_, l.p0_, l.ux_, l.uy_, t1_, [&](std::uint32_t cell, double, double t_out) {
        if (t_out > t0_) put(k++, cell);
      });
      return k;
    }
    if (line_->step_minor_ > 0) return run<1>(put);
    if (line_->step_minor_ < 0) return run<-1>(put);
    return run<0>(put);
  }

 private:
  struct Rows {
    long floor;    // ⌊v⌋ (offset)
    long on_line;  // 1 if v is exactly a row boundary
  };
  // For v ≥ 0 truncation is ⌊v⌋, so double(⌊v⌋) ≤ v and "v is on a line"
  // is v ≤ double(⌊v⌋): one ordered compare, where == also tests for NaN.
  // (A v < 0 lies off the grid, where either test fails `inside`.)
  [[nodiscard]] static Rows rows_of(double v) noexcept {
    const long f = static_cast<long>(v);
    return Rows{f, v <= static_cast<double>(f) ? 1L : 0L};
  }

  template <int S, class Put>
  std::size_t run(Put& put) const {
    const BeamLine& l = *line_;
    const long offset = static_cast<long>(BeamLine::kOffset);
    const long stride_minor = l.stride_minor_;
    long col_base = first_col_ * l.stride_major_ - offset * stride_minor;
    const long col_step = l.step_major_ * l.stride_major_;
    const long row_step = S * stride_minor;
    double d = static_cast<double>(first_col_ + (l.step_major_ > 0 ? 1 : 0)) - l.p_major_;
    const double d_step = static_cast<double>(l.step_major_);
    const double p_minor = l.p_minor_;
    const double slope = l.slope_;
    Rows in = rows_of(v_first_);
    std::size_t k = 0;
    const auto column = [&](double v_out) {
      const Rows out = rows_of(v_out);
      long first = in.floor;
      long last = in.floor;
      // A column along a row line (v_in = v_out on it) still has one cell.
      if constexpr (S > 0) last = std::max(out.floor - out.on_line, first);
      if constexpr (S < 0) {
        first = in.floor - in.on_line;
        last = std::min(out.floor, first);
      }
      const long index = col_base + first * stride_minor;
      put(k, static_cast<std::uint32_t>(index));
      put(k + 1, static_cast<std::uint32_t>(index + row_step));
      const long n = S == 0 ? 1 : (last - first) * S + 1;
      if (n > 2) [[unlikely]] {
        for (long r = 2; r < n; ++r) put(k + r, static_cast<std::uint32_t>(index + r * row_step));
      }
      k += static_cast<std::size_t>(n);
      in = out;
      col_base += col_step;
      d += d_step;
    };
    for (long c = 1; c < columns_; ++c) column(p_minor + d * slope);
    column(v_last_);
    return k;
  }

  const BeamLine* line_;
  double t0_ = 0.0, t1_ = 0.0;
  double v_first_ = 0.0, v_last_ = 0.0;
  long first_col_ = 0, columns_ = 0;
  std::size_t bound_ = 0;
  bool fallback_ = false;
};

}  // namespace dsc::raster
