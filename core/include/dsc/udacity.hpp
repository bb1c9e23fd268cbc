// Reader for the udacity sonar set (../shared/data/udacity-sonar, from
// udacity/RoboND-OccupancyGridMappingAlgorithm, MIT licence) as a
// dsc::ScanSource. Documented in docs/data.md.
//
// Files: measurement.txt "timestamp r1 … r8" (ranges in mm, 5110 = no echo)
// and poses.txt "timestamp x y theta" (mm, tenths of a degree, 0..3600),
// paired line by line (their timestamps must be equal). The mapping — the
// set documents no robot or sonar geometry, so it follows the course code:
//   * one device "sonar" (kind "sonar") with 8 transducers at the robot
//     origin, bearings −90, −37.5, −22.5, −7.5, 7.5, 22.5, 37.5, 90° (r1..r8);
//     the course code assumes a 20° beam (sonar_cone beta = 10°);
//   * range = value / 1000 m; a value ≥ 5110 mm (max_range 5.11 m) is no echo;
//     values below 170 mm (the course's Zmin) are invalid (min_range 0.17 m);
//   * pose x, y in metres (value / 1000), heading = value / 10 degrees,
//     counter-clockwise, wrapped to (−π, π];
//   * time = timestamp / 1000 s (the timestamps are milliseconds).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "dsc/scan.hpp"

namespace dsc {

struct UdacityOptions {
  std::vector<double> bearings_deg = {-90.0, -37.5, -22.5, -7.5, 7.5, 22.5, 37.5, 90.0};
  double max_range_m = 5.11;
  double min_range_m = 0.17;
};

class UdacitySonarReader final : public ScanSource {
 public:
  // `dir` holds measurement.txt and poses.txt.
  explicit UdacitySonarReader(const std::filesystem::path& dir, const UdacityOptions& options = {});
  UdacitySonarReader(const std::filesystem::path& measurements, const std::filesystem::path& poses,
                     const UdacityOptions& options = {});
  ~UdacitySonarReader() override;

  [[nodiscard]] const std::vector<Device>& devices() const override { return devices_; }
  bool next(Scan& out) override;
  [[nodiscard]] std::string description() const override { return description_; }
  [[nodiscard]] const std::vector<Scan>& scans() const noexcept { return scans_; }
  void rewind() noexcept { cursor_ = 0; }

 private:
  void load(const std::filesystem::path& measurements, const std::filesystem::path& poses,
            const UdacityOptions& options);

  std::string description_;
  std::vector<Device> devices_;
  std::vector<Scan> scans_;
  std::size_t cursor_ = 0;
};

}  // namespace dsc
