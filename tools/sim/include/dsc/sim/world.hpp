// The simulator's world model: walls with materials, free regions, and the
// robot's trajectory, read from a world YAML file (docs/simulator.md,
// configs/worlds/*.yaml).
#pragma once

#include <cstdint>
#include <filesystem>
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

// The robot drives along the straight line from `start` in direction
// `heading`, `distance` metres, at mean speed `speed` that varies smoothly by
// ±speed_variation (a fraction); it wobbles sideways (amplitude
// `lateral_wobble`) and in heading (amplitude `heading_wobble`) as a
// teleoperated robot does. The exact model is in docs/simulator.md.
struct Trajectory {
  Point2 start;
  double heading = 0.0;           // radians
  double distance = 6.0;          // metres
  double speed = 0.3;             // m/s
  double speed_variation = 0.1;   // fraction of speed
  double lateral_wobble = 0.05;   // metres
  double heading_wobble = 0.035;  // radians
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

  // Index of the material called `name`; throws dsc::Error if there is none.
  [[nodiscard]] std::uint32_t material_index(const std::string& name) const;
  // Checks the world (materials exist, walls non-degenerate, angles and
  // probabilities in range, trajectory positive); throws dsc::ConfigError.
  void validate() const;
};

// Reads a world file (strict YAML: unknown keys, wrong types and bad values
// are dsc::ConfigError with file:line:col).
[[nodiscard]] World load_world(const std::filesystem::path& path);
// The same from text; `name` stands for the file in messages.
[[nodiscard]] World parse_world(const std::string& yaml_text, const std::string& name);

}  // namespace dsc::sim
