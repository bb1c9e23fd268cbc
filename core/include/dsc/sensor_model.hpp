// Interface of sensor-model plugins (docs/design.md §3).
//
// A sensor model turns one reading (one sonar ping, one laser beam) into cell
// evidence. It is bound once to the grid geometry (precompute footprints
// there), then rasterize() is called once per reading: one virtual call per
// reading, none per cell, and the evidence is written into a buffer the
// caller sized once, so the model neither allocates nor checks capacity per
// cell.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "dsc/grid.hpp"
#include "dsc/mass.hpp"

namespace dsc {

// What the normalized indicators divide by (docs/design.md §4), and the range limits.
struct SensorTraits {
  double angular_resolution_deg = 0.0;  // beam width (sonar) or beam spacing (laser)
  double range_resolution_cm = 0.0;     // range quantization
  // Mean *scans* of the device per second: laser sweeps, or firing cycles of a
  // sonar ring (every transducer once). One definition for every model.
  double update_rate_hz = 0.0;
  double max_range_m = 0.0;  // readings at/after this are "no echo"
  double min_range_m = 0.0;
};

// One range reading. `pose` is the pose of the sensor in the world at the time
// of the reading (robot pose ∘ mounting pose); the beam axis points along
// pose.theta + bearing.
//
// prev_end / next_end (plugin ABI 4): world end points of returns of the same
// scan on either side of this beam (lower / higher beam index), samples of
// the surface around the hit; NaN (kNoNeighbour) when there is none or the
// caller does not know (the default: a Reading built by hand has no
// neighbours). The replay loop fills them with dsc::BeamEnds
// (dsc/beam_neighbours.hpp): for a return, the nearest beam on that side
// whose end point is at least 0.2 m from this one (at most 8 beams away, not
// across a beam without a return; the last return found if none is that
// far); for a beam without a return, the adjacent beams b − 1 and b + 1 if
// they returned. A laser model estimates from them the direction of the
// surface the beam hit (docs/sensors.md).
//
// direction (plugin ABI 6): (cos a, sin a) of the beam axis a = pose.theta +
// bearing, as std::cos and std::sin give them, when the caller has them
// already (the replay loop: dsc::BeamEnds computes them once per beam for
// the end points); NaN (the default) when not, and the model computes them.
// A model may use them instead of calling cos and sin; a caller that sets
// them must give exactly those values.
inline constexpr double kNoNeighbour = std::numeric_limits<double>::quiet_NaN();

struct Reading {
  Pose2 pose;
  double bearing = 0.0;      // radians, relative to pose.theta (laser beam angle)
  double range = 0.0;        // metres along the beam axis
  bool no_echo = false;      // nothing returned within max range
  double time = 0.0;         // seconds (informational; logs' clocks are unreliable)
  std::uint16_t sensor = 0;  // index of the sensor within the run
  std::uint32_t index = 0;   // index of the reading within the run
  Point2 prev_end{kNoNeighbour, kNoNeighbour};   // metres, world; NaN: none
  Point2 next_end{kNoNeighbour, kNoNeighbour};   // metres, world; NaN: none
  Point2 direction{kNoNeighbour, kNoNeighbour};  // (cos, sin) of the axis; NaN: not given
};

class SensorModel {
 public:
  SensorModel() = default;
  SensorModel(const SensorModel&) = delete;
  SensorModel& operator=(const SensorModel&) = delete;
  virtual ~SensorModel();

  [[nodiscard]] virtual SensorTraits traits() const = 0;

  // Prepares the model for a grid (precomputed offsets, cell walk tables).
  // Called before the first rasterize() and whenever the geometry changes.
  virtual void bind(const GridGeometry& geometry) = 0;

  // The size of the buffer rasterize() needs for the bound geometry: an upper
  // bound on the entries of one reading plus any scratch the model uses.
  [[nodiscard]] virtual std::size_t max_cells_per_reading() const = 0;

  // The hot path: writes the evidence of one reading to out[0, n) and returns
  // n — every cell at most once, only cells inside the bound grid, nothing for
  // cells with vacuous evidence. Entries from n on are left meaningless.
  // Throws std::length_error if out.size() < max_cells_per_reading().
  std::size_t rasterize(const Reading& reading, std::span<CellEvidence> out) const;

  // The same, appended to `out` (which grows by max_cells_per_reading()
  // entries first, then shrinks to what was written; for tests and tools).
  void rasterize_append(const Reading& reading, std::vector<CellEvidence>& out) const;

 protected:
  // What a plugin implements: rasterize() with the buffer's size checked.
  // `out` points at max_cells_per_reading() writable entries, all of which
  // the model may use; return the number of leading entries that hold the
  // reading's evidence.
  virtual std::size_t rasterize_into(const Reading& reading, CellEvidence* out) const = 0;
};

}  // namespace dsc
