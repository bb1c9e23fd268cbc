#include <cmath>

#include "dsc/carmen.hpp"
#include "dsc/error.hpp"
#include "io/carmen_lines.hpp"

namespace dsc {

namespace {

// The inverse of a rigid transform: inverse(p) ∘ p = identity.
Pose2 inverse(const Pose2& p) {
  const double c = std::cos(p.theta);
  const double s = std::sin(p.theta);
  return Pose2{-c * p.x - s * p.y, s * p.x - c * p.y, -p.theta};
}

bool same_ranges(const Scan& a, const Scan& b, double tol) {
  if (a.ranges.size() != b.ranges.size()) return false;
  for (std::size_t i = 0; i < a.ranges.size(); ++i) {
    if (std::fabs(static_cast<double>(a.ranges[i]) - static_cast<double>(b.ranges[i])) > tol) {
      return false;
    }
  }
  return true;
}

}  // namespace

CarmenPairedSource::~CarmenPairedSource() = default;

CarmenPairedSource::CarmenPairedSource(const std::filesystem::path& raw,
                                       const std::filesystem::path& corrected,
                                       const CarmenPairOptions& options)
    : description_(raw.string() + " + " + corrected.string()) {
  CarmenReader raw_log(raw, options.raw);
  CarmenReader cor_log(corrected, options.corrected);
  devices_ = raw_log.devices();
  scans_ = raw_log.scans();
  for (Scan& s : scans_) s.robot_true.reset();
  std::size_t from = 0;
  bool aligned = false;
  Pose2 transform;
  for (const Scan& c : cor_log.scans()) {
    std::size_t hit = scans_.size();
    for (std::size_t i = from; i < scans_.size(); ++i) {
      if (scans_[i].device == c.device && same_ranges(scans_[i], c, options.range_tolerance_m)) {
        hit = i;
        break;
      }
    }
    if (hit == scans_.size()) {
      if (unmatched_ == 0) first_unmatched_ = c.source_line;
      ++unmatched_;
      continue;
    }
    Scan& r = scans_[hit];
    if (!aligned) {
      transform = compose(r.robot, inverse(c.robot));
      aligned = true;
    }
    Pose2 t = compose(transform, c.robot);
    t.theta = io_detail::wrap_angle(t.theta);
    r.robot_true = t;
    max_drift_ = std::max(max_drift_, std::hypot(t.x - r.robot.x, t.y - r.robot.y));
    ++matched_;
    from = hit + 1;
  }
  if (matched_ == 0) {
    throw DataError(Location{corrected.string(), 0, 0},
                    "no scan of this log appears in " + raw.string() + " (ranges compared to " +
                        std::to_string(options.range_tolerance_m) + " m)");
  }
}

bool CarmenPairedSource::next(Scan& out) { return next_held_scan(scans_, cursor_, out); }

}  // namespace dsc
