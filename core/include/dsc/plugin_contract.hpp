// The contract every indicator plugin is held to (dsc/indicator.hpp), as one
// checker for all plugins — the built-in eleven in test_conformance and
// anyone's with `dsconflict check-plugin PATH.so` (docs/writing-an-indicator.md).
//
// The plugin is created with its schema's default fixed parameters and
// driven with cell updates made by a real FusionGrid on a 40 × 30 grid, two
// sensors (traits 15°, 1 cm, 2 Hz and 0.5°, 5 cm, 37.5 Hz), readings of 60
// distinct random cells each (fixed seeds):
//   * "quiet": 120 readings of empty evidence only (every Con = 0, m∅
//     unchanged);
//   * "conflict": 400 readings; cells with x ≥ 16 get occupied or empty
//     evidence at random (they become firm, then contradicted), the others
//     empty evidence only.
// Checks, each reported by name:
//   schema       — at least one swept parameter, the first named "threshold";
//                  every parameter described; defaults and every default
//                  sweep value inside [min, max]
//   create       — the plugin is created with its default fixed parameters
//                  and reset with the context
//   no_conflict  — after "quiet", nothing is suspect and every value is 0 at
//                  every point of the default sweep
//   values       — after "conflict", every value is finite, > 0 exactly on
//                  the suspect cells
//   reaches      — "conflict" makes some but not all cells suspect at the
//                  first sweep point (else the other checks prove little)
//   monotone     — the next value of any swept parameter gives a subset of
//                  the suspect cells
//   repeatable   — evaluating again, in reverse order, into a reused map
//                  gives the same maps
//   stateless    — evaluating mid-run does not change what follows, and
//                  observing everything in one batch gives the same maps as
//                  observing reading by reading
//   reset        — reset() clears: nothing suspect afterwards
//   eventful     — only for a plugin whose observed() is kEventfulUpdates:
//                  observing only the eventful updates of "conflict" (the
//                  update counts still following every update) gives the
//                  same maps, midway and at the end, as observing them all
// The context's update counts follow the records as the grid keeps them
// (dsc::UpdateCounter::follow), every record counted, observed or not.
// A check that throws fails with the exception's message.
#pragma once

#include <string>
#include <vector>

#include "dsc/registry.hpp"

namespace dsc {

struct ContractCheck {
  std::string name;  // one of the names above
  bool passed = false;
  std::string detail;  // what failed (empty when passed)
};

struct ContractReport {
  std::string plugin;
  std::vector<ContractCheck> checks;
  [[nodiscard]] bool passed() const noexcept;
  // One line per check: "ok   schema" / "FAIL monotone: threshold grew at …".
  [[nodiscard]] std::string text() const;
};

// Runs every check on an indicator plugin (kind kIndicator; a sensor model
// gives one failed "create" check).
[[nodiscard]] ContractReport check_indicator_contract(const LoadedPlugin& plugin);

}  // namespace dsc
