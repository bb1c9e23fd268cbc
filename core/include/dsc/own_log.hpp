// dsconflict's own text log format, version 1 ("dsclog"), fully specified in
// docs/log-format.md. It holds any number of range devices (a sonar ring and
// a laser in one file) with the mounting pose of every beam, and per scan the
// odometry pose (used for mapping) and, optionally, the true pose.
//
//   dsclog 1
//   # comment lines and blank lines are allowed anywhere
//   meta KEY VALUE...                         (free text, any number)
//   device NAME KIND BEAMS MIN_RANGE MAX_RANGE
//   beam NAME X Y THETA                       (BEAMS lines per device, in beam order)
//   fan NAME X Y THETA_FIRST THETA_STEP       (alternative: all beams at one place)
//   scan TIME NAME X Y THETA TX TY TTHETA R1 ... R_BEAMS
//
// Units: metres, radians, seconds. (X, Y, THETA) is the odometry pose,
// (TX, TY, TTHETA) the true pose or "- - -" if unknown. A range ≥ MAX_RANGE
// means "no echo". All device and beam lines come before the first scan line.
// Positions are bounded by ±1e7 m, headings by ±1e6 rad, ranges by 1e6 m.
// Every malformed line -> dsc::DataError "file:line:col: what".
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <istream>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "dsc/scan.hpp"

namespace dsc {

inline constexpr int kOwnLogVersion = 1;

// Writes the format. Numbers are printed with fixed decimals (positions
// 0.1 mm, angles 1e-6 rad, ranges 1 mm, time 1 µs) so that equal inputs give
// byte-identical files. Beams whose mounting poses share one position and
// step evenly in heading (to 1e-9 rad) are written as one `fan` line.
class OwnLogWriter {
 public:
  // `meta`: (key, value) pairs written as `meta` lines; keys must be single
  // words, values must not contain line breaks.
  OwnLogWriter(std::ostream& out, std::vector<Device> devices,
               const std::vector<std::pair<std::string, std::string>>& meta = {});
  void write(const Scan& scan);

 private:
  std::ostream& out_;
  std::vector<Device> devices_;
  std::string line_;
};

// Reads the format as a ScanSource. The header (everything up to the first
// scan line) is parsed by the constructor, so devices() is ready at once.
// Scan::robot is the odometry pose; Scan::robot_true the true pose if given.
class OwnLogReader final : public ScanSource {
 public:
  explicit OwnLogReader(const std::filesystem::path& path);
  // The same from a stream (e.g. text in memory); `name` stands for the file
  // in messages and description().
  OwnLogReader(std::unique_ptr<std::istream> in, const std::string& name);
  ~OwnLogReader() override;

  [[nodiscard]] const std::vector<Device>& devices() const override { return devices_; }
  bool next(Scan& out) override;
  [[nodiscard]] std::string description() const override { return path_.string(); }

  // The meta lines of the header, in file order.
  [[nodiscard]] const std::vector<std::pair<std::string, std::string>>& meta() const {
    return meta_;
  }

 private:
  bool read_line();
  void read_header();

  std::filesystem::path path_;
  std::unique_ptr<std::istream> in_;
  std::string line_;
  std::int64_t line_no_ = 0;
  bool pending_ = false;  // line_ holds a scan line not yet returned
  std::vector<Device> devices_;
  std::vector<std::pair<std::string, std::string>> meta_;
};

}  // namespace dsc
