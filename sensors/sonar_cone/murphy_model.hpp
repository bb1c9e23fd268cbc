// Murphy's (2000) Dempster-Shafer sonar model, the masses the sonar_cone
// plugin gives a cell of its cone (Murphy, "Introduction to AI Robotics",
// §11.4; docs/sensors.md). The cone's geometry (which cells, their r and α)
// is dsc::raster's (core/include/dsc/raster.hpp); this header holds the
// model only. Used by sonar_cone.cpp and its tests.
#pragma once

#include <numbers>

namespace dsc::sonar {

// Murphy's (2000) Dempster-Shafer sonar model (docs/design.md §3), as a function of
// the reading s, the cell's distance r from the transducer and its off-axis
// angle α (radians), for a cone of radius R and half-angle β:
//   Region I   (|r − s| ≤ tolerance): mO = ((R−r)/R + (β−α)/β)/2 · max_occupied, mE = 0
//   Region II  (r < s − tolerance):   mE = ((R−r)/R + (β−α)/β)/2,                mO = 0
//   Region III (r > s + tolerance):   nothing (vacuous).
// A reading without echo (no_echo) is Region II over the whole cone r ≤ R.
// Inputs outside the cone (r > R or α > β) give the vacuous mass.
struct MurphyParams {
  double max_range = 10.0;                              // R, metres
  double half_angle = 15.0 * std::numbers::pi / 180.0;  // β, radians
  double tolerance = 0.5;                               // metres
  double max_occupied = 0.98;
};

struct OccEmpty {
  double o = 0.0;
  double e = 0.0;
};

[[nodiscard]] inline OccEmpty murphy_mass(const MurphyParams& p, double s, double r, double alpha,
                                          bool no_echo) noexcept {
  if (!(r <= p.max_range) || !(alpha <= p.half_angle) || r < 0.0 || alpha < 0.0) return {};
  const double radial = (p.max_range - r) / p.max_range;
  const double angular = p.half_angle > 0.0 ? (p.half_angle - alpha) / p.half_angle : 1.0;
  const double m = 0.5 * (radial + angular);
  if (no_echo) return OccEmpty{0.0, m};
  if (r < s - p.tolerance) return OccEmpty{0.0, m};
  if (r <= s + p.tolerance) return OccEmpty{m * p.max_occupied, 0.0};
  return {};
}

// murphy_mass for the hot loop: the caller guarantees r ≤ R and α ≤ β (the
// cone's cells); the divisions by R and β are multiplications by their
// precomputed inverses (results within a few ulps of murphy_mass).
struct MurphyKernel {
  explicit MurphyKernel(const MurphyParams& p)
      : params(p),
        inv_r(1.0 / p.max_range),
        inv_beta(p.half_angle > 0.0 ? 1.0 / p.half_angle : 0.0) {}

  [[nodiscard]] OccEmpty operator()(double s, double r, double alpha, bool no_echo) const noexcept {
    const double angular = params.half_angle > 0.0 ? (params.half_angle - alpha) * inv_beta : 1.0;
    const double m = 0.5 * ((params.max_range - r) * inv_r + angular);
    if (no_echo || r < s - params.tolerance) return OccEmpty{0.0, m};
    if (r <= s + params.tolerance) return OccEmpty{m * params.max_occupied, 0.0};
    return {};
  }

  MurphyParams params;
  double inv_r;
  double inv_beta;
};

}  // namespace dsc::sonar
