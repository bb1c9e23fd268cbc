// The record of one cell update (docs/design.md §2): one reading's evidence combined
// into one cell. The fusion grid emits one per update; indicators consume them.
#pragma once

#include <cstdint>

namespace dsc {

struct CellUpdate {
  std::uint32_t cell = 0;     // linear cell index (GridGeometry::index)
  std::uint32_t reading = 0;  // index of the reading within its run
  std::uint16_t sensor = 0;   // index of the sensor within the run's sensor list
  std::uint16_t flags = 0;    // kClamped, kEventful (below)
  float k = 0.0F;             // conflict mass k of this combination, in [0, 1]
  double con = 0.0;           // Con = ln(1/(1−k)) (paper Eq. 1), ≥ 0, finite
  float o_before = 0.0F;      // Shafer mO before the update
  float e_before = 0.0F;      // Shafer mE before the update
  float o_after = 0.0F;       // Shafer mO after the update
  float e_after = 0.0F;       // Shafer mE after the update
  float phi_before = 0.0F;    // Smets m∅ before the update
  float phi_after = 0.0F;     // Smets m∅ after the update
  // The cell's update count after this update (FusionGrid::update_counts()):
  // 1 for its first update, n for its n-th. Two updates of one cell are
  // consecutive (no update of the cell between them) iff their ordinals
  // differ by 1, whether or not the updates between were given to a reader.
  std::uint32_t ordinal = 0;
  std::uint32_t unused = 0;  // keeps the record free of padding (always 0)

  // 1 − k was clamped (total conflict, combine.hpp).
  static constexpr std::uint16_t kClamped = 1U;
  // The update is eventful: Con > 0, or the record's Smets m∅ changed
  // (phi_after != phi_before). Set by the fusion grid; a quiet update (not
  // eventful) has Con = +0 (so k < 2⁻⁵³: 1 − k rounds to 1) and phi_after ==
  // phi_before exactly. See Indicator::observed().
  static constexpr std::uint16_t kEventful = 2U;
};

// 56 bytes since plugin ABI 7 (ordinal added; was 48).
static_assert(sizeof(CellUpdate) == 56, "CellUpdate is meant to stay 56 bytes");

}  // namespace dsc
