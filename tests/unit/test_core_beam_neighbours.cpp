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
}

}  // namespace
