// Belief masses over the frame Θ = {O, E} (docs/design.md §2).
#pragma once

#include <cstdint>

namespace dsc {

// A mass assignment (m∅, mO, mE, mΘ). For a Shafer (normalized) mass m∅ = 0.
// A fresh cell is vacuous: mΘ = 1. The four fields always sum to 1 (up to
// rounding); m∅ is kept explicitly and never computed as 1 − Σ.
struct Mass {
  double o = 0.0;          // mO, occupied
  double e = 0.0;          // mE, empty
  double theta = 1.0;      // mΘ, ignorance
  double empty_set = 0.0;  // m∅, conflict (Smets' TBM only)

  [[nodiscard]] double sum() const noexcept { return o + e + theta + empty_set; }
  friend bool operator==(const Mass&, const Mass&) = default;
};

// Evidence of one reading for one cell, as a sensor model produces it. It is a
// normalized mass with no ∅ part: mΘ = 1 − mO − mE. Stored in float to keep the
// per-reading evidence buffers small; combination is done in double.
struct CellEvidence {
  std::uint32_t cell = 0;  // linear cell index, see GridGeometry::index
  float o = 0.0F;
  float e = 0.0F;

  [[nodiscard]] Mass mass() const noexcept {
    const double mo = o;
    const double me = e;
    return Mass{mo, me, 1.0 - mo - me, 0.0};
  }
};

}  // namespace dsc
