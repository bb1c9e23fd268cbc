// Time-ordered range data as every log reader and the simulator deliver it.
//
// A *device* is one physical range sensor on the robot: a laser scanner, or a
// sonar ring. It has one mounting pose per beam (laser: all beams at the same
// place, one heading each; sonar ring: one pose per transducer). A *scan* is
// one firing of a device: one range per beam, with the robot pose at that
// time. The experiment turns each beam of a scan into one Reading for the
// sensor model bound to that device (docs/design.md §2: one laser beam or one sonar
// ping is one reading).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "dsc/grid.hpp"

namespace dsc {

struct Device {
  std::string name;          // e.g. "laser", "rearlaser", "sonar"
  std::string kind;          // "laser" or "sonar" (informational)
  std::vector<Pose2> beams;  // mounting pose of each beam in the robot frame
  double max_range_m = 0.0;  // a range ≥ this is "no echo"
  double min_range_m = 0.0;  // a range below this is invalid (dropped)
};

struct Scan {
  double time = 0.0;                // seconds; informational (real logs' clocks are unreliable)
  Pose2 robot;                      // robot pose in the world used for mapping
  std::optional<Pose2> robot_true;  // true/corrected pose where the source has one
  std::uint16_t device = 0;         // index into ScanSource::devices()
  std::vector<float> ranges;        // metres, one per beam of the device
  std::int64_t source_line = 0;     // line of the source file (for error messages), 0 if none
};

// A source of scans in time order: a log reader or the simulator.
class ScanSource {
 public:
  ScanSource() = default;
  ScanSource(const ScanSource&) = delete;
  ScanSource& operator=(const ScanSource&) = delete;
  virtual ~ScanSource();

  // The devices of this source; fixed before the first next().
  [[nodiscard]] virtual const std::vector<Device>& devices() const = 0;

  // Fills `out` with the next scan (reusing its storage) and returns true, or
  // returns false at the end. Malformed input throws dsc::DataError naming
  // the file and line.
  virtual bool next(Scan& out) = 0;

  // A human-readable name for progress and errors (usually the file path).
  [[nodiscard]] virtual std::string description() const = 0;
};

// The next() of a source that holds its scans in memory: copies
// scans[cursor] into `out` (copy assignment reuses out.ranges' storage, so
// nothing is allocated once it has the capacity), advances the cursor, and
// returns false at the end.
[[nodiscard]] inline bool next_held_scan(const std::vector<Scan>& scans, std::size_t& cursor,
                                         Scan& out) {
  if (cursor >= scans.size()) return false;
  out = scans[cursor++];
  return true;
}

}  // namespace dsc
