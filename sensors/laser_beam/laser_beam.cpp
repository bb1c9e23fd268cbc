// laser_beam — a beam model for laser range finders (docs/design.md §3).
//
// For one beam from the sensor position p along direction u with range s:
//  * the exact cell walk (Amanatides & Woo) of the segment p + t·u,
//    t ∈ [0, s + tolerance], visits each crossed cell once with the interval
//    [t_in, t_out] of the beam inside it;
//  * a cell with t_out ≥ s − tolerance (the beam ends in it, or it lies
//    within the tolerance band) gets {O: occupied_mass}; every earlier cell
//    gets {E: empty_mass}. With tolerance 0 only the cell in which the beam
//    ends is occupied.
//  * A no-echo beam (flagged, or s ≥ max_range) gives empty evidence along
//    t ∈ [0, max_used_range] and no occupied evidence (`no_echo: free`), or
//    no evidence at all (`no_echo: ignore`: a SICK "no return" may be glass
//    or a dark surface rather than free space). A real return longer than
//    max_used_range gives empty evidence up to max_used_range only.
//  * Optional cone (cone_half_angle > 0): in addition, every cell whose
//    centre lies in the cone of that half-angle around the beam, at distance
//    r ≤ end of the walk, gets evidence by its centre distance: occupied if
//    |r − s| ≤ max(tolerance, resolution/2), else empty. A cell in both sets
//    is taken from the cone, so each cell still gets one piece of evidence.
//  * A mass of 0 makes that evidence vacuous; vacuous cells are not listed.
//  * Where the empty part ends (`empty_until`, line model and walk; the cone
//    mode ignores it):
//      - `tolerance` (the model before version 1.1): at s − tolerance, as
//        above;
//      - `surface` (default): where the beam comes within one cell (plus
//        `surface_margin`) of the surface it hit. A surface is a line through
//        the hit point h = p + s·u with unit direction d; a cell of side res
//        spans res·(|d_x| + |d_y|) across it, so a cell the beam ENTERS at a
//        distance ≥ W = res·(|d_x| + |d_y|) + surface_margin from the line
//        does not come within surface_margin of it. The beam's distance from
//        the line at t is (s − t)·|u × d|, so the empty part is [0, e],
//        e = max(0, s − W/|u × d|), cut at s − tolerance and max_used_range:
//        exactly the cells the segment [0, e] crosses are empty; cells after
//        e that are not in the occupied band get nothing. d comes from the
//        neighbouring returns of the same scan (Reading::prev_end /
//        next_end; a neighbour counts if it is closer than max_range): the
//        chord next − prev when both exist and the one-sided directions
//        h − prev and next − h agree within `surface_agreement`; otherwise
//        (a corner, a depth edge, one neighbour) the one-sided line that
//        gives the smaller e. Without a neighbour the tolerance rule applies.
//        A no-echo beam's empty part ends no_echo_margin before its range
//        (a surface may lie just beyond the range at a grazing angle), and it
//        gives no evidence at all when a neighbouring return lies within
//        res·√2 + surface_margin of its line. The occupied band is the same
//        in both modes.
#include <algorithm>
#include <cmath>
#include <dsc/plugin.hpp>
#include <dsc/raster.hpp>
#include <limits>
#include <numbers>

namespace dsc::plugins {

class LaserBeam final : public SensorModel {
 public:
  enum class NoEcho { kFree, kIgnore };            // the `no_echo` choices, in order
  enum class EmptyUntil { kSurface, kTolerance };  // the `empty_until` choices
  explicit LaserBeam(const ParamValues& p)
      : occupied_(static_cast<float>(p.get("occupied_mass"))),
        empty_(static_cast<float>(p.get("empty_mass"))),
        tolerance_(p.get("tolerance")),
        max_range_(p.get("max_range")),
        max_used_range_(p.get("max_used_range")),
        min_range_(p.get("min_range")),
        no_echo_free_(p.get_choice<NoEcho>("no_echo") == NoEcho::kFree),
        cone_half_angle_(p.get("cone_half_angle") * std::numbers::pi / 180.0),
        surface_rule_(p.get_choice<EmptyUntil>("empty_until") == EmptyUntil::kSurface),
        cos_agreement_(std::cos(p.get("surface_agreement") * std::numbers::pi / 180.0)),
        surface_margin_(p.get("surface_margin")),
        no_echo_margin_(p.get("no_echo_margin")),
        angular_resolution_deg_(p.get("angular_resolution")),
        range_resolution_cm_(p.get("range_resolution")),
        update_rate_hz_(p.get("update_rate")) {}

  static PluginSchema schema() {
    PluginSchema s;
    s.version = "1.1";
    s.description =
        "Laser beam: empty along the exact cell walk until one cell before the surface hit "
        "(estimated from the neighbouring beams), occupied where the beam ends; optional "
        "narrow cone";
    s.params = {
        real_param({.name = "occupied_mass",
                    .value = 0.8,
                    .min = 0.0,
                    .max = 1.0,
                    .unit = "",
                    .description = "mO of the cell(s) where the beam ends"}),
        real_param({.name = "empty_mass",
                    .value = 0.6,
                    .min = 0.0,
                    .max = 1.0,
                    .unit = "",
                    .description = "mE of the cells the beam crosses before"}),
        real_param(
            {.name = "tolerance",
             .value = 0.0,
             .min = 0.0,
             .max = 5.0,
             .unit = "m",
             .description = "cells within this distance before/after the hit are occupied too"}),
        real_param({.name = "max_range",
                    .value = 80.0,
                    .min = 0.1,
                    .max = 1000.0,
                    .unit = "m",
                    .description = "a range >= this is a no-echo beam"}),
        real_param({.name = "max_used_range",
                    .value = 15.0,
                    .min = 0.1,
                    .max = 1000.0,
                    .unit = "m",
                    .description =
                        "no-echo and longer beams give empty evidence up to this distance only"}),
        real_param({.name = "min_range",
                    .value = 0.0,
                    .min = 0.0,
                    .max = 10.0,
                    .unit = "m",
                    .description = "ranges below this give no evidence"}),
        choice_param(
            {.name = "no_echo",
             .choices = {"free", "ignore"},
             .value = 0,
             .description = "no-echo beams: empty evidence up to max_used_range, or no evidence"}),
        real_param(
            {.name = "cone_half_angle",
             .value = 0.0,
             .min = 0.0,
             .max = 45.0,
             .unit = "deg",
             .description =
                 "0: the beam is a line; > 0: also the cells whose centres lie in this cone"}),
    };
    append(s.params, surface_rule_params());
    append(s.params, trait_params({.angular_resolution = 0.5,
                                   .angular_min = 0.001,
                                   .angular_note =
                                       "beam spacing (trait for the angular_resolution indicator)",
                                   .range_resolution = 1.0,
                                   .update_rate = 5.0,
                                   .update_rate_note = "mean scans per second (trait for the "
                                                       "update_rate indicator)"}));
    return s;
  }

  // The surface rule's parameters (version 1.1): where the empty part of a
  // beam ends, from the directions to the neighbouring returns.
  static std::vector<ParamSpec> surface_rule_params() {
    return {
        choice_param({.name = "empty_until",
                      .choices = {"surface", "tolerance"},
                      .value = 0,
                      .description =
                          "surface: the empty part ends where the beam comes within one cell of "
                          "the surface it hit (direction from the neighbouring returns); "
                          "tolerance: at range - tolerance (the model before 1.1)"}),
        real_param({.name = "surface_agreement",
                    .value = 10.0,
                    .min = 0.0,
                    .max = 90.0,
                    .unit = "deg",
                    .description =
                        "surface rule: the directions to the previous and to the next return "
                        "must agree within this, else the tolerance rule applies"}),
        real_param({.name = "surface_margin",
                    .value = 0.05,
                    .min = 0.0,
                    .max = 1.0,
                    .unit = "m",
                    .description = "surface rule: the empty part ends this much farther from the "
                                   "surface than one cell (range noise)"}),
        real_param({.name = "no_echo_margin",
                    .value = 0.5,
                    .min = 0.0,
                    .max = 100.0,
                    .unit = "m",
                    .description =
                        "surface rule: no-echo beams clear up to this much less than their range"}),
    };
  }

  static void append(std::vector<ParamSpec>& to, std::vector<ParamSpec> more) {
    for (ParamSpec& p : more) to.push_back(std::move(p));
  }

  SensorTraits traits() const override {
    return SensorTraits{angular_resolution_deg_, range_resolution_cm_, update_rate_hz_, max_range_,
                        min_range_};
  }

  void bind(const GridGeometry& g) override {
    geometry_ = g;
    // The longest walk: a hit reaches s + tolerance with s < max_range and
    // s ≤ max_used_range; any other beam stops at max_used_range.
    const double longest =
        std::max(std::min(max_range_, max_used_range_) + tolerance_, max_used_range_) +
        g.resolution();
    // + 3: the line model writes the cells of [0, a] and of [a, t_end] (the
    // cell at a twice) and one scratch slot after each; + 8: the surface
    // rule's `reach` segment (2 cells long: at most 7 cells and a scratch
    // slot) is written as scratch after the empty cells.
    bound_ = raster::walk_cell_bound(g, longest) + 3 + 8;
    if (cone_half_angle_ > 0.0) bound_ += raster::cone_cell_bound(g, longest);
  }

  std::size_t max_cells_per_reading() const override { return bound_; }

  std::size_t rasterize_into(const Reading& reading, CellEvidence* out) const override {
    const double s = reading.range;
    if (!std::isfinite(s) || s < 0.0 || s < min_range_) return 0;
    const bool no_echo = reading.no_echo || s >= max_range_;
    if (no_echo && !no_echo_free_) return 0;
    const bool hit = !no_echo && s <= max_used_range_;
    const double axis = reading.pose.theta + reading.bearing;
    const Point2 p{reading.pose.x, reading.pose.y};
    // The caller's cos and sin of the axis when it gives them (the same
    // values; Reading::direction).
    const bool given = !std::isnan(reading.direction.x);
    const double ux = given ? reading.direction.x : std::cos(axis);
    const double uy = given ? reading.direction.y : std::sin(axis);
    const double occupied_from = s - tolerance_;  // t_out ≥ this ⇒ occupied
    // No hit: empty out to max_used_range, but never past the range the
    // device reported (its maximum for a no-echo reading).
    const double t_end = hit ? s + tolerance_ : std::min(max_used_range_, s);
    // Where the tolerance rule ends the empty part: the cells of [0, a] are
    // empty except the one in which a hit reaches a (it is occupied).
    const double a = hit ? std::max(0.0, occupied_from) : t_end;
    // Where the surface rule ends it (≥ a: the tolerance rule applies).
    const double e = !surface_rule_ ? a
                     : no_echo      ? std::min(a - no_echo_margin_, no_echo_end(reading, p, ux, uy))
                                    : std::min(a, surface_end(reading, p, ux, uy, s));

    if (!(cone_half_angle_ > 0.0) && occupied_ > 0.0F && empty_ > 0.0F) {
      const raster::BeamLine line(geometry_, p, ux, uy);
      const raster::SegmentCells before(line, 0.0, e);
      const raster::SegmentCells band(line, a, hit ? t_end : a);
      // When the surface rule ends the empty part before a, the cell in which
      // the beam reaches a is the last cell of a short segment ending at a
      // (the last cell of a SegmentCells depends on its end alone, so it is
      // the cell the tolerance rule takes); otherwise `reach` is empty.
      const double reach_from = hit && e < a ? std::max(e, a - 2.0 * geometry_.resolution()) : a;
      const raster::SegmentCells reach(line, reach_from, a);
      // A beam ending on the grid's edge: if any part took walk_segment's
      // cells, the parts could round differently where they meet, so the
      // whole beam takes the walk below.
      if (!before.uses_walk() && !band.uses_walk() && !reach.uses_walk()) {
        return rasterize_line(before, reach, band, hit, a, out);
      }
    }
    if (!(cone_half_angle_ > 0.0))
      return rasterize_walk(p, ux, uy, hit, t_end, occupied_from, e, out);
    return rasterize_cone(p, axis, ux, uy, s, hit, t_end, occupied_from, out);
  }

 private:
  // The line model by walk_segment (beams ending on the grid's edge, or a
  // mass of 0): the cells the beam crosses up to t_end, occupied from
  // occupied_from on when it hit, empty when entered before e.
  std::size_t rasterize_walk(Point2 p, double ux, double uy, bool hit, double t_end,
                             double occupied_from, double e, CellEvidence* out) const {
    std::size_t n = 0;
    // Copies of the masses and flags in locals: the closure then holds no
    // reference that a store into `out` (floats) could alias, so they stay
    // in registers along the walk. A cell is empty if the beam enters it
    // before e (t_in < e: the segment [0, e] crosses it), unless occupied.
    const float occupied = occupied_;
    const float empty = empty_;
    const bool list_occupied = hit && occupied > 0.0F;
    const bool list_empty = empty > 0.0F;
    raster::walk_segment(geometry_, p, ux, uy, t_end,
                         [out, &n, hit, occupied_from, occupied, empty, list_occupied, list_empty,
                          e](std::uint32_t cell, double t_in, double t_out) {
                           if (hit && t_out >= occupied_from) {
                             if (list_occupied) out[n++] = CellEvidence{cell, occupied, 0.0F};
                           } else if (list_empty && t_in < e) {
                             out[n++] = CellEvidence{cell, 0.0F, empty};
                           }
                         });
    return n;
  }

  // Cone mode: cone cells by centre distance, then the walk cells whose
  // centres are not in the cone (same exact predicate, so no cell twice).
  std::size_t rasterize_cone(Point2 p, double axis, double ux, double uy, double s, bool hit,
                             double t_end, double occupied_from, CellEvidence* out) const {
    std::size_t n = 0;
    const double band = std::max(tolerance_, 0.5 * geometry_.resolution());
    raster::Sector sector;
    sector.apex = p;
    sector.axis = axis;
    sector.half_angle = cone_half_angle_;
    sector.radius = hit ? s + band : t_end;
    const double cone_occupied_from = s - band;
    raster::for_each_cone_cell(geometry_, sector, [&](std::uint32_t cell, double r, double) {
      if (hit && r >= cone_occupied_from) {
        if (occupied_ > 0.0F) out[n++] = CellEvidence{cell, occupied_, 0.0F};
      } else {
        if (empty_ > 0.0F) out[n++] = CellEvidence{cell, 0.0F, empty_};
      }
    });
    const raster::SectorTest test(sector);
    const GridGeometry& g = geometry_;
    raster::walk_segment(g, p, ux, uy, t_end, [&](std::uint32_t cell, double, double t_out) {
      const CellCoord c = g.coord(cell);
      double r = 0.0;
      double alpha = 0.0;
      if (test.test_cell(g, c.x, c.y, r, alpha)) return;  // already given by the cone
      if (hit && t_out >= occupied_from) {
        if (occupied_ > 0.0F) out[n++] = CellEvidence{cell, occupied_, 0.0F};
      } else {
        if (empty_ > 0.0F) out[n++] = CellEvidence{cell, 0.0F, empty_};
      }
    });
    return n;
  }

  // The end of the empty part by the surface rule (see the file comment):
  // e = max(0, s − W/|u × d|) with W = res·(|d_x| + |d_y|) + surface_margin
  // for the estimated surface direction d (unit). For any direction vector
  // D = L·d this is s − (res·(|D_x| + |D_y|) + margin·|D|)/|u × D|.
  // Neighbours that agree: D = the chord next − prev. Otherwise the more
  // grazing (smaller e) of the one-sided directions hit − prev and
  // next − hit that exist. +∞ (the tolerance rule) without a neighbour.
  // A handful of flops and up to three square roots per beam.
  [[nodiscard]] double surface_end(const Reading& r, Point2 p, double ux, double uy,
                                   double s) const noexcept {
    constexpr double none = std::numeric_limits<double>::infinity();
    const double res = geometry_.resolution();
    const Point2 q = r.prev_end;
    const Point2 m = r.next_end;
    // A neighbour counts if it is a return of this model (closer than
    // max_range); NaN fails the comparison.
    const auto valid = [&](Point2 x) {
      const double dx = x.x - p.x;
      const double dy = x.y - p.y;
      return dx * dx + dy * dy < max_range_ * max_range_;
    };
    const bool has_q = valid(q);
    const bool has_m = valid(m);
    if (!has_q && !has_m) return none;
    // The end for the surface along (dx, dy), any length; +∞ if zero.
    const double margin = surface_margin_;
    const auto end_along = [&](double dx, double dy) {
      // = (res·(|d_x| + |d_y|) + margin)·L
      const double w =
          res * (std::fabs(dx) + std::fabs(dy)) + margin * std::sqrt(dx * dx + dy * dy);
      if (!(w > 0.0)) return none;
      const double cross = std::fabs(ux * dy - uy * dx);  // = |u × d|·L = |u · n|·L
      // s − w/cross < 0 ⇔ cross·s < w (also catches cross = 0).
      return cross * s > w ? s - w / cross : 0.0;
    };
    const double hx = p.x + s * ux;
    const double hy = p.y + s * uy;
    const double ax = hx - q.x;  // previous return → hit
    const double ay = hy - q.y;
    const double bx = m.x - hx;  // hit → next return
    const double by = m.y - hy;
    if (has_q && has_m) {
      const double la2 = ax * ax + ay * ay;
      const double lb2 = bx * bx + by * by;
      const double dot = ax * bx + ay * by;
      // They agree: the angle between a and b is at most surface_agreement.
      if (la2 > 0.0 && lb2 > 0.0 && dot >= cos_agreement_ * std::sqrt(la2 * lb2)) {
        return end_along(m.x - q.x, m.y - q.y);
      }
      return std::min(end_along(ax, ay), end_along(bx, by));
    }
    return has_q ? end_along(ax, ay) : end_along(bx, by);
  }

  // The end of a no-echo beam's empty part by the surface rule: 0 (no empty
  // evidence) when a neighbouring beam returned at a point q within
  // res·√2 + margin of this beam's line (the surface it saw may run along
  // this beam, just beyond the range; its direction is unknown, and a cell
  // spans at most res·√2 across any line); +∞ (unchanged) otherwise.
  [[nodiscard]] double no_echo_end(const Reading& r, Point2 p, double ux,
                                   double uy) const noexcept {
    const double reach = std::numbers::sqrt2 * geometry_.resolution() + surface_margin_;
    const auto close = [&](Point2 q) {
      const double dx = q.x - p.x;
      const double dy = q.y - p.y;
      // NaN (no neighbour) fails both comparisons.
      return dx * dx + dy * dy < max_range_ * max_range_ && std::fabs(ux * dy - uy * dx) < reach;
    };
    return close(r.prev_end) || close(r.next_end) ? 0.0 : std::numeric_limits<double>::infinity();
  }

  // The line model through raster::SegmentCells (the same cells as the walk
  // below, column by column and without branches): `before` holds the cells
  // of [0, e], e ≤ a = s − tolerance, `reach` (surface rule, e < a; else
  // empty) those of a short segment ending at a, `band` those of
  // [a, s + tolerance]. The cells of [0, e] are empty. The cell in which a
  // hit reaches a (its t_out ≥ a) is occupied: the last cell of `before`
  // when e = a (the tolerance rule), else the last cell of `reach` — unless
  // the beam left the grid before a. The cells of [a, s + tolerance] are
  // occupied; the first of them is skipped when it is the last cell listed
  // (which is then occupied: the band wins). Without a hit, the cells of
  // [0, e] are empty. Writes at most before.bound() + max(reach.bound(),
  // 1 + band.bound()) ≤ max_cells_per_reading() entries (`reach` is written
  // as scratch after the empty cells).
  std::size_t rasterize_line(const raster::SegmentCells& before, const raster::SegmentCells& reach,
                             const raster::SegmentCells& band, bool hit, double a,
                             CellEvidence* const w) const {
    const float empty = empty_;
    const float occupied = occupied_;
    std::size_t n = before.emit([w, empty](std::size_t k, std::uint32_t cell) {
      w[k] = CellEvidence{cell, 0.0F, empty};
    });
    if (hit && n > 0 && before.clipped_end() >= a) {
      w[n - 1] = CellEvidence{w[n - 1].cell, occupied, 0.0F};
    }
    CellEvidence* const r = w + n;
    const std::size_t nr = reach.emit([r](std::size_t k, std::uint32_t cell) {
      r[k] = CellEvidence{cell, 0.0F, 0.0F};
    });
    if (nr > 0 && reach.clipped_end() >= a) {
      const std::uint32_t cell = r[nr - 1].cell;
      if (n > 0 && w[n - 1].cell == cell) {
        w[n - 1] = CellEvidence{cell, occupied, 0.0F};
      } else {
        w[n++] = CellEvidence{cell, occupied, 0.0F};
      }
    }
    CellEvidence* const b = w + n;
    std::size_t m = band.emit([b, occupied](std::size_t k, std::uint32_t cell) {
      b[k] = CellEvidence{cell, occupied, 0.0F};
    });
    if (m > 0 && n > 0 && b[0].cell == w[n - 1].cell) {
      w[n - 1] = CellEvidence{w[n - 1].cell, occupied, 0.0F};
      std::copy(b + 1, b + m, b);
      --m;
    }
    return n + m;
  }

  float occupied_;
  float empty_;
  double tolerance_;
  double max_range_;
  double max_used_range_;
  double min_range_;
  bool no_echo_free_;
  double cone_half_angle_;
  bool surface_rule_;      // empty_until: surface
  double cos_agreement_;   // cos(surface_agreement)
  double surface_margin_;  // metres added to the one-cell distance
  double no_echo_margin_;  // metres
  double angular_resolution_deg_;
  double range_resolution_cm_;
  double update_rate_hz_;
  GridGeometry geometry_;
  std::size_t bound_ = 0;
};

}  // namespace dsc::plugins

DSC_EXPORT_SENSOR_MODEL(dsc::plugins::LaserBeam, "laser_beam")
