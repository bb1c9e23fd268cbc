// Conflict attribution in fused runs (docs/attribution.md): which sensor is
// wrong, where.
//
// Beside the fused grid a run with attribution keeps one *shadow state* per
// sensor: the Shafer state of that sensor's evidence alone (Dempster's rule,
// the same dempster() as the fused grid) and two per-cell sums:
//
//   S_s(c) = Σ Con of s's evidence combined into s's shadow state
//            (self-conflict: s disagreeing with itself over time);
//   F_s(c) = Σ Con of s's updates of the *fused* grid (what the total
//            indicator would charge to s's updates).
//
// Cross-conflict X(c) = the Con of combining the sensors' current shadow
// masses (cross_conflict()). Dempster's rule is commutative and associative
// and the non-empty mass of the unnormalized combination of all evidence is
// exp(−Σ Con), so, up to rounding (and exactly only without clamped updates):
//
//   Σ_s F_s(c) = Σ_s S_s(c) + X(c)          (the fused conflict splits)
//
// The blame rule (blame_shares(), judge()) and the maps and scores of a
// sample (attribute()) are pure functions of these values.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "dsc/cell_update.hpp"
#include "dsc/grid.hpp"
#include "dsc/map_io.hpp"
#include "dsc/mass.hpp"

namespace dsc {

// The rule's parameters (config key `attribution`, docs/config.md).
struct AttributionRule {
  double threshold = 1.0;            // a cell is *conflicted* when its fused Σ Con ≥ this
  double ratio = 2.0;                // s is blamed when its share ≥ ratio × every other share
  std::size_t min_region_cells = 5;  // smaller connected regions are not judged
  int connectivity = 8;              // of the regions: 4 or 8
};

// One sensor's shadow state of one cell: 40 bytes (docs/attribution.md).
struct ShadowCell {
  double o = 0.0, e = 0.0, theta = 1.0;  // Shafer masses of this sensor's evidence alone
  double self_con = 0.0;                 // S_s: Σ Con within the shadow state
  double fused_con = 0.0;                // F_s: Σ Con of this sensor's fused updates
};

// The shadow states of a run: sensors × cells, plus per-sensor update counts.
class ShadowStates {
 public:
  ShadowStates() = default;
  ShadowStates(std::size_t sensors, std::size_t cells);

  [[nodiscard]] std::size_t sensors() const noexcept { return sensors_; }
  [[nodiscard]] std::size_t cells() const noexcept { return cells_; }

  // Combines one reading of `sensor` into its shadow state: evidence[i] goes
  // with fused[i] (the CellUpdate the fused grid made of it: same cell), whose
  // Con is added to F. Allocates nothing; no virtual call.
  void apply(std::uint16_t sensor, std::span<const CellEvidence> evidence,
             std::span<const CellUpdate> fused) noexcept;

  [[nodiscard]] const ShadowCell& at(std::size_t sensor, std::uint32_t cell) const noexcept {
    return state_[sensor * cells_ + cell];
  }
  [[nodiscard]] std::uint32_t updates(std::size_t sensor, std::uint32_t cell) const noexcept {
    return counts_[sensor * cells_ + cell];
  }
  // Bytes of state per cell (all sensors).
  [[nodiscard]] std::size_t bytes_per_cell() const noexcept {
    return sensors_ * (sizeof(ShadowCell) + sizeof(std::uint32_t));
  }

 private:
  std::size_t sensors_ = 0, cells_ = 0;
  std::vector<ShadowCell> state_;
  std::vector<std::uint32_t> counts_;
};

// X: the conflict of combining the masses (Dempster, left to right), Σ of
// each step's Con = ln(1/(1 − k)). For two masses a, b: k = a.O·b.E + a.E·b.O.
[[nodiscard]] double cross_conflict(std::span<const Mass> masses) noexcept;

// The blame shares of one cell: b_s = S_s + X·w_s, w_s = S_s / Σ_t S_t, or
// 1/n each when no sensor has self-conflict. Σ_s b_s = Σ S + X. `out` has
// one entry per sensor.
void blame_shares(std::span<const double> self, double cross, std::span<double> out) noexcept;

// The verdict over shares b (one cell's, or a region's sums): the sensor s
// with b_s > 0 and b_s ≥ ratio · b_t and b_s > b_t for every other t;
// kUndecided otherwise.
inline constexpr int kUndecided = -1;
[[nodiscard]] int judge(std::span<const double> shares, double ratio) noexcept;

// Cell labels of the blame maps.
inline constexpr std::uint8_t kBlameNone = 0;         // not conflicted (or a small region)
inline constexpr std::uint8_t kBlameUndecided = 255;  // conflicted, no sensor dominates
// else 1 + sensor index

// One connected region of conflicted cells and what the rule says of it.
struct BlameRegion {
  std::vector<std::uint32_t> cells;  // ascending
  std::vector<double> shares;        // Σ over the cells of b_s
  std::vector<double> fused;         // Σ over the cells of F_s (the "larger total Con" baseline)
  int verdict = kUndecided;          // sensor index or kUndecided
};

// What attribution says of the state at one moment.
struct AttributionResult {
  std::vector<double> self;   // per sensor: Σ_c S_s(c)
  std::vector<double> fused;  // per sensor: Σ_c F_s(c)
  double cross = 0.0;         // Σ_c X(c)
  std::vector<double> score;  // per sensor: Σ_c b_s(c) / Σ_c Σ_t b_t(c) (0 if no conflict)
  int verdict = kUndecided;   // judge(score, ratio): the sensor to blame for the whole map
  std::vector<std::uint8_t> cell_blame;     // per cell, the cell rule (kBlame*)
  std::vector<std::uint8_t> region_blame;   // per cell, its region's verdict (kBlame*)
  std::vector<float> cross_map;             // per cell X(c)
  std::vector<BlameRegion> regions;         // regions of ≥ min_region_cells cells, by first cell
  std::vector<std::uint64_t> blamed_cells;  // per sensor: cells whose region blames it
  std::uint64_t undecided_cells = 0;        // cells of undecided regions
};

// "blame_<sensor>.png"; cross_conflict.png draws X ≥ kCrossFull as full blue
// (docs/maps.md).
[[nodiscard]] std::string blame_file(const std::string& sensor);
inline constexpr double kCrossFull = 5.0;

// Applies the rule to every cell of the shadow states (geometry: their grid).
[[nodiscard]] AttributionResult attribute(const ShadowStates& shadows, const GridGeometry& geometry,
                                          const AttributionRule& rule);

// The Shafer mass of one sensor's shadow at a cell.
[[nodiscard]] inline Mass shadow_mass(const ShadowCell& c) noexcept {
  return Mass{c.o, c.e, c.theta, 0.0};
}

// Error (Eq. 2) of the map made of the sensors in `use` (indices) alone: per
// cell the Dempster combination of their shadow masses, counted where the
// truth labels the cell and at least one of them updated it. Cells listed in
// `only` (ascending) only, when given.
[[nodiscard]] double shadow_error(const ShadowStates& shadows, std::span<const std::size_t> use,
                                  const LabelMap& truth, std::span<const std::uint32_t> only = {});

// Advice (item 3 of issue 17): map with every sensor but the blamed one; with
// no verdict, with all. Returns the sensor indices to map with.
[[nodiscard]] std::vector<std::size_t> advise(int verdict, std::size_t sensors);

// Accuracy against the truth (docs/attribution.md): what the rule and the
// baselines say of one run's final state.
struct RegionOutcome {
  std::size_t cells = 0;
  std::vector<double> error;    // per sensor: own-map Error over the region (shadow_error)
  int truth = kUndecided;       // the sensor with the larger Error; kUndecided on a tie
  int rule = kUndecided;        // the region's verdict
  int larger_con = kUndecided;  // the sensor with the larger Σ F over the region
};

struct CellCounts {  // per sensor, blamed cells against cells its own map has wrong
  std::uint64_t blamed = 0, wrong = 0, both = 0;
};

struct AttributionOutcome {
  std::vector<double> error;    // per sensor: own-map Error, whole map
  int truth = kUndecided;       // the sensor whose own map has the larger Error
  int rule = kUndecided;        // AttributionResult::verdict
  int larger_con = kUndecided;  // the sensor with the larger Σ_c F_s(c)
  std::vector<RegionOutcome> regions;
  std::vector<CellCounts> cells;  // per sensor
};

// A cell counts as *wrong* in sensor s's own map when s updated it, the
// truth labels it, and cell_error of its shadow mass is > this.
inline constexpr double kWrongCellError = 0.5;

// The sensor with the strictly largest value; kUndecided on a tie for it.
[[nodiscard]] int strict_argmax(std::span<const double> values) noexcept;

[[nodiscard]] AttributionOutcome attribution_outcome(const ShadowStates& shadows,
                                                     const AttributionResult& result,
                                                     const LabelMap& truth);

}  // namespace dsc
