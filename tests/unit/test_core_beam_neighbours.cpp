// dsc::BeamEnds: the end points of a scan's beams and the neighbours it puts
// into Reading::prev_end / next_end (core/include/dsc/beam_neighbours.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <dsc/beam_neighbours.hpp>
#include <limits>
#include <numbers>
#include <vector>

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// Robot at (1, 2) facing +y; six beams mounted 0.1 m ahead at −10°, 0°, …,
// 40°. Beam b of range r ends at (1 − r·sin θ_b, 2.1 + r·cos θ_b). Adjacent
// ends at r = 1 are 2·sin 5° = 0.174 m apart (< 0.2), two apart 0.347 m.
dsc::Device six_beams() {
  dsc::Device d;
  d.max_range_m = 8.0;
  d.min_range_m = 0.1;
  for (int b = 0; b < 6; ++b) d.beams.push_back(dsc::Pose2{0.1, 0.0, (-10.0 + 10.0 * b) * kDeg});
  return d;
}
const dsc::Pose2 kRobot{1.0, 2.0, std::numbers::pi / 2.0};

dsc::Point2 end_of(int b, double r) {
  const double t = (-10.0 + 10.0 * b) * kDeg;
  return {1.0 - r * std::sin(t), 2.1 + r * std::cos(t)};
}

void expect_point(dsc::Point2 got, dsc::Point2 want, const char* what) {
  EXPECT_NEAR(got.x, want.x, 1e-12) << what;
  EXPECT_NEAR(got.y, want.y, 1e-12) << what;
}
void expect_none(dsc::Point2 got, const char* what) {
  EXPECT_TRUE(std::isnan(got.x) && std::isnan(got.y)) << what << ": " << got.x << ", " << got.y;
}

TEST(BeamEnds, EndPointsAndNoEchoRule) {
  const dsc::Device d = six_beams();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  // Beam 2: no echo (at max range); beam 5: below min range; beam 4: NaN.
  const std::vector<float> ranges{1.0F, 1.0F, 8.0F, 1.0F, nan, 0.05F};
  dsc::BeamEnds ends;
  ends.compute(kRobot, d, ranges);
  ASSERT_EQ(ends.size(), 6U);
  expect_point(ends.end(0), end_of(0, 1.0), "beam 0");
  expect_point(ends.end(3), end_of(3, 1.0), "beam 3");
  expect_none(ends.end(2), "no echo");
  expect_none(ends.end(4), "NaN range");
  expect_none(ends.end(5), "below min range");
}

TEST(BeamEnds, NeighboursAtLeastMinSpacingAwayNotAcrossGaps) {
  const dsc::Device d = six_beams();
  const std::vector<float> ranges{1.0F, 1.0F, 8.0F, 1.0F, 1.0F, 1.0F};  // beam 2: no echo
  dsc::BeamEnds ends;                                                   // 0.2 m, 8 beams
  ends.compute(kRobot, d, ranges);
  dsc::Reading r;
  // Beam 1: previous search finds beam 0 (0.174 m), reaches the first beam
  // and keeps it; next search stops at beam 2 (no echo): none.
  ends.fill(1, r);
  expect_point(r.prev_end, end_of(0, 1.0), "1 prev");
  expect_none(r.next_end, "1 next");
  // Beam 3: prev stops at beam 2; next passes beam 4 (0.174 m) and takes
  // beam 5 (0.347 m ≥ 0.2).
  ends.fill(3, r);
  expect_none(r.prev_end, "3 prev");
  expect_point(r.next_end, end_of(5, 1.0), "3 next");
  // Beam 4: prev is beam 3 (then the gap), next beam 5 (then the last beam).
  ends.fill(4, r);
  expect_point(r.prev_end, end_of(3, 1.0), "4 prev");
  expect_point(r.next_end, end_of(5, 1.0), "4 next");
  // Beam 2 (no end point): the adjacent beams.
  ends.fill(2, r);
  expect_point(r.prev_end, end_of(1, 1.0), "2 prev");
  expect_point(r.next_end, end_of(3, 1.0), "2 next");
  // First and last beam; an index past the scan.
  ends.fill(0, r);
  expect_none(r.prev_end, "0 prev");
  expect_point(r.next_end, end_of(1, 1.0), "0 next");  // the gap stops at beam 1
  ends.fill(9, r);
  expect_none(r.prev_end, "9 prev");
  expect_none(r.next_end, "9 next");
  // Spacing ≤ 0: always the adjacent beams.
  dsc::BeamEnds adjacent(0.0, 8);
  adjacent.compute(kRobot, d, ranges);
  adjacent.fill(3, r);
  expect_none(r.prev_end, "adjacent 3 prev");
  expect_point(r.next_end, end_of(4, 1.0), "adjacent 3 next");
  // At most max_steps beams: with 1 step, beam 3's next is beam 4.
  dsc::BeamEnds one(0.2, 1);
  one.compute(kRobot, d, ranges);
  one.fill(3, r);
  expect_point(r.next_end, end_of(4, 1.0), "one step");
}

TEST(BeamEnds, ReadingDefaultsToNoNeighbours) {
  const dsc::Reading r;
  expect_none(r.prev_end, "default prev");
  expect_none(r.next_end, "default next");
  expect_none(r.direction, "default direction");
}

// pose(b) is compose(robot, beams[b]) bit for bit (the robot's cos and sin
// taken once per scan), direction(b) the cos and sin of pose(b).theta + 0.0
// bit for bit for every beam with a reading (no echo included), NaN for the
// others. Beam 1 is mounted at 0° on a robot facing +y: pose (1, 2.1, π/2),
// direction (cos π/2, 1) = (6.1e-17, 1).
TEST(BeamEnds, PoseAndDirectionAreComposeAndCosSinBitForBit) {
  const dsc::Device d = six_beams();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const std::vector<float> ranges{1.0F, 1.0F, 8.0F, 1.0F, nan, 0.05F};
  dsc::BeamEnds ends;
  ends.compute(kRobot, d, ranges);
  for (std::size_t b = 0; b < 6; ++b) {
    const dsc::Pose2 want = dsc::compose(kRobot, d.beams[b]);
    EXPECT_EQ(ends.pose(b).x, want.x) << b;
    EXPECT_EQ(ends.pose(b).y, want.y) << b;
    EXPECT_EQ(ends.pose(b).theta, want.theta) << b;
    if (b < 4) {
      EXPECT_EQ(ends.direction(b).x, std::cos(want.theta + 0.0)) << b;
      EXPECT_EQ(ends.direction(b).y, std::sin(want.theta + 0.0)) << b;
    } else {
      expect_none(ends.direction(b), "no reading");
    }
  }
  expect_point(dsc::Point2{ends.pose(1).x, ends.pose(1).y}, dsc::Point2{1.0, 2.1}, "pose 1");
  expect_point(ends.direction(1), dsc::Point2{0.0, 1.0}, "direction 1");
  // A heading of −0.0: sin(−0.0 + 0.0) is +0.0, and so is the direction's y.
  dsc::Device ahead;
  ahead.max_range_m = 8.0;
  ahead.beams.push_back(dsc::Pose2{0.0, 0.0, -0.0});
  ends.compute(dsc::Pose2{0.0, 0.0, -0.0}, ahead, std::vector<float>{1.0F});
  EXPECT_TRUE(std::signbit(ends.pose(0).theta));
  EXPECT_EQ(ends.direction(0).x, 1.0);
  EXPECT_EQ(ends.direction(0).y, 0.0);
  EXPECT_FALSE(std::signbit(ends.direction(0).y));
}

}  // namespace
