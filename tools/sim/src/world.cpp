// World files and simulator options: strict YAML -> dsc::sim::World and
// dsc::sim::SimOptions (schemas in docs/simulator.md).
#include "dsc/sim/world.hpp"

#include <fmt/format.h>

#include <cctype>
#include <cmath>
#include <limits>
#include <numbers>

#include "dsc/error.hpp"
#include "dsc/sim/simulator.hpp"
#include "dsc/yaml_reader.hpp"

namespace dsc::sim {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
// The most wall segments a world may have (each ray is tested against every
// wall): docs/simulator.md, Limits.
constexpr std::size_t kMaxWalls = 10000;
// Default critical incidence angles (docs/simulator.md §Sonar).
constexpr double kSmoothCriticalDeg = 3.0;
constexpr double kRoughCriticalDeg = 80.0;
// Trajectories with waypoints and obstacle paths (docs/simulator.md).
constexpr double kMinLeg = 1e-6;       // metres: shorter legs are an error
constexpr double kMaxTurnDeg = 179.0;  // sharper turns (near U-turns) are an error
constexpr double kFitSlack = 1e-9;     // metres of rounding allowed where two arcs meet

// The largest |x| or |y| of a point of a world, metres (docs/simulator.md,
// Limits): far beyond any hallway, and small enough that cell indices and
// the cell walk of a wall stay in range (found by fuzz_world: a wall end at
// 1e105 m overflowed the truth map's cell walk).
constexpr double kMaxCoordinate = 1e4;

// The point (x, y) read from v, if within ±kMaxCoordinate.
Point2 bounded_point(const yaml::Value& v, double x, double y) {
  for (const double c : {x, y}) {
    if (std::fabs(c) > kMaxCoordinate) {
      v.fail(fmt::format("coordinate {} is outside ±10000 m (docs/simulator.md, Limits)", c));
    }
  }
  return Point2{x, y};
}

Point2 point_of(const yaml::Value& v) {
  const std::vector<double> xy = v.as_double_list();
  if (xy.size() != 2) v.fail("expected a point [x, y] in metres");
  return bounded_point(v, xy[0], xy[1]);
}

Material read_material(const std::string& name, yaml::MapReader m) {
  Material mat;
  mat.name = name;
  {
    yaml::MapReader s = m.map("sonar");
    const std::string surface = s.get_choice("surface", "smooth", {"smooth", "rough"});
    mat.sonar.rough = surface == "rough";
    mat.sonar.critical_angle =
        s.get_double("critical_angle_deg", mat.sonar.rough ? kRoughCriticalDeg : kSmoothCriticalDeg,
                     0.0, 90.0) *
        kDeg;
    s.finish();
  }
  {
    yaml::MapReader l = m.map("laser");
    const std::string type = l.get_choice("type", "opaque", {"opaque", "glass"});
    mat.laser.glass = type == "glass";
    if (mat.laser.glass) {
      mat.laser.return_cone = l.required("return_cone_deg").as_double_in(0.0, 90.0) * kDeg;
      mat.laser.pass_probability = l.required("pass_probability").as_double_in(0.0, 1.0);
    }
    l.finish();
  }
  m.finish();
  return mat;
}

// Length of the centre line through the waypoints (its arcs included).
double centre_line_length(const Trajectory& tr) {
  const std::vector<PathPiece> pieces = centre_line(tr);
  return pieces.back().s0 + pieces.back().length;
}

void read_trajectory(yaml::MapReader t, Trajectory& tr) {
  tr.start = point_of(t.required("start"));
  std::optional<yaml::Value> waypoints = t.optional("waypoints");
  if (waypoints) {
    if (t.has("heading_deg")) {
      t.required("heading_deg")
          .fail("heading_deg cannot be given with waypoints: the first leg sets the heading");
    }
    const std::vector<yaml::Value> points = waypoints->as_sequence();
    if (points.empty()) waypoints->fail("expected at least one waypoint [x, y]");
    if (points.size() > kMaxWalls) {
      waypoints->fail("more than " + std::to_string(kMaxWalls) + " waypoints");
    }
    for (const yaml::Value& p : points) tr.waypoints.push_back(point_of(p));
    tr.turn_radius = t.get_double("turn_radius_m", 0.5, 0.05, 100.0);
    if (const auto problem = trajectory_problem(tr)) points[problem->waypoint].fail(problem->what);
    tr.heading = std::atan2(tr.waypoints[0].y - tr.start.y, tr.waypoints[0].x - tr.start.x);
  } else {
    if (t.has("turn_radius_m")) {
      t.required("turn_radius_m").fail("turn_radius_m applies to a trajectory with waypoints only");
    }
    tr.heading = t.get_double("heading_deg", 0.0, -360.0, 360.0) * kDeg;
  }
  if (waypoints) {
    const double length = centre_line_length(tr);
    tr.distance = length;
    if (auto d = t.optional("distance_m")) {
      tr.distance = d->as_double_in(0.01, 1000.0);
      if (tr.distance > length + 1e-9) {
        d->fail(fmt::format("distance_m {} is longer than the waypoints' centre line ({:.3f} m)",
                            tr.distance, length));
      }
    }
  } else {
    tr.distance = t.get_double("distance_m", 6.0, 0.01, 1000.0);
  }
  tr.speed = t.get_double("speed_mps", 0.3, 0.01, 5.0);
  tr.speed_variation = t.get_double("speed_variation", 0.1, 0.0, 0.9);
  tr.lateral_wobble = t.get_double("lateral_wobble_m", 0.05, 0.0, 10.0);
  if (waypoints && tr.lateral_wobble >= tr.turn_radius) {
    t.required("lateral_wobble_m")
        .fail(fmt::format("lateral_wobble_m must be smaller than turn_radius_m ({})",
                          tr.turn_radius));
  }
  tr.heading_wobble = t.get_double("heading_wobble_deg", 2.0, 0.0, 45.0) * kDeg;
  t.finish();
}

// The most moving obstacles a world may have (each ray is tested against
// each): docs/simulator.md, Limits.
constexpr std::size_t kMaxObstacles = 100;

template <class MaterialOf>
void read_obstacles(const yaml::Value& list, const MaterialOf& material_of, World& w) {
  const std::vector<yaml::Value> items = list.as_sequence();
  if (items.size() > kMaxObstacles) {
    list.fail("more than " + std::to_string(kMaxObstacles) +
              " obstacles (docs/simulator.md, Limits)");
  }
  for (const yaml::Value& item : items) {
    yaml::MapReader o(item);
    Obstacle ob;
    ob.name = o.get_string("name", "obstacle " + std::to_string(w.obstacles.size()));
    const yaml::Value mv = o.required("material");
    ob.material = material_of(mv);
    if (w.materials[ob.material].laser.glass) {
      mv.fail("an obstacle's material must be opaque to the laser (laser: {type: opaque})");
    }
    ob.radius = o.get_double("radius_m", 0.2, 0.01, 5.0);
    const yaml::Value pv = o.required("path");
    const std::vector<yaml::Value> points = pv.as_sequence();
    if (points.size() < 2) pv.fail("a path needs at least two points");
    if (points.size() > kMaxWalls) pv.fail("more than " + std::to_string(kMaxWalls) + " points");
    for (const yaml::Value& p : points) {
      // [x, y] or [x, y, wait_s].
      const std::vector<double> xyw = p.as_double_list();
      if (xyw.size() != 2 && xyw.size() != 3) {
        p.fail("expected a point [x, y] or [x, y, wait_s] (metres, seconds)");
      }
      ob.path.push_back(bounded_point(p, xyw[0], xyw[1]));
      const double wait = xyw.size() == 3 ? xyw[2] : 0.0;
      if (!(wait >= 0.0 && wait <= 1e6)) {
        p.fail(fmt::format("a wait of {} s: expected 0 to 1e6 s", wait));
      }
      ob.waits.push_back(wait);
      const std::size_t n = ob.path.size();
      if (n >= 2 && std::hypot(ob.path[n - 1].x - ob.path[n - 2].x,
                               ob.path[n - 1].y - ob.path[n - 2].y) < kMinLeg) {
        p.fail("a leg of zero length (the point repeats the one before)");
      }
    }
    ob.speed = o.get_double("speed_mps", 1.0, 0.01, 10.0);
    ob.start_time = o.get_double("start_time_s", 0.0, 0.0, 1e6);
    ob.back_and_forth =
        o.get_choice("repeat", "once", {"once", "back_and_forth"}) == "back_and_forth";
    o.finish();
    w.obstacles.push_back(std::move(ob));
  }
}

// `name:`, which names output files: [A-Za-z0-9][A-Za-z0-9_.-]*, ≤ 100 characters.
std::string read_world_name(yaml::MapReader& r) {
  const yaml::Value nv = r.required("name");
  std::string name = nv.as_string();
  bool ok =
      !name.empty() && name.size() <= 100 && std::isalnum(static_cast<unsigned char>(name[0])) != 0;
  for (const char c : name) {
    ok = ok &&
         (std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '-' || c == '.');
  }
  if (!ok) {
    nv.fail("invalid world name '" + name +
            "': it names output files, so it must match [A-Za-z0-9][A-Za-z0-9_.-]* (at most 100 "
            "characters)");
  }
  return name;
}

// `walls:`, a list of {material, from, to} or {material, polyline}: one Wall
// per segment (metres), at most kMaxWalls in all; `material_of` maps a
// material name to its index.
template <class MaterialOf>
void read_walls(const yaml::Value& walls, const MaterialOf& material_of, World& w) {
  if (walls.is_sequence() && walls.node.size() > kMaxWalls) {
    walls.fail("more than " + std::to_string(kMaxWalls) + " walls (docs/simulator.md, Limits)");
  }
  for (const yaml::Value& item : walls.as_sequence()) {
    yaml::MapReader wr(item);
    const std::uint32_t mat = material_of(wr.required("material"));
    std::vector<Point2> pts;
    if (wr.has("polyline")) {
      const yaml::Value pl = wr.required("polyline");
      for (const yaml::Value& p : pl.as_sequence()) pts.push_back(point_of(p));
      if (pts.size() < 2) pl.fail("a polyline needs at least two points");
    } else {
      pts.push_back(point_of(wr.required("from")));
      pts.push_back(point_of(wr.required("to")));
    }
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
      if (std::hypot(pts[i + 1].x - pts[i].x, pts[i + 1].y - pts[i].y) < 1e-6) {
        wr.fail("wall segment of zero length");
      }
      w.walls.push_back(Wall{pts[i], pts[i + 1], mat});
    }
    if (w.walls.size() > kMaxWalls) {
      wr.fail("more than " + std::to_string(kMaxWalls) +
              " wall segments (docs/simulator.md, Limits)");
    }
    wr.finish();
  }
}

// `free:`, polygons (≥ 3 points, metres) whose cells the truth map labels free.
void read_free_regions(const yaml::Value& free, World& w) {
  for (const yaml::Value& poly : free.as_sequence()) {
    std::vector<Point2> pts;
    for (const yaml::Value& p : poly.as_sequence()) pts.push_back(point_of(p));
    if (pts.size() < 3) poly.fail("a free region is a polygon of at least three points");
    if (pts.size() > kMaxWalls)
      poly.fail("a free region of more than " + std::to_string(kMaxWalls) + " points");
    w.free_regions.push_back(std::move(pts));
  }
}

World read_world(const YAML::Node& root, const std::string& file) {
  yaml::MapReader r(root, file);
  World w;
  const long long version = r.required("world").as_int();
  if (version != 1)
    r.fail("unsupported world format version " + std::to_string(version) + " (expected 1)");
  w.name = read_world_name(r);
  w.description = r.get_string("description", "");

  yaml::MapReader mats = r.map("materials");
  for (const std::string& key : mats.keys()) {
    w.materials.push_back(read_material(key, yaml::MapReader(mats.required(key))));
  }
  mats.finish();
  if (w.materials.empty()) mats.fail("a world needs at least one material");

  auto material_of = [&](const yaml::Value& v) {
    const std::string name = v.as_string();
    for (std::uint32_t i = 0; i < w.materials.size(); ++i) {
      if (w.materials[i].name == name) return i;
    }
    std::string known;
    for (const Material& m : w.materials) known += (known.empty() ? "" : ", ") + m.name;
    v.fail("unknown material '" + name + "' (defined: " + known + ")");
  };

  read_walls(r.required("walls"), material_of, w);
  if (auto free = r.optional("free")) read_free_regions(*free, w);

  read_trajectory(r.map("trajectory"), w.trajectory);
  if (auto obstacles = r.optional("obstacles")) {
    read_obstacles(*obstacles, material_of, w);
  }
  r.finish();
  w.validate();
  return w;
}

}  // namespace

// ---- trajectory centre line and obstacles ----------------------------------

namespace {

struct Leg {
  Point2 a;
  double heading = 0.0;
  double length = 0.0;
};

std::vector<Leg> legs_of(const Trajectory& tr) {
  std::vector<Leg> legs;
  Point2 a = tr.start;
  for (const Point2 b : tr.waypoints) {
    legs.push_back(Leg{a, std::atan2(b.y - a.y, b.x - a.x), std::hypot(b.x - a.x, b.y - a.y)});
    a = b;
  }
  return legs;
}

// Signed turn from heading h0 to h1, in (−π, π].
double turn_between(double h0, double h1) noexcept {
  return std::remainder(h1 - h0, 2.0 * std::numbers::pi);
}

}  // namespace

std::optional<TrajectoryProblem> trajectory_problem(const Trajectory& tr) {
  const std::vector<Leg> legs = legs_of(tr);
  for (std::size_t i = 0; i < legs.size(); ++i) {
    if (!(legs[i].length >= kMinLeg)) {
      return TrajectoryProblem{i, "a leg of zero length (the point repeats the one before)"};
    }
  }
  // Tangent length of the arc at the corner before leg i (0 for the first).
  std::vector<double> tangent(legs.size() + 1, 0.0);
  for (std::size_t i = 1; i < legs.size(); ++i) {
    const double turn = turn_between(legs[i - 1].heading, legs[i].heading);
    if (std::fabs(turn) > kMaxTurnDeg * kDeg) {
      return TrajectoryProblem{
          i - 1, fmt::format("a turn of {:.1f} deg: at most {} deg (no U-turns)", turn / kDeg,
                             kMaxTurnDeg)};
    }
    tangent[i] = tr.turn_radius * std::tan(0.5 * std::fabs(turn));
  }
  for (std::size_t i = 0; i < legs.size(); ++i) {
    const double need = tangent[i] + tangent[i + 1];
    if (need > legs[i].length + kFitSlack) {
      return TrajectoryProblem{
          i, fmt::format("the leg to this point is {:.3f} m long, but the turns at its ends need "
                         "{:.3f} m of it at turn_radius_m {} (lower the radius or move the point)",
                         legs[i].length, need, tr.turn_radius)};
    }
  }
  return std::nullopt;
}

std::vector<PathPiece> centre_line(const Trajectory& tr) {
  if (tr.waypoints.empty()) {
    return {PathPiece{0.0, std::numeric_limits<double>::infinity(), tr.start, tr.heading, 0.0}};
  }
  if (const auto problem = trajectory_problem(tr)) {
    throw ConfigError(Location{"", 0, 0}, fmt::format("trajectory.waypoints[{}]: {}",
                                                      problem->waypoint, problem->what));
  }
  const std::vector<Leg> legs = legs_of(tr);
  std::vector<PathPiece> pieces;
  double s = 0.0;
  double cut_start = 0.0;  // metres of leg i taken by the arc before it
  for (std::size_t i = 0; i < legs.size(); ++i) {
    const Leg& leg = legs[i];
    const Point2 u{std::cos(leg.heading), std::sin(leg.heading)};
    double cut_end = 0.0;
    double turn = 0.0;
    if (i + 1 < legs.size()) {
      turn = turn_between(leg.heading, legs[i + 1].heading);
      cut_end = tr.turn_radius * std::tan(0.5 * std::fabs(turn));
    }
    const double straight = std::max(0.0, leg.length - cut_start - cut_end);
    const Point2 p0{leg.a.x + cut_start * u.x, leg.a.y + cut_start * u.y};
    if (straight > 0.0) {
      pieces.push_back(PathPiece{s, straight, p0, leg.heading, 0.0});
      s += straight;
    }
    if (turn != 0.0) {
      const double ds = leg.length - cut_end;
      pieces.push_back(PathPiece{s, tr.turn_radius * std::fabs(turn),
                                 Point2{leg.a.x + ds * u.x, leg.a.y + ds * u.y}, leg.heading,
                                 (turn > 0.0 ? 1.0 : -1.0) / tr.turn_radius});
      s += tr.turn_radius * std::fabs(turn);
    }
    cut_start = cut_end;
  }
  return pieces;
}

double Obstacle::path_length() const noexcept {
  double len = 0.0;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    len += std::hypot(path[i + 1].x - path[i].x, path[i + 1].y - path[i].y);
  }
  return len;
}

std::optional<Point2> Obstacle::centre(double t) const noexcept {
  if (path.size() < 2 || !(speed > 0.0) || t < start_time) return std::nullopt;
  const std::size_t n = path.size();
  const auto wait_at = [&](std::size_t i) { return i < waits.size() ? waits[i] : 0.0; };
  // The order of the stops: 0 … n−1, then (back and forth) n−2 … 1 and
  // round again from 0.
  const std::size_t stops = back_and_forth ? 2 * n - 2 : n;
  const auto point_of_stop = [&](std::size_t k) { return k < n ? k : 2 * n - 2 - k; };
  double cycle = 0.0;  // seconds of one pass through the stops
  for (std::size_t k = 0; k < stops; ++k) {
    const std::size_t i = point_of_stop(k);
    cycle += wait_at(i);
    if (back_and_forth || k + 1 < stops) {
      const Point2 a = path[i];
      const Point2 b = path[point_of_stop((k + 1) % stops)];
      cycle += std::hypot(b.x - a.x, b.y - a.y) / speed;
    }
  }
  double left = t - start_time;
  if (back_and_forth) {
    left = std::fmod(left, cycle);
  } else if (left > cycle) {
    return std::nullopt;
  }
  for (std::size_t k = 0; k < stops; ++k) {
    const std::size_t i = point_of_stop(k);
    const Point2 a = path[i];
    if (left <= wait_at(i)) return a;
    left -= wait_at(i);
    if (!back_and_forth && k + 1 == stops) return a;
    const Point2 b = path[point_of_stop((k + 1) % stops)];
    const double walk = std::hypot(b.x - a.x, b.y - a.y) / speed;
    if (left <= walk) {
      const double f = left / walk;
      return Point2{a.x + f * (b.x - a.x), a.y + f * (b.y - a.y)};
    }
    left -= walk;
  }
  return path[0];  // rounding at the end of a back-and-forth cycle
}

std::uint32_t World::material_index(const std::string& material) const {
  for (std::uint32_t i = 0; i < materials.size(); ++i) {
    if (materials[i].name == material) return i;
  }
  throw Error("world '" + name + "' has no material '" + material + "'");
}

void World::validate() const {
  const Location where{file.string(), 0, 0};
  if (materials.empty()) throw ConfigError(where, "world has no materials");
  for (const Material& m : materials) {
    if (!(m.sonar.critical_angle >= 0.0 && m.sonar.critical_angle <= std::numbers::pi / 2)) {
      throw ConfigError(where, "material '" + m.name + "': sonar critical angle outside 0..90°");
    }
    if (m.laser.glass && !(m.laser.pass_probability >= 0.0 && m.laser.pass_probability <= 1.0)) {
      throw ConfigError(where, "material '" + m.name + "': pass_probability outside 0..1");
    }
  }
  for (const Wall& wl : walls) {
    if (wl.material >= materials.size()) throw ConfigError(where, "wall with an unknown material");
    if (!std::isfinite(wl.a.x + wl.a.y + wl.b.x + wl.b.y) ||
        std::hypot(wl.b.x - wl.a.x, wl.b.y - wl.a.y) < 1e-6) {
      throw ConfigError(where, "degenerate wall segment");
    }
  }
  if (!(trajectory.distance > 0.0) || !(trajectory.speed > 0.0) ||
      !(trajectory.speed_variation >= 0.0 && trajectory.speed_variation < 1.0)) {
    throw ConfigError(where, "trajectory needs distance > 0, speed > 0, 0 <= speed_variation < 1");
  }
  if (!trajectory.waypoints.empty()) {
    if (!(trajectory.turn_radius > 0.0) || !(trajectory.lateral_wobble < trajectory.turn_radius)) {
      throw ConfigError(where, "trajectory needs turn_radius > 0 and lateral_wobble < turn_radius");
    }
    if (const auto problem = trajectory_problem(trajectory)) {
      throw ConfigError(
          where, fmt::format("trajectory.waypoints[{}]: {}", problem->waypoint, problem->what));
    }
  }
  for (const Obstacle& ob : obstacles) {
    if (ob.material >= materials.size() || materials[ob.material].laser.glass) {
      throw ConfigError(where, "obstacle '" + ob.name +
                                   "': unknown material or a material the laser passes through");
    }
    for (const double wait : ob.waits) {
      if (!(wait >= 0.0 && wait <= 1e6)) {
        throw ConfigError(where, "obstacle '" + ob.name + "': waits must be 0 to 1e6 s");
      }
    }
    if (ob.path.size() < 2 || ob.waits.size() > ob.path.size() || !(ob.radius > 0.0) ||
        !(ob.speed > 0.0) || !(ob.start_time >= 0.0) || !(ob.path_length() > 0.0)) {
      throw ConfigError(where, "obstacle '" + ob.name +
                                   "' needs a path of two points or more, radius > 0, speed > 0 "
                                   "and start_time >= 0");
    }
  }
}

World load_world(const std::filesystem::path& path) {
  const YAML::Node root = yaml::load_file(path);
  World w = read_world(root, path.string());
  w.file = path;
  return w;
}

World parse_world(const std::string& yaml_text, const std::string& name) {
  return read_world(yaml::load_string(yaml_text, name), name);
}

}  // namespace dsc::sim

// ---- simulator options (declared in simulator.hpp) --------------------------

namespace dsc::sim {

SimOptions read_sim_options(const yaml::Value& value) {
  SimOptions o;
  yaml::MapReader r(value);
  if (auto v = r.optional("sonar")) {
    yaml::MapReader s(*v);
    SonarOptions& so = o.sonar;
    so.enabled = s.get_bool("enabled", so.enabled);
    so.transducers = static_cast<int>(s.get_int("transducers", so.transducers, 1, 64));
    so.ring_radius = s.get_double("ring_radius_m", so.ring_radius, 0.0, 5.0);
    so.physics.beam_half_angle =
        s.get_double("beam_half_angle_deg", so.physics.beam_half_angle / kDeg, 0.0, 90.0) * kDeg;
    so.physics.rays = static_cast<int>(s.get_int("rays", so.physics.rays, 1, 1001));
    so.physics.min_range = s.get_double("min_range_m", so.physics.min_range, 0.0, 100.0);
    so.physics.max_range = s.get_double("max_range_m", so.physics.max_range, 0.01, 100.0);
    so.physics.max_bounces =
        static_cast<int>(s.get_int("max_bounces", so.physics.max_bounces, 0, 10));
    so.period = s.get_double("period_s", so.period, 1e-3, 100.0);
    so.noise_fraction = s.get_double("noise_fraction", so.noise_fraction, 0.0, 1.0);
    so.noise_floor = s.get_double("noise_floor_m", so.noise_floor, 0.0, 10.0);
    s.finish();
    if (so.physics.min_range >= so.physics.max_range)
      s.fail("sonar needs min_range_m < max_range_m");
  }
  if (auto v = r.optional("laser")) {
    yaml::MapReader l(*v);
    LaserOptions& lo = o.laser;
    lo.enabled = l.get_bool("enabled", lo.enabled);
    lo.fov = l.get_double("fov_deg", lo.fov / kDeg, 0.0, 360.0) * kDeg;
    lo.resolution = l.get_double("resolution_deg", lo.resolution / kDeg, 0.01, 90.0) * kDeg;
    if (auto m = l.optional("mount")) {
      const std::vector<double> p = m->as_double_list();
      if (p.size() != 3) m->fail("expected [x, y, theta_deg]");
      if (std::fabs(p[0]) > 10.0 || std::fabs(p[1]) > 10.0 || std::fabs(p[2]) > 360.0) {
        m->fail("the mount must be within 10 m of the robot centre, theta within ±360 deg");
      }
      lo.mount = Pose2{p[0], p[1], p[2] * kDeg};
    }
    lo.physics.max_range = l.get_double("max_range_m", lo.physics.max_range, 0.1, 1000.0);
    lo.physics.max_glass_passes =
        static_cast<int>(l.get_int("max_glass_passes", lo.physics.max_glass_passes, 0, 100));
    lo.period = l.get_double("period_s", lo.period, 1e-3, 100.0);
    lo.noise_sigma = l.get_double("noise_sigma_m", lo.noise_sigma, 0.0, 10.0);
    lo.quantum = l.get_double("quantum_m", lo.quantum, 0.0, 1.0);
    l.finish();
  }
  if (auto v = r.optional("odometry")) {
    yaml::MapReader d(*v);
    o.odometry_translation = d.get_double("translation", 0.0, 0.0, 1.0);
    o.odometry_rotation = d.get_double("rotation", 0.0, 0.0, 10.0);
    d.finish();
  }
  r.finish();
  if (!o.sonar.enabled && !o.laser.enabled)
    r.fail("at least one of sonar and laser must be enabled");
  return o;
}

}  // namespace dsc::sim
