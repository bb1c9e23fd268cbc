// The hallway simulator: a Nomad 200-like robot with a 16-transducer sonar
// ring and a SICK LMS200-like laser driven through a World (docs/simulator.md).
//
//   dsc::sim::World w = dsc::sim::load_world("configs/worlds/narrow.yaml");
//   auto source = dsc::sim::make_source(w, dsc::sim::SimOptions{}, 7);
//   dsc::LabelMap truth = dsc::sim::truth_map(w, dsc::sim::default_geometry(w));
//
// The source's devices are "sonar" (kind "sonar", 16 beams) and "laser"
// (kind "laser", 361 beams by default), in that order (a disabled device is
// left out). Scans come in time order; Scan::robot is the odometry pose (equal
// to the true pose unless odometry noise is set) and Scan::robot_true the true
// pose. All numbers are quantized exactly as the dsclog writer prints them
// (poses 0.1 mm / 1e-6 rad, ranges 1 mm, time 1 µs), so replaying the
// in-memory source and replaying its written log give identical scans.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <ostream>

#include "dsc/map_io.hpp"
#include "dsc/scan.hpp"
#include "dsc/sim/physics.hpp"
#include "dsc/sim/world.hpp"
#include "dsc/yaml_reader.hpp"

namespace dsc::sim {

struct SonarOptions {
  bool enabled = true;
  int transducers = 16;       // evenly spaced around the ring, transducer 0 facing forward
  double ring_radius = 0.24;  // metres from the robot centre (Nomad 200: ~0.46 m diameter)
  SonarParams physics;
  double period = 0.32;          // s per ring cycle (8 firing pairs × 40 ms)
  double noise_fraction = 0.01;  // σ of range noise as a fraction of range (Polaroid ±1 %)
  double noise_floor = 0.005;    // metres, minimum σ
};

struct LaserOptions {
  bool enabled = true;
  double fov = 3.14159265358979323846;  // radians (180°), centred on the robot heading
  double resolution = 3.14159265358979323846 / 360.0;  // radians between beams (0.5°)
  Pose2 mount{0.10, 0.0, 0.0};                         // on top of the turret, just above the ring
  LaserParams physics;
  double period = 0.2;        // s per scan (361 values over 38.4 kbaud ≈ 5 Hz)
  double noise_sigma = 0.01;  // metres
  double quantum = 0.01;      // metres (cm mode); 0.001 for mm mode
};

struct SimOptions {
  SonarOptions sonar;
  LaserOptions laser;
  // Odometry noise: per scan interval, the travelled distance δ is scaled by
  // (1 + odometry_translation·N(0,1)) and the heading change gets
  // odometry_rotation·δ·N(0,1) radians added (δ in metres). 0 = exact.
  double odometry_translation = 0.0;
  double odometry_rotation = 0.0;
};

// Reads simulator options from a YAML map (strict: unknown keys and bad
// values are dsc::ConfigError with file:line:col); absent keys keep the
// defaults above. Keys (metres, degrees, seconds):
//   sonar:    {enabled, transducers, ring_radius_m, beam_half_angle_deg, rays,
//              min_range_m, max_range_m, max_bounces, period_s,
//              noise_fraction, noise_floor_m}
//   laser:    {enabled, fov_deg, resolution_deg, mount: [x, y, theta_deg],
//              max_range_m, max_glass_passes, period_s, noise_sigma_m, quantum_m}
//   odometry: {translation, rotation}
[[nodiscard]] SimOptions read_sim_options(const yaml::Value& value);

// The robot's true pose at time t (seconds from the start) for a trajectory
// whose random shape is drawn from `seed`; also the time the run ends. With
// waypoints the lateral offset y(s) is taken along the centre line's left
// normal and the heading is the offset curve's tangent direction
// θ(s) + atan2(y'(s), 1 − κ(s)·y(s)) plus the heading wobble
// (docs/simulator.md, Robot).
class RobotPath {
 public:
  RobotPath(const Trajectory& trajectory, std::uint64_t seed);
  [[nodiscard]] Pose2 pose(double t) const noexcept;
  [[nodiscard]] double distance(double t) const noexcept;  // metres travelled along the axis
  [[nodiscard]] double end_time() const noexcept { return end_time_; }

 private:
  Trajectory tr_;
  std::vector<PathPiece> pieces_;     // the centre line (waypoint trajectories only)
  double tau_v_, chi_v_;              // speed variation period and phase
  double lam1_, phi1_, lam2_, phi2_;  // lateral wobble wavelengths (m) and phases
  double tau1_, psi1_, tau2_, psi2_;  // heading wobble periods (s) and phases
  double end_time_ = 0.0;
  [[nodiscard]] double lateral(double s) const noexcept;
  [[nodiscard]] double lateral_slope(double s) const noexcept;
  [[nodiscard]] Pose2 pose_on_centre_line(double t, double s, double y) const noexcept;
};

// The devices the source will have for these options (mounting poses
// quantized as the log writes them).
[[nodiscard]] std::vector<Device> sim_devices(const SimOptions& options);

// A ScanSource simulating one run of `world` with `seed`. The world is copied.
[[nodiscard]] std::unique_ptr<ScanSource> make_source(const World& world, const SimOptions& options,
                                                      std::uint64_t seed);

// The truth map of the world on `geometry`: cells the wall segments pass
// through occupied (exact cell walk), other cells whose centre is inside a
// free region free, all others unknown.
[[nodiscard]] LabelMap truth_map(const World& world, const GridGeometry& geometry);

// The paper's grid for a run of this world: 28 m square, 0.1016 m cells,
// centred on the trajectory start.
[[nodiscard]] GridGeometry default_geometry(const World& world, double size_m = 28.0,
                                            double resolution = 0.1016);

// Runs the simulation and writes it as a dsclog to `out` (meta lines name
// the world, the seed and the generator). Returns the number of scans.
std::size_t write_log(const World& world, const SimOptions& options, std::uint64_t seed,
                      std::ostream& out);

}  // namespace dsc::sim
