// Binarizing the error image (DESIGN §5, paper §4.2: "standard binarization
// techniques" applied to the grayscale image of per-cell errors).
//
// The error image holds, per cell, max(|mO − tO|, |mE − tE|) ∈ [0, 1] where
// the cell is counted by Error (truth-labelled and updated at least once,
// dsc::error_image()), and nothing elsewhere. Binarizing highlights the
// counted cells whose error is above a level: Otsu's level by default, a
// fixed level as option.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace dsc::eval {

// Number of histogram bins of otsu_level(): errors in [0, 1] are binned as
// bin = min(255, floor(value · 256)).
inline constexpr int kOtsuBins = 256;

// Otsu's level (Otsu 1979): of the 256-bin histogram of `values` over the
// cells where mask[i] != 0, the level that maximizes the between-class
// variance ω0·ω1·(μ0 − μ1)². Returned as the upper edge of the last bin of the
// lower class, (b + 1)/256, so that value > level selects the upper class.
// Ties between levels: the lowest b. With no masked cell, or every masked
// value in one bin, there is no second class: returns 1.0 (nothing is above).
// `values` and `mask` have the same size (std::invalid_argument otherwise).
[[nodiscard]] double otsu_level(std::span<const float> values, std::span<const std::uint8_t> mask);

// out[i] = 1 if mask[i] != 0 and values[i] > level, else 0. `out` is resized
// to values.size() (its storage reused).
void binarize(std::span<const float> values, std::span<const std::uint8_t> mask, double level,
              std::vector<std::uint8_t>& out);

}  // namespace dsc::eval
