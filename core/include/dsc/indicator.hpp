// Interface of indicator plugins (docs/design.md §4).
//
// An indicator labels each cell *suspect* or *normal* from features of its
// conflict history. Two phases:
//  * observe(): called with each batch of CellUpdates (one reading, or a few
//    readings in time order) to update plugin-owned per-cell state sized at
//    reset(). Hot path: no allocation, no virtual call per cell. An
//    indicator whose observed() is Observed::kEventfulUpdates is given only
//    the eventful updates when every indicator of the run says so (see
//    Observed); the per-cell update counts come from the context.
//  * evaluate(): at a sample point, for one point of the parameter sweep,
//    writes the per-cell value after thresholding and the suspect mask. It
//    must not change the state, so any number of points can be evaluated
//    without replaying data. It is const and keeps no mutable state, so
//    several threads may evaluate one indicator at once (each with its own
//    IndicatorMap).
//
// Conventions every indicator of this project follows (docs/indicators.md;
// tests/unit/test_conformance.cpp checks them for every built plugin):
//  * The suspect rule: a cell is suspect when its per-cell function f is
//    positive and reaches the threshold, f > 0 and f ≥ threshold (see
//    dsc::reaches() in accumulators.hpp for the exact comparison). A cell
//    that never received an update, or whose history holds no conflict, is
//    therefore never suspect, whatever the threshold.
//  * The first swept parameter is the threshold, and the set of suspect cells
//    can only shrink when any swept parameter grows (monotone sweeps).
//  * value[i] = f(i) if cell i is suspect, else 0; values are finite.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "dsc/cell_update.hpp"
#include "dsc/grid.hpp"
#include "dsc/params.hpp"
#include "dsc/sensor_model.hpp"

namespace dsc {

// What an indicator knows about the run it observes.
struct IndicatorContext {
  GridGeometry geometry;
  // Traits of each sensor of the run, indexed by CellUpdate::sensor; the
  // normalized indicators divide each update's Con by its sensor's trait.
  std::vector<SensorTraits> sensors;
  // The values each swept parameter will take in evaluate() during this run,
  // one list per swept parameter in the order the plugin's schema declares
  // them (ResolvedPlugin::sweep). Empty: the schema's default sweeps. An
  // indicator whose per-cell state depends on a swept parameter (e.g.
  // increase_frequency's magnitude) prepares for exactly these values.
  std::vector<std::vector<double>> sweep;
  // The number of updates each cell has received so far, every update
  // counted whether or not it was given to observe() (FusionGrid::
  // update_counts(); CellUpdate::ordinal is the count after each update).
  // One count per cell of `geometry` (reset() checks the size); read-only,
  // owned by the caller, valid until the next reset(), and current whenever
  // evaluate() is called: it includes every update of the batches observed
  // so far, and none of later ones. Hosts that feed records by hand keep it
  // with dsc::UpdateCounter.
  std::span<const std::uint32_t> update_counts;
};

// Which updates an indicator's observe() needs (Indicator::observed()).
//  kAllUpdates      — every update of the run, in time order (the default).
//  kEventfulUpdates — the eventful updates (CellUpdate::kEventful: Con > 0,
//                     or the record's Smets m∅ changed; a quiet update has
//                     Con = +0, k < 2⁻⁵³ and phi_after == phi_before), in
//                     time order. The indicator promises that observing
//                     any superset of them in time order (e.g. every
//                     update) gives the same state, evaluate() for
//                     evaluate(), bit for bit. What it cannot see of the
//                     quiet updates it reads from the context
//                     (update_counts) or the records (ordinal).
enum class Observed : std::uint8_t { kAllUpdates = 0, kEventfulUpdates = 1 };

// Keeps per-cell update counts and ordinals for a stream of records fed to
// indicators by hand (tests, the plugin contract check, benchmarks), as the
// fusion grid keeps them: give counts() as IndicatorContext::update_counts,
// and pass every record through number() (hand-made records: ordinal =
// ++count) or follow() (records a FusionGrid made: count = ordinal) before
// observing it or a subset of it.
class UpdateCounter {
 public:
  void reset(std::size_t cells) { counts_.assign(cells, 0U); }
  void number(std::span<CellUpdate> updates) noexcept {
    for (CellUpdate& u : updates) u.ordinal = ++counts_[u.cell];
  }
  void follow(std::span<const CellUpdate> updates) noexcept {
    for (const CellUpdate& u : updates) counts_[u.cell] = u.ordinal;
  }
  [[nodiscard]] std::span<const std::uint32_t> counts() const noexcept { return counts_; }

 private:
  std::vector<std::uint32_t> counts_;
};

// A half-open range [begin, end) of linear cell indices (GridGeometry::index:
// row-major, so a range of whole rows is a horizontal band of the grid).
struct CellRange {
  std::size_t begin = 0;
  std::size_t end = 0;

  [[nodiscard]] bool empty() const noexcept { return end <= begin; }
  [[nodiscard]] std::size_t size() const noexcept { return empty() ? 0 : end - begin; }
  friend bool operator==(const CellRange&, const CellRange&) = default;
};

// The result of evaluating one parameter point over the grid.
//  value[i]   — the indicator's per-cell function if cell i is suspect, else 0
//  suspect[i] — 1 if cell i is suspect (the conflict map), else 0
//  nonzero    — every cell outside this range has value 0 and suspect 0
//               (cells inside may be 0 too; `end` may exceed the map's size:
//               readers clamp it). Readers may skip the cells outside
//               (map_totals does); writers keep it true: it starts as the
//               whole map, resize() to a new size resets it so, threshold_map()
//               narrows it to the indicator's conflicted cells, and a plugin
//               that fills the map by itself either keeps the whole range or
//               sets a range it has cleared outside.
//  scratch    — working storage an indicator may use during evaluate (e.g.
//               area's connected components); its content is unspecified
//               afterwards. Owned by the caller so evaluate stays const and
//               allocates nothing once the map has been used.
struct IndicatorMap {
  std::vector<float> value;
  std::vector<std::uint8_t> suspect;
  std::vector<std::uint32_t> scratch;
  CellRange nonzero{0, SIZE_MAX};  // until a writer narrows it: the whole map

  void resize(std::size_t cells) {
    if (cells == value.size() && cells == suspect.size()) return;
    value.resize(cells);
    suspect.resize(cells);
    nonzero = CellRange{0, cells};
  }
};

class Indicator {
 public:
  Indicator() = default;
  Indicator(const Indicator&) = delete;
  Indicator& operator=(const Indicator&) = delete;
  virtual ~Indicator();

  // Sizes and clears the per-cell state for a new run (remembers the grid's
  // cell count, then reset_state()). Throws dsc::DataError if the context
  // cannot be used (update_counts not one count per cell; a sensor trait the
  // indicator divides by is not positive) and dsc::ConfigError for a sweep it
  // cannot prepare.
  void reset(const IndicatorContext& context);

  // Accumulates a batch of updates, in time order. Every update's cell is
  // < geometry.cell_count() and its sensor < sensors.size() (for indicators
  // that use sensor traits; others ignore the sensor). Observing a batch
  // equals observing its parts in order.
  virtual void observe(std::span<const CellUpdate> updates) = 0;

  // Which updates observe() needs (see Observed); valid after reset(), and
  // may depend on the fixed parameters and the reset's context (e.g.
  // gambino's `increase`). The host asks once per run, after reset(). The
  // default, kAllUpdates, is always correct.
  [[nodiscard]] virtual Observed observed() const { return Observed::kAllUpdates; }

  // Writes the thresholded values and suspect mask for one sweep point (one
  // value per swept parameter, schema order): checks the point's size
  // (dsc::PluginError naming the plugin otherwise), resizes `out` to the
  // grid's cell count reusing its storage, then evaluate_into().
  void evaluate(ParamPoint point, IndicatorMap& out) const;

  // The plugin's name (set when the plugin library creates the object).
  [[nodiscard]] const std::string& name() const noexcept { return name_; }

 protected:
  // What a plugin implements. reset_state: size and clear the state for
  // `context`. evaluate_into: fill `out` (already sized; point already
  // checked) for one point; const — evaluating must not change the state.
  virtual void reset_state(const IndicatorContext& context) = 0;
  virtual void evaluate_into(ParamPoint point, IndicatorMap& out) const = 0;

 private:
  friend struct IndicatorIdentity;
  std::string name_ = "indicator";
  std::size_t point_size_ = SIZE_MAX;  // values per point; SIZE_MAX: not checked
  std::size_t cells_ = 0;              // the last reset's grid
};

// Set by DSC_EXPORT_INDICATOR's factory (dsc/plugin.hpp) from the plugin's
// name and schema, so that a plugin states neither again.
struct IndicatorIdentity {
  static void set(Indicator& indicator, std::string name, std::size_t point_size) {
    indicator.name_ = std::move(name);
    indicator.point_size_ = point_size;
  }
};

}  // namespace dsc
