// sonar_cone: Murphy's book vectors through the mass function and through the
// plugin's rasterize(), the cone footprint against an independent brute-force
// rasterization, symmetry, no-echo handling and traits.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <dsc/raster.hpp>
#include <dsc/registry.hpp>
#include <filesystem>
#include <map>
#include <memory>
#include <numbers>
#include <random>
#include <set>
#include <vector>

#include "sonar_cone/murphy_model.hpp"
#include "test_sensor_support.hpp"

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

using dsc::test::by_cell;
using dsc::test::reading_at;

const dsc::LoadedPlugin& sonar_plugin() { return dsc::test::sensor_plugin("dsc_sonar_cone.so"); }

std::unique_ptr<dsc::SensorModel> make_sonar(
    const std::vector<std::pair<std::string, double>>& overrides = {}) {
  return dsc::test::make_sensor("dsc_sonar_cone.so", overrides);
}

// Independent brute force over every cell of the grid: distance by hypot,
// angle by atan2 of the offset minus the axis, wrapped to (−π, π]; masses by
// the book's formulas written out again here.
struct Expected {
  double o = 0.0;
  double e = 0.0;
};
std::map<std::uint32_t, Expected> brute_force(const dsc::GridGeometry& g, const dsc::Reading& rd,
                                              double R, double beta, double tol, double max_occ,
                                              bool no_echo) {
  std::map<std::uint32_t, Expected> out;
  const double s = rd.range;
  const double axis = rd.pose.theta + rd.bearing;
  // No echo: empty out to the reported range (the device's maximum) or R,
  // whichever is shorter.
  const double limit = no_echo ? std::min(R, s) : std::min(R, s + tol);
  for (int y = 0; y < g.height(); ++y) {
    for (int x = 0; x < g.width(); ++x) {
      const dsc::Point2 c = g.center({x, y});
      const double dx = c.x - rd.pose.x;
      const double dy = c.y - rd.pose.y;
      const double r = std::hypot(dx, dy);
      const double a =
          r == 0.0 ? 0.0
                   : std::fabs(std::remainder(std::atan2(dy, dx) - axis, 2 * std::numbers::pi));
      if (r > limit || a > beta) continue;
      const double m = ((R - r) / R + (beta - a) / beta) / 2.0;
      Expected ex;
      if (no_echo || r < s - tol) {
        ex.e = m;
      } else {
        ex.o = m * max_occ;
      }
      if (ex.o > 0.0 || ex.e > 0.0) out[g.index({x, y})] = ex;
    }
  }
  return out;
}

TEST(SonarConeMass, BookVectors) {
  // Murphy's book, R = 10, β = 15°:
  // Region II, s = 6, r = 3.5, α = 0: mE = ((10−3.5)/10 + (15−0)/15)/2 = (0.65 + 1)/2 = 0.825.
  // Region I, s = 6, r = 6, α = 5°: mO = ((10−6)/10 + (15−5)/15)/2 · 0.98
  //                                   = (0.4 + 0.6667)/2 · 0.98 = 0.52267 ≈ 0.523.
  dsc::sonar::MurphyParams p;  // defaults: R 10, β 15°, tolerance 0.5, max_occupied 0.98
  const auto m2 = dsc::sonar::murphy_mass(p, 6.0, 3.5, 0.0, false);
  EXPECT_NEAR(m2.e, 0.825, 1e-12);
  EXPECT_EQ(m2.o, 0.0);
  const auto m1 = dsc::sonar::murphy_mass(p, 6.0, 6.0, 5.0 * kDeg, false);
  EXPECT_NEAR(m1.o, 0.98 * (0.4 + 10.0 / 15.0) / 2.0, 1e-12);
  EXPECT_NEAR(m1.o, 0.523, 5e-4);
  EXPECT_EQ(m1.e, 0.0);
  // Region I spans |r − s| ≤ 0.5; beyond is Region III (vacuous).
  EXPECT_GT(dsc::sonar::murphy_mass(p, 6.0, 6.5, 0.0, false).o, 0.0);
  const auto m3 = dsc::sonar::murphy_mass(p, 6.0, 6.51, 0.0, false);
  EXPECT_EQ(m3.o, 0.0);
  EXPECT_EQ(m3.e, 0.0);
  // Just inside Region II boundary: r = 5.49 < 5.5 is empty, r = 5.5 occupied.
  EXPECT_GT(dsc::sonar::murphy_mass(p, 6.0, 5.49, 0.0, false).e, 0.0);
  EXPECT_GT(dsc::sonar::murphy_mass(p, 6.0, 5.5, 0.0, false).o, 0.0);
  // No echo: Region II everywhere in the cone, e.g. r = 8, α = 0: (0.2 + 1)/2 = 0.6.
  EXPECT_NEAR(dsc::sonar::murphy_mass(p, 10.0, 8.0, 0.0, true).e, 0.6, 1e-12);
}

TEST(SonarConeMass, KernelEqualsReferenceFormula) {
  // The plugin's hot-loop mass function (MurphyKernel: inverses of R and β
  // precomputed) gives the book vectors and agrees with murphy_mass to
  // rounding over a grid of (s, r, α) inside the cone, echo and no echo.
  const dsc::sonar::MurphyParams p;
  const dsc::sonar::MurphyKernel k(p);
  EXPECT_NEAR(k(6.0, 3.5, 0.0, false).e, 0.825, 1e-12);
  EXPECT_NEAR(k(6.0, 6.0, 5.0 * kDeg, false).o, 0.98 * (0.4 + 10.0 / 15.0) / 2.0, 1e-12);
  int checked = 0;
  for (double s = 0.25; s < 10.0; s += 0.75) {
    for (double r = 0.0; r <= 10.0; r += 0.125) {
      for (double a = 0.0; a <= 15.0 * kDeg; a += 0.9 * kDeg) {
        for (bool no_echo : {false, true}) {
          const auto want = dsc::sonar::murphy_mass(p, s, r, a, no_echo);
          const auto got = k(s, r, a, no_echo);
          ASSERT_NEAR(got.o, want.o, 1e-14);
          ASSERT_NEAR(got.e, want.e, 1e-14);
          ++checked;
        }
      }
    }
  }
  EXPECT_GT(checked, 10000);
}

TEST(SonarConeRasterize, BookVectorsThroughPlugin) {
  auto model = make_sonar();
  // 0.5 m cells, origin (−15, −15): centres at −14.75 + 0.5·i, so the
  // transducer at (0.25, 0.25) sits on the centre of cell (30, 30).
  const dsc::GridGeometry g(60, 60, 0.5, {-15.0, -15.0});
  model->bind(g);
  std::vector<dsc::CellEvidence> ev;
  // Region II: heading 0, reading 6; the centre 3.5 m ahead is cell (37, 30).
  model->rasterize_append(reading_at(0.25, 0.25, 0.0, 6.0), ev);
  auto cells = by_cell(ev);
  ASSERT_TRUE(cells.count(g.index({37, 30})));
  EXPECT_NEAR(cells[g.index({37, 30})].e, 0.825, 1e-6);
  EXPECT_EQ(cells[g.index({37, 30})].o, 0.0F);
  // Region I: heading −5°, reading 6; the centre 6 m along +x, cell (42, 30),
  // is at r = 6, α = 5°.
  ev.clear();
  model->rasterize_append(reading_at(0.25, 0.25, -5.0 * kDeg, 6.0), ev);
  cells = by_cell(ev);
  ASSERT_TRUE(cells.count(g.index({42, 30})));
  EXPECT_NEAR(cells[g.index({42, 30})].o, 0.98 * (0.4 + 10.0 / 15.0) / 2.0, 1e-6);
  EXPECT_EQ(cells[g.index({42, 30})].e, 0.0F);
}

TEST(SonarConeRasterize, FootprintEqualsBruteForce) {
  struct Case {
    double res, x, y, heading, range, beta_deg;
    bool no_echo;
  };
  const std::vector<Case> cases = {
      {0.1016, 0.0, 0.0, 0.0, 6.0, 15.0, false},       {0.1016, 0.37, -1.21, 0.7, 3.3, 15.0, false},
      {0.1016, -2.05, 1.9, 2.9, 9.2, 15.0, false},     {0.1016, 1.0, 1.0, -1.2, 10.0, 15.0, false},
      {0.05, 0.013, 0.027, 4.4, 2.2, 12.5, false},     {0.2, -3.3, -4.1, -3.0, 5.5, 30.0, false},
      {0.25, 1.11, -0.77, 1.5707963, 7.7, 15.0, true}, {0.1016, 0.5, 0.5, 11.0, 0.3, 15.0, false},
      {0.1, 13.0, 13.0, 0.785, 6.0, 20.0, false},     // partly outside the grid
      {0.1, -0.04, 0.06, 3.14159, 4.0, 60.0, false},  // wide cone
  };
  for (const Case& c : cases) {
    const double R = 10.0;
    auto model = make_sonar({{"beta", c.beta_deg}});
    const dsc::GridGeometry g = dsc::GridGeometry::centered(28.0, c.res, {0.0, 0.0});
    model->bind(g);
    std::vector<dsc::CellEvidence> ev;
    const dsc::Reading rd = reading_at(c.x, c.y, c.heading, c.range, c.no_echo);
    model->rasterize_append(rd, ev);
    EXPECT_LE(ev.size(), model->max_cells_per_reading());
    const auto got = by_cell(ev);
    // A reading at R (10.0 above) is a no-echo reading too.
    const auto want =
        brute_force(g, rd, R, c.beta_deg * kDeg, 0.5, 0.98, c.no_echo || c.range >= R);
    EXPECT_EQ(got.size(), want.size()) << "res " << c.res << " heading " << c.heading;
    EXPECT_GT(want.size(), 0U);
    for (const auto& [cell, ex] : want) {
      auto it = got.find(cell);
      ASSERT_NE(it, got.end()) << "missing cell " << cell << " heading " << c.heading;
      EXPECT_NEAR(it->second.o, ex.o, 1e-6);
      EXPECT_NEAR(it->second.e, ex.e, 1e-6);
    }
  }
}

TEST(SonarConeRasterize, RandomFootprintsEqualBruteForce) {
  // 300 pseudo-random readings (fixed seed) on a 12 m grid at three
  // resolutions, headings over several turns (unwrapped), and half-angles
  // from 3° to 80°: the cell sets must be identical.
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> pos(-7.0, 7.0);
  std::uniform_real_distribution<double> head(-10.0, 10.0);
  std::uniform_real_distribution<double> range(0.05, 7.0);
  std::uniform_real_distribution<double> beta(3.0, 80.0);
  const double resolutions[] = {0.1016, 0.05, 0.3};
  std::size_t total = 0;
  for (int i = 0; i < 300; ++i) {
    const double res = resolutions[i % 3];
    const double b = beta(rng);
    auto model = make_sonar({{"beta", b}, {"max_range", 6.5}});
    const dsc::GridGeometry g = dsc::GridGeometry::centered(12.0, res, {0.0, 0.0});
    model->bind(g);
    const dsc::Reading rd = reading_at(pos(rng), pos(rng), head(rng), range(rng));
    std::vector<dsc::CellEvidence> ev;
    model->rasterize_append(rd, ev);
    const auto got = by_cell(ev);
    const auto want = brute_force(g, rd, 6.5, b * kDeg, 0.5, 0.98, rd.range >= 6.5);
    ASSERT_EQ(got.size(), want.size()) << "case " << i;
    for (const auto& [cell, ex] : want) ASSERT_TRUE(got.count(cell)) << "case " << i;
    total += got.size();
  }
  EXPECT_GT(total, 10000U);
}

TEST(SonarConeRasterize, FootprintCountMatchesSectorArea) {
  // A 6.0 m reading with tolerance 0.5 covers the sector of radius 6.5 and
  // half-angle 15°: area = π·6.5²·(30/360) = 11.061 m², i.e. 11.061/0.1016²
  // ≈ 1071.6 cell centres; the count differs by a boundary term only.
  auto model = make_sonar();
  const dsc::GridGeometry g = dsc::GridGeometry::centered(28.0, 0.1016, {0.0, 0.0});
  model->bind(g);
  for (double heading : {0.0, 0.3, 0.7854, 2.0, -2.5}) {
    std::vector<dsc::CellEvidence> ev;
    model->rasterize_append(reading_at(0.013, -0.021, heading, 6.0), ev);
    EXPECT_NEAR(static_cast<double>(ev.size()), 1071.6, 1071.6 * 0.03) << heading;
  }
}

TEST(SonarConeRasterize, SymmetricAboutAxisThroughCellCentre) {
  auto model = make_sonar();
  const dsc::GridGeometry g(101, 101, 0.1, {-5.05, -5.05});  // cell (50, 50) centred on 0
  model->bind(g);
  for (double heading : {0.0, std::numbers::pi}) {
    std::vector<dsc::CellEvidence> ev;
    model->rasterize_append(reading_at(0.0, 0.0, heading, 3.7), ev);
    const auto cells = by_cell(ev);
    ASSERT_GT(cells.size(), 100U);
    std::size_t off_axis = 0;
    for (const auto& [cell, e] : cells) {
      const dsc::CellCoord c = g.coord(cell);
      const dsc::CellCoord mirror{c.x, 100 - c.y};
      const auto it = cells.find(g.index(mirror));
      ASSERT_NE(it, cells.end()) << "no mirror for (" << c.x << "," << c.y << ")";
      EXPECT_FLOAT_EQ(it->second.o, e.o);
      EXPECT_FLOAT_EQ(it->second.e, e.e);
      off_axis += c.y != 50 ? 1 : 0;
    }
    EXPECT_GT(off_axis, 0U);
  }
  // Heading π/2: mirror about the column of the apex.
  std::vector<dsc::CellEvidence> ev;
  model->rasterize_append(reading_at(0.0, 0.0, std::numbers::pi / 2.0, 3.7), ev);
  const auto cells = by_cell(ev);
  for (const auto& [cell, e] : cells) {
    const dsc::CellCoord c = g.coord(cell);
    const auto it = cells.find(g.index({100 - c.x, c.y}));
    ASSERT_NE(it, cells.end());
    EXPECT_NEAR(it->second.o, e.o, 1e-6);
    EXPECT_NEAR(it->second.e, e.e, 1e-6);
  }
}

TEST(SonarConeRasterize, NoEchoFreeOrIgnored) {
  const dsc::GridGeometry g = dsc::GridGeometry::centered(28.0, 0.1016, {0.0, 0.0});
  auto free_model = make_sonar({{"max_range", 6.5}});
  free_model->bind(g);
  std::vector<dsc::CellEvidence> ev;
  // A reading at max range is a no-echo reading: only empty evidence,
  // over the whole cone r ≤ R = 6.5.
  free_model->rasterize_append(reading_at(0.0, 0.0, 0.0, 6.5), ev);
  ASSERT_GT(ev.size(), 1000U);
  for (const auto& e : ev) EXPECT_EQ(e.o, 0.0F);
  const auto want = brute_force(g, reading_at(0.0, 0.0, 0.0, 6.5), 6.5, 15 * kDeg, 0.5, 0.98, true);
  EXPECT_EQ(ev.size(), want.size());
  // The flag alone makes a no-echo reading of a shorter range (a device whose
  // maximum, 2 m here, is below R): empty evidence out to 2 m only.
  std::vector<dsc::CellEvidence> ev2;
  free_model->rasterize_append(reading_at(0.0, 0.0, 0.0, 2.0, true), ev2);
  for (const auto& e : ev2) EXPECT_EQ(e.o, 0.0F);
  EXPECT_EQ(ev2.size(),
            brute_force(g, reading_at(0.0, 0.0, 0.0, 2.0), 6.5, 15 * kDeg, 0.5, 0.98, true).size());
  EXPECT_LT(ev2.size(), ev.size() / 5);  // (2/6.5)² of the cone's area

  auto ignore_model = make_sonar({{"max_range", 6.5}, {"no_echo", 1.0}});
  ignore_model->bind(g);
  ev.clear();
  ignore_model->rasterize_append(reading_at(0.0, 0.0, 0.0, 6.5), ev);
  EXPECT_TRUE(ev.empty());
  ignore_model->rasterize_append(reading_at(0.0, 0.0, 0.0, 3.0), ev);
  EXPECT_FALSE(ev.empty());
}

TEST(SonarConeRasterize, InvalidRangesGiveNothing) {
  auto model = make_sonar({{"min_range", 0.2}});
  const dsc::GridGeometry g = dsc::GridGeometry::centered(10.0, 0.1, {0.0, 0.0});
  model->bind(g);
  std::vector<dsc::CellEvidence> ev;
  model->rasterize_append(reading_at(0.0, 0.0, 0.0, std::nan("")), ev);
  model->rasterize_append(reading_at(0.0, 0.0, 0.0, -1.0), ev);
  model->rasterize_append(reading_at(0.0, 0.0, 0.0, 0.1), ev);
  EXPECT_TRUE(ev.empty());
}

TEST(SonarConeTraits, FromParameters) {
  auto model = make_sonar({{"beta", 12.5}, {"update_rate", 4.5}, {"max_range", 6.5}});
  const dsc::SensorTraits t = model->traits();
  EXPECT_DOUBLE_EQ(t.angular_resolution_deg, 25.0);  // beam width 2β
  EXPECT_DOUBLE_EQ(t.range_resolution_cm, 1.0);
  EXPECT_DOUBLE_EQ(t.update_rate_hz, 4.5);
  EXPECT_DOUBLE_EQ(t.max_range_m, 6.5);
  const auto& schema = sonar_plugin().info->schema;
  const auto find = [&](const char* n) {
    return *std::find_if(schema.params.begin(), schema.params.end(),
                         [&](const dsc::ParamSpec& s) { return s.name == n; });
  };
  EXPECT_DOUBLE_EQ(find("beta").default_value, 15.0);
  EXPECT_DOUBLE_EQ(find("tolerance").default_value, 0.5);
  EXPECT_DOUBLE_EQ(find("max_occupied").default_value, 0.98);
  EXPECT_DOUBLE_EQ(find("max_range").default_value, 10.0);
  EXPECT_DOUBLE_EQ(find("angular_resolution").default_value, 0.0);  // 0 = 2β
  // An explicit angular resolution replaces 2β (e.g. a ring's 22.5° spacing).
  EXPECT_DOUBLE_EQ(
      make_sonar({{"beta", 12.5}, {"angular_resolution", 22.5}})->traits().angular_resolution_deg,
      22.5);
}

TEST(Raster, AtanMatchesStd) {
  double worst = 0.0;
  for (int i = 0; i <= 200000; ++i) {
    const double x = i * 1e-4;  // [0, 20]
    worst = std::max(worst, std::fabs(dsc::raster::atan_nonneg(x) - std::atan(x)));
  }
  EXPECT_LT(worst, 1e-15);
  EXPECT_NEAR(dsc::raster::off_axis_angle(1.0, -1.0), 0.75 * std::numbers::pi, 1e-15);
  EXPECT_NEAR(dsc::raster::off_axis_angle(1.0, 0.0), 0.5 * std::numbers::pi, 1e-15);
}

}  // namespace
