// Binarizing the error image (docs/design.md §5, paper §4.2: "standard binarization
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

// Number of histogram bins of otsu_level(). Bins are closed on the right:
// bin b holds the values in (b/256, (b + 1)/256], bin 0 also 0 itself, i.e.
//   bin = clamp(ceil(value · 256) − 1, 0, 255)
// (values below 0 count in bin 0, above 1 in bin 255).
//
// Contract fix: this header first said bin = min(255, floor(value · 256)),
// bins closed on the left. Then a value exactly on a bin edge, e.g. an error
// of exactly 0.5 (a common mass), sits in the bin above the edge, and with
// the level (b + 1)/256 on that edge `value > level` put it in the lower
// class although Otsu counted it in the upper one. With right-closed bins
// `value > (b + 1)/256` holds exactly for the values of bins above b, so
// binarize(values, mask, otsu_level(values, mask), out) highlights exactly
// Otsu's upper class.
inline constexpr int kOtsuBins = 256;

// The bin of one value (see kOtsuBins). NaN: std::invalid_argument.
[[nodiscard]] int otsu_bin(float value);

// Otsu's level (Otsu 1979): of the 256-bin histogram of `values` over the
// cells where mask[i] != 0, the level that maximizes the between-class
// variance ω0·ω1·(μ0 − μ1)². Returned as the upper edge of the last bin of the
// lower class, (b + 1)/256, so that value > level selects the upper class.
// Ties between levels: the lowest b (so b is the last non-empty bin of the
// lower class; ties are equal in the double arithmetic used:
// ω0·ω1·(μ0 − μ1)² ∝ (s0·n − s·n0)² / (n0·n1) with the bin counts n0, n1 = n − n0
// and bin-index sums s0, s; the bin index stands for the bin's value, an affine
// map that moves no maximum). With no masked cell, or every masked value in
// one bin, there is no second class: returns 1.0 (nothing is above).
// `values` and `mask` have the same size (std::invalid_argument otherwise);
// a masked NaN is std::invalid_argument.
[[nodiscard]] double otsu_level(std::span<const float> values, std::span<const std::uint8_t> mask);

// out[i] = 1 if mask[i] != 0 and values[i] > level, else 0. `out` is resized
// to values.size() (its storage reused). `values` and `mask` have the same
// size (std::invalid_argument otherwise).
void binarize(std::span<const float> values, std::span<const std::uint8_t> mask, double level,
              std::vector<std::uint8_t>& out);

}  // namespace dsc::eval
