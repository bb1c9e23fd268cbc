// The simulator's world model: walls with materials, free regions, and the
// robot's trajectory, read from a world YAML file (docs/simulator.md,
// configs/worlds/*.yaml).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "dsc/grid.hpp"

namespace dsc::sim {

// How a surface returns ultrasound (docs/simulator.md §Sonar). A ray that hits
// the surface at incidence angle ψ (between the ray and the surface normal)
// echoes back to the transducer if ψ ≤ critical_angle; otherwise it is
// reflected specularly (mirror direction) and may echo after further bounces.
// Smooth surfaces (painted sheetrock, glass) have a small critical angle,
// rough ones (brick, cinder block) a large one.
struct SonarSurface {
  bool rough = false;           // informational; the physics uses critical_angle
  double critical_angle = 0.0;  // radians
};

// How a surface returns the laser. Opaque surfaces return every beam. Glass
// returns beams within `return_cone` of its normal (specular reflection back
// into the receiver); other beams pass through with probability
// `pass_probability` and are otherwise returned by the glass (dirt, smudges).
struct LaserSurface {
  bool glass = false;
  double return_cone = 0.0;       // radians, glass only
  double pass_probability = 0.0;  // glass only
};

struct Material {
  std::string name;
  SonarSurface sonar;
  LaserSurface laser;
};

// One wall: a line segment (the surface the sensors see) of one material.
// The truth map marks the cells the segment passes through as occupied.
struct Wall {
  Point2 a;
  Point2 b;
  std::uint32_t material = 0;  // index into World::materials
};

// The robot drives along its centre line from `start`, `distance` metres, at
// mean speed `speed` that varies smoothly by ±speed_variation (a fraction); it
// wobbles sideways (amplitude `lateral_wobble`) and in heading (amplitude
// `heading_wobble`) as a teleoperated robot does. The centre line is the
// straight line in direction `heading` when `waypoints` is empty; otherwise the
// polyline start → waypoints[0] → … → waypoints.back(), each corner rounded by
// a circular arc of radius `turn_radius` tangent to both legs (the heading of
// the first leg replaces `heading`). The exact model is in docs/simulator.md.
struct Trajectory {
  Point2 start;
  double heading = 0.0;           // radians (ignored with waypoints)
  double distance = 6.0;          // metres along the centre line
  double speed = 0.3;             // m/s
  double speed_variation = 0.1;   // fraction of speed
  double lateral_wobble = 0.05;   // metres
  double heading_wobble = 0.035;  // radians
  std::vector<Point2> waypoints;  // empty: a straight run
  double turn_radius = 0.5;       // metres, waypoints only
};

// One piece of a trajectory's centre line: a straight leg (curvature 0) or a
// circular arc (curvature ±1/turn_radius, positive turning left), starting at
// arc length s0 at point p0 with tangent direction heading0.
struct PathPiece {
  double s0 = 0.0;         // metres along the centre line
  double length = 0.0;     // metres
  Point2 p0;               // start point
  double heading0 = 0.0;   // radians, tangent direction at p0
  double curvature = 0.0;  // 1/m
};

// The centre line of a trajectory as pieces in order (one straight leg,
// infinitely long, without waypoints; with waypoints legs and arcs, the last
// leg ending at the last waypoint). Throws dsc::ConfigError naming the
// waypoint when trajectory_problem() finds one.
[[nodiscard]] std::vector<PathPiece> centre_line(const Trajectory& trajectory);

// What is wrong with a trajectory's waypoints, if anything: the index into
// `waypoints` of the corner or leg at fault and a message (a leg of zero
// length, a U-turn, a turn whose arc does not fit into its legs).
struct TrajectoryProblem {
  std::size_t waypoint = 0;
  std::string what;
};
[[nodiscard]] std::optional<TrajectoryProblem> trajectory_problem(const Trajectory& trajectory);

// A moving obstacle (a person walking through, the paper's fourth cause of
// conflict): a disc of `radius` whose centre walks the polyline `path` at
// `speed`, starting at path[0] at `start_time`, standing waits[i] seconds
// at path[i] each time it reaches it (a person who stops to wait or read a
// notice, then walks on). It is there only from start_time on: with
// `back_and_forth` it walks the path to its end and back for ever (path
// points 0, 1, …, n−1, n−2, …, 1, 0, 1, …), otherwise it is gone once it
// has stood its wait at the last point (it walked out of the hall). Sonar and
// laser see it at the time of each reading with its material's surface
// models; the truth map does not contain it.
struct Obstacle {
  std::string name;
  double radius = 0.2;        // metres
  std::vector<Point2> path;   // at least two points
  std::vector<double> waits;  // seconds at each path point (empty: no waits)
  double speed = 1.0;         // m/s
  double start_time = 0.0;    // s
  bool back_and_forth = false;
  std::uint32_t material = 0;  // index into World::materials; opaque to the laser

  // Length of `path`, metres.
  [[nodiscard]] double path_length() const noexcept;
  // The disc's centre at time t (seconds from the run's start), or nullopt
  // when the obstacle is not in the world at t.
  [[nodiscard]] std::optional<Point2> centre(double t) const noexcept;
};

struct World {
  std::string name;
  std::string description;
  std::filesystem::path file;  // where it was loaded from (empty for in-memory worlds)
  std::vector<Material> materials;
  std::vector<Wall> walls;
  // Polygons (vertex lists, either orientation) of the known free space: the
  // truth map labels cells whose centre is inside one of them free.
  std::vector<std::vector<Point2>> free_regions;
  Trajectory trajectory;
  std::vector<Obstacle> obstacles;

  // Index of the material called `name`; throws dsc::Error if there is none.
  [[nodiscard]] std::uint32_t material_index(const std::string& name) const;
  // Checks the world (materials exist, walls non-degenerate, angles and
  // probabilities in range, trajectory positive, waypoints drivable,
  // obstacles well formed and opaque to the laser); throws dsc::ConfigError.
  void validate() const;
};

// Reads a world file (strict YAML: unknown keys, wrong types and bad values
// are dsc::ConfigError with file:line:col).
[[nodiscard]] World load_world(const std::filesystem::path& path);
// The same from text; `name` stands for the file in messages.
[[nodiscard]] World parse_world(const std::string& yaml_text, const std::string& name);

}  // namespace dsc::sim
