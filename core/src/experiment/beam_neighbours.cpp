// BeamEnds: the end points of a scan's beams (dsc/beam_neighbours.hpp).
#include "dsc/beam_neighbours.hpp"

#include <algorithm>
#include <cmath>

namespace dsc {

void BeamEnds::compute(const Pose2& robot, const Device& device, std::span<const float> ranges) {
  size_ = std::min(ranges.size(), device.beams.size());
  if (ends_.size() < size_) {
    ends_.resize(size_);
    beams_.resize(size_);
  }
  const Point2 none{kNoNeighbour, kNoNeighbour};
  const double c = std::cos(robot.theta);
  const double s = std::sin(robot.theta);
  for (std::size_t b = 0; b < size_; ++b) {
    const double range = ranges[b];
    Beam& beam = beams_[b];
    beam.pose = compose(robot, c, s, device.beams[b]);
    if (!std::isfinite(range) || range < device.min_range_m) {
      beam.direction = none;
      ends_[b] = none;
      continue;
    }
    const Pose2& p = beam.pose;
    const double ux = std::cos(p.theta);
    const double uy = std::sin(p.theta);
    // sin(θ + 0.0) = sin(θ) + 0.0 (both +0 for θ = −0), and cos(θ + 0.0) =
    // cos(θ): what the model computes from pose.theta + bearing.
    beam.direction = Point2{ux, uy + 0.0};
    ends_[b] = range >= device.max_range_m ? none : Point2{p.x + range * ux, p.y + range * uy};
  }
  // The runs of beams with end points, capped at max_steps, both ways.
  const auto has_end = [this](std::size_t b) { return std::isfinite(ends_[b].x); };
  long run = 0;
  for (std::size_t b = 0; b < size_; ++b) {
    beams_[b].before = run;
    run = has_end(b) ? std::min(run + 1, max_steps_) : 0;
  }
  run = 0;
  for (std::size_t b = size_; b-- > 0;) {
    beams_[b].after = run;
    run = has_end(b) ? std::min(run + 1, max_steps_) : 0;
  }
}

void BeamEnds::fill(std::size_t b, Reading& r) const noexcept {
  const Point2 none{kNoNeighbour, kNoNeighbour};
  if (b >= size_) {
    r.prev_end = r.next_end = none;
    return;
  }
  const Point2 h = ends_[b];
  const auto valid = [](Point2 p) { return std::isfinite(p.x); };
  // Immediate neighbours for a beam without an end point.
  if (!valid(h) || min_spacing_ <= 0.0) {
    r.prev_end = b > 0 ? ends_[b - 1] : none;
    r.next_end = b + 1 < size_ ? ends_[b + 1] : none;
    return;
  }
  const double min2 = min_spacing_ * min_spacing_;
  // The search of the rule above over the `limit` beams on one side that
  // are on the scan and have end points (Beam::before / after): it stops at
  // the first end point at least min_spacing away, else takes the last one.
  const auto search = [&](const Point2* q, long step, long limit) {
    Point2 found = none;
    for (long j = 1; j <= limit; ++j) {
      found = q[step * j];
      const double dx = found.x - h.x;
      const double dy = found.y - h.y;
      if (dx * dx + dy * dy >= min2) break;
    }
    return found;
  };
  const Point2* here = ends_.data() + b;
  r.prev_end = search(here, -1, beams_[b].before);
  r.next_end = search(here, 1, beams_[b].after);
}

}  // namespace dsc
