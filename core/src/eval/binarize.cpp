#include "dsc/eval/binarize.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>

namespace dsc::eval {

namespace {
void check_sizes(std::span<const float> values, std::span<const std::uint8_t> mask) {
  if (values.size() != mask.size()) {
    throw std::invalid_argument("binarize: values and mask have different sizes");
  }
}
}  // namespace

int otsu_bin(float value) {
  if (std::isnan(value)) throw std::invalid_argument("otsu_bin: NaN value");
  // value · 256 is exact in float (a power of two) unless it overflows, which
  // the clamp below catches before the conversion.
  const float scaled = std::ceil(value * static_cast<float>(kOtsuBins)) - 1.0F;
  if (!(scaled > 0.0F)) return 0;
  if (scaled >= static_cast<float>(kOtsuBins - 1)) return kOtsuBins - 1;
  return static_cast<int>(scaled);
}

double otsu_level(std::span<const float> values, std::span<const std::uint8_t> mask) {
  check_sizes(values, mask);
  std::array<std::int64_t, kOtsuBins> count{};
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (mask[i] != 0) ++count[static_cast<std::size_t>(otsu_bin(values[i]))];
  }
  std::int64_t n = 0, s = 0;  // cells and Σ bin index
  for (int b = 0; b < kOtsuBins; ++b) {
    n += count[static_cast<std::size_t>(b)];
    s += b * count[static_cast<std::size_t>(b)];
  }
  // Between-class variance of the split "bins 0..b | b+1..255":
  //   ω0·ω1·(μ0 − μ1)² = (s0·n − s·n0)² / (n² · n0 · n1),
  // maximized without the constant n². s0·n − s·n0 is exact in int64 for
  // n < 1.9e8 cells.
  int best_b = -1;
  double best = 0.0;
  std::int64_t n0 = 0, s0 = 0;
  for (int b = 0; b + 1 < kOtsuBins; ++b) {
    n0 += count[static_cast<std::size_t>(b)];
    s0 += b * count[static_cast<std::size_t>(b)];
    const std::int64_t n1 = n - n0;
    if (n0 == 0 || n1 == 0) continue;
    const auto diff = static_cast<double>(s0 * n - s * n0);
    const double between = diff * diff / (static_cast<double>(n0) * static_cast<double>(n1));
    if (best_b < 0 || between > best) {
      best = between;
      best_b = b;
    }
  }
  if (best_b < 0) return 1.0;  // no masked cell, or all in one bin
  return static_cast<double>(best_b + 1) / kOtsuBins;
}

void binarize(std::span<const float> values, std::span<const std::uint8_t> mask, double level,
              std::vector<std::uint8_t>& out) {
  check_sizes(values, mask);
  out.resize(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    out[i] = (mask[i] != 0 && static_cast<double>(values[i]) > level) ? 1 : 0;
  }
}

}  // namespace dsc::eval
