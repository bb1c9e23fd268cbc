// laser_beam — a beam model for laser range finders (DESIGN §3).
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
#include <algorithm>
#include <cmath>
#include <dsc/plugin.hpp>
#include <dsc/raster.hpp>
#include <numbers>

namespace dsc::plugins {

class LaserBeam final : public SensorModel {
 public:
  explicit LaserBeam(const ParamValues& p)
      : occupied_(static_cast<float>(p.get("occupied_mass"))),
        empty_(static_cast<float>(p.get("empty_mass"))),
        tolerance_(p.get("tolerance")),
        max_range_(p.get("max_range")),
        max_used_range_(p.get("max_used_range")),
        min_range_(p.get("min_range")),
        no_echo_free_(p.get_int("no_echo") == 0),
        cone_half_angle_(p.get("cone_half_angle") * std::numbers::pi / 180.0),
        angular_resolution_deg_(p.get("angular_resolution")),
        range_resolution_cm_(p.get("range_resolution")),
        update_rate_hz_(p.get("update_rate")) {}

  static PluginSchema schema() {
    PluginSchema s;
    s.version = "1.0";
    s.description =
        "Laser beam: empty along the exact cell walk, occupied where the beam ends; "
        "optional narrow cone";
    s.params = {
        real_param("occupied_mass", 0.8, 0.0, 1.0, "", "mO of the cell(s) where the beam ends"),
        real_param("empty_mass", 0.6, 0.0, 1.0, "", "mE of the cells the beam crosses before"),
        real_param("tolerance", 0.0, 0.0, 5.0, "m",
                   "cells within this distance before/after the hit are occupied too"),
        real_param("max_range", 80.0, 0.1, 1000.0, "m", "a range >= this is a no-echo beam"),
        real_param("max_used_range", 15.0, 0.1, 1000.0, "m",
                   "no-echo and longer beams give empty evidence up to this distance only"),
        real_param("min_range", 0.0, 0.0, 10.0, "m", "ranges below this give no evidence"),
        choice_param("no_echo", {"free", "ignore"}, 0,
                     "no-echo beams: empty evidence up to max_used_range, or no evidence"),
        real_param("cone_half_angle", 0.0, 0.0, 45.0, "deg",
                   "0: the beam is a line; > 0: also the cells whose centres lie in this cone"),
        real_param("angular_resolution", 0.5, 0.001, 360.0, "deg",
                   "beam spacing (trait for the angular_resolution indicator)"),
        real_param("range_resolution", 1.0, 0.001, 1000.0, "cm",
                   "range quantization (trait for the range_resolution indicator)"),
        real_param("update_rate", 5.0, 0.001, 10000.0, "Hz",
                   "mean scans per second (trait for the update_rate indicator)"),
    };
    return s;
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
    // cell at a twice) and one scratch slot after each.
    bound_ = raster::walk_cell_bound(g, longest) + 3;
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
    const double ux = std::cos(axis);
    const double uy = std::sin(axis);
    const double occupied_from = s - tolerance_;  // t_out ≥ this ⇒ occupied
    // No hit: empty out to max_used_range, but never past the range the
    // device reported (its maximum for a no-echo reading).
    const double t_end = hit ? s + tolerance_ : std::min(max_used_range_, s);

    if (!(cone_half_angle_ > 0.0) && occupied_ > 0.0F && empty_ > 0.0F) {
      const double a = hit ? std::max(0.0, occupied_from) : t_end;
      const raster::SegmentCells before(geometry_, p, ux, uy, 0.0, a);
      const raster::SegmentCells band(geometry_, p, ux, uy, a, hit ? t_end : a);
      // A beam ending on the grid's edge: if either part took walk_segment's
      // cells, the two parts could round differently where they meet, so the
      // whole beam takes the walk below.
      if (!before.uses_walk() && !band.uses_walk()) {
        return rasterize_line(before, band, hit, a, out);
      }
    }
    std::size_t n = 0;
    if (!(cone_half_angle_ > 0.0)) {
      // Copies of the masses and flags in locals: the closure then holds no
      // reference that a store into `out` (floats) could alias, so they stay
      // in registers along the walk.
      const float occupied = occupied_;
      const float empty = empty_;
      const bool list_occupied = hit && occupied > 0.0F;
      const bool list_empty = empty > 0.0F;
      raster::walk_segment(geometry_, p, ux, uy, t_end,
                           [out, &n, hit, occupied_from, occupied, empty, list_occupied,
                            list_empty](std::uint32_t cell, double /*t_in*/, double t_out) {
                             if (hit && t_out >= occupied_from) {
                               if (list_occupied) out[n++] = CellEvidence{cell, occupied, 0.0F};
                             } else if (list_empty) {
                               out[n++] = CellEvidence{cell, 0.0F, empty};
                             }
                           });
      return n;
    }

    // Cone mode: cone cells by centre distance, then the walk cells whose
    // centres are not in the cone (same exact predicate, so no cell twice).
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

 private:
  // The line model through raster::SegmentCells (the same cells as the walk
  // below, column by column and without branches): the cells of [0, a],
  // a = s − tolerance, are empty except the last, in which the beam reaches
  // a (its t_out ≥ a) — unless the beam left the grid before a; the cells of
  // [a, s + tolerance] are occupied, the first of them skipped when it is
  // that same last cell. Without a hit, the cells of [0, t_end] are empty.
  // Writes at most before.bound() + band.bound() ≤ max_cells_per_reading()
  // entries.
  std::size_t rasterize_line(const raster::SegmentCells& before, const raster::SegmentCells& band,
                             bool hit, double a, CellEvidence* const w) const {
    const float empty = empty_;
    const float occupied = occupied_;
    std::size_t n = before.emit([w, empty](std::size_t k, std::uint32_t cell) {
      w[k] = CellEvidence{cell, 0.0F, empty};
    });
    if (hit && n > 0 && before.clipped_end() >= a) {
      w[n - 1] = CellEvidence{w[n - 1].cell, occupied, 0.0F};
    }
    CellEvidence* const b = w + n;
    std::size_t m = band.emit([b, occupied](std::size_t k, std::uint32_t cell) {
      b[k] = CellEvidence{cell, occupied, 0.0F};
    });
    if (m > 0 && n > 0 && b[0].cell == w[n - 1].cell) {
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
  double angular_resolution_deg_;
  double range_resolution_cm_;
  double update_rate_hz_;
  GridGeometry geometry_;
  std::size_t bound_ = 0;
};

}  // namespace dsc::plugins

DSC_EXPORT_SENSOR_MODEL(dsc::plugins::LaserBeam, "laser_beam")
