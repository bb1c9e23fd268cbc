// The corrected path, segments and poses of a real-data study's runs
// (pose_variants.hpp has the rules).
#include "dsc/pose_variants.hpp"

#include <cmath>
#include <numbers>

#include "dsc/error.hpp"

namespace dsc {

namespace {

double wrap(double a) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  a = std::remainder(a, kTwoPi);
  return a <= -std::numbers::pi ? a + kTwoPi : a;
}

// inverse(p) ∘ p = identity.
Pose2 inverse(const Pose2& p) {
  const double c = std::cos(p.theta);
  const double s = std::sin(p.theta);
  return Pose2{-c * p.x - s * p.y, s * p.x - c * p.y, -p.theta};
}

// a⁻¹ ∘ b: b in a's frame.
Pose2 relative(const Pose2& a, const Pose2& b) { return compose(inverse(a), b); }

double distance(const Pose2& a, const Pose2& b) { return std::hypot(b.x - a.x, b.y - a.y); }

// A log held in memory as a source (scans [first, end) with given poses).
class VariantSource final : public ScanSource {
 public:
  VariantSource(PosedLog log, std::vector<Pose2> poses, std::size_t first)
      : log_(std::move(log)), poses_(std::move(poses)), first_(first) {}
  const std::vector<Device>& devices() const override { return log_.devices; }
  bool next(Scan& out) override {
    if (cursor_ >= poses_.size()) return false;
    const std::size_t k = first_ + cursor_;
    const Scan& s = log_.scans[k];
    out.time = s.time;
    out.robot = poses_[cursor_];
    out.robot_true = log_.truth[k];
    out.device = s.device;
    out.ranges.assign(s.ranges.begin(), s.ranges.end());
    out.source_line = s.source_line;
    ++cursor_;
    return true;
  }
  std::string description() const override { return log_.description; }

 private:
  PosedLog log_;
  std::vector<Pose2> poses_;
  std::size_t first_;
  std::size_t cursor_ = 0;
};

}  // namespace

std::vector<std::optional<Pose2>> corrected_path(const std::vector<Scan>& scans) {
  std::vector<std::optional<Pose2>> truth(scans.size());
  std::optional<std::size_t> prev;
  for (std::size_t j = 0; j < scans.size(); ++j) {
    if (!scans[j].robot_true) continue;
    truth[j] = scans[j].robot_true;
    if (prev && j > *prev + 1) {
      const std::size_t i = *prev;
      const Pose2& ti = *scans[i].robot_true;
      const Pose2& tj = *scans[j].robot_true;
      // The log's own travel from i to each scan up to j.
      std::vector<double> travel(j - i + 1, 0.0);
      for (std::size_t k = i + 1; k <= j; ++k) {
        travel[k - i] = travel[k - i - 1] + distance(scans[k - 1].robot, scans[k].robot);
      }
      const double total = travel.back();
      for (std::size_t k = i + 1; k < j; ++k) {
        const double f = total > 0.0 ? travel[k - i] / total
                                     : static_cast<double>(k - i) / static_cast<double>(j - i);
        const Pose2 fwd = compose(ti, relative(scans[i].robot, scans[k].robot));
        const Pose2 bwd = compose(tj, relative(scans[j].robot, scans[k].robot));
        truth[k] = Pose2{fwd.x + f * (bwd.x - fwd.x), fwd.y + f * (bwd.y - fwd.y),
                         wrap(fwd.theta + f * wrap(bwd.theta - fwd.theta))};
      }
    }
    prev = j;
  }
  return truth;
}

PosedLog load_posed_log(ScanSource& source) {
  PosedLog log;
  log.devices = source.devices();
  log.description = source.description();
  Scan s;
  while (source.next(s)) log.scans.push_back(s);
  if (log.scans.empty()) throw DataError(Location{log.description}, "the source has no scans");
  log.truth = corrected_path(log.scans);
  return log;
}

LogSegment corrected_span(const PosedLog& log) {
  LogSegment span{0, log.scans.size(), -1};
  std::size_t first = log.scans.size();
  std::size_t last = 0;
  for (std::size_t k = 0; k < log.scans.size(); ++k) {
    if (!log.scans[k].robot_true) continue;
    first = std::min(first, k);
    last = k;
  }
  if (first < log.scans.size()) span = LogSegment{first, last + 1, -1};
  return span;
}

std::vector<LogSegment> cut_segments(const PosedLog& log, double length_m, int count) {
  std::vector<LogSegment> all;
  const LogSegment span = corrected_span(log);
  std::size_t start = span.first;
  while (start < span.end && log.scans[start].robot_true) {
    double travel = 0.0;
    std::size_t k = start + 1;
    for (; k < span.end; ++k) {
      travel += distance(*log.truth[k - 1], *log.truth[k]);
      if (travel > length_m) break;
    }
    if (k >= span.end) break;  // the last piece is shorter than length_m
    all.push_back(LogSegment{start, k + 1, static_cast<int>(all.size())});
    start = k + 1;
    while (start < span.end && !log.scans[start].robot_true) ++start;
  }
  if (count <= 0 || all.size() <= static_cast<std::size_t>(count)) return all;
  std::vector<LogSegment> kept;
  const std::size_t n = all.size();
  for (int i = 0; i < count; ++i) {
    const std::size_t idx = count == 1 ? 0
                                       : static_cast<std::size_t>(std::lround(
                                             static_cast<double>(i) * static_cast<double>(n - 1) /
                                             static_cast<double>(count - 1)));
    kept.push_back(all[idx]);
  }
  return kept;
}

std::vector<Pose2> variant_poses(const PosedLog& log, const RunVariant& v,
                                 const OdometryAlphas& alpha) {
  std::vector<Pose2> poses;
  poses.reserve(v.end_scan - v.first_scan);
  for (std::size_t k = v.first_scan; k < v.end_scan; ++k) {
    const Scan& s = log.scans[k];
    switch (v.poses) {
      case PoseMode::kLog:
        poses.push_back(s.robot);
        break;
      case PoseMode::kCorrected:
        if (!log.truth[k]) {
          throw DataError(Location{log.description, static_cast<int>(s.source_line)},
                          "scan has no corrected pose (poses: corrected)");
        }
        poses.push_back(*log.truth[k]);
        break;
      case PoseMode::kOdometry: {
        const std::size_t first = v.first_scan;
        if (!log.truth[first]) {
          throw DataError(Location{log.description, static_cast<int>(log.scans[first].source_line)},
                          "the run's first scan has no corrected pose (poses: odometry)");
        }
        poses.push_back(compose(*log.truth[first], relative(log.scans[first].robot, s.robot)));
        break;
      }
    }
  }
  if (v.severity && *v.severity > 0.0) {
    OdometryAlphas a = alpha;
    for (double& x : a) x *= *v.severity;
    NoisyOdometry noise(a, v.noise_seed);
    for (Pose2& p : poses) p = noise.next(p);
  }
  return poses;
}

std::unique_ptr<ScanSource> make_variant_source(std::unique_ptr<ScanSource> inner,
                                                const RunConfig& entry, const RunVariant& v) {
  if (!v.active) return inner;
  PosedLog log = load_posed_log(*inner);
  if (v.end_scan > log.scans.size() || v.first_scan >= v.end_scan) {
    throw DataError(Location{log.description}, "the log changed since the run was planned (scans " +
                                                   std::to_string(v.first_scan) + ".." +
                                                   std::to_string(v.end_scan) + " of " +
                                                   std::to_string(log.scans.size()) + ")");
  }
  const OdometryAlphas alpha =
      entry.odometry_noise ? entry.odometry_noise->alpha : OdometryAlphas{};
  std::vector<Pose2> poses = variant_poses(log, v, alpha);
  return std::make_unique<VariantSource>(std::move(log), std::move(poses), v.first_scan);
}

}  // namespace dsc
