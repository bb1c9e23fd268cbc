// Thrun et al.'s odometry motion model (dsc/odometry_noise.hpp): the
// decomposition by hand, exactness with α = 0, the variance formulas by hand
// and checked statistically with a fixed seed, determinism per seed.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "dsc/odometry_noise.hpp"

namespace {

constexpr double kPi = std::numbers::pi;

TEST(OdometryStep, DecompositionByHand) {
  // (0, 0, 0) → (1, 1, π/2): drive off at 45°, then turn the other 45°.
  const dsc::OdometryStep s = dsc::odometry_step({0, 0, 0}, {1, 1, kPi / 2});
  EXPECT_NEAR(s.trans, std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(s.rot1, kPi / 4, 1e-15);
  EXPECT_NEAR(s.rot2, kPi / 4, 1e-15);
  // Backwards: (0, 0, 0) → (−2, 0, 0): rot1 = π, rot2 = −π wrapped to π.
  const dsc::OdometryStep b = dsc::odometry_step({0, 0, 0}, {-2, 0, 0});
  EXPECT_NEAR(b.trans, 2.0, 1e-15);
  EXPECT_NEAR(std::fabs(b.rot1), kPi, 1e-15);
  // No motion: nothing.
  const dsc::OdometryStep z = dsc::odometry_step({3, 4, 1}, {3, 4, 1});
  EXPECT_EQ(z.trans, 0.0);
  EXPECT_EQ(z.rot1, 0.0);
  EXPECT_EQ(z.rot2, 0.0);
}

TEST(OdometryStep, ApplyInvertsDecomposition) {
  dsc::Rng rng(7);
  for (int i = 0; i < 1000; ++i) {
    const dsc::Pose2 a{rng.uniform(-50, 50), rng.uniform(-50, 50), rng.uniform(-kPi, kPi)};
    const double scale = i % 3 == 0 ? 0.004 : 2.0;  // includes turns in place
    const dsc::Pose2 b{a.x + scale * rng.uniform(-1, 1), a.y + scale * rng.uniform(-1, 1),
                       rng.uniform(-kPi, kPi)};
    const dsc::Pose2 c = dsc::apply_step(a, dsc::odometry_step(a, b));
    EXPECT_NEAR(c.x, b.x, 1e-12);
    EXPECT_NEAR(c.y, b.y, 1e-12);
    EXPECT_NEAR(std::remainder(c.theta - b.theta, 2 * kPi), 0.0, 1e-12);
  }
}

TEST(OdometryNoise, ZeroAlphaGivesExactPoses) {
  const dsc::OdometryAlphas zero{0, 0, 0, 0};
  dsc::NoisyOdometry odo(zero, 42);
  dsc::Rng rng(3);
  dsc::Pose2 p{1, 2, 0.3};
  for (int i = 0; i < 500; ++i) {
    const dsc::Pose2 q = odo.next(p);
    EXPECT_NEAR(q.x, p.x, 1e-9);
    EXPECT_NEAR(q.y, p.y, 1e-9);
    EXPECT_NEAR(std::remainder(q.theta - p.theta, 2 * kPi), 0.0, 1e-9);
    p = dsc::apply_step(p, {rng.uniform(-0.3, 0.3), rng.uniform(0, 0.5), rng.uniform(-0.3, 0.3)});
  }
}

TEST(OdometryNoise, VariancesByHand) {
  const dsc::OdometryAlphas a{0.1, 0.01, 0.05, 0.2};
  // rot1 0.2, trans 2, rot2 −0.1:
  //   rot1: 0.1·0.04 + 0.01·4 = 0.044; trans: 0.05·4 + 0.2·(0.04 + 0.01) = 0.21;
  //   rot2: 0.1·0.01 + 0.01·4 = 0.041.
  const auto v = dsc::step_variances({0.2, 2.0, -0.1}, a);
  EXPECT_NEAR(v[0], 0.044, 1e-15);
  EXPECT_NEAR(v[1], 0.21, 1e-15);
  EXPECT_NEAR(v[2], 0.041, 1e-15);
  // Driving backwards: rot1 = π − 0.2 counts as 0.2, rot2 = −(π − 0.1) as 0.1.
  const auto b = dsc::step_variances({kPi - 0.2, 2.0, -(kPi - 0.1)}, a);
  EXPECT_NEAR(b[0], 0.044, 1e-12);
  EXPECT_NEAR(b[1], 0.21, 1e-12);
  EXPECT_NEAR(b[2], 0.041, 1e-12);
  // A turn in place (trans < 1 cm): rot1 counts as 0.
  //   rot1: 0.01·0.005² = 2.5e-7; trans: 0.05·0.005² + 0.2·0.09 = 0.01800125;
  //   rot2: 0.1·0.09 + 2.5e-7 = 0.00900025.
  const auto c = dsc::step_variances({1.0, 0.005, 0.3}, a);
  EXPECT_NEAR(c[0], 2.5e-7, 1e-18);
  EXPECT_NEAR(c[1], 0.01800125, 1e-15);
  EXPECT_NEAR(c[2], 0.00900025, 1e-15);
}

TEST(OdometryNoise, SampleMomentsMatchTheModel) {
  // 40,000 draws with seed 2024. The sample variance of n normal draws has a
  // relative standard error of sqrt(2/n) = 0.71 %; the tolerance is 4 % (5.6
  // standard errors). The mean's standard error is σ/√n = σ·0.5 %.
  const dsc::OdometryAlphas a{0.1, 0.01, 0.05, 0.2};
  const dsc::OdometryStep step{0.2, 2.0, -0.1};
  const auto var = dsc::step_variances(step, a);
  dsc::Rng rng(2024);
  constexpr int kN = 40000;
  double sum[3] = {0, 0, 0};
  double sq[3] = {0, 0, 0};
  for (int i = 0; i < kN; ++i) {
    const dsc::OdometryStep s = dsc::sample_step(step, a, rng);
    const double d[3] = {s.rot1 - step.rot1, s.trans - step.trans, s.rot2 - step.rot2};
    for (int k = 0; k < 3; ++k) {
      sum[k] += d[k];
      sq[k] += d[k] * d[k];
    }
  }
  for (int k = 0; k < 3; ++k) {
    const double mean = sum[k] / kN;
    const double v = sq[k] / kN - mean * mean;
    EXPECT_NEAR(v / var[k], 1.0, 0.04) << "part " << k;
    EXPECT_LT(std::fabs(mean), 4.0 * std::sqrt(var[k] / kN)) << "part " << k;
  }
}

TEST(OdometryNoise, DeterministicPerSeed) {
  const dsc::OdometryAlphas a{0.05, 0.002, 0.01, 0.001};
  const auto path = [&](std::uint64_t seed) {
    dsc::NoisyOdometry odo(a, seed);
    std::vector<double> xs;
    for (int i = 0; i < 20; ++i) {
      const dsc::Pose2 p = odo.next({0.5 * i, 0.0, 0.0});
      xs.push_back(p.x);
      xs.push_back(p.y);
      xs.push_back(p.theta);
    }
    return xs;
  };
  EXPECT_EQ(path(5), path(5));
  EXPECT_NE(path(5), path(6));
  // The first pose is the reference's own.
  dsc::NoisyOdometry odo(a, 9);
  const dsc::Pose2 first = odo.next({3, 4, 0.5});
  EXPECT_EQ(first.x, 3.0);
  EXPECT_EQ(first.y, 4.0);
  EXPECT_EQ(first.theta, 0.5);
}

}  // namespace
