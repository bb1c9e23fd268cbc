// CARMEN log reader (docs/design.md §7), as a dsc::ScanSource. Documented in
// docs/data.md.
//
// Reads old and new CARMEN logs, plain or gzip-compressed:
//   FLASER n r1..rn x y θ odom_x odom_y odom_θ [ts host ts]      (front laser)
//   RLASER  (same fields)                                          (rear laser)
//   ROBOTLASERk type start fov res max_range acc rem_mode n r1..rn m rem1..remm
//               lx ly lθ rx ry rθ tv rv fsd ssd turn_axis [ts host ts]
//   RAWLASERk   type start fov res max_range acc rem_mode n r1..rn m rem1..remm [ts host ts]
//   ODOM x y θ tv rv accel [ts host ts]                  (pose for RAWLASER scans)
//   PARAM name value ...                          (robot_frontlaser_offset, ...)
// Every other message (NEFF, SYNC, TRUEPOS, SONAR, ...) and '#' comments are
// skipped. Laser k = 1 is the front laser (FLASER, ROBOTLASER1, RAWLASER1),
// k = 2 the rear one (RLASER, ROBOTLASER2, RAWLASER2), k = 3, 4 more lasers;
// each becomes one Device. For one laser the reader uses ROBOTLASERk if the
// log has it, else FLASER/RLASER, else RAWLASERk (posed by the latest ODOM
// line before it in file order; scans before the first ODOM are skipped).
//
// Poses: FLASER/RLASER/ROBOTLASER scans are posed by the logged LASER pose
// (x y θ), with the device mounted at the robot origin, or — with
// pose = kOdometry — by the odometry/robot pose, the laser mounted at
// robot_frontlaser_offset (PARAM) ahead of it. Headings are wrapped to
// (−π, π] (logs do not wrap them). File order is time order: the logs'
// timestamps are unreliable (6 significant digits, zeros, wrapped) and are
// only copied to Scan::time.
//
// Beam directions: FLASER/RLASER carry no angles; like CARMEN, the reader
// assumes a SICK LMS: start −90°, and 1° (180/181 beams), 0.5° (360/361) or
// 0.25° (400/401) steps, else 180°/(n − 1). ROBOTLASER/RAWLASER carry start
// angle and resolution.
//
// Reading is streamed: the constructor reads a look-ahead of at most
// kCarmenLookaheadScans laser messages or kCarmenLookaheadBytes of text,
// which defines the devices (and the message family of each laser). A log
// that fits in the look-ahead is held in memory; a longer one is read line by
// line as next() is called, so memory does not grow with the log and a run
// that stops early (max_scans, max_distance_m) stops reading. In a streamed
// log, a laser first seen after the look-ahead is skipped, and an error
// after the look-ahead is thrown by next(). Malformed input throws
// dsc::DataError naming file:line:col; poses beyond ±1e7 m, ROBOTLASER /
// RAWLASER maximum ranges outside 0..10000 m are malformed.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "dsc/scan.hpp"

namespace dsc {

struct CarmenOptions {
  enum class PoseSource { kLaser, kOdometry };
  PoseSource pose = PoseSource::kLaser;
  // A range ≥ this is "no echo". 0 = automatic: the max_range field of
  // ROBOTLASER/RAWLASER messages, and kCarmenFlaserMaxRange for FLASER/RLASER.
  double max_range_m = 0.0;
  // A range below this is invalid (the replay drops it): SICK error codes.
  double min_range_m = 0.01;
  // The log's poses are corrected (SLAM) poses: Scan::robot_true = Scan::robot.
  bool poses_corrected = false;
};

// FLASER lines carry no maximum range. The real logs mark "no return" with
// 81.91 (8191 cm), 81.83/81.87 (SICK error codes), 51.05–51.16, 50.00 or
// 32.767, while real returns above 32 m exist only outdoors (freiburg-campus,
// up to ≈38 m). 32 m makes every sentinel a no-echo reading.
inline constexpr double kCarmenFlaserMaxRange = 32.0;

// The look-ahead of CarmenReader (docs/data.md, Limits).
inline constexpr std::size_t kCarmenLookaheadScans = 2000;
inline constexpr std::size_t kCarmenLookaheadBytes = 16u << 20;

class CarmenReader final : public ScanSource {
 public:
  explicit CarmenReader(const std::filesystem::path& path, const CarmenOptions& options = {});
  ~CarmenReader() override;

  [[nodiscard]] const std::vector<Device>& devices() const override { return devices_; }
  bool next(Scan& out) override;
  [[nodiscard]] std::string description() const override { return path_.string(); }

  // All scans, in file order (what next() walks through). For a streamed log
  // this reads the whole log into memory (CarmenPairedSource needs it).
  [[nodiscard]] const std::vector<Scan>& scans();
  // Back to the first scan.
  void rewind();
  // True if the log is longer than the look-ahead and is read as it goes.
  [[nodiscard]] bool streamed() const noexcept { return streaming_; }
  // PARAM lines: name → value (the last one wins).
  [[nodiscard]] const std::map<std::string, std::string>& params() const noexcept {
    return params_;
  }
  // Messages that were read but not used (other lasers' duplicates, RAWLASER
  // scans before the first ODOM, unknown message types); for a streamed log,
  // those read so far.
  [[nodiscard]] std::int64_t skipped_messages() const noexcept { return skipped_; }

  struct PendingScan;  // internal: one parsed laser message

 private:
  struct Stream;
  bool accept(PendingScan& p, Scan* out);
  bool read_next(Stream& st, Scan& out);

  std::filesystem::path path_;
  CarmenOptions options_;
  std::vector<Device> devices_;
  std::vector<Scan> scans_;  // the whole log if it fits the look-ahead
  std::map<std::string, std::string> params_;
  std::int64_t skipped_ = 0;
  std::size_t cursor_ = 0;
  bool streaming_ = false;
  std::unique_ptr<Stream> stream_;
  std::array<int, 5> chosen_{};                     // message family per laser 1..4 (-1: none)
  std::array<int, 5> device_of_{};                  // device index per laser (-1: none yet)
  std::array<std::array<double, 3>, 5> configs_{};  // beams, start, increment
};

// A raw-odometry log paired with a SLAM-corrected log of the same run (e.g.
// mit-csail.clf and csail-corrected.log.gz, where the corrected file keeps a
// subset of the raw scans): every scan of the raw log, posed by its raw
// odometry (Scan::robot), and — for the scans that also appear in the
// corrected log — the corrected pose as Scan::robot_true, expressed in the
// raw log's frame. Scans are matched by their ranges, never by timestamp: a
// corrected scan matches the next raw scan (in file order, after the
// previous match) whose ranges all agree within `range_tolerance_m` (the
// corrected files print 2 decimals). The frames are aligned on the first
// match: robot_true = T ∘ corrected with T = raw₀ ∘ corrected₀⁻¹.
struct CarmenPairOptions {
  CarmenOptions raw;        // how to read the raw log
  CarmenOptions corrected;  // how to read the corrected log
  double range_tolerance_m = 0.011;
};

class CarmenPairedSource final : public ScanSource {
 public:
  CarmenPairedSource(const std::filesystem::path& raw, const std::filesystem::path& corrected,
                     const CarmenPairOptions& options = {});
  ~CarmenPairedSource() override;

  [[nodiscard]] const std::vector<Device>& devices() const override { return devices_; }
  bool next(Scan& out) override;
  [[nodiscard]] std::string description() const override { return description_; }

  [[nodiscard]] const std::vector<Scan>& scans() const noexcept { return scans_; }
  void rewind() noexcept { cursor_ = 0; }
  // Corrected scans matched / not found in the raw log.
  [[nodiscard]] std::size_t matched() const noexcept { return matched_; }
  [[nodiscard]] std::size_t unmatched() const noexcept { return unmatched_; }
  // The largest distance between the raw and the aligned corrected position.
  [[nodiscard]] double max_drift_m() const noexcept { return max_drift_; }
  // The line of the corrected log's first scan not found in the raw log (0: all found).
  [[nodiscard]] std::int64_t first_unmatched_line() const noexcept { return first_unmatched_; }

 private:
  std::string description_;
  std::vector<Device> devices_;
  std::vector<Scan> scans_;
  std::size_t matched_ = 0;
  std::size_t unmatched_ = 0;
  double max_drift_ = 0.0;
  std::int64_t first_unmatched_ = 0;
  std::size_t cursor_ = 0;
};

}  // namespace dsc
