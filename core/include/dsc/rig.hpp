// Sensor rigs: the devices of a robot described in YAML, not code
// (docs/sensors.md, configs/rigs/). A rig file is
//
//   version: 1
//   name: nomad200                    # optional
//   devices:
//     - name: sonar                   # device name, read by sensors[].device
//       kind: sonar                   # sonar | laser (informational)
//       max_range: 6.5                # m; a range >= this is no echo
//       min_range: 0.15               # m; ranges below are invalid (default 0)
//       mount: [0, 0, 0]              # optional [x m, y m, theta deg] of the whole device
//       ring:                         # one of ring / fan / beams
//         count: 16
//         radius: 0.25                # m, transducers on a circle around the mount
//         first: 0                    # deg, bearing of transducer 0
//         step: 22.5                  # deg (counter-clockwise)
//     - name: laser
//       kind: laser
//       max_range: 8.0
//       fan:                          # all beams at the mount position
//         fov: 180                    # deg
//         resolution: 0.5             # deg: fov/resolution + 1 beams
//         start: -90                  # deg, first beam (default -fov/2)
//     - name: custom
//       kind: sonar
//       max_range: 5
//       beams:                        # explicit [x m, y m, theta deg] per beam
//         - [0.1, 0.0, 0]
//         - [0.0, 0.1, 90]
//
// Angles are degrees in files, radians in Device. Every error is a
// dsc::ConfigError naming file:line:col and the key path.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "dsc/scan.hpp"

namespace dsc {

// Transducer i at bearing first + i·step on a circle of `radius` around
// `mount`, facing outwards: pose mount ∘ (radius·cos b, radius·sin b, b).
[[nodiscard]] Device sonar_ring(std::string name, int count, double radius_m, double first_rad,
                                double step_rad, double max_range_m, double min_range_m = 0.0,
                                const Pose2& mount = {});

// Beams at `mount`, headings start + i·resolution for i = 0..round(fov/resolution).
[[nodiscard]] Device laser_fan(std::string name, double fov_rad, double resolution_rad,
                               double start_rad, double max_range_m, double min_range_m = 0.0,
                               const Pose2& mount = {});

// Reads a rig file. Throws ConfigError.
[[nodiscard]] std::vector<Device> load_rig(const std::filesystem::path& path);
// The same from YAML text; `name` stands for the file in messages.
[[nodiscard]] std::vector<Device> parse_rig(const std::string& text, const std::string& name);

}  // namespace dsc
