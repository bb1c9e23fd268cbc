// The record of one cell update (docs/design.md §2): one reading's evidence combined
// into one cell. The fusion grid emits one per update; indicators consume them.
#pragma once

#include <cstdint>

namespace dsc {

struct CellUpdate {
  std::uint32_t cell = 0;     // linear cell index (GridGeometry::index)
  std::uint32_t reading = 0;  // index of the reading within its run
  std::uint16_t sensor = 0;   // index of the sensor within the run's sensor list
  std::uint16_t flags = 0;    // kClamped if 1 − k was clamped (total conflict)
  float k = 0.0F;             // conflict mass k of this combination, in [0, 1]
  double con = 0.0;           // Con = ln(1/(1−k)) (paper Eq. 1), ≥ 0, finite
  float o_before = 0.0F;      // Shafer mO before the update
  float e_before = 0.0F;      // Shafer mE before the update
  float o_after = 0.0F;       // Shafer mO after the update
  float e_after = 0.0F;       // Shafer mE after the update
  float phi_before = 0.0F;    // Smets m∅ before the update
  float phi_after = 0.0F;     // Smets m∅ after the update

  static constexpr std::uint16_t kClamped = 1U;
};

static_assert(sizeof(CellUpdate) == 48, "CellUpdate is meant to stay 48 bytes");

}  // namespace dsc
