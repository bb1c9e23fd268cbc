// The end points of a scan's beams, for Reading::prev_end / next_end (plugin
// ABI 4): what a laser model needs to estimate the direction of the surface a
// beam hit from the neighbouring returns of the same scan (docs/sensors.md).
//
// The replay loop calls compute() once per scan and fill() once per reading:
//
//   BeamEnds ends;                          // one per run: storage is reused
//   ends.compute(scan.robot, device, scan.ranges);
//   for (b ...) { Reading r; ...; ends.fill(b, r); }
//
// Beam b's end point is its world position, compose(robot, device.beams[b]),
// plus range·(cos θ, sin θ) with θ that pose's heading — the point the
// reading's model computes as pose + range·u (bearing 0, as the replay
// loop builds readings). A beam has no end point (NaN) when its range is not
// finite, below the device's min_range_m or at/after its max_range_m (the
// replay's no-echo rule).
//
// fill(b): for a beam with an end point h, prev_end is the end point of the
// first beam b − j, j = 1 … max_steps, with |end − h| ≥ min_spacing; the
// search stops at the first or last beam, at a beam without an end
// point, or after max_steps beams, and then takes the last end point it
// passed (NaN if none: b − 1 has none). next_end likewise with b + j. A
// spacing of a few cells makes the direction of the chord robust to range
// noise (a 1 cm error over 0.2 m is 3°, over the 8 mm between adjacent
// beams at 0.9 m it is 50°). For a beam without an end point, prev_end and
// next_end are the end points of b − 1 and b + 1 (NaN where they have none).
// Beams are in the device's order; a sonar ring does not wrap around.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "dsc/grid.hpp"
#include "dsc/scan.hpp"
#include "dsc/sensor_model.hpp"

namespace dsc {

class BeamEnds {
 public:
  static constexpr double kMinSpacing = 0.2;  // metres
  static constexpr long kMaxSteps = 8;        // beams

  BeamEnds() = default;
  // min_spacing in metres; ≤ 0: the adjacent beams (b ± 1) always.
  BeamEnds(double min_spacing, long max_steps) : min_spacing_(min_spacing), max_steps_(max_steps) {}

  // The end points of the beams of one scan. ranges.size() must equal
  // device.beams.size() (the replay checks it first); extra ranges or beams
  // are ignored. Allocates only when a scan has more beams than any before.
  void compute(const Pose2& robot, const Device& device, std::span<const float> ranges);

  // Sets r.prev_end and r.next_end for the reading of beam b of the last
  // computed scan (the rule above; NaN where there is no neighbour, and
  // both NaN for b ≥ size()). No allocation.
  void fill(std::size_t b, Reading& r) const noexcept;

  // The reading of beam b of the last computed scan as the replay builds it
  // (integrate_scan): pose(b), direction(b), the range — at or after
  // device.max_range_m a no-echo reading at max_range_m — and the
  // neighbouring returns (fill()); time, sensor and index are left for the
  // caller. For a beam that has a reading: `range` (the scan's) finite and
  // ≥ device.min_range_m, and `device` the one given to compute().
  [[nodiscard]] Reading reading(std::size_t b, double range, const Device& device) const noexcept {
    Reading r;
    r.pose = pose(b);  // compose(robot, device.beams[b])
    r.direction = direction(b);
    r.no_echo = range >= device.max_range_m;
    r.range = r.no_echo ? device.max_range_m : range;
    fill(b, r);
    return r;
  }

  // The end point of beam b (NaN when it has none); b < size().
  [[nodiscard]] Point2 end(std::size_t b) const noexcept { return ends_[b]; }
  // Beam b's world pose, compose(robot, device.beams[b]) (the same bits; the
  // robot's cos and sin are computed once per scan); b < size().
  [[nodiscard]] const Pose2& pose(std::size_t b) const noexcept { return beams_[b].pose; }
  // Reading::direction for beam b's reading with that pose and bearing 0:
  // (cos a, sin a) of a = pose(b).theta + 0.0, the values the model would
  // compute; NaN when the range is not finite or below min_range_m (no
  // reading). The same cos and sin give the end point. b < size().
  [[nodiscard]] Point2 direction(std::size_t b) const noexcept { return beams_[b].direction; }
  [[nodiscard]] std::size_t size() const noexcept { return size_; }

 private:
  struct Beam {
    Pose2 pose;
    Point2 direction;
    // The beams fill() may search on either side: how many consecutive
    // beams before (after) this one have end points, at most max_steps.
    long before = 0;
    long after = 0;
  };
  std::vector<Point2> ends_;
  std::vector<Beam> beams_;
  std::size_t size_ = 0;
  double min_spacing_ = kMinSpacing;
  long max_steps_ = kMaxSteps;
};

}  // namespace dsc
