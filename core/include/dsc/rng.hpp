// Deterministic random numbers (the simulator, odometry noise on real logs).
//
// std:: distributions are implementation-defined, so dsconflict draws its
// variates itself from std::mt19937_64 (whose output sequence the standard
// fixes): uniform() takes the top 53 bits of one 64-bit output, normal() is
// Box–Muller on two uniforms. Independent streams (trajectory, sonar, laser,
// odometry) are seeded with SplitMix64 of (seed, stream id), so that changing
// one sensor's settings does not change another's noise. Equal seeds give
// equal sequences on the same platform and libm.
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

namespace dsc {

// SplitMix64 finalizer (Steele, Lea & Flood 2014), a bijective mixer of 64 bits.
[[nodiscard]] constexpr std::uint64_t splitmix64(std::uint64_t x) noexcept {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}
  // Stream `stream` of master seed `seed`.
  Rng(std::uint64_t seed, std::uint64_t stream) : engine_(splitmix64(seed ^ splitmix64(stream))) {}

  // Uniform on [0, 1): (x >> 11) · 2^-53.
  double uniform() noexcept { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  // Uniform on [lo, hi).
  double uniform(double lo, double hi) noexcept { return lo + (hi - lo) * uniform(); }
  // Standard normal, Box–Muller: r = sqrt(−2 ln(1 − u1)), z = r cos(2π u2),
  // the second variate r sin(2π u2) is kept for the next call.
  double normal() noexcept {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const double u1 = 1.0 - uniform();  // (0, 1]
    const double u2 = uniform();
    const double r = std::sqrt(-2.0 * std::log(u1));
    const double a = 2.0 * std::numbers::pi * u2;
    spare_ = r * std::sin(a);
    has_spare_ = true;
    return r * std::cos(a);
  }

 private:
  std::mt19937_64 engine_;
  bool has_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace dsc
