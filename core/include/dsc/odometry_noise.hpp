// Thrun, Burgard & Fox's odometry motion model (Probabilistic Robotics, 2005,
// §5.4, Table 5.6 "sample_motion_model_odometry"), used to degrade the poses
// of a real log in a controlled way (docs/real-data.md).
//
// The motion between two poses a → b is decomposed into a rotation, a
// translation and a rotation (odometry_step):
//   trans = |b − a|                                       (metres)
//   rot1  = atan2(b.y − a.y, b.x − a.x) − a.θ             (radians, wrapped; 0 if trans = 0)
//   rot2  = b.θ − a.θ − rot1                              (radians, wrapped)
//
// sample_step perturbs each part with zero-mean Gaussian noise of variance
//   σ²(rot1)  = α1·rot1'² + α2·trans²
//   σ²(trans) = α3·trans² + α4·(rot1'² + rot2'²)
//   σ²(rot2)  = α1·rot2'² + α2·trans²
// (α1 [rad²/rad²], α2 [rad²/m²], α3 [m²/m²], α4 [m²/rad²]). rot' is the
// rotation taken modulo a reversal, min(|rot|, π − |rot|), so that driving
// backwards (rot1 ≈ ±π) is not a half-turn of rotation noise — as ROS AMCL's
// implementation of the same model does — and rot1' = 0 when
// trans < kInPlaceTranslation (a turn in place: the direction of a few
// millimetres of travel is not a rotation the wheels made). All α = 0 gives the step unchanged,
// so apply_step(a, sample_step(odometry_step(a, b))) = b up to rounding.
//
// Draws come from dsc::Rng (rng.hpp): three normal() per step, in the order
// rot1, trans, rot2, so a seed fixes the whole perturbed path.
#pragma once

#include <array>

#include "dsc/grid.hpp"
#include "dsc/rng.hpp"

namespace dsc {

inline constexpr double kInPlaceTranslation = 0.01;  // metres

// α1..α4 of the model.
using OdometryAlphas = std::array<double, 4>;

struct OdometryStep {
  double rot1 = 0.0;   // radians
  double trans = 0.0;  // metres
  double rot2 = 0.0;   // radians
};

[[nodiscard]] OdometryStep odometry_step(const Pose2& from, const Pose2& to) noexcept;

// The pose reached from `from` by `step` (heading wrapped to (−π, π]).
[[nodiscard]] Pose2 apply_step(const Pose2& from, const OdometryStep& step) noexcept;

// The variances of the noise added to rot1, trans, rot2 (formulas above).
[[nodiscard]] std::array<double, 3> step_variances(const OdometryStep& step,
                                                   const OdometryAlphas& alpha) noexcept;

// One draw of the model: each part plus N(0, its variance).
[[nodiscard]] OdometryStep sample_step(const OdometryStep& step, const OdometryAlphas& alpha,
                                       Rng& rng) noexcept;

// Dead reckoning with noisy odometry along a reference path: the first pose
// is taken as it is, each later one is the previous noisy pose moved by the
// perturbed step between the two reference poses.
class NoisyOdometry {
 public:
  NoisyOdometry(const OdometryAlphas& alpha, std::uint64_t seed) : alpha_(alpha), rng_(seed) {}
  // The noisy pose for reference pose `reference` (the next one along the path).
  [[nodiscard]] Pose2 next(const Pose2& reference) noexcept;

 private:
  OdometryAlphas alpha_;
  Rng rng_;
  bool started_ = false;
  Pose2 last_reference_;
  Pose2 pose_;
};

}  // namespace dsc
