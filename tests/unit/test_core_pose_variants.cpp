// The corrected path, segments and pose variants of a real-data study
// (dsc/pose_variants.hpp) and the reference-map rule (dsc/reference_map.hpp),
// on hand-made scans whose answers are worked out by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "dsc/pose_variants.hpp"
#include "dsc/reference_map.hpp"

namespace {

dsc::Scan scan(dsc::Pose2 robot, std::optional<dsc::Pose2> truth = std::nullopt) {
  dsc::Scan s;
  s.robot = robot;
  s.robot_true = truth;
  s.ranges = {1.0f};
  return s;
}

// Robot poses along x, one per metre, with a corrected pose every `every` scans.
dsc::PosedLog straight_log(int n, int every, double y_true = 0.0) {
  dsc::PosedLog log;
  log.devices.push_back(dsc::Device{"laser", "laser", {dsc::Pose2{}}, 10.0, 0.0});
  for (int k = 0; k < n; ++k) {
    const dsc::Pose2 p{static_cast<double>(k), 0.0, 0.0};
    log.scans.push_back(scan(p, k % every == 0
                                    ? std::optional<dsc::Pose2>(dsc::Pose2{p.x, y_true, 0.0})
                                    : std::nullopt));
  }
  log.truth = dsc::corrected_path(log.scans);
  log.description = "test";
  return log;
}

TEST(CorrectedPath, InterpolatesBetweenCorrectedScans) {
  // robot (0,0,0), (1,0,0), (2,0,0); corrected at 0: (0,0,0), at 2: (2,0.2,0).
  // Scan 1: fwd = (1, 0, 0), bwd = (2, 0.2, 0) ∘ (−1, 0, 0) = (1, 0.2, 0),
  // f = 1/2 → (1, 0.1, 0).
  std::vector<dsc::Scan> s = {scan({0, 0, 0}, dsc::Pose2{0, 0, 0}), scan({1, 0, 0}),
                              scan({2, 0, 0}, dsc::Pose2{2, 0.2, 0}), scan({3, 0, 0})};
  const auto t = dsc::corrected_path(s);
  ASSERT_TRUE(t[1]);
  EXPECT_NEAR(t[1]->x, 1.0, 1e-15);
  EXPECT_NEAR(t[1]->y, 0.1, 1e-15);
  EXPECT_NEAR(t[1]->theta, 0.0, 1e-15);
  EXPECT_EQ(t[2]->y, 0.2);
  EXPECT_FALSE(t[3]);  // after the last corrected scan
}

TEST(CorrectedPath, HeadingCorrectionIsBlended) {
  // Corrected heading 0 at scan 0 and 0.2 at scan 4, robot heading 0 and
  // straight: at scan 1 (f = 1/4) fwd has heading 0, bwd 0.2 → 0.05.
  std::vector<dsc::Scan> s;
  for (int k = 0; k <= 4; ++k) s.push_back(scan({static_cast<double>(k), 0, 0}));
  s[0].robot_true = dsc::Pose2{0, 0, 0};
  s[4].robot_true = dsc::Pose2{4, 0, 0.2};
  const auto t = dsc::corrected_path(s);
  EXPECT_NEAR(t[1]->theta, 0.05, 1e-15);
  EXPECT_NEAR(t[2]->theta, 0.10, 1e-15);
}

TEST(Segments, CutByCorrectedTravel) {
  // 21 scans 1 m apart, all corrected; 6 m segments. Travel exceeds 6 m at
  // scan 7 (7 m), which ends the first segment: [0, 8); the next starts at 8
  // and ends with scan 15: [8, 16); the rest (16..20, 4 m) is dropped.
  const dsc::PosedLog log = straight_log(21, 1);
  const auto seg = dsc::cut_segments(log, 6.0, 0);
  ASSERT_EQ(seg.size(), 2u);
  EXPECT_EQ(seg[0].first, 0u);
  EXPECT_EQ(seg[0].end, 8u);
  EXPECT_EQ(seg[1].first, 8u);
  EXPECT_EQ(seg[1].end, 16u);
  EXPECT_EQ(seg[1].index, 1);
  // Segments start only at corrected scans: corrected every 3 scans, the
  // second segment starts at scan 9, not 8.
  const auto seg3 = dsc::cut_segments(straight_log(30, 3), 6.0, 0);
  ASSERT_GE(seg3.size(), 2u);
  EXPECT_EQ(seg3[1].first, 9u);
  EXPECT_EQ(seg3[1].end, 17u);
}

TEST(Segments, CountSpreadsEvenly) {
  // 101 scans → 12 segments of 8 scans; count 3 keeps indices 0, round(5.5) = 6, 11.
  const dsc::PosedLog log = straight_log(101, 1);
  ASSERT_EQ(dsc::cut_segments(log, 6.0, 0).size(), 12u);
  const auto kept = dsc::cut_segments(log, 6.0, 3);
  ASSERT_EQ(kept.size(), 3u);
  EXPECT_EQ(kept[0].index, 0);
  EXPECT_EQ(kept[1].index, 6);
  EXPECT_EQ(kept[2].index, 11);
  EXPECT_EQ(kept[1].first, 48u);
}

TEST(VariantPoses, OdometryStartsAtCorrectedPoseAndFollowsTheLog) {
  // Corrected path shifted by y = 0.5 and the raw odometry turned: robot
  // poses (k·cos 0.1, k·sin 0.1, 0.1). Odometry from the corrected start
  // (0, 0.5, 0): true_s ∘ (robot_s⁻¹ ∘ robot_k) = (k, 0.5, 0).
  dsc::PosedLog log;
  log.devices.push_back(dsc::Device{"laser", "laser", {dsc::Pose2{}}, 10.0, 0.0});
  for (int k = 0; k < 5; ++k) {
    log.scans.push_back(scan({k * std::cos(0.1), k * std::sin(0.1), 0.1},
                             dsc::Pose2{static_cast<double>(k), 0.5, 0.0}));
  }
  log.truth = dsc::corrected_path(log.scans);
  dsc::RunVariant v;
  v.active = true;
  v.first_scan = 1;
  v.end_scan = 5;
  v.poses = dsc::PoseMode::kOdometry;
  const auto odo = dsc::variant_poses(log, v, {});
  ASSERT_EQ(odo.size(), 4u);
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(odo[i].x, 1.0 + i, 1e-12);
    EXPECT_NEAR(odo[i].y, 0.5, 1e-12);
    EXPECT_NEAR(odo[i].theta, 0.0, 1e-12);
  }
  v.poses = dsc::PoseMode::kCorrected;
  EXPECT_EQ(dsc::variant_poses(log, v, {})[2].x, 3.0);
  v.poses = dsc::PoseMode::kLog;
  EXPECT_EQ(dsc::variant_poses(log, v, {})[2].theta, 0.1);
}

TEST(VariantPoses, SeverityZeroIsExactAndNoiseIsSeeded) {
  const dsc::PosedLog log = straight_log(12, 1);
  dsc::RunVariant v;
  v.active = true;
  v.first_scan = 2;
  v.end_scan = 10;
  v.poses = dsc::PoseMode::kCorrected;
  const dsc::OdometryAlphas alpha{0.05, 0.002, 0.01, 0.001};
  const auto exact = dsc::variant_poses(log, v, alpha);
  v.severity = 0.0;
  v.noise_seed = 77;
  const auto zero = dsc::variant_poses(log, v, alpha);
  for (std::size_t i = 0; i < exact.size(); ++i) {
    EXPECT_EQ(zero[i].x, exact[i].x);
    EXPECT_EQ(zero[i].y, exact[i].y);
  }
  v.severity = 2.0;
  const auto a = dsc::variant_poses(log, v, alpha);
  const auto b = dsc::variant_poses(log, v, alpha);
  EXPECT_EQ(a.front().x, exact.front().x);  // starts at the corrected pose
  EXPECT_EQ(a.front().y, exact.front().y);
  double drift = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].x, b[i].x);
    EXPECT_EQ(a[i].y, b[i].y);
    drift = std::max(drift, std::hypot(a[i].x - exact[i].x, a[i].y - exact[i].y));
  }
  EXPECT_GT(drift, 1e-3);
  v.noise_seed = 78;
  EXPECT_NE(dsc::variant_poses(log, v, alpha).back().y, a.back().y);
}

TEST(ReferenceLabel, RuleByHand) {
  using dsc::CellLabel;
  // One laser hit (mO 0.8): BetP = 0.8 + 0.2/2 = 0.9 > 0.65.
  EXPECT_EQ(dsc::reference_label({0.8, 0.0, 0.2, 0.0}, 1), CellLabel::occupied);
  // One pass (mE 0.6): BetP = 0.2, not below 0.196.
  EXPECT_EQ(dsc::reference_label({0.0, 0.6, 0.4, 0.0}, 1), CellLabel::unknown);
  // Two passes: mE = 1 − 0.4² = 0.84, BetP = 0.08.
  EXPECT_EQ(dsc::reference_label({0.0, 0.84, 0.16, 0.0}, 2), CellLabel::free);
  // Exactly at the thresholds: neither (the comparisons are strict).
  EXPECT_EQ(dsc::reference_label({0.65, 0.35, 0.0, 0.0}, 3), CellLabel::unknown);
  EXPECT_EQ(dsc::reference_label({0.196, 0.804, 0.0, 0.0}, 3), CellLabel::unknown);
  // Never updated.
  EXPECT_EQ(dsc::reference_label({0.0, 0.0, 1.0, 0.0}, 0), CellLabel::unknown);
}

}  // namespace
