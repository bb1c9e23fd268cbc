// The fusion grid: per cell, a Shafer state (Dempster's rule) and a Smets
// state (unnormalized conjunctive rule), updated together (docs/design.md §2);
// the Smets state is kept as its m∅ (CellState).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "dsc/cell_update.hpp"
#include "dsc/grid.hpp"
#include "dsc/mass.hpp"

namespace dsc {

// The builds of the combination loop in one binary, chosen at run time:
// baseline x86-64 (one cell at a time) and AVX2 (two cells per instruction).
// Both do the same IEEE double operations on every value in the same order,
// without FMA, so states and records are bit-identical whichever runs
// (test_core_fusion_grid compares them). Why no AVX-512 loop, and the
// measurements behind these choices: docs/fusion-grid.md.
enum class FusionSimd : std::uint8_t { kBaseline = 0, kAvx2 = 1 };

// A cell's two DS states in 32 bytes, two cells per cache line: the Shafer
// state (Dempster's rule) and the Smets m∅. The Smets state (unnormalized
// conjunctive rule) is not stored apart: for sensor evidence (b.∅ = 0) its
// non-∅ part is always (1 − m∅) times the Shafer state, so the two are
// described by these four numbers (docs/math.md, "The Smets state from the
// Shafer state"). m∅ is a running value, m∅' = m∅ + (1 − m∅)·k, never
// computed as 1 − Σ; once Σ Con ≳ ln(2⁵³) ≈ 36.7 it is within 2⁻⁵³ of 1 and
// stays there, so smets()'s non-∅ masses are below 2⁻⁵³ while shafer() goes on.
struct alignas(32) CellState {
  double o = 0.0;         // Shafer mO
  double e = 0.0;         // Shafer mE
  double theta = 1.0;     // Shafer mΘ
  double conflict = 0.0;  // Smets m∅, in [0, 1]

  // The normalized state, m∅ = 0.
  [[nodiscard]] Mass shafer() const noexcept { return Mass{o, e, theta, 0.0}; }
  // The unnormalized state: (1 − m∅)·(O, E, Θ), m∅. Its non-∅ masses are
  // accurate to ~1e-16 absolute, not relative: normalize it through
  // shafer(), which is its normalization exactly.
  [[nodiscard]] Mass smets() const noexcept {
    const double w = 1.0 - conflict;
    return Mass{w * o, w * e, w * theta, conflict};
  }
};
static_assert(sizeof(CellState) == 32, "CellState is meant to fill half a cache line");

class FusionGrid {
 public:
  FusionGrid() = default;
  explicit FusionGrid(const GridGeometry& geometry);

  [[nodiscard]] const GridGeometry& geometry() const noexcept { return geometry_; }

  // Back to the vacuous state (mΘ = 1 everywhere, no updates).
  void reset();

  // Combines one reading's evidence into the grid, both states, and appends one
  // CellUpdate per evidence entry to `out` (in evidence order). Each cell must
  // appear at most once in `evidence` (the sensor models guarantee it) and
  // every index must be < cell_count(). Allocates nothing once `out` has the
  // capacity. Returns the number of updates appended.
  std::size_t apply(std::uint16_t sensor, std::uint32_t reading,
                    std::span<const CellEvidence> evidence, std::vector<CellUpdate>& out);

  // The same, writing the records to out[0, evidence.size()) of a buffer the
  // caller sized once (the replay: one scan's worth), so that nothing is
  // constructed or zeroed per reading. Throws std::length_error if
  // out.size() < evidence.size(). Returns evidence.size().
  std::size_t apply_into(std::uint16_t sensor, std::uint32_t reading,
                         std::span<const CellEvidence> evidence, std::span<CellUpdate> out);

  // The same combination, writing only the records of the eventful updates
  // (CellUpdate::kEventful) to out[0, n), in evidence order, and returning n:
  // the records are bit for bit those apply_into() would write, with the
  // quiet ones left out. Each update's record is written to the next free
  // slot, which advances only if the update was eventful (the AVX2 loop
  // skips the stores of a pair that is quiet on both cells, most pairs), so
  // out[n, evidence.size()) may be overwritten too: the same size
  // requirement and std::length_error as apply_into(). Con is computed for
  // the written records only. The grid's states, update counts and counters
  // are those of apply_into().
  std::size_t apply_eventful_into(std::uint16_t sensor, std::uint32_t reading,
                                  std::span<const CellEvidence> evidence,
                                  std::span<CellUpdate> out);

  // The same combination without emitting records (used by benchmarks and by
  // callers that only want the map).
  void apply(std::span<const CellEvidence> evidence) noexcept;

  [[nodiscard]] const CellState& cell(std::uint32_t index) const noexcept { return cells_[index]; }
  [[nodiscard]] std::span<const CellState> cells() const noexcept { return cells_; }
  // Number of updates each cell has received (every update, recorded or
  // not; CellUpdate::ordinal is the count after the update). The storage is
  // allocated once by the constructor: the span stays valid, and current,
  // for the grid's lifetime (reset() clears it in place).
  [[nodiscard]] std::span<const std::uint32_t> update_counts() const noexcept {
    return update_counts_;
  }
  // Number of updates whose 1 − k was clamped (total conflict), since reset.
  [[nodiscard]] std::uint64_t clamped_updates() const noexcept { return clamped_; }
  [[nodiscard]] std::uint64_t total_updates() const noexcept { return total_; }

  // The loop that combines (see FusionSimd). A grid starts with the widest one
  // the CPU runs; set_simd() selects a narrower one (tests, benchmarks) and
  // never one the CPU lacks (it takes the widest available instead).
  void set_simd(FusionSimd wanted) noexcept;
  [[nodiscard]] FusionSimd simd() const noexcept { return simd_; }

 private:
  GridGeometry geometry_;
  std::vector<CellState> cells_;
  std::vector<std::uint32_t> update_counts_;
  std::uint64_t clamped_ = 0;
  std::uint64_t total_ = 0;
  FusionSimd simd_ = FusionSimd::kBaseline;
};

}  // namespace dsc
