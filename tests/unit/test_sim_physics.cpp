// Sonar and laser ray physics of the simulator, against values worked out by
// hand (issue 5 item 7), and the truth map of a tiny world cell by cell.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "dsc/sim/physics.hpp"
#include "dsc/sim/simulator.hpp"
#include "dsc/sim/world.hpp"

namespace {

using dsc::Point2;
using dsc::Pose2;
using namespace dsc::sim;

constexpr double kDeg = std::numbers::pi / 180.0;

World base_world() {
  World w;
  w.name = "test";
  Material smooth;
  smooth.name = "smooth";
  smooth.sonar.critical_angle = 3.0 * kDeg;
  Material rough;
  rough.name = "rough";
  rough.sonar.rough = true;
  rough.sonar.critical_angle = 80.0 * kDeg;
  Material glass;
  glass.name = "glass";
  glass.sonar.critical_angle = 3.0 * kDeg;
  glass.laser = LaserSurface{true, 10.0 * kDeg, 1.0};
  w.materials = {smooth, rough, glass};
  return w;
}

void add_wall(World& w, Point2 a, Point2 b, const char* material) {
  w.walls.push_back(Wall{a, b, w.material_index(material)});
}

// Default transducer: ±12.5° beam, 25 rays (1.04° apart, the axis ray
// included), 0.15–6.5 m, 2 bounces.
const SonarParams kSonar{};

TEST(SimSonar, SmoothWallAtNormalIncidenceReadsTheWallDistance) {
  World w = base_world();
  add_wall(w, {2.0, -5.0}, {2.0, 5.0}, "smooth");
  const RayCaster c(w);
  // The axis ray meets the wall x = 2 at ψ = 0 after 2 m; every other ray is
  // longer (2 / cos φ), so the first echo is at 2.000 m.
  const SonarEcho e = trace_sonar(c, Pose2{0.0, 0.0, 0.0}, kSonar);
  EXPECT_TRUE(e.echo);
  EXPECT_NEAR(e.range, 2.0, 1e-12);
  EXPECT_EQ(e.bounces, 0);
}

TEST(SimSonar, SmoothWallAt45DegreesGivesNoEcho) {
  World w = base_world();
  add_wall(w, {2.0, -10.0}, {2.0, 10.0}, "smooth");
  const RayCaster c(w);
  // Axis at 45° to the wall normal: the rays meet the wall at ψ ∈ [32.5°,
  // 57.5°], all beyond the 3° critical angle, and are mirrored away into
  // empty space: no echo, the reading is max range.
  const SonarEcho e = trace_sonar(c, Pose2{0.0, 0.0, 45.0 * kDeg}, kSonar);
  EXPECT_FALSE(e.echo);
  EXPECT_DOUBLE_EQ(e.range, 6.5);
}

TEST(SimSonar, SmoothWallAt45DegreesGivesMultipathLongerThanTheWall) {
  World w = base_world();
  // Mirror through (2, 0) at 45°: the axis ray (+x) meets it at ψ = 45° and
  // is reflected to +y (d' = d − 2(d·n)n with n = (−1, 1)/√2 gives (0, 1)); it
  // meets the wall y = 3 at (2, 3) at normal incidence and echoes back along
  // the same path: range = 2 + 3 = 5 m, longer than the 2 m to the mirror.
  // A ray at angle φ leaves the mirror at 90° − φ and meets y = 3 at ψ = |φ|,
  // so only |φ| ≤ 3° echo, and their paths (≈ 5.0008 m for φ = ±1.04°) are
  // longer than the axis ray's.
  add_wall(w, {0.0, -2.0}, {4.0, 2.0}, "smooth");
  add_wall(w, {0.0, 3.0}, {5.0, 3.0}, "smooth");
  const RayCaster c(w);
  const SonarEcho e = trace_sonar(c, Pose2{0.0, 0.0, 0.0}, kSonar);
  EXPECT_TRUE(e.echo);
  EXPECT_NEAR(e.range, 5.0, 1e-9);
  EXPECT_EQ(e.bounces, 1);
  EXPECT_GT(e.range, 2.0);
}

TEST(SimSonar, RoughWallAt45DegreesReadsTheNearestPointInTheBeam) {
  World w = base_world();
  add_wall(w, {2.0, -10.0}, {2.0, 10.0}, "rough");
  const RayCaster c(w);
  // Rough (ψc = 80°): every ray of the beam echoes; the shortest is the beam
  // edge at 45° − 12.5° = 32.5° from the normal: 2 / cos 32.5° = 2.371 m.
  const SonarEcho e = trace_sonar(c, Pose2{0.0, 0.0, 45.0 * kDeg}, kSonar);
  EXPECT_TRUE(e.echo);
  EXPECT_NEAR(e.range, 2.0 / std::cos(32.5 * kDeg), 1e-9);
  EXPECT_NEAR(e.range, 2.3714, 1e-4);
  EXPECT_EQ(e.bounces, 0);
}

TEST(SimSonar, EchoesOutsideTheRangeWindowAreLost) {
  World near = base_world();
  add_wall(near, {0.1, -5.0}, {0.1, 5.0}, "smooth");  // 0.1 m < 0.15 m blanking
  EXPECT_FALSE(trace_sonar(RayCaster(near), Pose2{}, kSonar).echo);
  World far = base_world();
  add_wall(far, {7.0, -5.0}, {7.0, 5.0}, "smooth");  // 7 m > 6.5 m
  EXPECT_FALSE(trace_sonar(RayCaster(far), Pose2{}, kSonar).echo);
}

TEST(SimSonar, WallJustOutsideTheVisibilityAngleIsMissed) {
  World w = base_world();
  add_wall(w, {2.0, -10.0}, {2.0, 10.0}, "smooth");
  const RayCaster c(w);
  // Visible while some ray is within 3° of the normal: |axis| ≤ 12.5° + 3°.
  EXPECT_TRUE(trace_sonar(c, Pose2{0, 0, 15.0 * kDeg}, kSonar).echo);
  EXPECT_FALSE(trace_sonar(c, Pose2{0, 0, 16.0 * kDeg}, kSonar).echo);
  // The ring's 22.5° neighbour of a wall-facing transducer never sees it.
  EXPECT_FALSE(trace_sonar(c, Pose2{0, 0, 22.5 * kDeg}, kSonar).echo);
}

TEST(SimLaser, GlassPassesAt60DegreesAndReturnsAt0Degrees) {
  World w = base_world();
  add_wall(w, {2.0, -20.0}, {2.0, 20.0}, "glass");
  add_wall(w, {5.0, -20.0}, {5.0, 20.0}, "smooth");  // opaque wall behind the glass
  const RayCaster c(w);
  Rng rng(1);
  const LaserParams lp{};
  // 0°: inside the 10° return cone: the glass returns it at 2 m.
  const LaserEcho e0 = trace_laser(c, Pose2{0, 0, 0.0}, lp, rng);
  EXPECT_TRUE(e0.echo);
  EXPECT_NEAR(e0.range, 2.0, 1e-12);
  EXPECT_EQ(e0.glass_passes, 0);
  // 60°: passes (probability 1) and hits the wall x = 5 at 5 / cos 60° = 10 m.
  const LaserEcho e60 = trace_laser(c, Pose2{0, 0, 60.0 * kDeg}, lp, rng);
  EXPECT_TRUE(e60.echo);
  EXPECT_NEAR(e60.range, 10.0, 1e-9);
  EXPECT_EQ(e60.glass_passes, 1);
}

TEST(SimLaser, GlassThatNeverPassesReturnsAtTheGlass) {
  World w = base_world();
  w.materials[2].laser.pass_probability = 0.0;
  add_wall(w, {2.0, -20.0}, {2.0, 20.0}, "glass");
  const RayCaster c(w);
  Rng rng(1);
  // 60°: 2 / cos 60° = 4 m.
  const LaserEcho e = trace_laser(c, Pose2{0, 0, 60.0 * kDeg}, LaserParams{}, rng);
  EXPECT_TRUE(e.echo);
  EXPECT_NEAR(e.range, 4.0, 1e-9);
}

TEST(SimLaser, PassProbabilityIsHonoured) {
  World w = base_world();
  w.materials[2].laser.pass_probability = 0.9;
  add_wall(w, {2.0, -20.0}, {2.0, 20.0}, "glass");
  const RayCaster c(w);
  Rng rng(42);
  int passed = 0;
  const int n = 10000;
  for (int i = 0; i < n; ++i) {
    const LaserEcho e = trace_laser(c, Pose2{0, 0, 60.0 * kDeg}, LaserParams{}, rng);
    if (!e.echo) ++passed;  // nothing behind the glass: a pass is "no echo"
  }
  // Binomial(10000, 0.9): σ = sqrt(n p (1 − p)) = 30; allow 4σ = 120.
  EXPECT_NEAR(passed, 9000, 120);
}

TEST(SimTruth, TinyWorldCellByCell) {
  World w = base_world();
  // Grid 5 × 4 cells of 1 m, origin (0, 0).
  // Wall A along row 0: (0.5, 0.5)–(4.5, 0.5) passes through cells (0..4, 0).
  // Wall B (1.5, 1.2)–(3.5, 2.8), slope 0.8: starts in (1, 1); crosses x = 2 at
  // y = 1.6 -> (2, 1); y = 2 at x = 2.5 -> (2, 2); x = 3 at y = 2.4 -> (3, 2);
  // ends in (3, 2).
  // Free region (0, 0)–(5, 0)–(5, 3)–(0, 3): centres of rows 0..2 inside,
  // row 3 (centre y = 3.5) outside -> unknown.
  add_wall(w, {0.5, 0.5}, {4.5, 0.5}, "smooth");
  add_wall(w, {1.5, 1.2}, {3.5, 2.8}, "smooth");
  w.free_regions.push_back({{0, 0}, {5, 0}, {5, 3}, {0, 3}});
  const dsc::GridGeometry g(5, 4, 1.0, Point2{0, 0});
  const dsc::LabelMap m = truth_map(w, g);
  // Rows from the top (y = 3) down; '.' unknown, 'F' free, 'O' occupied.
  const char* expect[4] = {".....", "FFOOF", "FOOFF", "OOOOO"};
  for (int row = 0; row < 4; ++row) {
    for (int x = 0; x < 5; ++x) {
      const int y = 3 - row;
      const dsc::CellLabel l = m.at(dsc::CellCoord{x, y});
      const char got = l == dsc::CellLabel::occupied ? 'O' : l == dsc::CellLabel::free ? 'F' : '.';
      EXPECT_EQ(got, expect[row][x]) << "cell (" << x << ", " << y << ")";
    }
  }
}

}  // namespace

namespace {

// The truth map's wall cells are raster::walk_segment's (issue 15): the
// cells a wall crosses over a positive length. Two cases where the
// simulator's former walk differed (its tie rule stepped y first, and it
// marked the cell a wall merely ends on).
TEST(SimTruth, WallCellsAreTheCellsCrossedOverAPositiveLength) {
  World w = base_world();
  // Wall C (0.5, 0.5)–(2.5, 2.5), slope 1: passes exactly through the cell
  // corners (1, 1) and (2, 2), so the walk steps diagonally: cells (0, 0),
  // (1, 1), (2, 2) only. (The former walk also marked (0, 1) and (1, 2),
  // which the wall touches only at a corner.)
  add_wall(w, {0.5, 0.5}, {2.5, 2.5}, "smooth");
  // Wall D (2.5, 3.5)–(4.0, 3.5): ends exactly on the line x = 4, so it
  // crosses cells (2, 3) and (3, 3) and not (4, 3), which cell_of((4, 3.5))
  // names. (The former walk marked (4, 3) too.)
  add_wall(w, {2.5, 3.5}, {4.0, 3.5}, "smooth");
  const dsc::GridGeometry g(5, 4, 1.0, Point2{0, 0});
  const dsc::LabelMap m = truth_map(w, g);
  // Rows from the top (y = 3) down; no free region, so '.' or 'O'.
  const char* expect[4] = {"..OO.", "..O..", ".O...", "O...."};
  for (int row = 0; row < 4; ++row) {
    for (int x = 0; x < 5; ++x) {
      const int y = 3 - row;
      const bool occupied = m.at(dsc::CellCoord{x, y}) == dsc::CellLabel::occupied;
      EXPECT_EQ(occupied ? 'O' : '.', expect[row][x]) << "cell (" << x << ", " << y << ")";
    }
  }
}

}  // namespace
