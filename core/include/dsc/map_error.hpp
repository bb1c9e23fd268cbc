// Map quality against a truth map (paper Eq. 2–4, docs/design.md §5).
#pragma once

#include <span>
#include <vector>

#include "dsc/fusion_grid.hpp"
#include "dsc/map_io.hpp"

namespace dsc {

// Per-cell error max(|mO − truthO|, |mE − truthE|) (Eq. 3–4) of a cell whose
// truth label is occupied (truthO = 1, truthE = 0) or free (0, 1); the masses
// are the Shafer state.
[[nodiscard]] inline double cell_error(const Mass& m, CellLabel truth) noexcept {
  const double to = truth == CellLabel::occupied ? 1.0 : 0.0;
  const double te = truth == CellLabel::free ? 1.0 : 0.0;
  const double eo = m.o > to ? m.o - to : to - m.o;
  const double ee = m.e > te ? m.e - te : te - m.e;
  return eo > ee ? eo : ee;
}

// Error (Eq. 2) = Σ cell_error over the cells that the truth labels occupied
// or free AND that were updated at least once (paper footnote 1). The truth
// map must have the grid's geometry (use resample()). Summed in cell order.
[[nodiscard]] double map_error(const FusionGrid& grid, const LabelMap& truth);

// The error image: cell_error where counted by map_error, else 0; and a mask
// of the cells counted. Both resized to the cell count.
void error_image(const FusionGrid& grid, const LabelMap& truth, std::vector<float>& error,
                 std::vector<std::uint8_t>& counted);

}  // namespace dsc
