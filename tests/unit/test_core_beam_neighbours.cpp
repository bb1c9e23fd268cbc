// dsc::BeamEnds: the end points of a scan's beams and the neighbours it puts
// into Reading::prev_end / next_end (core/include/dsc/beam_neighbours.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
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

// The rule of beam_neighbours.hpp written out plainly: from beam b, step
// through b ± 1, b ± 2, … while on the scan, with an end point and within
// max_steps; stop at the first end point at least min_spacing from b's.
dsc::Point2 reference_search(const dsc::BeamEnds& ends, long b, long step, double min_spacing,
                             long max_steps) {
  const dsc::Point2 none{dsc::kNoNeighbour, dsc::kNoNeighbour};
  const dsc::Point2 h = ends.end(static_cast<std::size_t>(b));
  dsc::Point2 found = none;
  for (long j = 1; j <= max_steps; ++j) {
    const long k = b + step * j;
    if (k < 0 || k >= static_cast<long>(ends.size())) break;
    const dsc::Point2 q = ends.end(static_cast<std::size_t>(k));
    if (!std::isfinite(q.x)) break;
    found = q;
    if (std::hypot(q.x - h.x, q.y - h.y) >= min_spacing) break;
  }
  return found;
}

TEST(BeamEnds, NeighboursEqualThePlainRuleOnRandomScans) {
  // 200 scans of 90 beams at 1° (some beyond max range, below min range or
  // NaN: gaps), for three spacings and step limits; the neighbours must be
  // the plain rule's, bit for bit. Ranges of 0.5 − 6 m put adjacent ends
  // 1 − 10 cm apart, so searches run up to the step limit.
  dsc::Device d;
  d.max_range_m = 8.0;
  d.min_range_m = 0.1;
  for (int b = 0; b < 90; ++b) d.beams.push_back(dsc::Pose2{0.1, 0.0, (b - 45) * kDeg});
  std::uint64_t seed = 12345;
  const auto uniform = [&seed] {  // splitmix64 → [0, 1)
    seed += 0x9E3779B97F4A7C15ULL;
    std::uint64_t z = seed;
    z = (z ^ (z >> 30U)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27U)) * 0x94D049BB133111EBULL;
    return static_cast<double>((z ^ (z >> 31U)) >> 11U) * 0x1.0p-53;
  };
  const double spacings[] = {0.2, 0.05, 0.0};
  const long steps[] = {8, 3, 1};
  int checked = 0;
  for (int s = 0; s < 200; ++s) {
    // A surface whose range drifts by up to ±2 cm per beam, with gaps and
    // depth jumps.
    std::vector<float> ranges(d.beams.size());
    double range = 1.0 + 3.0 * uniform();
    for (float& r : ranges) {
      const double u = uniform();
      range = std::clamp(range + 0.04 * (uniform() - 0.5), 0.5, 6.0);
      if (u < 0.02) range = 1.0 + 3.0 * uniform();
      r = u < 0.04   ? std::numeric_limits<float>::quiet_NaN()
          : u < 0.06 ? 9.0F
          : u < 0.08 ? 0.05F
                     : static_cast<float>(range);
    }
    const int v = s % 3;
    dsc::BeamEnds ends(spacings[v], steps[v]);
    ends.compute(dsc::Pose2{uniform(), uniform(), 6.0 * uniform()}, d, ranges);
    for (std::size_t b = 0; b < ends.size(); ++b) {
      dsc::Reading r;
      ends.fill(b, r);
      const long i = static_cast<long>(b);
      dsc::Point2 want_prev = reference_search(ends, i, -1, spacings[v], steps[v]);
      dsc::Point2 want_next = reference_search(ends, i, 1, spacings[v], steps[v]);
      if (!std::isfinite(ends.end(b).x) || spacings[v] <= 0.0) {  // the adjacent beams
        want_prev = b > 0 ? ends.end(b - 1) : dsc::Point2{dsc::kNoNeighbour, dsc::kNoNeighbour};
        want_next = b + 1 < ends.size() ? ends.end(b + 1)
                                        : dsc::Point2{dsc::kNoNeighbour, dsc::kNoNeighbour};
      }
      const auto same = [](dsc::Point2 a, dsc::Point2 c) {
        return (std::isnan(a.x) && std::isnan(c.x)) || (a.x == c.x && a.y == c.y);
      };
      ASSERT_TRUE(same(r.prev_end, want_prev)) << "scan " << s << " beam " << b;
      ASSERT_TRUE(same(r.next_end, want_next)) << "scan " << s << " beam " << b;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 200 * 90);
}

}  // namespace
