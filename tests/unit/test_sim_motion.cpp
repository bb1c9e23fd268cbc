// The simulator's motion features (issue 17 item 5): a trajectory that turns
// corners (waypoints), moving obstacles seen by both sensors at the time of
// each reading, the truth map without them, and their world-file errors.
// Values worked out by hand in the comments.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>

#include "dsc/error.hpp"
#include "dsc/sim/physics.hpp"
#include "dsc/sim/simulator.hpp"
#include "dsc/sim/world.hpp"

namespace {

using dsc::Point2;
using dsc::Pose2;
using namespace dsc::sim;

constexpr double kPi = std::numbers::pi;

// A trajectory with no randomness left in it: no speed variation, no
// wobble, so s(t) = v·t exactly and the robot is on the centre line.
Trajectory calm(double speed) {
  Trajectory tr;
  tr.start = Point2{0.0, 0.0};
  tr.speed = speed;
  tr.speed_variation = 0.0;
  tr.lateral_wobble = 0.0;
  tr.heading_wobble = 0.0;
  return tr;
}

// start (0, 0) → (2, 0) → (2, 2), turn radius 0.5 m, 0.5 m/s.
// The corner turns +90°, so each leg gives up r·tan 45° = 0.5 m to the arc:
//   leg 1: (0, 0) → (1.5, 0), s ∈ [0, 1.5];
//   arc:   centre (1.5, 0.5), radius 0.5, length 0.5·π/2 = π/4,
//          s ∈ [1.5, 1.5 + π/4];
//   leg 2: (2, 0.5) → (2, 2), 1.5 m, s ∈ [1.5 + π/4, 3 + π/4].
Trajectory l_turn() {
  Trajectory tr = calm(0.5);
  tr.waypoints = {{2.0, 0.0}, {2.0, 2.0}};
  tr.turn_radius = 0.5;
  tr.distance = 3.0 + kPi / 4.0;
  return tr;
}

TEST(SimTrajectory, CentreLineOfAnLTurnIsLegArcLeg) {
  const std::vector<PathPiece> p = centre_line(l_turn());
  ASSERT_EQ(p.size(), 3U);
  EXPECT_NEAR(p[0].length, 1.5, 1e-12);
  EXPECT_EQ(p[0].curvature, 0.0);
  EXPECT_NEAR(p[1].s0, 1.5, 1e-12);
  EXPECT_NEAR(p[1].length, kPi / 4.0, 1e-12);
  EXPECT_NEAR(p[1].curvature, 2.0, 1e-12);  // 1/r, turning left
  EXPECT_NEAR(p[1].p0.x, 1.5, 1e-12);
  EXPECT_NEAR(p[1].p0.y, 0.0, 1e-12);
  EXPECT_NEAR(p[2].s0, 1.5 + kPi / 4.0, 1e-12);
  EXPECT_NEAR(p[2].length, 1.5, 1e-12);
  EXPECT_NEAR(p[2].p0.x, 2.0, 1e-12);
  EXPECT_NEAR(p[2].p0.y, 0.5, 1e-12);
  EXPECT_NEAR(p[2].heading0, kPi / 2.0, 1e-12);
}

TEST(SimTrajectory, PoseAtGivenTimesAroundTheCorner) {
  const RobotPath path(l_turn(), 1);
  // t = 1 s: s = 0.5 on leg 1 → (0.5, 0), heading 0.
  Pose2 p = path.pose(1.0);
  EXPECT_NEAR(p.x, 0.5, 1e-12);
  EXPECT_NEAR(p.y, 0.0, 1e-12);
  EXPECT_NEAR(p.theta, 0.0, 1e-12);
  // t = 3 + π/4 s: s = 1.5 + π/8, half-way round the arc: 45° turned, at
  // centre + 0.5·(sin 45°, −cos 45°) = (1.5 + 0.353553, 0.5 − 0.353553).
  p = path.pose(3.0 + kPi / 4.0);
  EXPECT_NEAR(p.x, 1.5 + 0.5 * std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(p.y, 0.5 - 0.5 * std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(p.theta, kPi / 4.0, 1e-12);
  EXPECT_NEAR(p.x, 1.853553, 1e-6);
  EXPECT_NEAR(p.y, 0.146447, 1e-6);
  // t = 6 s: s = 3, 3 − (1.5 + π/4) = 0.714602 up leg 2 → (2, 1.214602), 90°.
  p = path.pose(6.0);
  EXPECT_NEAR(p.x, 2.0, 1e-12);
  EXPECT_NEAR(p.y, 0.5 + 3.0 - 1.5 - kPi / 4.0, 1e-12);
  EXPECT_NEAR(p.y, 1.214602, 1e-6);
  EXPECT_NEAR(p.theta, kPi / 2.0, 1e-12);
  // The run ends at s = 3 + π/4: t = (3 + π/4)/0.5 = 7.570796 s, at (2, 2).
  EXPECT_NEAR(path.end_time(), 7.570796, 1e-6);
  p = path.pose(path.end_time());
  EXPECT_NEAR(p.x, 2.0, 1e-9);
  EXPECT_NEAR(p.y, 2.0, 1e-9);
}

TEST(SimTrajectory, HeadingIsTheDirectionOfMotionOnTheOffsetCurve) {
  // With lateral wobble, the pose leaves the centre line along its normal;
  // without heading wobble, the heading must be the direction in which the
  // robot moves (independent check: a central difference of the position),
  // on the legs and on the arc, where the offset curve's tangent is
  // T·(1 − κy) + y'·N.
  Trajectory tr = l_turn();
  tr.lateral_wobble = 0.2;
  tr.speed_variation = 0.1;
  const RobotPath path(tr, 5);
  const double h = 1e-6;
  for (double t = 0.5; t < path.end_time() - 0.5; t += 0.25) {
    const Pose2 a = path.pose(t - h);
    const Pose2 b = path.pose(t + h);
    const double moving = std::atan2(b.y - a.y, b.x - a.x);
    EXPECT_NEAR(std::remainder(path.pose(t).theta - moving, 2.0 * kPi), 0.0, 1e-6) << "t " << t;
  }
  // The wobble stays within its amplitude of the centre line: on leg 2
  // (x = 2) |x − 2| ≤ 0.2, e.g. at t = 6.5 s (s ≥ 0.5·0.9·6.5 = 2.9 > 2.29).
  EXPECT_LE(std::fabs(path.pose(6.5).x - 2.0), 0.2 + 1e-12);
}

TEST(SimTrajectory, StraightTrajectoryIsUnchangedByTheFeature) {
  // Without waypoints the pose is the old closed form: s along the heading.
  Trajectory tr = calm(0.3);
  tr.heading = kPi / 6.0;
  const RobotPath path(tr, 2);
  // t = 10 s: s = 3 m at 30° → (3 cos 30°, 3 sin 30°) = (2.598076, 1.5).
  const Pose2 p = path.pose(10.0);
  EXPECT_NEAR(p.x, 2.598076, 1e-6);
  EXPECT_NEAR(p.y, 1.5, 1e-12);
  EXPECT_NEAR(p.theta, kPi / 6.0, 1e-12);
}

World person_world() {
  World w;
  w.name = "person";
  Material brick;
  brick.name = "brick";
  brick.sonar = SonarSurface{true, 80.0 * kPi / 180.0};
  Material person;
  person.name = "person";
  person.sonar = SonarSurface{true, 80.0 * kPi / 180.0};
  w.materials = {brick, person};
  w.walls.push_back(Wall{{8.0, -3.0}, {8.0, 3.0}, 0});
  w.free_regions.push_back({{-1.0, -3.0}, {8.0, -3.0}, {8.0, 3.0}, {-1.0, 3.0}});
  w.trajectory = calm(0.3);
  w.trajectory.distance = 3.0;
  Obstacle ob;
  ob.name = "walker";
  ob.radius = 0.25;
  ob.path = {{4.0, 0.0}, {4.0, 1.0}};
  ob.speed = 0.5;
  ob.start_time = 1.92;
  ob.material = 1;
  w.obstacles.push_back(ob);
  return w;
}

TEST(SimObstacle, CentreAlongItsPathAtTheTime) {
  Obstacle ob = person_world().obstacles[0];
  // Leaves (4, 0) at 1.92 s at 0.5 m/s; the path is 1 m: at its end at 3.92 s.
  EXPECT_FALSE(ob.centre(1.9).has_value());  // not there yet
  EXPECT_NEAR(ob.centre(2.92)->y, 0.5, 1e-12);
  EXPECT_FALSE(ob.centre(4.0).has_value());  // walked out (repeat: once)
  ob.back_and_forth = true;
  // 4.42 s: walked 1.25 m = to the end and 0.25 m back → y = 0.75.
  EXPECT_NEAR(ob.centre(4.42)->y, 0.75, 1e-12);
  // 6.42 s: walked 2.25 m = one round trip (2 m) and 0.25 m → y = 0.25.
  EXPECT_NEAR(ob.centre(6.42)->y, 0.25, 1e-12);
}

TEST(SimObstacle, WaitsAtItsPointsThenWalksOn) {
  Obstacle ob;
  ob.path = {{0.0, 0.0}, {2.0, 0.0}, {2.0, 1.0}};
  ob.waits = {1.0, 3.0, 0.5};
  ob.speed = 0.5;
  ob.start_time = 2.0;
  // Timeline from 2 s: stands at (0, 0) until 3 s; walks 2 m in 4 s to
  // (2, 0) at 7 s; stands until 10 s; walks 1 m in 2 s to (2, 1) at 12 s;
  // stands until 12.5 s; then gone (once).
  EXPECT_FALSE(ob.centre(1.5).has_value());
  EXPECT_NEAR(ob.centre(2.5)->x, 0.0, 1e-12);
  EXPECT_NEAR(ob.centre(5.0)->x, 1.0, 1e-12);  // 2 s of walking: 1 m
  EXPECT_NEAR(ob.centre(8.5)->x, 2.0, 1e-12);  // standing
  EXPECT_NEAR(ob.centre(8.5)->y, 0.0, 1e-12);
  EXPECT_NEAR(ob.centre(11.0)->y, 0.5, 1e-12);  // 1 s up the last leg
  EXPECT_NEAR(ob.centre(12.4)->y, 1.0, 1e-12);
  EXPECT_FALSE(ob.centre(12.6).has_value());
  // Back and forth: stops 0, 1, 2, 1 and round again; one cycle is
  // waits 1 + 3 + 0.5 + 3 = 7.5 s plus walks 4 + 2 + 2 + 4 = 12 s = 19.5 s.
  // At 2 + 15 s: 1 + 4 + 3 + 2 + 0.5 = 10.5 s brings it back to (2, 1);
  // then 2 s down to (2, 0) at 12.5 s, 3 s standing there until 15.5 s.
  ob.back_and_forth = true;
  EXPECT_NEAR(ob.centre(17.0)->x, 2.0, 1e-12);
  EXPECT_NEAR(ob.centre(17.0)->y, 0.0, 1e-12);
  // At 2 + 19.5 + 0.5 s: the second cycle, standing at (0, 0) again.
  EXPECT_NEAR(ob.centre(22.0)->x, 0.0, 1e-12);
  // At 2 + 16.5 s: 1 s into the 4 s walk from (2, 0) back to (0, 0): x = 1.5.
  EXPECT_NEAR(ob.centre(18.5)->x, 1.5, 1e-12);
}

TEST(SimObstacle, LaserAndSonarHitTheDiscWhereItIsAtTheReadingsTime) {
  World w = person_world();
  SimOptions o;
  o.laser.noise_sigma = 0.0;
  o.laser.quantum = 0.001;
  o.sonar.noise_fraction = 0.0;
  o.sonar.noise_floor = 0.0;
  auto src = make_source(w, o, 1);
  ASSERT_EQ(src->devices().size(), 2U);
  const std::size_t forward_laser_beam = 180;  // −90° + 180 · 0.5° = 0°
  bool saw_sonar = false;
  bool saw_laser = false;
  dsc::Scan s;
  while (src->next(s)) {
    if (s.device == 0 && std::fabs(s.time - 1.92) < 1e-9) {
      // Ring cycle 6 at 1.92 s: robot at x = 0.3·1.92 = 0.576, transducer 0
      // at 0.576 + 0.24 = 0.816; the disc (centre (4, 0), just arrived)
      // is rough: the axis ray echoes at normal incidence from
      // 4 − 0.25 − 0.816 = 2.934 m (off-axis rays are longer).
      EXPECT_NEAR(s.ranges[0], 2.934, 1e-6);
      // Without the obstacle the end wall is 8 − 0.816 = 7.184 m away,
      // beyond 6.5 m: no echo.
      saw_sonar = true;
    }
    if (s.device == 0 && std::fabs(s.time - 1.6) < 1e-9) {
      EXPECT_EQ(s.ranges[0], 6.5f);  // 1.6 s: the person is not there yet
    }
    if (s.device == 1 && std::fabs(s.time - 2.0) < 1e-9) {
      // Laser scan 10 at 2.0 s: robot at 0.6, laser at 0.7; the disc has
      // walked 0.04 m: centre (4, 0.04). The 0° beam (y = 0) enters it at
      // x = 4 − √(0.25² − 0.04²) = 4 − √0.0609 = 3.753221: range 3.053 m
      // (mm quantum).
      EXPECT_NEAR(s.ranges[forward_laser_beam], 3.053, 1e-6);
      saw_laser = true;
    }
    if (s.device == 1 && std::fabs(s.time - 4.0) < 1e-9) {
      // 4.0 s: the person has walked out; robot at 1.2, laser at 1.3, the
      // brick wall at 8: 6.7 m.
      EXPECT_NEAR(s.ranges[forward_laser_beam], 6.7, 1e-6);
    }
  }
  EXPECT_TRUE(saw_sonar);
  EXPECT_TRUE(saw_laser);
}

TEST(SimObstacle, RayCasterHitsTheDiscsOutsideOnly) {
  World w = person_world();
  RayCaster c(w);
  c.set_discs({Disc{{3.0, 0.0}, 0.5, 1}});
  // From (0, 0) along +x: enters the disc at x = 2.5, normal (−1, 0).
  auto hit = c.cast({0.0, 0.0}, {1.0, 0.0}, 100.0);
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(hit->distance, 2.5, 1e-12);
  EXPECT_EQ(hit->wall, 1U);  // surface index: 1 wall, then the disc
  EXPECT_EQ(hit->material, 1U);
  EXPECT_NEAR(hit->normal.x, -1.0, 1e-12);
  // Along y = 0.3: enters at x = 3 − √(0.25 − 0.09) = 2.6, cos ψ = 0.4/0.5.
  hit = c.cast({0.0, 0.3}, {1.0, 0.0}, 100.0);
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(hit->distance, 2.6, 1e-12);
  EXPECT_NEAR(hit->cos_incidence, 0.8, 1e-12);
  // Along y = 0.6 it passes by and meets the wall x = 8.
  hit = c.cast({0.0, 0.6}, {1.0, 0.0}, 100.0);
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(hit->distance, 8.0, 1e-12);
  EXPECT_EQ(hit->wall, 0U);
  // From inside the disc it is not seen.
  hit = c.cast({3.1, 0.0}, {1.0, 0.0}, 100.0);
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(hit->distance, 4.9, 1e-12);
}

TEST(SimObstacle, TruthMapIsTheStaticMap) {
  const World with = person_world();
  World without = with;
  without.obstacles.clear();
  const dsc::GridGeometry g = default_geometry(with);  // 28 m, 0.1016 m
  const dsc::LabelMap a = truth_map(with, g);
  const dsc::LabelMap b = truth_map(without, g);
  EXPECT_EQ(a.labels, b.labels);
  // The cells the person walks through are free in the truth: (4, 0.5).
  EXPECT_EQ(a.at(g.cell_of(Point2{4.0, 0.5})), dsc::CellLabel::free);
  EXPECT_EQ(a.at(g.cell_of(Point2{8.0, 0.5})), dsc::CellLabel::occupied);
}

// World-file errors: the key and line (the CLI's rows are in
// tests/integration/test_cli_catalogue.cpp).
TEST(SimWorld, WaypointAndObstacleErrorsNameTheKey) {
  const std::string head =
      "world: 1\nname: t\nmaterials:\n  m: {sonar: {surface: rough}, laser: {type: opaque}}\n"
      "  g: {sonar: {surface: smooth}, laser: {type: glass, return_cone_deg: 10, "
      "pass_probability: 0.9}}\nwalls:\n  - {from: [0, 0], to: [1, 0], material: m}\n";
  // Line 8 on.
  const std::string traj = "trajectory:\n  start: [0, 0]\n  waypoints: [[4, 0], [4, 4]]\n";
  const World w = parse_world(head + traj, "w.yaml");
  // Default distance: the whole centre line, 8 − 2·0.5 + π/4 = 7.785398.
  EXPECT_NEAR(w.trajectory.distance, 7.0 + kPi / 4.0, 1e-12);
  auto fails_at = [](const std::string& text, int line, const std::string& what) {
    try {
      (void)parse_world(text, "w.yaml");
      ADD_FAILURE() << "no error: " << what;
    } catch (const dsc::ConfigError& e) {
      EXPECT_EQ(e.where().line, line) << e.what();
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  fails_at(head + traj + "  heading_deg: 10\n", 11, "cannot be given with waypoints");
  fails_at(head + traj + "  distance_m: 9\n", 11, "longer than the waypoints' centre line");
  fails_at(head + traj + "  turn_radius_m: 5\n", 10, "turns at its ends need");
  fails_at(head + traj + "  turn_radius_m: 0.1\n  lateral_wobble_m: 0.1\n", 12,
           "smaller than turn_radius_m");
  fails_at(head + "trajectory:\n  start: [0, 0]\n  waypoints: [[4, 0], [4, 0]]\n", 10,
           "zero length");
  fails_at(head + "trajectory:\n  start: [0, 0]\n  waypoints: [[4, 0], [0, 0.001]]\n", 10,
           "no U-turns");
  fails_at(head + "trajectory:\n  start: [0, 0]\n  turn_radius_m: 1\n", 10, "waypoints only");
  const std::string ob = head + traj + "obstacles:\n";
  const World wo =
      parse_world(ob + "  - {material: m, path: [[1, 1], [2, 1]], speed_mps: 1.2}\n", "w.yaml");
  ASSERT_EQ(wo.obstacles.size(), 1U);
  EXPECT_EQ(wo.obstacles[0].radius, 0.2);  // default
  EXPECT_EQ(wo.obstacles[0].speed, 1.2);
  fails_at(ob + "  - {material: g, path: [[1, 1], [2, 1]]}\n", 12, "opaque to the laser");
  fails_at(ob + "  - {material: m, path: [[1, 1]]}\n", 12, "at least two points");
  fails_at(ob + "  - {material: m, path: [[1, 1], [2, 1]], radius_m: 0}\n", 12, "radius_m");
  fails_at(ob + "  - {material: m, path: [[1, 1], [2, 1]], repeat: twice}\n", 12, "twice");
  fails_at(ob + "  - {material: m, path: [[1, 1], [2, 1]], colour: red}\n", 12, "colour");
  fails_at(ob + "  - {material: m, path: [[1, 1], [2, 1, -3]]}\n", 12, "a wait of -3 s");
  fails_at(ob + "  - {material: m, path: [[1, 1], [2, 1, 3, 4]]}\n", 12, "[x, y, wait_s]");
  EXPECT_EQ(parse_world(ob + "  - {material: m, path: [[1, 1, 2], [2, 1]]}\n", "w.yaml")
                .obstacles[0]
                .waits,
            (std::vector<double>{2.0, 0.0}));
}

}  // namespace

namespace {

const std::filesystem::path kWorlds = std::filesystem::path(DSC_SOURCE_DIR) / "configs" / "worlds";

TEST(SimHeldOutWorlds, LHallTurnsTheCornerAndTheSonarHearsTheGlassDoor) {
  const World w = load_world(kWorlds / "l_glass_door.yaml");
  // Centre line: 5 m of leg 1 less 0.6 m, a quarter arc of 0.6 m radius,
  // 4 m of leg 2 less 0.6 m: 4.4 + 0.3π + 3.4 = 8.742478 m.
  EXPECT_NEAR(w.trajectory.distance, 7.8 + 0.3 * kPi, 1e-9);
  auto src = make_source(w, SimOptions{}, 1);
  dsc::Scan s;
  int rings_on_leg1 = 0;
  int door_echoes = 0;
  int through_door = 0;
  double last_theta = 0.0;
  while (src->next(s)) {
    const Pose2 p = *s.robot_true;
    last_theta = p.theta;
    if (s.device == 0 && p.x > 4.5 && p.x < 7.5) {
      // Transducer 0 faces the door (x = 10) within the heading wobble:
      // normal incidence on glass, an echo at 10 − (x + 0.24 cos θ) within
      // the 1 % noise (4σ) and the 3° critical angle (1/cos 3° − 1 < 0.2 %).
      ++rings_on_leg1;
      const double d = 10.0 - (p.x + 0.24 * std::cos(p.theta));
      if (std::fabs(s.ranges[0] - d) < 0.05 * d) ++door_echoes;
    }
    if (s.device == 1 && p.theta > 0.3 && p.theta < 1.2) {
      // Turning: beams that end beyond the door's plane passed the glass
      // (the room's brick wall is at x = 13).
      const auto& beams = src->devices()[1].beams;
      for (std::size_t i = 0; i < beams.size(); ++i) {
        const Pose2 b = dsc::compose(p, beams[i]);
        const double ex = b.x + s.ranges[i] * std::cos(b.theta);
        const double ey = b.y + s.ranges[i] * std::sin(b.theta);
        if (ex > 10.5 && std::fabs(ey) < 3.0) ++through_door;
      }
    }
  }
  EXPECT_GT(rings_on_leg1, 20);  // 3 m at ~0.3 m/s, a ring every 0.32 s: ~31
  EXPECT_EQ(door_echoes, rings_on_leg1);
  EXPECT_GT(through_door, 0);
  EXPECT_NEAR(last_theta, kPi / 2.0, 0.1);  // up leg 2 at the end (heading wobble ±2°)
}

TEST(SimHeldOutWorlds, WalkerKeepsThePeopleClearOfTheRobot) {
  // The robot (Nomad 200, radius 0.23 m) and the two people (0.2 m) never
  // touch in the five seeds of the attribution study: at least 0.3 m between
  // their edges at every scan (worked out in walker.yaml: ~0.31 m).
  const World w = load_world(kWorlds / "walker.yaml");
  ASSERT_EQ(w.obstacles.size(), 2U);
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    auto src = make_source(w, SimOptions{}, seed);
    dsc::Scan s;
    double gap = 1e9;
    bool saw_both = false;
    while (src->next(s)) {
      int present = 0;
      for (const Obstacle& ob : w.obstacles) {
        if (const auto c = ob.centre(s.time)) {
          ++present;
          gap = std::min(
              gap, std::hypot(c->x - s.robot_true->x, c->y - s.robot_true->y) - ob.radius - 0.23);
        }
      }
      saw_both = saw_both || present == 2;
    }
    EXPECT_GT(gap, 0.3) << "seed " << seed;
    EXPECT_TRUE(saw_both);
  }
}

}  // namespace
