#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <numbers>
#include <optional>
#include <string_view>

#include "dsc/carmen.hpp"
#include "io/carmen_lines.hpp"

namespace dsc {

namespace {

using io_detail::Fields;
using io_detail::LineReader;
using io_detail::Token;
using io_detail::wrap_angle;

constexpr double kPi = std::numbers::pi;
constexpr int kMaxLaser = 4;
constexpr long kMaxBeams = 100000;

// Message families, in order of preference for one laser.
enum Family { kRobotLaser = 0, kFlaser = 1, kRawLaser = 2, kFamilies = 3 };

const char* family_name(Family f, int laser) {
  static const std::array<std::array<const char*, kMaxLaser + 1>, kFamilies> names = {{
      {"", "ROBOTLASER1", "ROBOTLASER2", "ROBOTLASER3", "ROBOTLASER4"},
      {"", "FLASER", "RLASER", "FLASER", "FLASER"},
      {"", "RAWLASER1", "RAWLASER2", "RAWLASER3", "RAWLASER4"},
  }};
  return names[static_cast<std::size_t>(f)][static_cast<std::size_t>(laser)];
}

// CARMEN's guesses for FLASER/RLASER lines (carmen_laser_guess_fov /
// carmen_laser_guess_angle_increment): a SICK LMS starting at −90°.
double guess_increment(long n) {
  if (n == 181 || n == 180) return kPi / 180.0;
  if (n == 361 || n == 360) return kPi / 360.0;
  if (n == 401 || n == 400) return kPi / 720.0;
  return n > 1 ? kPi / static_cast<double>(n - 1) : 0.0;
}

struct BeamConfig {
  long beams = 0;
  double start = 0.0;      // radians, first beam relative to the laser heading
  double increment = 0.0;  // radians between beams
  double max_range = 0.0;  // metres (ROBOTLASER/RAWLASER field; 0 for FLASER)
};

struct Pending {
  Family family;
  int laser;
  int line;
  BeamConfig config;
  Scan scan;  // robot pose, ranges, time, source_line; device set at the end
};

// Parses an optional trailing timestamp; logs' clocks are unreliable, so a
// malformed one is not an error.
double optional_time(const std::vector<Token>& t, std::size_t i) {
  if (i >= t.size()) return 0.0;
  double v = 0.0;
  const std::string_view s = t[i].text;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  return ec == std::errc() && std::isfinite(v) ? v : 0.0;
}

Pose2 pose_at(const Fields& f, std::size_t i) {
  return Pose2{f.finite(i, "x"), f.finite(i + 1, "y"), wrap_angle(f.finite(i + 2, "theta"))};
}

void read_ranges(const Fields& f, std::size_t first, long n, std::vector<float>& out) {
  out.resize(static_cast<std::size_t>(n));
  for (long b = 0; b < n; ++b) {
    out[static_cast<std::size_t>(b)] =
        f.range(first + static_cast<std::size_t>(b), static_cast<std::size_t>(b));
  }
}

long beam_count(const Fields& f, std::size_t i, std::string_view msg) {
  const long n = f.integer(i, "num_readings");
  if (n < 1 || n > kMaxBeams) {
    f.fail(i, std::string(msg) + ": beam count " + std::to_string(n) + " out of range 1.." +
                  std::to_string(kMaxBeams));
  }
  return n;
}

void expect_fields(const Fields& f, std::size_t a, std::size_t b, std::string_view msg, long n) {
  if (f.size() == a || f.size() == b) return;
  if (f.size() < a) f.require(a, msg);
  f.fail(std::min(f.size(), b) - 1, "wrong beam count: " + std::string(msg) + " declares " +
                                        std::to_string(n) + " beams, so the line must have " +
                                        std::to_string(a) + " or " + std::to_string(b) +
                                        " fields, found " + std::to_string(f.size()));
}

}  // namespace

CarmenReader::~CarmenReader() = default;

CarmenReader::CarmenReader(const std::filesystem::path& path, const CarmenOptions& options)
    : path_(path) {
  LineReader reader(path);
  std::vector<Token> tokens;
  std::vector<Pending> pending;
  std::optional<Pose2> odom;
  std::array<std::array<bool, kMaxLaser + 1>, kFamilies> present{};
  bool any_line = false;
  const bool use_odometry = options.pose == CarmenOptions::PoseSource::kOdometry;

  while (reader.next()) {
    any_line = true;
    io_detail::split(reader.line(), tokens);
    if (tokens.empty() || tokens[0].text.front() == '#') continue;
    const Fields f(reader, tokens);
    const std::string_view msg = tokens[0].text;

    if (msg == "PARAM") {
      if (tokens.size() >= 3) params_[std::string(tokens[1].text)] = std::string(tokens[2].text);
      continue;
    }
    if (msg == "ODOM") {
      f.require(4, "ODOM");
      odom = pose_at(f, 1);
      continue;
    }

    Pending p{};
    p.line = reader.line_no();
    p.scan.source_line = reader.line_no();
    if (msg == "FLASER" || msg == "RLASER") {
      p.family = kFlaser;
      p.laser = msg == "FLASER" ? 1 : 2;
      f.require(2, msg);
      const long n = beam_count(f, 1, msg);
      const std::size_t pose_i = 2 + static_cast<std::size_t>(n);
      expect_fields(f, pose_i + 6, pose_i + 9, msg, n);
      read_ranges(f, 2, n, p.scan.ranges);
      const Pose2 laser = pose_at(f, pose_i);
      const Pose2 robot = pose_at(f, pose_i + 3);
      p.scan.robot = use_odometry ? robot : laser;
      p.scan.time = optional_time(tokens, pose_i + 6);
      p.config = BeamConfig{n, -kPi / 2.0, guess_increment(n), 0.0};
    } else if (msg.starts_with("ROBOTLASER") || msg.starts_with("RAWLASER")) {
      const bool robot_msg = msg.starts_with("ROBOTLASER");
      const std::string_view id = msg.substr(robot_msg ? 10 : 8);
      if (id.size() != 1 || id[0] < '1' || id[0] > '0' + kMaxLaser) {
        ++skipped_;
        continue;
      }
      p.family = robot_msg ? kRobotLaser : kRawLaser;
      p.laser = id[0] - '0';
      f.require(10, msg);
      BeamConfig c;
      c.start = f.finite(2, "start_angle");
      c.increment = f.finite(4, "angular_resolution");
      c.max_range = f.finite(5, "maximum_range");
      const long n = beam_count(f, 8, msg);
      c.beams = n;
      const std::size_t rem_i = 9 + static_cast<std::size_t>(n);
      f.require(rem_i + 1, msg);
      const long m = f.integer(rem_i, "num_remissions");
      if (m < 0 || m > kMaxBeams) f.fail(rem_i, "remission count out of range");
      const std::size_t tail = rem_i + 1 + static_cast<std::size_t>(m);
      if (robot_msg) {
        expect_fields(f, tail + 11, tail + 14, msg, n);
        read_ranges(f, 9, n, p.scan.ranges);
        const Pose2 laser = pose_at(f, tail);
        const Pose2 robot = pose_at(f, tail + 3);
        p.scan.robot = use_odometry ? robot : laser;
        p.scan.time = optional_time(tokens, tail + 11);
      } else {
        expect_fields(f, tail, tail + 3, msg, n);
        read_ranges(f, 9, n, p.scan.ranges);
        p.scan.time = optional_time(tokens, tail);
        if (!odom) {
          ++skipped_;  // no pose yet
          continue;
        }
        p.scan.robot = *odom;
      }
      p.config = c;
    } else {
      ++skipped_;  // NEFF, SYNC, TRUEPOS, SONAR, ... carry no laser scan
      continue;
    }
    present[static_cast<std::size_t>(p.family)][static_cast<std::size_t>(p.laser)] = true;
    pending.push_back(std::move(p));
  }

  if (!any_line) throw DataError(Location{path_.string(), 1, 0}, "empty file");

  // One message family per laser: the first of ROBOTLASER, FLASER/RLASER,
  // RAWLASER that the log has.
  std::array<int, kMaxLaser + 1> chosen{};
  chosen.fill(-1);
  std::array<int, kMaxLaser + 1> device_of{};
  device_of.fill(-1);
  for (int k = 1; k <= kMaxLaser; ++k) {
    for (int fam = 0; fam < kFamilies; ++fam) {
      if (present[static_cast<std::size_t>(fam)][static_cast<std::size_t>(k)]) {
        chosen[static_cast<std::size_t>(k)] = fam;
        break;
      }
    }
  }

  const auto param = [&](const char* name) {
    const auto it = params_.find(name);
    if (it == params_.end()) return 0.0;
    double v = 0.0;
    const auto [p, ec] =
        std::from_chars(it->second.data(), it->second.data() + it->second.size(), v);
    return ec == std::errc() && std::isfinite(v) ? v : 0.0;
  };

  std::array<BeamConfig, kMaxLaser + 1> configs{};
  for (Pending& p : pending) {
    const auto k = static_cast<std::size_t>(p.laser);
    if (chosen[k] != p.family) {
      ++skipped_;
      continue;
    }
    if (device_of[k] < 0) {
      // The first scan of a laser defines its device.
      Device d;
      d.name = k == 1 ? "laser" : (k == 2 ? "rearlaser" : "laser" + std::to_string(k));
      d.kind = "laser";
      // Mounting pose: at the robot origin if the scan pose is the laser's own
      // pose; otherwise at CARMEN's offsets (rear laser facing backwards).
      Pose2 mount;
      if (use_odometry || p.family == kRawLaser) {
        if (k == 1) mount = Pose2{param("robot_frontlaser_offset"), 0.0, 0.0};
        if (k == 2) mount = Pose2{-param("robot_rearlaser_offset"), 0.0, kPi};
      }
      d.beams.resize(static_cast<std::size_t>(p.config.beams));
      for (long b = 0; b < p.config.beams; ++b) {
        d.beams[static_cast<std::size_t>(b)] =
            Pose2{mount.x, mount.y,
                  mount.theta + p.config.start + static_cast<double>(b) * p.config.increment};
      }
      if (options.max_range_m > 0.0) {
        d.max_range_m = options.max_range_m;
      } else if (p.family == kFlaser) {
        d.max_range_m = kCarmenFlaserMaxRange;
      } else {
        d.max_range_m = p.config.max_range > 0.0 ? p.config.max_range : kCarmenFlaserMaxRange;
      }
      d.min_range_m = options.min_range_m;
      device_of[k] = static_cast<int>(devices_.size());
      configs[k] = p.config;
      devices_.push_back(std::move(d));
    } else {
      const BeamConfig& c = configs[k];
      const char* name = family_name(static_cast<Family>(p.family), p.laser);
      if (p.config.beams != c.beams) {
        throw DataError(Location{path_.string(), p.line, 0},
                        std::string("wrong beam count: ") + name + " has " +
                            std::to_string(p.config.beams) +
                            " beams, earlier scans of this laser " + std::to_string(c.beams));
      }
      if (std::fabs(p.config.start - c.start) > 1e-6 ||
          std::fabs(p.config.increment - c.increment) > 1e-9) {
        throw DataError(
            Location{path_.string(), p.line, 0},
            std::string(name) + ": start angle or resolution differs from earlier scans");
      }
    }
    p.scan.device = static_cast<std::uint16_t>(device_of[k]);
    if (options.poses_corrected) p.scan.robot_true = p.scan.robot;
    scans_.push_back(std::move(p.scan));
  }
  if (scans_.empty()) {
    throw DataError(Location{path_.string(), reader.line_no(), 0},
                    "no laser scans (FLASER, RLASER, ROBOTLASERk, or RAWLASERk after an ODOM)");
  }
}

bool CarmenReader::next(Scan& out) {
  if (cursor_ >= scans_.size()) return false;
  const Scan& s = scans_[cursor_++];
  out.time = s.time;
  out.robot = s.robot;
  out.robot_true = s.robot_true;
  out.device = s.device;
  out.ranges.assign(s.ranges.begin(), s.ranges.end());
  out.source_line = s.source_line;
  return true;
}

}  // namespace dsc
