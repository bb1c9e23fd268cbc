#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <map>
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

// Parses an optional trailing timestamp; logs' clocks are unreliable, so a
// malformed one is not an error.
double optional_time(const std::vector<Token>& t, std::size_t i) {
  if (i >= t.size()) return 0.0;
  double v = 0.0;
  const std::string_view s = t[i].text;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  return ec == std::errc() && std::isfinite(v) ? v : 0.0;
}

// A coordinate beyond this is not a robot pose (docs/data.md, Limits).
constexpr double kMaxCoordinate = 1e7;

double coordinate(const Fields& f, std::size_t i, const char* name) {
  const double v = f.finite(i, name);
  if (std::fabs(v) > kMaxCoordinate) {
    f.fail(i, std::string("field ") + name + " = " + std::string(f.text(i)) +
                  " is outside ±1e7 m (docs/data.md, Limits)");
  }
  return v;
}

Pose2 pose_at(const Fields& f, std::size_t i) {
  const double x = coordinate(f, i, "x");
  const double y = coordinate(f, i + 1, "y");
  return Pose2{x, y, wrap_angle(f.finite(i + 2, "theta"))};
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

// One laser message as parsed, before it is bound to a device.
struct CarmenReader::PendingScan {
  Family family;
  int laser;
  int line;
  BeamConfig config;
  Scan scan;  // robot pose, ranges, time, source_line; device set at the end
};

namespace {

using Pending = CarmenReader::PendingScan;

// The n ranges from field ranges_i, the laser pose at pose_i and the robot
// (odometry) pose after it — p's pose is one of the two — and the optional
// timestamp at time_i.
void read_scan_fields(const Fields& f, const std::vector<Token>& tokens, std::size_t ranges_i,
                      long n, std::size_t pose_i, std::size_t time_i, bool use_odometry,
                      Pending& p) {
  read_ranges(f, ranges_i, n, p.scan.ranges);
  const Pose2 laser = pose_at(f, pose_i);
  const Pose2 robot = pose_at(f, pose_i + 3);
  p.scan.robot = use_odometry ? robot : laser;
  p.scan.time = optional_time(tokens, time_i);
}

// An old-format FLASER / RLASER message into p: n ranges, then the laser
// pose, the robot (odometry) pose and an optional timestamp.
void parse_flaser(const Fields& f, const std::vector<Token>& tokens, std::string_view msg,
                  bool use_odometry, Pending& p) {
  p.family = kFlaser;
  p.laser = msg == "FLASER" ? 1 : 2;
  f.require(2, msg);
  const long n = beam_count(f, 1, msg);
  const std::size_t pose_i = 2 + static_cast<std::size_t>(n);
  expect_fields(f, pose_i + 6, pose_i + 9, msg, n);
  read_scan_fields(f, tokens, 2, n, pose_i, pose_i + 6, use_odometry, p);
  p.config = BeamConfig{n, -kPi / 2.0, guess_increment(n), 0.0};
}

// A new-format ROBOTLASERn / RAWLASERn message into p: the beam
// configuration, n ranges, m remissions, then (ROBOTLASER) the laser and
// robot poses or (RAWLASER) nothing, the pose being the latest ODOM. Returns
// false, counting it in `skipped`, for a laser id outside 1..kMaxLaser or a
// RAWLASER before any ODOM.
bool parse_new_laser(const Fields& f, const std::vector<Token>& tokens, std::string_view msg,
                     const std::optional<Pose2>& odom, bool use_odometry, Pending& p,
                     std::int64_t& skipped) {
  const bool robot_msg = msg.starts_with("ROBOTLASER");
  const std::string_view id = msg.substr(robot_msg ? 10 : 8);
  if (id.size() != 1 || id[0] < '1' || id[0] > '0' + kMaxLaser) {
    ++skipped;
    return false;
  }
  p.family = robot_msg ? kRobotLaser : kRawLaser;
  p.laser = id[0] - '0';
  f.require(10, msg);
  BeamConfig c;
  c.start = f.finite(2, "start_angle");
  c.increment = f.finite(4, "angular_resolution");
  c.max_range = f.finite(5, "maximum_range");
  if (std::fabs(c.start) > 4.0 * kPi) f.fail(2, "start_angle outside ±4π rad");
  if (std::fabs(c.increment) > 2.0 * kPi) f.fail(4, "angular_resolution outside ±2π rad");
  if (c.max_range < 0.0 || c.max_range > 1e4) {
    f.fail(5, "maximum_range " + std::string(f.text(5)) + " is outside 0..10000 m");
  }
  const long n = beam_count(f, 8, msg);
  c.beams = n;
  const std::size_t rem_i = 9 + static_cast<std::size_t>(n);
  f.require(rem_i + 1, msg);
  const long m = f.integer(rem_i, "num_remissions");
  if (m < 0 || m > kMaxBeams) f.fail(rem_i, "remission count out of range");
  const std::size_t tail = rem_i + 1 + static_cast<std::size_t>(m);
  if (robot_msg) {
    expect_fields(f, tail + 11, tail + 14, msg, n);
    read_scan_fields(f, tokens, 9, n, tail, tail + 11, use_odometry, p);
  } else {
    expect_fields(f, tail, tail + 3, msg, n);
    read_ranges(f, 9, n, p.scan.ranges);
    p.scan.time = optional_time(tokens, tail);
    if (!odom) {
      ++skipped;  // no pose yet
      return false;
    }
    p.scan.robot = *odom;
  }
  p.config = c;
  return true;
}

// One laser message of the log as a Pending scan, or nothing (a comment,
// PARAM, ODOM or a message that carries no usable scan; `skipped` counts the
// latter). `odom` is the latest ODOM pose (for RAWLASER).
std::optional<Pending> parse_line(const LineReader& reader, std::vector<Token>& tokens,
                                  std::optional<Pose2>& odom, bool use_odometry,
                                  std::map<std::string, std::string>* params,
                                  std::int64_t& skipped) {
  io_detail::split(reader.line(), tokens);
  if (tokens.empty() || tokens[0].text.front() == '#') return std::nullopt;
  const Fields f(reader, tokens);
  const std::string_view msg = tokens[0].text;

  if (msg == "PARAM") {
    if (params != nullptr && tokens.size() >= 3) {
      (*params)[std::string(tokens[1].text)] = std::string(tokens[2].text);
    }
    return std::nullopt;
  }
  if (msg == "ODOM") {
    f.require(4, "ODOM");
    odom = pose_at(f, 1);
    return std::nullopt;
  }

  Pending p{};
  p.line = reader.line_no();
  p.scan.source_line = reader.line_no();
  if (msg == "FLASER" || msg == "RLASER") {
    parse_flaser(f, tokens, msg, use_odometry, p);
  } else if (msg.starts_with("ROBOTLASER") || msg.starts_with("RAWLASER")) {
    if (!parse_new_laser(f, tokens, msg, odom, use_odometry, p, skipped)) return std::nullopt;
  } else {
    ++skipped;  // NEFF, SYNC, TRUEPOS, SONAR, ... carry no laser scan
    return std::nullopt;
  }
  return p;
}

}  // namespace

// The streaming state: a reader positioned after the last scan delivered.
struct CarmenReader::Stream {
  explicit Stream(const std::filesystem::path& path) : reader(path) {}
  LineReader reader;
  std::vector<Token> tokens;
  std::optional<Pose2> odom;
};

CarmenReader::~CarmenReader() = default;

CarmenReader::CarmenReader(const std::filesystem::path& path, const CarmenOptions& options)
    : path_(path), options_(options) {
  LineReader reader(path);
  std::vector<Token> tokens;
  std::vector<Pending> pending;
  std::optional<Pose2> odom;
  std::array<std::array<bool, kMaxLaser + 1>, kFamilies> present{};
  bool any_line = false;
  const bool use_odometry = options.pose == CarmenOptions::PoseSource::kOdometry;

  // The look-ahead: up to kCarmenLookaheadScans laser messages or
  // kCarmenLookaheadBytes of text. A log that fits is held in memory; a
  // longer one is streamed (devices are defined by the look-ahead).
  std::size_t bytes = 0;
  while (reader.next()) {
    any_line = true;
    bytes += reader.line().size() + 1;
    std::optional<Pending> p = parse_line(reader, tokens, odom, use_odometry, &params_, skipped_);
    if (p) {
      present[static_cast<std::size_t>(p->family)][static_cast<std::size_t>(p->laser)] = true;
      pending.push_back(std::move(*p));
    }
    if (pending.size() >= kCarmenLookaheadScans || bytes >= kCarmenLookaheadBytes) {
      streaming_ = true;
      break;
    }
  }

  if (!any_line) throw DataError(Location{path_.string(), 1, 0}, "empty file");

  // One message family per laser: the first of ROBOTLASER, FLASER/RLASER,
  // RAWLASER that the log (its look-ahead, for a streamed log) has.
  chosen_.fill(-1);
  device_of_.fill(-1);
  for (int k = 1; k <= kMaxLaser; ++k) {
    for (int fam = 0; fam < kFamilies; ++fam) {
      if (present[static_cast<std::size_t>(fam)][static_cast<std::size_t>(k)]) {
        chosen_[static_cast<std::size_t>(k)] = fam;
        break;
      }
    }
  }

  Scan scan;
  for (Pending& p : pending) {
    if (accept(p, &scan) && !streaming_) scans_.push_back(std::move(scan));
  }
  if (devices_.empty()) {
    throw DataError(Location{path_.string(), reader.line_no(), 0},
                    "no laser scans (FLASER, RLASER, ROBOTLASERk, or RAWLASERk after an ODOM)");
  }
  if (streaming_) {
    skipped_ = 0;  // counted again as the stream is read
    stream_ = std::make_unique<Stream>(path_);
  }
}

bool CarmenReader::accept(Pending& p, Scan* out) {
  const auto k = static_cast<std::size_t>(p.laser);
  if (chosen_[k] != p.family) {
    ++skipped_;
    return false;
  }
  if (device_of_[k] < 0) {
    if (streaming_ && stream_) {
      ++skipped_;  // a laser first seen after the look-ahead has no device
      return false;
    }
    const auto param = [&](const char* name) {
      const auto it = params_.find(name);
      if (it == params_.end()) return 0.0;
      double v = 0.0;
      const auto [ptr, ec] =
          std::from_chars(it->second.data(), it->second.data() + it->second.size(), v);
      return ec == std::errc() && std::isfinite(v) ? v : 0.0;
    };
    const bool use_odometry = options_.pose == CarmenOptions::PoseSource::kOdometry;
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
    if (options_.max_range_m > 0.0) {
      d.max_range_m = options_.max_range_m;
    } else if (p.family == kFlaser) {
      d.max_range_m = kCarmenFlaserMaxRange;
    } else {
      d.max_range_m = p.config.max_range > 0.0 ? p.config.max_range : kCarmenFlaserMaxRange;
    }
    d.min_range_m = options_.min_range_m;
    device_of_[k] = static_cast<int>(devices_.size());
    configs_[k] = {static_cast<double>(p.config.beams), p.config.start, p.config.increment};
    devices_.push_back(std::move(d));
  } else {
    const auto& c = configs_[k];
    const char* name = family_name(static_cast<Family>(p.family), p.laser);
    if (static_cast<double>(p.config.beams) != c[0]) {
      throw DataError(Location{path_.string(), p.line, 0},
                      std::string("wrong beam count: ") + name + " has " +
                          std::to_string(p.config.beams) + " beams, earlier scans of this laser " +
                          std::to_string(static_cast<long>(c[0])));
    }
    if (std::fabs(p.config.start - c[1]) > 1e-6 || std::fabs(p.config.increment - c[2]) > 1e-9) {
      throw DataError(Location{path_.string(), p.line, 0},
                      std::string(name) + ": start angle or resolution differs from earlier scans");
    }
  }
  p.scan.device = static_cast<std::uint16_t>(device_of_[k]);
  if (options_.poses_corrected) p.scan.robot_true = p.scan.robot;
  if (out != nullptr) *out = std::move(p.scan);
  return true;
}

bool CarmenReader::read_next(Stream& st, Scan& out) {
  const bool use_odometry = options_.pose == CarmenOptions::PoseSource::kOdometry;
  while (st.reader.next()) {
    std::optional<Pending> p =
        parse_line(st.reader, st.tokens, st.odom, use_odometry, nullptr, skipped_);
    if (p && accept(*p, &out)) return true;
  }
  return false;
}

bool CarmenReader::next(Scan& out) {
  if (streaming_) return read_next(*stream_, out);
  return next_held_scan(scans_, cursor_, out);
}

const std::vector<Scan>& CarmenReader::scans() {
  if (streaming_ && scans_.empty()) {
    Stream st(path_);
    const std::int64_t skipped = skipped_;
    Scan s;
    while (read_next(st, s)) scans_.push_back(s);
    skipped_ = skipped;
  }
  return scans_;
}

void CarmenReader::rewind() {
  cursor_ = 0;
  if (streaming_) {
    skipped_ = 0;
    stream_ = std::make_unique<Stream>(path_);
  }
}

}  // namespace dsc
