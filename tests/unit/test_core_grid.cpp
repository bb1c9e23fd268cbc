// Grid geometry in the ROS map_server convention (grid.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>

#include "dsc/error.hpp"
#include "dsc/grid.hpp"

namespace {

using dsc::CellCoord;
using dsc::GridGeometry;
using dsc::Point2;

TEST(GridGeometry, PaperGridIs276CellsCentredOnTheStart) {
  // 28 m / 0.1016 m = 275.59 → 276 cells; the grid spans 276·0.1016 =
  // 28.0416 m, so its corner is half of that, 14.0208 m, below the centre.
  const Point2 c{3.5, -1.25};
  const GridGeometry g = GridGeometry::centered(28.0, 0.1016, c);
  EXPECT_EQ(g.width(), 276);
  EXPECT_EQ(g.height(), 276);
  EXPECT_EQ(g.cell_count(), 276U * 276U);
  EXPECT_EQ(g.resolution(), 0.1016);
  EXPECT_NEAR(g.origin().x, 3.5 - 14.0208, 1e-12);
  EXPECT_NEAR(g.origin().y, -1.25 - 14.0208, 1e-12);
  // The centre of the grid is the given point: the corner between cells
  // 137 and 138 (276 is even) in both axes.
  EXPECT_NEAR(g.origin().x + 138 * 0.1016, 3.5, 1e-12);
  const CellCoord at_centre = g.cell_of(Point2{3.5 + 1e-6, -1.25 + 1e-6});
  EXPECT_EQ(at_centre, (CellCoord{138, 138}));
  EXPECT_EQ(g.cell_of(Point2{3.5 - 1e-6, -1.25 - 1e-6}), (CellCoord{137, 137}));
}

TEST(GridGeometry, CentredRoundsUpButToleratesExactMultiples) {
  // 10/0.5 = 20 exactly → 20 cells.
  EXPECT_EQ(GridGeometry::centered(10.0, 0.5, Point2{}).width(), 20);
  // 0.3048/0.1016 (1 ft in 4-inch cells) = 3.0000000000000004 in double:
  // still 3 cells, not 4.
  ASSERT_GT(0.3048 / 0.1016, 3.0);
  EXPECT_EQ(GridGeometry::centered(0.3048, 0.1016, Point2{}).width(), 3);
  // 0.7/0.1 = 6.999999999999999 → 7.
  EXPECT_EQ(GridGeometry::centered(0.7, 0.1, Point2{}).width(), 7);
  // 1.05/0.5 = 2.1 → rounded up to 3 cells (the grid covers at least size_m).
  const GridGeometry g = GridGeometry::centered(1.05, 0.5, Point2{});
  EXPECT_EQ(g.width(), 3);
  EXPECT_EQ(g.origin().x, -0.75);
}

TEST(GridGeometry, RejectsBadSizes) {
  EXPECT_THROW(GridGeometry(0, 10, 0.1, Point2{}), dsc::Error);
  EXPECT_THROW(GridGeometry(10, -1, 0.1, Point2{}), dsc::Error);
  EXPECT_THROW(GridGeometry(10, 10, 0.0, Point2{}), dsc::Error);
  EXPECT_THROW(GridGeometry(10, 10, -0.1, Point2{}), dsc::Error);
  EXPECT_THROW(GridGeometry(10, 10, std::nan(""), Point2{}), dsc::Error);
  EXPECT_THROW(GridGeometry(10, 10, INFINITY, Point2{}), dsc::Error);
  EXPECT_THROW(GridGeometry(70000, 70000, 0.1, Point2{}), dsc::Error);  // > 2^32 cells
  EXPECT_THROW(GridGeometry::centered(0.0, 0.1, Point2{}), dsc::Error);
  EXPECT_THROW(GridGeometry::centered(10.0, 0.0, Point2{}), dsc::Error);
}

// A 10 × 8 grid of 0.5 m cells with its corner at (−2.5, −2): every boundary
// x = −2.5 + 0.5·i is exact in binary, so boundary tests are exact.
GridGeometry small() { return GridGeometry(10, 8, 0.5, Point2{-2.5, -2.0}); }

TEST(GridGeometry, RosConventionRowZeroIsTheBottom) {
  const GridGeometry g = small();
  // Index = y·width + x: row y = 0 holds the smallest world y.
  EXPECT_EQ(g.index(CellCoord{0, 0}), 0U);
  EXPECT_EQ(g.index(CellCoord{3, 0}), 3U);
  EXPECT_EQ(g.index(CellCoord{0, 1}), 10U);
  EXPECT_EQ(g.index(CellCoord{9, 7}), 79U);
  // Cell (0, 0) is at the bottom-left: its centre is the origin + half a cell.
  const Point2 c00 = g.center(CellCoord{0, 0});
  EXPECT_EQ(c00.x, -2.25);
  EXPECT_EQ(c00.y, -1.75);
  // Moving up in the world (+y) moves to a higher row, i.e. a larger index.
  EXPECT_EQ(g.cell_of(Point2{-2.25, 1.9}), (CellCoord{0, 7}));
  EXPECT_EQ(*g.index_of(Point2{-2.25, 1.9}), 70U);
  EXPECT_EQ(g.center(CellCoord{9, 7}).x, 2.25);
  EXPECT_EQ(g.center(CellCoord{9, 7}).y, 1.75);
}

TEST(GridGeometry, CellsAreHalfOpen) {
  const GridGeometry g = small();
  // The lower-left corner belongs to cell 0; the boundary x = −2.0 belongs
  // to cell 1 (cells are [lo, hi)); just below it is still cell 0.
  EXPECT_EQ(g.cell_of(Point2{-2.5, -2.0}), (CellCoord{0, 0}));
  EXPECT_EQ(g.cell_of(Point2{-2.0, -1.5}), (CellCoord{1, 1}));
  EXPECT_EQ(g.cell_of(Point2{std::nextafter(-2.0, -10.0), std::nextafter(-1.5, -10.0)}),
            (CellCoord{0, 0}));
  // The world point (0, 0): (0 + 2.5)/0.5 = 5, (0 + 2)/0.5 = 4.
  EXPECT_EQ(g.cell_of(Point2{0.0, 0.0}), (CellCoord{5, 4}));
  // The upper/right edge (x = 2.5, y = 2) is outside: cell 10 / row 8.
  EXPECT_EQ(g.cell_of(Point2{2.5, 0.0}), (CellCoord{10, 4}));
  EXPECT_FALSE(g.index_of(Point2{2.5, 0.0}).has_value());
  EXPECT_FALSE(g.index_of(Point2{0.0, 2.0}).has_value());
  // 1e-12 inside the upper corner is the last cell. (One ulp inside would
  // not do: 2.4999999999999996 + 2.5 rounds to 5.0, the next cell — the
  // subtraction of the origin rounds; only boundaries where it is exact,
  // like the lower ones above, are sharp to the last bit.)
  ASSERT_TRUE(g.index_of(Point2{2.5 - 1e-12, 2.0 - 1e-12}).has_value());
  EXPECT_EQ(*g.index_of(Point2{2.5 - 1e-12, 2.0 - 1e-12}), 79U);
}

TEST(GridGeometry, NegativeCoordinatesFloorNotTruncate) {
  const GridGeometry g = small();
  // x = −2.6 is 0.1 m left of the grid: (−2.6 + 2.5)/0.5 = −0.2 → cell −1,
  // not 0 as truncation toward zero would give.
  EXPECT_EQ(g.cell_of(Point2{-2.6, 0.0}).x, -1);
  EXPECT_FALSE(g.contains(g.cell_of(Point2{-2.6, 0.0})));
  EXPECT_FALSE(g.index_of(Point2{-2.6, 0.0}).has_value());
  EXPECT_EQ(g.cell_of(Point2{0.0, -3.1}).y, -3);  // (−3.1 + 2)/0.5 = −2.2 → −3
  // Inside the grid at negative world coordinates: (−1.2 + 2.5)/0.5 = 2.6 → 2,
  // (−0.3 + 2)/0.5 = 3.4 → 3.
  EXPECT_EQ(g.cell_of(Point2{-1.2, -0.3}), (CellCoord{2, 3}));
  EXPECT_EQ(*g.index_of(Point2{-1.2, -0.3}), 32U);
}

TEST(GridGeometry, FarAwayAndNanPointsAreOutsideWithoutUndefinedBehaviour) {
  // 1e300 m is ~2e300 cells away: floor() of that does not fit an int, and
  // converting it is undefined behaviour (x86 happens to give INT_MIN; GCC's
  // -fsanitize=float-cast-overflow flags it); NaN likewise. cell_of maps
  // both to INT_MIN explicitly, so they are simply outside the grid.
  const GridGeometry g = small();
  const double nan = std::nan("");
  for (const Point2 p : {Point2{1e300, 0.0}, Point2{-1e300, 0.0}, Point2{0.0, 1e300},
                         Point2{nan, 0.0}, Point2{0.0, nan},
                         Point2{std::numeric_limits<double>::infinity(),
                                -std::numeric_limits<double>::infinity()}}) {
    EXPECT_FALSE(g.contains(g.cell_of(p)));
    EXPECT_FALSE(g.index_of(p).has_value());
  }
  EXPECT_EQ(g.cell_of(Point2{nan, 0.0}).x, std::numeric_limits<int>::min());
  EXPECT_EQ(g.cell_of(Point2{nan, 0.0}).y, 4);  // the other axis is unaffected
  // Large but representable cell numbers are kept exactly: 1e8 m is
  // (1e8 + 2.5)/0.5 = 200000005 cells from the corner.
  EXPECT_EQ(g.cell_of(Point2{1e8, 0.0}).x, 200000005);
}

TEST(GridGeometry, ContainsChecksAllFourSides) {
  const GridGeometry g = small();
  EXPECT_TRUE(g.contains(CellCoord{0, 0}));
  EXPECT_TRUE(g.contains(CellCoord{9, 7}));
  EXPECT_FALSE(g.contains(CellCoord{-1, 0}));
  EXPECT_FALSE(g.contains(CellCoord{0, -1}));
  EXPECT_FALSE(g.contains(CellCoord{10, 0}));
  EXPECT_FALSE(g.contains(CellCoord{0, 8}));
}

TEST(GridGeometry, IndexCoordCenterRoundTripOnThePaperGrid) {
  // Every cell of the 276 × 276 grid: coord(index(c)) = c, and the centre
  // of c (half a cell from every boundary, far beyond rounding) maps back to c.
  const GridGeometry g = GridGeometry::centered(28.0, 0.1016, Point2{-7.3, 11.9});
  std::uint32_t expected_index = 0;
  for (int y = 0; y < g.height(); ++y) {
    for (int x = 0; x < g.width(); ++x, ++expected_index) {
      const CellCoord c{x, y};
      const std::uint32_t i = g.index(c);
      ASSERT_EQ(i, expected_index);
      ASSERT_EQ(g.coord(i), c);
      const Point2 p = g.center(c);
      ASSERT_EQ(g.cell_of(p), c);
      ASSERT_EQ(g.index_of(p), i);
      // Points a third of a cell from the centre stay in the cell.
      const double d = g.resolution() / 3.0;
      ASSERT_EQ(g.cell_of(Point2{p.x - d, p.y + d}), c);
      ASSERT_EQ(g.cell_of(Point2{p.x + d, p.y - d}), c);
    }
  }
  EXPECT_EQ(expected_index, g.cell_count());
}

TEST(GridGeometry, EqualityComparesAllFields) {
  EXPECT_EQ(small(), small());
  EXPECT_NE(small(), GridGeometry(10, 8, 0.5, Point2{-2.5, -1.5}));
  EXPECT_NE(small(), GridGeometry(10, 8, 0.25, Point2{-2.5, -2.0}));
  EXPECT_NE(small(), GridGeometry(8, 10, 0.5, Point2{-2.5, -2.0}));
}

TEST(Compose, MountingPoseInTheWorld) {
  // A sensor mounted 0.2 m ahead and 0.1 m left of the robot, looking 90°
  // left; the robot at (1, 2) facing +y (θ = π/2). Rotating (0.2, 0.1) by
  // 90° gives (−0.1, 0.2): the sensor is at (0.9, 2.2), heading π.
  const double half_pi = std::numbers::pi / 2.0;
  const dsc::Pose2 p = dsc::compose(dsc::Pose2{1.0, 2.0, half_pi}, dsc::Pose2{0.2, 0.1, half_pi});
  EXPECT_NEAR(p.x, 0.9, 1e-15);
  EXPECT_NEAR(p.y, 2.2, 1e-15);
  EXPECT_NEAR(p.theta, std::numbers::pi, 1e-15);
  // The identity frame changes nothing.
  const dsc::Pose2 q = dsc::compose(dsc::Pose2{}, dsc::Pose2{0.3, -0.4, 0.5});
  EXPECT_EQ(q.x, 0.3);
  EXPECT_EQ(q.y, -0.4);
  EXPECT_EQ(q.theta, 0.5);
}

}  // namespace
