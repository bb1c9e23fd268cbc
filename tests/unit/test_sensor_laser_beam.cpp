// laser_beam and the exact cell walk: walk vs brute force (every cell whose
// square the segment crosses over a positive length), hit cell, masses,
// tolerance band, no-echo / max used range, cone mode, grid clipping.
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
#include <span>
#include <vector>

#include "test_sensor_support.hpp"

namespace {

using dsc::test::by_cell;
dsc::Reading beam(double x, double y, double heading, double range, bool no_echo = false) {
  return dsc::test::reading_at(x, y, heading, range, no_echo);
}

// empty_until: choice index 1 = tolerance (the rule before ABI 4); the
// default, 0, is the surface rule.
constexpr double kTolerance = 1.0;

std::unique_ptr<dsc::SensorModel> make_laser(
    const std::vector<std::pair<std::string, double>>& overrides = {}) {
  return dsc::test::make_sensor("dsc_laser_beam.so", overrides);
}

// The part of the segment p + t·u, t ∈ [0, T], inside the closed square of
// cell (x, y), by the slab method: [lo, hi] (empty if hi ≤ lo). A direction
// component with |u| ≤ parallel is taken as parallel to that axis: the
// segment is inside the slab if it lies within `slack` of it, and
// `along_side` is set if it runs within `slack` of one of the slab's sides.
struct CellClip {
  double lo;
  double hi;
  bool along_side;
};
CellClip clip_cell(const dsc::GridGeometry& g, dsc::Point2 p, double ux, double uy, double T, int x,
                   int y, double parallel = 0.0, double slack = 0.0) {
  const double res = g.resolution();
  CellClip c{0.0, T, false};
  const auto clip = [&](double pc, double u, double a) {
    const double b = a + res;
    if (std::fabs(u) <= parallel) {
      if (pc < a - slack || pc > b + slack) c.hi = -1.0;
      c.along_side = c.along_side || std::fabs(pc - a) <= slack || std::fabs(pc - b) <= slack;
      return;
    }
    const double ta = (a - pc) / u;
    const double tb = (b - pc) / u;
    c.lo = std::max(c.lo, std::min(ta, tb));
    c.hi = std::min(c.hi, std::max(ta, tb));
  };
  clip(p.x, ux, g.origin().x + x * res);
  clip(p.y, uy, g.origin().y + y * res);
  return c;
}

// Brute force: every cell whose closed square the segment p + t·u,
// t ∈ [0, T], crosses over a positive length (> 1e-12 m). Returns
// cell → (t_enter, t_exit).
std::map<std::uint32_t, std::pair<double, double>> brute_walk(const dsc::GridGeometry& g,
                                                              dsc::Point2 p, double ux, double uy,
                                                              double T) {
  std::map<std::uint32_t, std::pair<double, double>> out;
  for (int y = 0; y < g.height(); ++y) {
    for (int x = 0; x < g.width(); ++x) {
      const CellClip c = clip_cell(g, p, ux, uy, T, x, y);
      if (c.hi - c.lo > 1e-12) out[g.index({x, y})] = {c.lo, c.hi};
    }
  }
  return out;
}

// The cells of raster::SegmentCells, in order, via emit().
std::vector<std::uint32_t> segment_cells(const dsc::GridGeometry& g, dsc::Point2 p, double ux,
                                         double uy, double t_begin, double t_end) {
  const dsc::raster::BeamLine line(g, p, ux, uy);
  const dsc::raster::SegmentCells cells(line, t_begin, t_end);
  std::vector<std::uint32_t> out(cells.bound(), 0xFFFFFFFFU);
  const std::size_t n = cells.emit([&](std::size_t k, std::uint32_t c) {
    EXPECT_LT(k, cells.bound());
    if (k < out.size()) out[k] = c;
  });
  EXPECT_TRUE(cells.bound() == 0 ? n == 0 : n < cells.bound());
  out.resize(n);
  return out;
}

TEST(CellWalk, EqualsBruteForceOnRandomSegments) {
  // 400 pseudo-random segments (fixed seed), starting inside and outside the
  // grid, all directions, lengths up to 12 m, at three resolutions: both
  // walks (walk_segment and SegmentCells) give the brute force's cells, each
  // once.
  std::mt19937 rng(4711);
  std::uniform_real_distribution<double> pos(-7.0, 7.0);
  std::uniform_real_distribution<double> ang(-4.0, 4.0);
  std::uniform_real_distribution<double> len(0.01, 12.0);
  const double resolutions[] = {0.1016, 0.05, 0.37};
  for (int i = 0; i < 400; ++i) {
    const dsc::GridGeometry g = dsc::GridGeometry::centered(10.0, resolutions[i % 3], {0.0, 0.0});
    const dsc::Point2 p{pos(rng), pos(rng)};
    const double a = ang(rng);
    const double ux = std::cos(a);
    const double uy = std::sin(a);
    const double T = len(rng);
    std::vector<std::uint32_t> cells;
    double last_t = -1.0;
    dsc::raster::walk_segment(g, p, ux, uy, T, [&](std::uint32_t c, double t_in, double t_out) {
      EXPECT_GE(t_in, last_t - 1e-12);  // in order along the segment
      EXPECT_GT(t_out, t_in);
      last_t = t_out;
      cells.push_back(c);
    });
    const auto want = brute_walk(g, p, ux, uy, T);
    std::set<std::uint32_t> got(cells.begin(), cells.end());
    ASSERT_EQ(got.size(), cells.size()) << "a cell visited twice, case " << i;
    ASSERT_EQ(got.size(), want.size()) << "case " << i;
    for (const auto& [c, iv] : want) ASSERT_TRUE(got.count(c)) << "case " << i;

    const auto columns = segment_cells(g, p, ux, uy, 0.0, T);
    const std::set<std::uint32_t> by_columns(columns.begin(), columns.end());
    ASSERT_EQ(by_columns.size(), columns.size()) << "SegmentCells: a cell twice, case " << i;
    ASSERT_EQ(by_columns.size(), want.size()) << "SegmentCells, case " << i;
    for (const auto& [c, iv] : want) ASSERT_TRUE(by_columns.count(c)) << "SegmentCells, case " << i;
  }
}

TEST(CellWalk, IntervalsAndCornerCrossing) {
  // 1 m cells, origin 0. From (0.5, 0.5) along 45°: the segment passes exactly
  // through the corners (1, 1), (2, 2): only the diagonal cells (0,0), (1,1),
  // (2,2) are crossed over a positive length (brute force agrees), the side
  // neighbours only touch at a corner.
  const dsc::GridGeometry g(5, 5, 1.0, {0.0, 0.0});
  const double u = std::sqrt(0.5);
  std::vector<std::uint32_t> cells;
  std::vector<std::pair<double, double>> t;
  dsc::raster::walk_segment(g, {0.5, 0.5}, u, u, 2.4 * std::sqrt(2.0),
                            [&](std::uint32_t c, double a, double b) {
                              cells.push_back(c);
                              t.emplace_back(a, b);
                            });
  const std::vector<std::uint32_t> want = {g.index({0, 0}), g.index({1, 1}), g.index({2, 2})};
  EXPECT_EQ(cells, want);
  ASSERT_EQ(t.size(), 3U);
  // t enters cell (1,1) at |(0.5,0.5)| = 0.7071 and leaves at 2.1213.
  EXPECT_NEAR(t[1].first, std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(t[1].second, 3.0 * std::sqrt(0.5), 1e-12);
  EXPECT_EQ(brute_walk(g, {0.5, 0.5}, u, u, 2.4 * std::sqrt(2.0)).size(), 3U);
}

TEST(CellWalk, ClipsToGrid) {
  // Start 3 m left of a 2 m grid, heading +x along y = 0.55: crosses the
  // 20 cells of row 5 (0.1 m cells) and nothing outside.
  const dsc::GridGeometry g(20, 20, 0.1, {0.0, 0.0});
  std::vector<std::uint32_t> cells;
  dsc::raster::walk_segment(g, {-3.0, 0.55}, 1.0, 0.0, 10.0,
                            [&](std::uint32_t c, double, double) { cells.push_back(c); });
  ASSERT_EQ(cells.size(), 20U);
  for (int i = 0; i < 20; ++i) EXPECT_EQ(cells[i], g.index({i, 5}));
  cells.clear();
  dsc::raster::walk_segment(g, {-3.0, 0.55}, -1.0, 0.0, 10.0,
                            [&](std::uint32_t c, double, double) { cells.push_back(c); });
  EXPECT_TRUE(cells.empty());
}

TEST(SegmentCells, EqualsWalkSegmentInOrder) {
  // 3000 pseudo-random segments (fixed seed) at four resolutions, starting
  // inside and outside the grid, some leaving it, with t_begin = 0 or a
  // random part of the length: the same cells in the same order as
  // walk_segment's cells with t_out > t_begin. (The two round differently,
  // so they may differ only for a segment within ~1e-12 cells of a corner;
  // random doubles never are.)
  std::mt19937 rng(90210);
  std::uniform_real_distribution<double> pos(-7.0, 7.0);
  std::uniform_real_distribution<double> ang(-4.0, 4.0);
  std::uniform_real_distribution<double> len(0.0, 14.0);
  std::uniform_real_distribution<double> part(0.0, 1.0);
  const double resolutions[] = {0.1016, 0.05, 0.37, 1.0};
  std::size_t total = 0;
  for (int i = 0; i < 3000; ++i) {
    const dsc::GridGeometry g = dsc::GridGeometry::centered(10.0, resolutions[i % 4], {0.0, 0.0});
    const dsc::Point2 p{pos(rng), pos(rng)};
    const double a = ang(rng);
    const double T = len(rng);
    const double t_begin = i % 3 == 0 ? part(rng) * T : 0.0;
    std::vector<std::uint32_t> want;
    dsc::raster::walk_segment(g, p, std::cos(a), std::sin(a), T,
                              [&](std::uint32_t c, double, double t_out) {
                                if (t_out > t_begin) want.push_back(c);
                              });
    ASSERT_EQ(segment_cells(g, p, std::cos(a), std::sin(a), t_begin, T), want) << "case " << i;
    total += want.size();
  }
  EXPECT_GT(total, 50000U);  // the cases do cross many cells (70,028 with this seed)
}

TEST(SegmentCells, ByHand) {
  const dsc::GridGeometry g(5, 5, 1.0, {0.0, 0.0});
  // 45° from (0.5, 0.5) through the corners (1, 1), (2, 2): the diagonal
  // cells only, as CellWalk.IntervalsAndCornerCrossing.
  const double u = std::sqrt(0.5);
  EXPECT_EQ(segment_cells(g, {0.5, 0.5}, u, u, 0.0, 2.4 * std::sqrt(2.0)),
            (std::vector<std::uint32_t>{g.index({0, 0}), g.index({1, 1}), g.index({2, 2})}));
  // Along +x on y = 2.5 from x = 0.5, t ∈ [1.0, 2.7]: x from 1.5 to 3.2,
  // cells (1,2), (2,2), (3,2).
  EXPECT_EQ(segment_cells(g, {0.5, 2.5}, 1.0, 0.0, 1.0, 2.7),
            (std::vector<std::uint32_t>{g.index({1, 2}), g.index({2, 2}), g.index({3, 2})}));
  // Starting exactly on the line x = 3 and moving −x: the cell to the right
  // of the line is only touched; (2,1), (1,1) are crossed.
  EXPECT_EQ(segment_cells(g, {3.0, 1.5}, -1.0, 0.0, 0.0, 1.5),
            (std::vector<std::uint32_t>{g.index({2, 1}), g.index({1, 1})}));
  // Slope 1/2 from (0.25, 0.5): y = 0.5 + (x − 0.25)/2 reaches 1 at x = 1.25,
  // 2 at 3.25; to x = 4.9: (0,0), (1,0), (1,1), (2,1), (3,1), (3,2), (4,2).
  const double n = std::sqrt(1.25);
  EXPECT_EQ(segment_cells(g, {0.25, 0.5}, 1.0 / n, 0.5 / n, 0.0, 4.65 * n),
            (std::vector<std::uint32_t>{g.index({0, 0}), g.index({1, 0}), g.index({1, 1}),
                                        g.index({2, 1}), g.index({3, 1}), g.index({3, 2}),
                                        g.index({4, 2})}));
  // Leaving the grid at x = 5 (clipped), and a segment entirely outside.
  EXPECT_EQ(segment_cells(g, {3.5, 4.5}, 1.0, 0.0, 0.0, 10.0),
            (std::vector<std::uint32_t>{g.index({3, 4}), g.index({4, 4})}));
  EXPECT_TRUE(segment_cells(g, {-1.0, 6.0}, 1.0, 0.0, 0.0, 10.0).empty());
  EXPECT_TRUE(segment_cells(g, {1.5, 1.5}, 1.0, 0.0, 2.0, 2.0).empty());  // zero length
}

// For segments within rounding of cell lines and corners (lattice starts,
// headings k·45°), SegmentCells and walk_segment may round differently; what
// must hold is exactness up to rounding: every cell the brute-force clip says
// is crossed over more than 1e-9 m is listed (except along a cell side, which
// belongs to one of its two cells by rounding), every listed cell is touched
// (clip length > −1e-9 m), no cell twice, none outside the grid, and fewer
// cells than bound().
TEST(SegmentCells, ExactUpToRoundingOnLatticeSegments) {
  const dsc::GridGeometry g(27, 23, 0.37, {-5.0, -4.255});
  const double res = g.resolution();
  std::mt19937 rng(31337);
  std::uniform_int_distribution<int> cx(-4, 30);  // some starts outside the grid
  std::uniform_int_distribution<int> cy(-4, 26);
  std::uniform_int_distribution<int> k8(0, 15);
  std::uniform_real_distribution<double> len(0.0, 14.0);
  std::size_t listed = 0;
  for (int i = 0; i < 3000; ++i) {
    const double half = (i % 2 == 0) ? 0.5 : 0.0;  // cell centres or corners
    const dsc::Point2 p{g.origin().x + (cx(rng) + half) * res,
                        g.origin().y + (cy(rng) + half) * res};
    const double a = k8(rng) * std::numbers::pi / 8.0;
    const double T = len(rng);
    const double t_begin = i % 3 == 0 ? 0.5 * T : 0.0;
    const dsc::raster::BeamLine line(g, p, std::cos(a), std::sin(a));
    const dsc::raster::SegmentCells cells(line, t_begin, T);
    const auto got = segment_cells(g, p, std::cos(a), std::sin(a), t_begin, T);
    ASSERT_LE(got.size() + (got.empty() ? 0 : 1), cells.bound()) << i;
    const std::set<std::uint32_t> unique(got.begin(), got.end());
    ASSERT_EQ(unique.size(), got.size()) << "a cell twice, case " << i;
    for (const std::uint32_t c : got) ASSERT_LT(c, g.cell_count()) << "outside, case " << i;
    // Brute force on [t_begin, T]: clip from the point at t_begin.
    const dsc::Point2 q{p.x + t_begin * std::cos(a), p.y + t_begin * std::sin(a)};
    for (int y = 0; y < g.height(); ++y) {
      for (int x = 0; x < g.width(); ++x) {
        // Along a cell side, which of its two cells owns the segment is rounding.
        const CellClip clip = clip_cell(g, q, std::cos(a), std::sin(a), T - t_begin, x, y,
                                        /*parallel=*/1e-15, /*slack=*/1e-9);
        const double length = clip.hi - clip.lo;
        const std::uint32_t c = g.index({x, y});
        if (length > 1e-9 && !clip.along_side) {
          ASSERT_TRUE(unique.count(c))
              << "missed a crossed cell (" << x << ", " << y << ") by " << length << ", case " << i
              << ": p = (" << p.x << ", " << p.y << "), a = " << a << ", t = [" << t_begin << ", "
              << T << "]";
        }
        if (unique.count(c)) {
          ASSERT_GT(length, -1e-9) << "listed an untouched cell, case " << i;
        }
      }
    }
    listed += got.size();
  }
  EXPECT_GT(listed, 15000U);  // 18,460 with this seed
}

TEST(SegmentCells, LeavingThroughAnEdgeCornerStaysInTheGrid) {
  // Found in review: moving at 225° from (1.55, 1.05) on 0.1 m cells, the
  // segment leaves the grid's bottom edge exactly at a cell corner; the last
  // column's entry value lay on the edge line and named row −1 (cell index
  // 2^32 − 46). Such a segment now takes walk_segment's cells.
  const dsc::GridGeometry g(50, 46, 0.1, {0.0, 0.0});
  const double a = 5.0 * std::numbers::pi / 4.0;
  const auto got = segment_cells(g, {1.55, 1.05}, std::cos(a), std::sin(a), 0.0, 3.0426);
  std::vector<std::uint32_t> want;
  dsc::raster::walk_segment(g, {1.55, 1.05}, std::cos(a), std::sin(a), 3.0426,
                            [&](std::uint32_t c, double, double) { want.push_back(c); });
  EXPECT_EQ(got, want);
  for (const std::uint32_t c : got) EXPECT_LT(c, g.cell_count());
  const dsc::raster::BeamLine line(g, {1.55, 1.05}, std::cos(a), std::sin(a));
  EXPECT_TRUE(dsc::raster::SegmentCells(line, 0.0, 3.0426).uses_walk());
}

TEST(LaserBeam, AxisAlignedHitByHand) {
  // 0.1 m cells, origin 0; sensor at the centre of cell (0, 3), beam along +x,
  // range 1.0: the beam ends at x = 1.05, inside cell 10. Cells 0..9 get
  // {E: 0.6}, cell 10 gets {O: 0.8} (the defaults), nothing else.
  auto model = make_laser();
  const dsc::GridGeometry g(40, 40, 0.1, {0.0, 0.0});
  model->bind(g);
  std::vector<dsc::CellEvidence> ev;
  model->rasterize_append(beam(0.05, 0.35, 0.0, 1.0), ev);
  ASSERT_EQ(ev.size(), 11U);
  for (int i = 0; i < 10; ++i) {
    EXPECT_EQ(ev[i].cell, g.index({i, 3}));
    EXPECT_FLOAT_EQ(ev[i].e, 0.6F);
    EXPECT_EQ(ev[i].o, 0.0F);
  }
  EXPECT_EQ(ev[10].cell, g.index({10, 3}));
  EXPECT_FLOAT_EQ(ev[10].o, 0.8F);
  EXPECT_EQ(ev[10].e, 0.0F);
}

// Reading::direction (ABI 6): a reading carrying the cos and sin of its
// axis gives the same evidence, bit for bit, as one without (the model then
// computes them); and the model does use a given direction: a beam at
// (0.05, 0.35) heading +y, told its direction is +x, hits at x = 1.05, the
// cell (10, 3) of this 0.1 m grid, like the +x beam of the test above.
TEST(LaserBeam, GivenDirectionGivesTheSameEvidence) {
  auto model = make_laser();
  const dsc::GridGeometry g = dsc::GridGeometry::centered(12.0, 0.1016, {0.0, 0.0});
  model->bind(g);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> pos(-4.0, 4.0);
  std::uniform_real_distribution<double> ang(-3.2, 3.2);
  std::uniform_real_distribution<double> len(0.05, 9.0);
  for (int i = 0; i < 300; ++i) {
    dsc::Reading rd = beam(pos(rng), pos(rng), ang(rng), len(rng), i % 5 == 0);
    rd.prev_end = dsc::Point2{rd.pose.x + pos(rng), rd.pose.y + pos(rng)};
    std::vector<dsc::CellEvidence> without;
    model->rasterize_append(rd, without);
    const double axis = rd.pose.theta + rd.bearing;
    rd.direction = dsc::Point2{std::cos(axis), std::sin(axis)};
    std::vector<dsc::CellEvidence> with;
    model->rasterize_append(rd, with);
    ASSERT_EQ(with.size(), without.size()) << i;
    for (std::size_t k = 0; k < with.size(); ++k) {
      EXPECT_EQ(with[k].cell, without[k].cell) << i;
      EXPECT_EQ(with[k].o, without[k].o) << i;
      EXPECT_EQ(with[k].e, without[k].e) << i;
    }
  }
  const dsc::GridGeometry small(40, 40, 0.1, {0.0, 0.0});
  model->bind(small);
  dsc::Reading told = beam(0.05, 0.35, std::numbers::pi / 2.0, 1.0);
  told.direction = dsc::Point2{1.0, 0.0};
  std::vector<dsc::CellEvidence> ev;
  model->rasterize_append(told, ev);
  ASSERT_FALSE(ev.empty());
  EXPECT_EQ(ev.back().cell, small.index({10, 3}));
  EXPECT_GT(ev.back().o, 0.0F);
}

TEST(LaserBeam, MassesAndToleranceAreParameters) {
  // tolerance 0.1, range 1.0 from x = 0.05: the walk runs to t = 1.1
  // (x = 1.15, cell 11); cells with t_out ≥ 0.9 are occupied. Cell k leaves
  // at t = (k + 1)·0.1 − 0.05, so k ≥ 9 (t_out = 0.95): cells 9, 10, 11
  // occupied, 0..8 empty.
  auto model = make_laser({{"occupied_mass", 0.7}, {"empty_mass", 0.25}, {"tolerance", 0.1}});
  const dsc::GridGeometry g(40, 40, 0.1, {0.0, 0.0});
  model->bind(g);
  std::vector<dsc::CellEvidence> ev;
  model->rasterize_append(beam(0.05, 0.35, 0.0, 1.0), ev);
  ASSERT_EQ(ev.size(), 12U);
  for (int i = 0; i < 12; ++i) {
    EXPECT_EQ(ev[i].cell, g.index({i, 3}));
    if (i >= 9) {
      EXPECT_FLOAT_EQ(ev[i].o, 0.7F) << i;
      EXPECT_EQ(ev[i].e, 0.0F);
    } else {
      EXPECT_FLOAT_EQ(ev[i].e, 0.25F) << i;
      EXPECT_EQ(ev[i].o, 0.0F);
    }
  }
}

TEST(LaserBeam, RandomBeamsHitCellAndWalk) {
  auto model = make_laser();
  const dsc::GridGeometry g = dsc::GridGeometry::centered(12.0, 0.1016, {0.0, 0.0});
  model->bind(g);
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> pos(-4.0, 4.0);
  std::uniform_real_distribution<double> ang(-3.2, 3.2);
  std::uniform_real_distribution<double> len(0.05, 5.0);
  for (int i = 0; i < 200; ++i) {
    const dsc::Reading rd = beam(pos(rng), pos(rng), ang(rng), len(rng));
    std::vector<dsc::CellEvidence> ev;
    model->rasterize_append(rd, ev);
    EXPECT_LE(ev.size(), model->max_cells_per_reading());
    const auto cells = by_cell(ev);
    const double a = rd.pose.theta;
    const dsc::Point2 p{rd.pose.x, rd.pose.y};
    const auto want = brute_walk(g, p, std::cos(a), std::sin(a), rd.range);
    const dsc::Point2 end{p.x + rd.range * std::cos(a), p.y + rd.range * std::sin(a)};
    const auto hit = g.index_of(end);
    ASSERT_EQ(cells.size(), want.size()) << i;
    std::size_t occupied = 0;
    for (const auto& [c, e] : cells) {
      ASSERT_TRUE(want.count(c)) << i;
      if (e.o > 0.0F) {
        ++occupied;
        if (hit) {
          EXPECT_EQ(c, *hit) << i;
        }
      }
    }
    EXPECT_EQ(occupied, hit ? 1U : 0U) << i;
  }
}

TEST(LaserBeam, LineModelEqualsTheWalkRuleAndStaysInItsBuffer) {
  // 600 random beams on a 6 m grid (many leave it), tolerance 0 and 0.3 m,
  // max_used_range 3 m, some no-echo: the evidence equals the rule applied
  // to walk_segment's cells (empty for t_out < s − tolerance, occupied from
  // there to s + tolerance; no hit: empty to min(max_used_range, s)), and
  // rasterize() writes nothing past max_cells_per_reading() entries.
  const dsc::GridGeometry g = dsc::GridGeometry::centered(6.0, 0.1016, {0.0, 0.0});
  std::mt19937 rng(1234);
  std::uniform_real_distribution<double> pos(-3.5, 3.5);
  std::uniform_real_distribution<double> ang(-3.2, 3.2);
  std::uniform_real_distribution<double> len(0.0, 12.0);
  std::size_t occupied_cells = 0;
  for (const double tol : {0.0, 0.3}) {
    auto model = make_laser({{"tolerance", tol},
                             {"max_used_range", 3.0},
                             {"max_range", 10.0},
                             {"empty_until", kTolerance}});
    model->bind(g);
    const std::size_t need = model->max_cells_per_reading();
    for (int i = 0; i < 300; ++i) {
      const dsc::Reading rd = beam(pos(rng), pos(rng), ang(rng), len(rng), i % 10 == 0);
      const dsc::CellEvidence guard{0xDEADBEEFU, -1.0F, -1.0F};
      std::vector<dsc::CellEvidence> buf(need + 8, guard);
      const std::size_t n = model->rasterize(rd, std::span<dsc::CellEvidence>(buf.data(), need));
      for (std::size_t k = need; k < buf.size(); ++k) ASSERT_EQ(buf[k].cell, guard.cell) << i;
      buf.resize(n);
      const double s = rd.range;
      const bool hit = !rd.no_echo && s < 10.0 && s <= 3.0;
      const double t_end = hit ? s + tol : std::min(3.0, s);
      std::map<std::uint32_t, std::pair<float, float>> want;
      dsc::raster::walk_segment(g, {rd.pose.x, rd.pose.y}, std::cos(rd.pose.theta),
                                std::sin(rd.pose.theta), t_end,
                                [&](std::uint32_t c, double, double t_out) {
                                  const bool occ = hit && t_out >= s - tol;
                                  want[c] = occ ? std::pair{0.8F, 0.0F} : std::pair{0.0F, 0.6F};
                                });
      const auto got = by_cell(buf);
      ASSERT_EQ(got.size(), buf.size()) << "a cell twice, beam " << i;
      ASSERT_EQ(got.size(), want.size()) << "beam " << i;
      for (const auto& [c, e] : got) {
        ASSERT_TRUE(want.count(c)) << i;
        EXPECT_EQ(e.o, want[c].first) << i;
        EXPECT_EQ(e.e, want[c].second) << i;
        occupied_cells += e.o > 0.0F ? 1U : 0U;
      }
    }
  }
  EXPECT_GT(occupied_cells, 300U);  // the band and the hits were exercised
}

// rasterize() into a buffer of exactly max_cells_per_reading() entries
// followed by guards; checks the guards, and that no cell is listed twice or
// lies outside the grid. Returns the evidence.
std::vector<dsc::CellEvidence> rasterize_guarded(const dsc::SensorModel& model,
                                                 const dsc::GridGeometry& g,
                                                 const dsc::Reading& rd) {
  const std::size_t need = model.max_cells_per_reading();
  const dsc::CellEvidence guard{0xDEADBEEFU, -1.0F, -1.0F};
  std::vector<dsc::CellEvidence> buf(need + 8, guard);
  const std::size_t n = model.rasterize(rd, std::span<dsc::CellEvidence>(buf.data(), need));
  for (std::size_t k = need; k < buf.size(); ++k) EXPECT_EQ(buf[k].cell, guard.cell) << "overrun";
  buf.resize(n);
  std::set<std::uint32_t> cells;
  for (const auto& e : buf) {
    EXPECT_TRUE(cells.insert(e.cell).second) << "cell " << e.cell << " twice";
    EXPECT_LT(e.cell, g.cell_count());
  }
  return buf;
}

TEST(LaserBeam, LatticePosesOutsideRobotsAndLongNoEchoBeams) {
  // Found in review: (1) with max_range 8 < max_used_range 15 a no-echo beam
  // walks 15 m, more than the buffer was sized for; (2) a robot outside the
  // grid at (2.6416, −1.8288) looking at 135°, range 0.96370, tolerance one
  // cell: the empty part and the occupied band rounded differently where
  // they meet and listed (39, 2) twice. Both as regression cases, then 24,000
  // beams from cell centres and corners (inside and outside the grid) at
  // headings k·45°, all ranges, some no-echo.
  const dsc::GridGeometry paper = dsc::GridGeometry::centered(28.0, 0.1016, {0.0, 0.0});
  auto sick8 =
      make_laser({{"max_range", 8.0}, {"empty_until", kTolerance}});  // max_used_range stays 15
  sick8->bind(paper);
  EXPECT_EQ(rasterize_guarded(*sick8, paper, beam(0.0, 0.0, 0.7, 14.0)).size(), 194U);

  const dsc::GridGeometry g(40, 30, 0.1016, {-2.032, -1.524});
  auto banded = make_laser({{"tolerance", 0.1016}, {"empty_until", kTolerance}});
  banded->bind(g);
  const auto ev = rasterize_guarded(
      *banded, g,
      beam(2.6415999999999995, -1.8288, 3.0 * std::numbers::pi / 4.0, 0.96370458762263866));
  EXPECT_FALSE(ev.empty());

  std::mt19937 rng(777);
  std::uniform_int_distribution<int> cx(-6, 46);
  std::uniform_int_distribution<int> cy(-6, 36);
  std::uniform_int_distribution<int> k8(0, 7);
  std::uniform_real_distribution<double> len(0.0, 16.0);
  std::size_t total = 0;
  for (const auto& model : {std::cref(sick8), std::cref(banded)}) {
    model.get()->bind(g);
    for (int i = 0; i < 12000; ++i) {
      const double half = (i % 2 == 0) ? 0.5 : 0.0;
      const dsc::Reading rd = beam(g.origin().x + (cx(rng) + half) * g.resolution(),
                                   g.origin().y + (cy(rng) + half) * g.resolution(),
                                   k8(rng) * std::numbers::pi / 4.0, len(rng), i % 10 == 0);
      total += rasterize_guarded(*model.get(), g, rd).size();
      if (::testing::Test::HasFailure()) FAIL() << "beam " << i;
    }
  }
  EXPECT_GT(total, 100000U);
}

TEST(LaserBeam, ZeroMassIsNotListed) {
  // empty_mass 0: the 10 crossed cells would get vacuous evidence and are
  // left out; only the hit cell (10, 3) remains (cf. AxisAlignedHitByHand).
  auto model = make_laser({{"empty_mass", 0.0}});
  const dsc::GridGeometry g(40, 40, 0.1, {0.0, 0.0});
  model->bind(g);
  std::vector<dsc::CellEvidence> ev;
  model->rasterize_append(beam(0.05, 0.35, 0.0, 1.0), ev);
  ASSERT_EQ(ev.size(), 1U);
  EXPECT_EQ(ev[0].cell, g.index({10, 3}));
}

TEST(LaserBeam, NoEchoAndMaxUsedRange) {
  // max_used_range 2.0: a no-echo beam (range ≥ max_range 80) from x = 0.05
  // along +x gives empty evidence for t ∈ [0, 2], x ∈ [0.05, 2.05]: cells
  // 0..20 (21 cells) and no occupied evidence. A real return beyond
  // max_used_range (5 m) is clipped the same way. A beam flagged no-echo at
  // range 1.0 (a device whose maximum is 1 m) is empty only out to 1.0:
  // x ∈ [0.05, 1.05], cells 0..10 (11 cells) — never past what it can see.
  auto model = make_laser({{"max_used_range", 2.0}, {"empty_until", kTolerance}});
  const dsc::GridGeometry g(100, 40, 0.1, {0.0, 0.0});
  model->bind(g);
  const std::pair<dsc::Reading, int> cases[] = {{beam(0.05, 0.35, 0.0, 81.91), 21},
                                                {beam(0.05, 0.35, 0.0, 5.0), 21},
                                                {beam(0.05, 0.35, 0.0, 1.0, true), 11}};
  for (const auto& [rd, n] : cases) {
    std::vector<dsc::CellEvidence> ev;
    model->rasterize_append(rd, ev);
    ASSERT_EQ(ev.size(), static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
      EXPECT_EQ(ev[i].cell, g.index({i, 3}));
      EXPECT_EQ(ev[i].o, 0.0F);
      EXPECT_FLOAT_EQ(ev[i].e, 0.6F);
    }
  }
}

TEST(LaserBeam, NoEchoIgnored) {
  // no_echo: ignore — a flagged beam or one at/after max_range gives nothing,
  // a real return is unchanged (11 cells as in AxisAlignedHitByHand).
  auto model = make_laser({{"no_echo", 1.0}, {"max_range", 30.0}});
  const dsc::GridGeometry g(100, 40, 0.1, {0.0, 0.0});
  model->bind(g);
  std::vector<dsc::CellEvidence> ev;
  model->rasterize_append(beam(0.05, 0.35, 0.0, 1.0, true), ev);
  model->rasterize_append(beam(0.05, 0.35, 0.0, 30.0), ev);
  EXPECT_TRUE(ev.empty());
  model->rasterize_append(beam(0.05, 0.35, 0.0, 1.0), ev);
  EXPECT_EQ(ev.size(), 11U);
}

TEST(LaserBeam, ConeModeEachCellOnceAndCoversWalk) {
  // cone_half_angle 2°: the evidence is the union of the cone's centre cells
  // and the walk cells, each once; cone cells at |r − s| ≤ max(tol, res/2)
  // are occupied. Check against an independent brute force of the cone.
  constexpr double kDeg = std::numbers::pi / 180.0;
  auto model = make_laser({{"cone_half_angle", 2.0}});
  const dsc::GridGeometry g = dsc::GridGeometry::centered(12.0, 0.1016, {0.0, 0.0});
  model->bind(g);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> pos(-3.0, 3.0);
  std::uniform_real_distribution<double> ang(-3.2, 3.2);
  std::uniform_real_distribution<double> len(0.5, 5.0);
  for (int i = 0; i < 50; ++i) {
    const dsc::Reading rd = beam(pos(rng), pos(rng), ang(rng), len(rng));
    std::vector<dsc::CellEvidence> ev;
    model->rasterize_append(rd, ev);
    const auto cells = by_cell(ev);
    const double a = rd.pose.theta;
    const dsc::Point2 p{rd.pose.x, rd.pose.y};
    const double band = 0.5 * 0.1016;
    std::set<std::uint32_t> want;
    for (const auto& [c, iv] : brute_walk(g, p, std::cos(a), std::sin(a), rd.range)) want.insert(c);
    std::size_t cone_cells = 0;
    for (int y = 0; y < g.height(); ++y) {
      for (int x = 0; x < g.width(); ++x) {
        const dsc::Point2 c = g.center({x, y});
        const double r = std::hypot(c.x - p.x, c.y - p.y);
        const double off =
            std::fabs(std::remainder(std::atan2(c.y - p.y, c.x - p.x) - a, 2 * std::numbers::pi));
        if (r <= rd.range + band && off <= 2.0 * kDeg) {
          const std::uint32_t idx = g.index({x, y});
          want.insert(idx);
          ++cone_cells;
          ASSERT_TRUE(cells.count(idx)) << i;
          const bool occ = r >= rd.range - band;
          EXPECT_EQ(cells.at(idx).o > 0.0F, occ) << i;
        }
      }
    }
    EXPECT_GT(cone_cells, 0U);
    EXPECT_EQ(cells.size(), want.size()) << i;
  }
}

TEST(LaserBeam, NonFinitePoseGivesNothing) {
  auto model = make_laser({{"cone_half_angle", 1.0}});
  const dsc::GridGeometry g(40, 40, 0.1, {0.0, 0.0});
  model->bind(g);
  std::vector<dsc::CellEvidence> ev;
  const double nan = std::nan("");
  model->rasterize_append(beam(nan, 0.35, 0.0, 1.0), ev);
  model->rasterize_append(beam(0.05, 0.35, nan, 1.0), ev);
  model->rasterize_append(beam(0.05, 0.35, 0.0, nan), ev);
  EXPECT_TRUE(ev.empty());
}

TEST(LaserBeam, TraitsFromParameters) {
  auto model = make_laser({{"angular_resolution", 1.0}, {"update_rate", 4.7}});
  const dsc::SensorTraits t = model->traits();
  EXPECT_DOUBLE_EQ(t.angular_resolution_deg, 1.0);
  EXPECT_DOUBLE_EQ(t.range_resolution_cm, 1.0);
  EXPECT_DOUBLE_EQ(t.update_rate_hz, 4.7);
  EXPECT_DOUBLE_EQ(t.max_range_m, 80.0);
}

}  // namespace

// ---------------------------------------------------------------------------
// The surface rule (empty_until: surface, the default): the empty part ends
// where the beam comes within W = res·(|d_x| + |d_y|) + surface_margin of the
// surface line through the hit, d estimated from Reading::prev_end/next_end.

// The grazing beam of the surface tests, worked by hand: 0.1 m cells, origin
// 0, sensor at (0.05, 0.05), heading atan(0.25), a wall y = 0.95 (cell row
// 9). The beam hits it at x = 0.05 + 0.9/0.25 = 3.65 (cell (36, 9)), range
// s = 3.6·√(1 + 1/16) = 3.710795; |u × d| = sin θ = 0.25/√1.0625 = 0.242536
// for d = (1, 0). With surface_margin 0.02: W = 0.1 + 0.02 = 0.12 and
// e = s − 0.12/0.242536 = 3.216025, where x = 3.17, y = 0.83. The beam
// crosses rows at x = 0.4k − 0.15 (never on a column line), so the cells of
// [0, e] are the 32 columns 0…31 plus 8 row changes: 40 empty cells, the
// last (31, 8); (32…34, 8) and (34, 35, 9) get nothing; (36, 9) is occupied.
// The tolerance rule empties columns 0…35 plus 9 row changes: 45 cells,
// among them the wall cells (34, 9) and (35, 9).
struct Grazing {
  dsc::GridGeometry g{100, 40, 0.1, {0.0, 0.0}};
  double theta = std::atan(0.25);
  double s = 3.6 * std::sqrt(1.0625);
  dsc::Reading reading() const {
    dsc::Reading r = beam(0.05, 0.05, theta, s);
    r.prev_end = {3.0, 0.95};  // returns on the wall, either side of the hit
    r.next_end = {4.3, 0.95};
    return r;
  }
};

void expect_grazing_cells(const dsc::GridGeometry& g, const std::vector<dsc::CellEvidence>& ev,
                          int last_empty_col, int last_empty_row) {
  // All listed cells but the last are empty and end at (last_empty_col,
  // last_empty_row); the last is the hit cell (36, 9), occupied.
  ASSERT_FALSE(ev.empty());
  for (std::size_t i = 0; i + 1 < ev.size(); ++i) {
    EXPECT_FLOAT_EQ(ev[i].e, 0.6F) << i;
    EXPECT_EQ(ev[i].o, 0.0F) << i;
  }
  const dsc::CellCoord last = g.coord(ev[ev.size() - 2].cell);
  EXPECT_EQ(last.x, last_empty_col);
  EXPECT_EQ(last.y, last_empty_row);
  EXPECT_EQ(ev.back().cell, g.index({36, 9}));
  EXPECT_FLOAT_EQ(ev.back().o, 0.8F);
  EXPECT_EQ(ev.back().e, 0.0F);
}

TEST(LaserBeamSurface, GrazingHitByHand) {
  const Grazing c;
  auto surface = make_laser({{"surface_margin", 0.02}});
  auto tolerance = make_laser({{"empty_until", kTolerance}});
  surface->bind(c.g);
  tolerance->bind(c.g);
  std::vector<dsc::CellEvidence> ev;
  surface->rasterize_append(c.reading(), ev);
  ASSERT_EQ(ev.size(), 41U);
  expect_grazing_cells(c.g, ev, 31, 8);
  const auto cells = by_cell(ev);
  for (const dsc::CellCoord gap : {dsc::CellCoord{32, 8}, dsc::CellCoord{34, 8},
                                   dsc::CellCoord{34, 9}, dsc::CellCoord{35, 9}}) {
    EXPECT_EQ(cells.count(c.g.index(gap)), 0U) << gap.x << "," << gap.y;
  }
  // The tolerance rule: 45 empty cells up to the wall cell (35, 9).
  ev.clear();
  tolerance->rasterize_append(c.reading(), ev);
  ASSERT_EQ(ev.size(), 46U);
  expect_grazing_cells(c.g, ev, 35, 9);
  EXPECT_FLOAT_EQ(by_cell(ev).at(c.g.index({34, 9})).e, 0.6F);
}

TEST(LaserBeamSurface, CornerOneNeighbourAndOutOfRangeNeighbours) {
  const Grazing c;
  auto model = make_laser({{"surface_margin", 0.02}});
  model->bind(c.g);
  std::vector<dsc::CellEvidence> ev;
  // A corner: the next return is on an end wall x = 3.65 going up, so the
  // one-sided directions (1, 0) and (0, 1) disagree (90°). The line along
  // (0, 1) gives e = s − 0.12/cos θ = 3.587 > 3.216: the more grazing wall
  // wins, the same 41 cells as above.
  dsc::Reading r = c.reading();
  r.next_end = {3.65, 1.5};
  model->rasterize_append(r, ev);
  ASSERT_EQ(ev.size(), 41U);
  expect_grazing_cells(c.g, ev, 31, 8);
  // Only the previous return: its one-sided line is the wall: 41 cells.
  r = c.reading();
  r.next_end = {dsc::kNoNeighbour, dsc::kNoNeighbour};
  ev.clear();
  model->rasterize_append(r, ev);
  ASSERT_EQ(ev.size(), 41U);
  expect_grazing_cells(c.g, ev, 31, 8);
  // Only the end-wall return: the line x = 3.65 (e = 3.587: x = 3.53,
  // y = 0.92, cell (35, 9)); the beam enters (35, 9) at x = 3.5 < 3.53, so
  // the empty part is that of the tolerance rule, 45 cells.
  r.prev_end = {dsc::kNoNeighbour, dsc::kNoNeighbour};
  r.next_end = {3.65, 1.5};
  ev.clear();
  model->rasterize_append(r, ev);
  ASSERT_EQ(ev.size(), 46U);
  expect_grazing_cells(c.g, ev, 35, 9);
  // Neighbours at or beyond max_range (here 5 m from the sensor) are not
  // returns of this model: no neighbour, the tolerance rule, 46 cells.
  auto short_range = make_laser({{"surface_margin", 0.02}, {"max_range", 5.0}});
  short_range->bind(c.g);
  r = c.reading();
  r.prev_end = {5.5, 0.95};
  r.next_end = {6.0, 0.95};
  ev.clear();
  short_range->rasterize_append(r, ev);
  ASSERT_EQ(ev.size(), 46U);
  expect_grazing_cells(c.g, ev, 35, 9);
}

TEST(LaserBeamSurface, BeamAlongTheSurfaceGivesOnlyItsHit) {
  // Along +x from (0.05, 0.35), range 1.0 (hit cell (10, 3)); the returns
  // either side lie on the line through (0.5, 0.36) and (1.5, 0.34), which
  // the beam meets at 1° (the directions agree): |u × d| = 0.02/1.0002 and
  // s·|u × d| = 0.02 < W = 0.1 + 0.05 (default margin), so e = 0: no empty
  // cell, the occupied hit cell only.
  auto model = make_laser();
  const dsc::GridGeometry g(40, 40, 0.1, {0.0, 0.0});
  model->bind(g);
  dsc::Reading r = beam(0.05, 0.35, 0.0, 1.0);
  r.prev_end = {0.5, 0.36};
  r.next_end = {1.5, 0.34};
  std::vector<dsc::CellEvidence> ev;
  model->rasterize_append(r, ev);
  ASSERT_EQ(ev.size(), 1U);
  EXPECT_EQ(ev[0].cell, g.index({10, 3}));
  EXPECT_FLOAT_EQ(ev[0].o, 0.8F);
}

TEST(LaserBeamSurface, NormalIncidenceKeepsTheCellsBeforeTheWall) {
  // Along +x from (0.05, 0.35) onto a wall x = 1.08 (cell column 10), range
  // 1.03; returns above and below on the wall: d = (0, 1), |u × d| = 1,
  // W = 0.1 + 0.05, e = 1.03 − 0.15 = 0.88 (x = 0.93, cell 9): cells 0…9
  // empty (cell 9 is entered at x = 0.9 < 0.93), cell 10 occupied — the
  // same as the tolerance rule.
  auto model = make_laser();
  const dsc::GridGeometry g(40, 40, 0.1, {0.0, 0.0});
  model->bind(g);
  dsc::Reading r = beam(0.05, 0.35, 0.0, 1.03);
  r.prev_end = {1.08, 0.1};
  r.next_end = {1.08, 0.6};
  std::vector<dsc::CellEvidence> ev;
  model->rasterize_append(r, ev);
  ASSERT_EQ(ev.size(), 11U);
  for (int i = 0; i < 10; ++i) EXPECT_FLOAT_EQ(ev[i].e, 0.6F) << i;
  EXPECT_EQ(ev[10].cell, g.index({10, 3}));
  EXPECT_FLOAT_EQ(ev[10].o, 0.8F);
  // A wall at x = 1.02 (range 0.97), 0.02 m into cell 10: e = 0.82
  // (x = 0.87); cell 9, entered at x = 0.9 (t = 0.85 > e: its far side is
  // 0.02 < margin from the wall), gets nothing: 9 empty cells, then the
  // occupied (10, 3). The tolerance rule would empty cell 9 too.
  r = beam(0.05, 0.35, 0.0, 0.97);
  r.prev_end = {1.02, 0.1};
  r.next_end = {1.02, 0.6};
  ev.clear();
  model->rasterize_append(r, ev);
  ASSERT_EQ(ev.size(), 10U);
  EXPECT_EQ(ev[8].cell, g.index({8, 3}));
  EXPECT_FLOAT_EQ(ev[8].e, 0.6F);
  EXPECT_EQ(ev[9].cell, g.index({10, 3}));
  EXPECT_FLOAT_EQ(ev[9].o, 0.8F);
}

TEST(LaserBeamSurface, NoEchoBeams) {
  // max_used_range 2.0, no-echo along +x from (0.05, 0.35): the empty part
  // ends no_echo_margin (0.5) early, at t = 1.5 (x = 1.55): cells 0…15 (16;
  // the tolerance rule: 21). A return of a neighbouring beam within
  // res·√2 + margin = 0.1914 of the beam's line: no evidence; 0.3 away:
  // the 16 cells again.
  auto model = make_laser({{"max_used_range", 2.0}});
  const dsc::GridGeometry g(100, 40, 0.1, {0.0, 0.0});
  model->bind(g);
  dsc::Reading r = beam(0.05, 0.35, 0.0, 81.91);
  std::vector<dsc::CellEvidence> ev;
  model->rasterize_append(r, ev);
  ASSERT_EQ(ev.size(), 16U);
  for (int i = 0; i < 16; ++i) {
    EXPECT_EQ(ev[i].cell, g.index({i, 3}));
    EXPECT_FLOAT_EQ(ev[i].e, 0.6F);
  }
  r.prev_end = {1.9, 0.35 + 0.18};
  ev.clear();
  model->rasterize_append(r, ev);
  EXPECT_TRUE(ev.empty());
  r.prev_end = {1.9, 0.35 + 0.3};
  ev.clear();
  model->rasterize_append(r, ev);
  EXPECT_EQ(ev.size(), 16U);
}

TEST(LaserBeamSurface, WithoutNeighboursHitsFollowTheToleranceRule) {
  // A Reading built by hand (no neighbours): every hit and every return
  // past max_used_range gives the tolerance rule's evidence.
  const dsc::GridGeometry g = dsc::GridGeometry::centered(6.0, 0.1016, {0.0, 0.0});
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> pos(-3.5, 3.5);
  std::uniform_real_distribution<double> ang(-3.2, 3.2);
  std::uniform_real_distribution<double> len(0.0, 5.0);
  for (const double tol : {0.0, 0.3}) {
    auto surface = make_laser({{"tolerance", tol}, {"max_used_range", 3.0}});
    auto tolerance =
        make_laser({{"tolerance", tol}, {"max_used_range", 3.0}, {"empty_until", kTolerance}});
    surface->bind(g);
    tolerance->bind(g);
    for (int i = 0; i < 300; ++i) {
      const dsc::Reading rd = beam(pos(rng), pos(rng), ang(rng), len(rng));
      std::vector<dsc::CellEvidence> a;
      std::vector<dsc::CellEvidence> b;
      surface->rasterize_append(rd, a);
      tolerance->rasterize_append(rd, b);
      ASSERT_EQ(a.size(), b.size()) << i;
      for (std::size_t k = 0; k < a.size(); ++k) {
        EXPECT_EQ(a[k].cell, b[k].cell) << i;
        EXPECT_EQ(a[k].o, b[k].o) << i;
        EXPECT_EQ(a[k].e, b[k].e) << i;
      }
    }
  }
}

TEST(LaserBeamSurface, NoEmptyCellComesWithinTheMarginOfTheSurface) {
  // 4,000 random walls (a line through a random point, random direction) on
  // a 6 m grid (beams may leave it), a sensor on one side, a beam onto the
  // wall and the returns of beams ±1.5° on the same line as neighbours
  // (their directions agree: the chord is the wall). Independently of the
  // formula for e: every empty cell's square lies on the sensor's side of
  // the wall at a distance ≥ surface_margin (all four corners; 1e-9 slack),
  // the hit cell is occupied, the buffer is never overrun, no cell twice.
  // Also the walk path (occupied_mass 0: walk_segment with the same rule)
  // lists exactly the line model's empty cells.
  const dsc::GridGeometry g = dsc::GridGeometry::centered(6.0, 0.1016, {0.0, 0.0});
  std::mt19937 rng(4242);
  std::uniform_real_distribution<double> pos(-3.2, 3.2);
  std::uniform_real_distribution<double> ang(-3.2, 3.2);
  std::uniform_real_distribution<double> off(0.05, 4.0);
  std::uniform_real_distribution<double> tilt(-1.45, 1.45);  // beam vs wall normal
  std::size_t empty_cells = 0;
  std::size_t grazing = 0;
  for (const double margin : {0.0, 0.05}) {
    auto model = make_laser({{"surface_margin", margin}});
    auto walk = make_laser({{"surface_margin", margin}, {"occupied_mass", 0.0}});
    model->bind(g);
    walk->bind(g);
    for (int i = 0; i < 2000; ++i) {
      const dsc::Point2 w0{pos(rng), pos(rng)};
      const double phi = ang(rng);
      const double dx = std::cos(phi);
      const double dy = std::sin(phi);
      const double nx = -dy;  // unit normal, towards the sensor
      const double ny = dx;
      const double h = off(rng);  // sensor's distance from the wall
      const double along = pos(rng);
      const dsc::Point2 p{w0.x + along * dx + h * nx, w0.y + along * dy + h * ny};
      // Beam direction: −n turned by `tilt` (its incidence from the normal).
      const double a = tilt(rng);
      const auto hit_of = [&](double angle, double& range) {
        const double ux = -nx * std::cos(angle) + dx * std::sin(angle);
        const double uy = -ny * std::cos(angle) + dy * std::sin(angle);
        range = h / std::cos(angle);  // (p + range·u − w0)·n = 0
        return dsc::Point2{p.x + range * ux, p.y + range * uy};
      };
      double s = 0.0;
      double s_prev = 0.0;
      double s_next = 0.0;
      const dsc::Point2 hit = hit_of(a, s);
      const double step = 1.5 * std::numbers::pi / 180.0;
      if (std::fabs(a) + step >= 1.55) continue;
      dsc::Reading rd;
      rd.pose = dsc::Pose2{p.x, p.y, std::atan2(hit.y - p.y, hit.x - p.x)};
      rd.range = s;
      rd.prev_end = hit_of(a - step, s_prev);
      rd.next_end = hit_of(a + step, s_next);
      grazing += std::fabs(a) > 1.2 ? 1U : 0U;
      const auto ev = rasterize_guarded(*model, g, rd);
      if (::testing::Test::HasFailure()) FAIL() << "beam " << i;
      std::set<std::uint32_t> empty;
      for (const auto& e : ev) {
        if (e.e == 0.0F) continue;
        empty.insert(e.cell);
        const dsc::CellCoord c = g.coord(e.cell);
        const double res = g.resolution();
        for (int k = 0; k < 4; ++k) {
          const double cx = g.origin().x + (c.x + (k & 1)) * res;
          const double cy = g.origin().y + (c.y + (k >> 1)) * res;
          const double dist = (cx - w0.x) * nx + (cy - w0.y) * ny;
          ASSERT_GE(dist, margin - 1e-9) << "beam " << i << " cell " << c.x << "," << c.y;
        }
      }
      empty_cells += empty.size();
      if (const auto cell = g.index_of(hit)) {
        const auto cells = by_cell(ev);
        // The hit point lies on the wall; the cell containing it by the
        // half-open rule may be the next one when it is on a cell line.
        if (cells.count(*cell) != 0U) {
          EXPECT_FLOAT_EQ(cells.at(*cell).o, 0.8F) << i;
        }
      }
      std::set<std::uint32_t> walk_empty;
      for (const auto& e : rasterize_guarded(*walk, g, rd)) walk_empty.insert(e.cell);
      ASSERT_EQ(walk_empty, empty) << "beam " << i;
    }
  }
  EXPECT_GT(empty_cells, 50000U);
  EXPECT_GT(grazing, 300U);
}
