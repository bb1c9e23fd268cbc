// The simulated run: determinism per seed, in-memory source == replayed log,
// the trajectory's limits, the paper hallways' sensing situations, world-file
// errors.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "dsc/error.hpp"
#include "dsc/own_log.hpp"
#include "dsc/sim/simulator.hpp"
#include "dsc/sim/world.hpp"

namespace {

namespace fs = std::filesystem;
using namespace dsc::sim;

const fs::path kWorlds = fs::path(DSC_SOURCE_DIR) / "configs" / "worlds";
constexpr double kDeg = std::numbers::pi / 180.0;

std::string log_text(const World& w, std::uint64_t seed, const SimOptions& o = {}) {
  std::ostringstream out;
  write_log(w, o, seed, out);
  return out.str();
}

TEST(SimSource, SameSeedGivesByteIdenticalLogs) {
  const World w = load_world(kWorlds / "narrow.yaml");
  const std::string a = log_text(w, 7);
  const std::string b = log_text(w, 7);
  EXPECT_EQ(a, b);
  EXPECT_GT(a.size(), 100000U);
  EXPECT_NE(a, log_text(w, 8));
  // With odometry noise too.
  SimOptions o;
  o.odometry_translation = 0.02;
  o.odometry_rotation = 0.01;
  EXPECT_EQ(log_text(w, 3, o), log_text(w, 3, o));
}

TEST(SimSource, ReplayedLogEqualsTheInMemorySource) {
  const World w = load_world(kWorlds / "window.yaml");
  SimOptions o;
  o.odometry_translation = 0.01;
  const fs::path p =
      fs::temp_directory_path() / ("dsc_test_sim_" + std::to_string(::getpid()) + ".dsclog");
  {
    std::ofstream f(p, std::ios::binary);
    write_log(w, o, 11, f);
  }
  dsc::OwnLogReader r(p);
  auto src = make_source(w, o, 11);
  ASSERT_EQ(r.devices().size(), src->devices().size());
  for (std::size_t d = 0; d < r.devices().size(); ++d) {
    const auto& a = r.devices()[d].beams;
    const auto& b = src->devices()[d].beams;
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(a[i].x, b[i].x);
      EXPECT_EQ(a[i].y, b[i].y);
      EXPECT_EQ(a[i].theta, b[i].theta) << "device " << d << " beam " << i;
    }
  }
  dsc::Scan x;
  dsc::Scan y;
  std::size_t n = 0;
  while (src->next(x)) {
    ASSERT_TRUE(r.next(y));
    ASSERT_EQ(x.device, y.device);
    EXPECT_EQ(x.time, y.time);
    EXPECT_EQ(x.robot.x, y.robot.x);
    EXPECT_EQ(x.robot.y, y.robot.y);
    EXPECT_EQ(x.robot.theta, y.robot.theta);
    EXPECT_EQ(x.robot_true->x, y.robot_true->x);
    EXPECT_EQ(x.robot_true->theta, y.robot_true->theta);
    ASSERT_EQ(x.ranges, y.ranges) << "scan " << n;
    ++n;
  }
  EXPECT_FALSE(r.next(y));
  // 6 m at 0.3 m/s ≈ 20 s: sonar every 0.32 s (≈ 63 rings), laser every
  // 0.2 s (≈ 101 scans).
  EXPECT_GT(n, 150U);
  EXPECT_LT(n, 175U);
}

TEST(SimSource, TrajectoryCoversSixMetresNearTheCentreLine) {
  const World w = load_world(kWorlds / "wide.yaml");
  for (std::uint64_t seed : {1ULL, 2ULL, 99ULL}) {
    const RobotPath path(w.trajectory, seed);
    // s(t) = v0 (t − ε τ/(2π)(cos(2πt/τ + χ) − cos χ)); the bracket's second
    // term is at most ε τ/π·v0 = 0.1 · 8/π · 0.3 = 0.076 m in size, so
    // T = 20 s ± 0.255 s.
    EXPECT_NEAR(path.end_time(), 20.0, 0.26);
    EXPECT_NEAR(path.distance(path.end_time()), 6.0, 1e-9);
    const dsc::Pose2 p0 = path.pose(0.0);
    EXPECT_DOUBLE_EQ(p0.x, w.trajectory.start.x);
    EXPECT_LE(std::abs(p0.y), 0.05);  // starts within A of the centre line
    for (double t = 0.0; t <= path.end_time(); t += 0.1) {
      const dsc::Pose2 p = path.pose(t);
      // |lateral| ≤ A = 0.05 m; heading ≤ atan(slope) + 2°, slope
      // ≤ 0.05·(0.7·2π/4 + 0.3·2π/2) = 0.1021 (shortest wavelengths 4 m, 2 m).
      EXPECT_LE(std::abs(p.y), 0.05 + 1e-12);
      EXPECT_LE(std::abs(p.theta), std::atan(0.1021) + 2.0 * kDeg);
    }
  }
}

TEST(SimSource, SmoothHallwayDefeatsTheObliqueTransducers) {
  const World w = load_world(kWorlds / "narrow.yaml");
  auto src = make_source(w, SimOptions{}, 5);
  ASSERT_EQ(src->devices().size(), 2U);
  EXPECT_EQ(src->devices()[0].name, "sonar");
  EXPECT_EQ(src->devices()[0].beams.size(), 16U);
  EXPECT_EQ(src->devices()[1].name, "laser");
  EXPECT_EQ(src->devices()[1].beams.size(), 361U);
  dsc::Scan s;
  int rings = 0;
  int side_echo = 0;
  int oblique_echo = 0;
  int laser_side_ok = 0;
  int scans = 0;
  while (src->next(s)) {
    if (s.device == 0) {
      ++rings;
      // Transducer 4 faces the left wall (y = 0.9) at ≈ normal incidence from
      // 0.24 m off centre: 0.9 − 0.24 = 0.66 m, ± the 0.05 m lateral wobble
      // (the fan's most normal ray reads the perpendicular distance whatever
      // the heading wobble), ± 4.5σ of noise (σ = 1 % · 0.7 m = 7 mm): < 0.08.
      if (std::abs(s.ranges[4] - 0.66) < 0.08) ++side_echo;
      // Transducers 2 and 6 (45°, 135°) meet the walls at ≈ 45°: mirrored
      // away, no echo (6.5 m).
      if (s.ranges[2] < 6.5F || s.ranges[6] < 6.5F) ++oblique_echo;
    } else {
      ++scans;
      // Laser beam 360 (+90°) from 0.1 m ahead of the centre: ≈ 0.9 m.
      if (std::abs(s.ranges[360] - 0.9) < 0.13) ++laser_side_ok;
    }
  }
  EXPECT_EQ(side_echo, rings);
  EXPECT_EQ(oblique_echo, 0);
  EXPECT_EQ(laser_side_ok, scans);
}

TEST(SimSource, LaserSeesThroughTheWindows) {
  const World w = load_world(kWorlds / "window.yaml");
  SimOptions o;
  o.sonar.enabled = false;
  auto src = make_source(w, o, 5);
  ASSERT_EQ(src->devices().size(), 1U);
  dsc::Scan s;
  int beyond = 0;
  int total = 0;
  while (src->next(s)) {
    // Beam 300 (+60°) crosses y = 1 (the window row) about 1.15 m ahead; the
    // run (x 10.5..16.5) sees windows [9.5, 12.5], [13.5, 16.5], [17.5, 20.5],
    // so most of these beams pass (p = 0.9) and reach the facade at y = 11
    // (≈ 11.5 m) — far beyond the hallway's 1 m half-width.
    ++total;
    if (s.ranges[300] > 5.0F) ++beyond;
  }
  EXPECT_GT(beyond, total / 2);
}

TEST(SimWorld, StrictYamlErrorsNameTheLine) {
  const std::string good =
      "world: 1\nname: t\nmaterials:\n  m:\n    sonar: {surface: smooth}\n    laser: {type: "
      "opaque}\n"
      "walls:\n  - {from: [0, 0], to: [1, 0], material: m}\ntrajectory:\n  start: [0, 0]\n";
  const World w = parse_world(good, "good.yaml");
  EXPECT_EQ(w.walls.size(), 1U);
  EXPECT_NEAR(w.materials[0].sonar.critical_angle, 3.0 * kDeg, 1e-15);  // smooth default
  auto fails_at = [](const std::string& text, int line, const std::string& what) {
    try {
      (void)parse_world(text, "w.yaml");
      ADD_FAILURE() << "no error";
    } catch (const dsc::ConfigError& e) {
      EXPECT_EQ(e.where().line, line) << e.what();
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  std::string bad = good;
  bad.replace(bad.find("material: m}"), 12, "material: x}");
  fails_at(bad, 8, "unknown material 'x'");
  bad = good;
  bad.replace(bad.find("{type: opaque}"), 14, "{type: paper}");
  fails_at(bad, 6, "paper");
  fails_at(good + "colour: red\n", 11, "colour");
  // Points are bounded (found by fuzz_world: 1e105 overflowed the cell walk).
  bad = good;
  bad.replace(bad.find("to: [1, 0]"), 10, "to: [1, -1e105]");
  fails_at(bad, 8, "outside ±10000 m");
  bad = good;
  bad.replace(bad.find("start: [0, 0]"), 13, "start: [10000.5, 0]");
  fails_at(bad, 10, "coordinate 10000.5 is outside");
  bad = good;
  bad.replace(bad.find("start: [0, 0]"), 13, "start: [10000, -10000]");
  EXPECT_EQ(parse_world(bad, "w.yaml").trajectory.start.y, -10000.0);  // the limit itself is fine
}

}  // namespace

namespace {

TEST(SimOptionsYaml, KeysOverrideDefaultsAndUnknownKeysFail) {
  const YAML::Node n = dsc::yaml::load_string(
      "sonar: {rays: 11, max_range_m: 5.0}\nlaser: {resolution_deg: 1.0, max_range_m: 8, "
      "mount: [0.2, 0, 0]}\nodometry: {translation: 0.02}\n",
      "opts.yaml");
  const SimOptions o = read_sim_options(dsc::yaml::Value{n, "opts.yaml", ""});
  EXPECT_EQ(o.sonar.physics.rays, 11);
  EXPECT_DOUBLE_EQ(o.sonar.physics.max_range, 5.0);
  EXPECT_DOUBLE_EQ(o.sonar.period, 0.32);  // default kept
  EXPECT_NEAR(o.laser.resolution, std::numbers::pi / 180.0, 1e-15);
  EXPECT_DOUBLE_EQ(o.laser.mount.x, 0.2);
  EXPECT_DOUBLE_EQ(o.odometry_translation, 0.02);
  // 180° at 1°: 181 beams.
  EXPECT_EQ(sim_devices(o)[1].beams.size(), 181U);
  const YAML::Node bad = dsc::yaml::load_string("laser:\n  colour: red\n", "bad.yaml");
  try {
    (void)read_sim_options(dsc::yaml::Value{bad, "bad.yaml", ""});
    ADD_FAILURE() << "no error";
  } catch (const dsc::ConfigError& e) {
    EXPECT_EQ(e.where().line, 2) << e.what();
  }
}

}  // namespace
