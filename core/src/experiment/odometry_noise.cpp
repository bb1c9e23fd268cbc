// Thrun et al.'s odometry motion model (odometry_noise.hpp has the formulas).
#include "dsc/odometry_noise.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace dsc {

namespace {

// To (−π, π].
double wrap(double a) noexcept {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  a = std::remainder(a, kTwoPi);
  return a <= -std::numbers::pi ? a + kTwoPi : a;
}

// A rotation modulo a reversal: min(|rot|, π − |rot|) for rot in (−π, π].
double unreversed(double rot) noexcept {
  const double r = std::fabs(rot);
  return std::min(r, std::numbers::pi - r);
}

}  // namespace

OdometryStep odometry_step(const Pose2& from, const Pose2& to) noexcept {
  OdometryStep s;
  const double dx = to.x - from.x;
  const double dy = to.y - from.y;
  s.trans = std::hypot(dx, dy);
  s.rot1 = s.trans == 0.0 ? 0.0 : wrap(std::atan2(dy, dx) - from.theta);
  s.rot2 = wrap(to.theta - from.theta - s.rot1);
  return s;
}

Pose2 apply_step(const Pose2& from, const OdometryStep& step) noexcept {
  const double h = from.theta + step.rot1;
  return Pose2{from.x + step.trans * std::cos(h), from.y + step.trans * std::sin(h),
               wrap(h + step.rot2)};
}

std::array<double, 3> step_variances(const OdometryStep& step,
                                     const OdometryAlphas& alpha) noexcept {
  // A turn in place: the direction of a few millimetres of travel is not a
  // rotation the wheels made.
  const double r1 = step.trans < kInPlaceTranslation ? 0.0 : unreversed(step.rot1);
  const double r2 = unreversed(step.rot2);
  const double t2 = step.trans * step.trans;
  return {alpha[0] * r1 * r1 + alpha[1] * t2, alpha[2] * t2 + alpha[3] * (r1 * r1 + r2 * r2),
          alpha[0] * r2 * r2 + alpha[1] * t2};
}

OdometryStep sample_step(const OdometryStep& step, const OdometryAlphas& alpha, Rng& rng) noexcept {
  const std::array<double, 3> var = step_variances(step, alpha);
  OdometryStep out = step;
  out.rot1 += std::sqrt(var[0]) * rng.normal();
  out.trans += std::sqrt(var[1]) * rng.normal();
  out.rot2 += std::sqrt(var[2]) * rng.normal();
  return out;
}

Pose2 NoisyOdometry::next(const Pose2& reference) noexcept {
  if (!started_) {
    started_ = true;
    pose_ = reference;
  } else {
    pose_ = apply_step(pose_, sample_step(odometry_step(last_reference_, reference), alpha_, rng_));
  }
  last_reference_ = reference;
  return pose_;
}

}  // namespace dsc
