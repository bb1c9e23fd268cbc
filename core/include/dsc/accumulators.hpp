// Reusable per-cell accumulators and evaluation helpers for indicator plugins
// (docs/design.md §4), so that each plugin is a few lines.
//
// Accumulators are header-only and inline: a plugin's observe() loops over a
// batch of CellUpdates inside the accumulator, with no call out of the plugin
// and no allocation per update. Each is sized once by reset(cells). The cold
// helpers (validation, connected components) live in core/src/indicators/.
//
// Every accumulator below is exact on the eventful updates
// (Observed::kEventfulUpdates): it reads nothing from a quiet update (Con =
// +0, m∅ unchanged), so observing only the eventful updates, or any superset
// of them in time order, gives the same bits. Update counts come from the
// context (IndicatorContext::update_counts), runs are told apart by
// CellUpdate::ordinal. A plugin built on them alone may declare
// kEventfulUpdates (EventCount: if its predicate is false for every quiet
// update).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <utility>
#include <vector>

#include "dsc/cell_update.hpp"
#include "dsc/indicator.hpp"
#include "dsc/params.hpp"

namespace dsc {

// ---------------------------------------------------------------------------
// The suspect rule shared by every indicator (docs/indicators.md).
//
// A cell is suspect when its per-cell function f reaches the threshold:
//   f > 0  and  f ≥ threshold − 1e-9·|threshold|.
// "Exactly at the threshold" is suspect (≥, as the paper's "at least").
// The relative slack of 1e-9 only makes values and thresholds that are equal
// on paper but written in decimal compare equal (0.05 + 18·0.05 ≠ 0.95 in
// binary; 19/20 must reach a 0.95 threshold); it is far below any difference
// a sweep step makes. f > 0 means that a cell without conflict is never
// suspect, even at a threshold of 0.
inline constexpr double kThresholdRelativeSlack = 1e-9;

// The smallest value that reaches `threshold` under the rule above.
[[nodiscard]] inline double threshold_cut(double threshold) noexcept {
  return threshold - kThresholdRelativeSlack * std::abs(threshold);
}

[[nodiscard]] inline bool reaches(double value, double threshold) noexcept {
  return value > 0.0 && value >= threshold_cut(threshold);
}

// Fills `out` for a per-cell-threshold indicator: for each cell i < cells,
// v = f(i); suspect[i] = reaches(v, threshold); value[i] = suspect ? v : 0.
// Branch-free, so that the loop vectorizes when f does.
//
// With `live` (the accumulator's conflicted(): the cells where f may be
// > 0; f(i) must be ≤ 0 outside it), f is evaluated inside `live` only, the
// cells of out.nonzero outside `live` are cleared, and out.nonzero becomes
// `live` — the same map as the whole-grid loop, at the cost of the cells that
// ever had conflict.
template <class F>
void threshold_map(std::size_t cells, CellRange live, double threshold, F&& f, IndicatorMap& out) {
  out.resize(cells);
  live.end = std::min(live.end, cells);
  if (live.empty()) live = CellRange{0, 0};
  const CellRange old{out.nonzero.begin, std::min(out.nonzero.end, cells)};
  std::uint8_t* suspect = out.suspect.data();
  float* value = out.value.data();
  const auto clear = [&](std::size_t b, std::size_t e) {
    if (e <= b) return;
    std::fill(suspect + b, suspect + e, std::uint8_t{0});
    std::fill(value + b, value + e, 0.0F);
  };
  if (live.empty()) {
    clear(old.begin, old.end);
  } else {
    clear(old.begin, std::min(old.end, live.begin));
    clear(std::max(old.begin, live.end), old.end);
  }
  const double cut = threshold_cut(threshold);
  for (std::size_t i = live.begin; i < live.end; ++i) {
    const double v = f(i);
    const bool s = (v > 0.0) & (v >= cut);
    suspect[i] = static_cast<std::uint8_t>(s);
    value[i] = s ? static_cast<float>(v) : 0.0F;
  }
  out.nonzero = live;
}

template <class F>
void threshold_map(std::size_t cells, double threshold, F&& f, IndicatorMap& out) {
  threshold_map(cells, CellRange{0, cells}, threshold, std::forward<F>(f), out);
}

// Throws dsc::PluginError naming `plugin` unless the point has `n` values.
void expect_point_size(ParamPoint point, std::size_t n, std::string_view plugin);

// ---------------------------------------------------------------------------
// Sensor traits as per-update divisors (the normalized indicators).

enum class SensorTrait { kAngularResolutionDeg, kRangeResolutionCm, kUpdateRateHz };

[[nodiscard]] std::string_view to_string(SensorTrait trait) noexcept;

// One divisor per sensor of the context: the trait's value. Throws
// dsc::DataError naming `plugin`, the sensor index and the trait if a value
// is not finite and positive (a division by it would be meaningless).
[[nodiscard]] std::vector<double> sensor_divisors(const IndicatorContext& context,
                                                  SensorTrait trait, std::string_view plugin);

// Thrown (dsc::DataError) by the accumulators when an update names a sensor
// the context does not have.
[[noreturn]] void throw_unknown_sensor(std::uint16_t sensor, std::size_t sensors);

// ---------------------------------------------------------------------------
// Sweeps prepared at reset.

// The values swept parameter number `index` (schema order, `count` swept
// parameters in all) takes in this run: context.sweep[index], or the default
// sweep of `spec` when the context gives none. Throws dsc::ConfigError if the
// context's sweep has the wrong number of lists or an empty list.
[[nodiscard]] std::vector<double> prepared_sweep(const IndicatorContext& context, std::size_t index,
                                                 std::size_t count, const ParamSpec& spec);
// The same for the swept parameter called `name` among a schema's `params`
// (its index and the count of swept parameters follow from the schema);
// dsc::PluginError if no swept parameter has that name.
[[nodiscard]] std::vector<double> prepared_sweep(const IndicatorContext& context,
                                                 std::span<const ParamSpec> params,
                                                 std::string_view name);

// Index of `value` in `levels` (equal within 1e-9 relative), or throws
// dsc::PluginError naming `plugin` and `param` and listing the levels.
[[nodiscard]] std::size_t find_level(std::span<const double> levels, double value,
                                     std::string_view plugin, std::string_view param);

namespace acc {

// The smallest range of cells that holds every cell added since reset(): an
// accumulator adds the cells whose per-cell function can be > 0 (those with
// an update of Con > 0), and its conflicted() range tells threshold_map
// where to look. Two compares per added cell.
class LiveRange {
 public:
  void reset() noexcept {
    lo_ = UINT32_MAX;
    hi_ = 0;
  }
  void add(std::uint32_t cell) noexcept {
    lo_ = std::min(lo_, cell);
    hi_ = std::max(hi_, cell + 1);
  }
  [[nodiscard]] CellRange range() const noexcept {
    return lo_ < hi_ ? CellRange{lo_, hi_} : CellRange{0, 0};
  }

 private:
  std::uint32_t lo_ = UINT32_MAX;
  std::uint32_t hi_ = 0;  // one past the last added cell
};

// Σ x per cell with x = Con, or x = Con / divisor[sensor of the update].
class ConSum {
 public:
  void reset(std::size_t cells) {
    sum_.assign(cells, 0.0);
    live_.reset();
  }

  // Quiet updates (Con = 0, most of a run's) are skipped: sums start at +0
  // and Con ≥ 0, so adding 0 never changes a sum's bits, and skipping them
  // keeps the scattered read-modify-write for the updates that matter.
  void observe(std::span<const CellUpdate> updates) noexcept {
    double* sum = sum_.data();
    for (const CellUpdate& u : updates) {
      if (u.con != 0.0) {
        sum[u.cell] += u.con;
        live_.add(u.cell);
      }
    }
  }

  // Σ Con / divisor[u.sensor] (one divisor per sensor, see sensor_divisors).
  void observe_divided(std::span<const CellUpdate> updates, std::span<const double> divisor) {
    double* sum = sum_.data();
    for (const CellUpdate& u : updates) {
      if (u.sensor >= divisor.size()) throw_unknown_sensor(u.sensor, divisor.size());
      if (u.con != 0.0) {  // 0 / d = +0: as above
        sum[u.cell] += u.con / divisor[u.sensor];
        live_.add(u.cell);
      }
    }
  }

  [[nodiscard]] double operator[](std::size_t i) const noexcept { return sum_[i]; }
  [[nodiscard]] std::span<const double> values() const noexcept { return sum_; }
  [[nodiscard]] std::size_t size() const noexcept { return sum_.size(); }
  // The cells with a sum > 0 lie in this range.
  [[nodiscard]] CellRange conflicted() const noexcept { return live_.range(); }

 private:
  std::vector<double> sum_;
  LiveRange live_;
};

// max Con of a single update per cell (0 for a cell never updated).
class ConMax {
 public:
  void reset(std::size_t cells) {
    max_.assign(cells, 0.0);
    live_.reset();
  }

  void observe(std::span<const CellUpdate> updates) noexcept {
    double* m = max_.data();
    // max(m, 0) = m for m ≥ 0: quiet updates are skipped (see ConSum).
    for (const CellUpdate& u : updates) {
      if (u.con != 0.0) {
        m[u.cell] = std::max(m[u.cell], u.con);
        live_.add(u.cell);
      }
    }
  }

  [[nodiscard]] double operator[](std::size_t i) const noexcept { return max_[i]; }
  [[nodiscard]] std::size_t size() const noexcept { return max_.size(); }
  // The cells with a maximum > 0 lie in this range.
  [[nodiscard]] CellRange conflicted() const noexcept { return live_.range(); }

 private:
  std::vector<double> max_;
  LiveRange live_;
};

// Per cell: the number of updates (from the context's update counts), and
// the number with Con > 0 (conflicting).
class UpdateCounts {
 public:
  struct Cell {
    std::uint32_t updates = 0;
    std::uint32_t conflicting = 0;
  };

  // `update_counts`: IndicatorContext::update_counts, one count per cell,
  // read at every operator[] (it must stay valid until the next reset).
  void reset(std::size_t cells, std::span<const std::uint32_t> update_counts) {
    conflicting_.assign(cells, 0U);
    updates_ = update_counts;
    live_.reset();
  }

  // Updates with Con = 0 change nothing.
  void observe(std::span<const CellUpdate> updates) noexcept {
    std::uint32_t* conflicting = conflicting_.data();
    for (const CellUpdate& u : updates) {
      if (u.con > 0.0) {
        ++conflicting[u.cell];
        live_.add(u.cell);
      }
    }
  }

  [[nodiscard]] Cell operator[](std::size_t i) const noexcept {
    return Cell{updates_[i], conflicting_[i]};
  }
  [[nodiscard]] std::size_t size() const noexcept { return conflicting_.size(); }
  // The cells with conflicting > 0 lie in this range.
  [[nodiscard]] CellRange conflicted() const noexcept { return live_.range(); }

 private:
  std::vector<std::uint32_t> conflicting_;
  std::span<const std::uint32_t> updates_;  // the context's update counts
  LiveRange live_;
};

// Per cell: Σ Con and the number of updates (from the context's update
// counts), for means.
class ConSumCount {
 public:
  struct Cell {
    double sum = 0.0;
    std::uint32_t updates = 0;
  };

  // `update_counts` as UpdateCounts::reset.
  void reset(std::size_t cells, std::span<const std::uint32_t> update_counts) {
    sum_.assign(cells, 0.0);
    updates_ = update_counts;
    live_.reset();
  }

  // Quiet updates are skipped as in ConSum (adding +0 to a sum ≥ +0).
  void observe(std::span<const CellUpdate> updates) noexcept {
    double* sum = sum_.data();
    for (const CellUpdate& u : updates) {
      if (u.con != 0.0) {
        sum[u.cell] += u.con;
        live_.add(u.cell);
      }
    }
  }

  // Σ Con / updates, 0 for a cell never updated.
  [[nodiscard]] double mean(std::size_t i) const noexcept {
    const std::uint32_t n = updates_[i];
    return n == 0 ? 0.0 : sum_[i] / static_cast<double>(n);
  }
  [[nodiscard]] Cell operator[](std::size_t i) const noexcept { return Cell{sum_[i], updates_[i]}; }
  [[nodiscard]] std::size_t size() const noexcept { return sum_.size(); }
  // The cells with a sum > 0 lie in this range.
  [[nodiscard]] CellRange conflicted() const noexcept { return live_.range(); }

 private:
  std::vector<double> sum_;
  std::span<const std::uint32_t> updates_;  // the context's update counts
  LiveRange live_;
};

// Per cell and per level m_j (fixed at reset): the number of updates with
// Con ≥ m_j (exact comparison: levels are magnitudes of Con itself), and the
// number of updates (from the context's update counts). Storage: cells ×
// levels counters. A level m_j ≤ 0 is reached by every update (Con ≥ 0), so
// its count is the update count; the levels > 0 are counted from the updates
// with Con ≥ the smallest of them (never a quiet one).
class AtLeastCounts {
 public:
  // `update_counts` as UpdateCounts::reset.
  void reset(std::size_t cells, std::span<const double> levels,
             std::span<const std::uint32_t> update_counts) {
    levels_.assign(levels.begin(), levels.end());
    stride_ = levels_.size();
    counts_.assign(cells * stride_, 0U);
    cells_ = cells;
    updates_ = update_counts;
    min_positive_ = HUGE_VAL;
    every_update_ = false;
    for (const double m : levels_) {
      if (m > 0.0) min_positive_ = std::min(min_positive_, m);
      every_update_ |= !(m > 0.0);
    }
    live_.reset();
  }

  void observe(std::span<const CellUpdate> updates) noexcept {
    std::uint32_t* counts = counts_.data();
    const double* lv = levels_.data();
    const std::size_t n = levels_.size();
    for (const CellUpdate& u : updates) {
      if (!(u.con >= min_positive_)) continue;  // reaches no level > 0
      std::uint32_t* c = counts + static_cast<std::size_t>(u.cell) * stride_;
      for (std::size_t j = 0; j < n; ++j) c[j] += u.con >= lv[j] ? 1U : 0U;
      live_.add(u.cell);
    }
  }

  [[nodiscard]] std::uint32_t updates(std::size_t cell) const noexcept { return updates_[cell]; }
  [[nodiscard]] std::uint32_t at_least(std::size_t cell, std::size_t level) const noexcept {
    return levels_[level] > 0.0 ? counts_[cell * stride_ + level] : updates_[cell];
  }
  [[nodiscard]] std::span<const double> levels() const noexcept { return levels_; }
  [[nodiscard]] std::size_t size() const noexcept { return cells_; }
  // The cells with at_least(cell, j) > 0 for some level j lie in this range
  // (every cell when a level is ≤ 0: every updated cell reaches it).
  [[nodiscard]] CellRange conflicted() const noexcept {
    return every_update_ ? CellRange{0, cells_} : live_.range();
  }

 private:
  std::vector<double> levels_;
  std::size_t stride_ = 0;
  std::size_t cells_ = 0;
  std::vector<std::uint32_t> counts_;
  std::span<const std::uint32_t> updates_;  // the context's update counts
  double min_positive_ = HUGE_VAL;          // the smallest level > 0
  bool every_update_ = false;               // some level is ≤ 0
  LiveRange live_;
};

// Per cell: the most recent run of consecutive conflicting (Con > 0) updates.
// A conflicting update extends the cell's run if the cell's previous update
// was conflicting too, else it opens a new run (discarding the previous
// one). A quiet update (Con = 0) thus ends the run but keeps its statistics:
// they describe "the last contiguous set of conflicting updates" until the
// next run opens. "Previous update conflicting" is read from the ordinals
// (CellUpdate::ordinal), so updates with Con = 0 need not be observed: the
// run goes on iff the update's ordinal is the ordinal of the cell's last
// conflicting update + 1.
class LastRun {
 public:
  struct Cell {
    double sum = 0.0;          // Σ Con over the run
    std::uint32_t length = 0;  // updates in the run (0: no run yet)
    std::uint32_t last = 0;    // ordinal of the cell's last conflicting update (0: none)
  };

  void reset(std::size_t cells) {
    cells_.assign(cells, Cell{});
    live_.reset();
  }

  // A cell without a run has sum = 0, length = 0, so extending it equals
  // opening a run.
  void observe(std::span<const CellUpdate> updates) noexcept {
    Cell* cells = cells_.data();
    for (const CellUpdate& u : updates) {
      if (!(u.con > 0.0)) continue;
      Cell& c = cells[u.cell];
      live_.add(u.cell);
      if (u.ordinal != c.last + 1U) {
        c.sum = 0.0;
        c.length = 0;
      }
      c.sum += u.con;
      ++c.length;
      c.last = u.ordinal;
    }
  }

  // Mean Con over the run, 0 if the cell never had a conflicting update.
  [[nodiscard]] double mean(std::size_t i) const noexcept {
    const Cell& c = cells_[i];
    return c.length == 0 ? 0.0 : c.sum / static_cast<double>(c.length);
  }
  [[nodiscard]] const Cell& operator[](std::size_t i) const noexcept { return cells_[i]; }
  [[nodiscard]] std::size_t size() const noexcept { return cells_.size(); }
  // The cells with a run (length > 0) lie in this range.
  [[nodiscard]] CellRange conflicted() const noexcept { return live_.range(); }

 private:
  std::vector<Cell> cells_;
  LiveRange live_;
};

// Per cell: the number of updates for which `pred(update)` holds. The
// predicate is a plugin's inline lambda (no virtual call per update).
class EventCount {
 public:
  void reset(std::size_t cells) {
    count_.assign(cells, 0U);
    live_.reset();
  }

  template <class Pred>
  void observe_if(std::span<const CellUpdate> updates, Pred&& pred) {
    std::uint32_t* count = count_.data();
    // The predicate reads the record only, so the cell's counter is touched
    // only for an event.
    for (const CellUpdate& u : updates) {
      if (pred(u)) {
        ++count[u.cell];
        live_.add(u.cell);
      }
    }
  }

  [[nodiscard]] std::uint32_t operator[](std::size_t i) const noexcept { return count_[i]; }
  [[nodiscard]] std::size_t size() const noexcept { return count_.size(); }
  // The cells with a count > 0 lie in this range.
  [[nodiscard]] CellRange conflicted() const noexcept { return live_.range(); }

 private:
  std::vector<std::uint32_t> count_;
  LiveRange live_;
};

}  // namespace acc

// ---------------------------------------------------------------------------
// Connected components (the area indicator).

// Keeps, in `mask` (a width × height raster, row-major as GridGeometry::index,
// nonzero = set), only the connected regions of at least `min_size` set
// cells; cells of smaller regions are cleared to 0, kept ones set to 1.
// `connectivity` is 4 (edge neighbours) or 8 (edges and corners); anything
// else throws dsc::PluginError. `scratch` is working storage (resized to at
// most width·height, reused between calls). Returns the number of kept cells.
// Linear in the raster size.
std::size_t keep_large_regions(std::span<std::uint8_t> mask, int width, int height,
                               int connectivity, std::size_t min_size,
                               std::vector<std::uint32_t>& scratch);

}  // namespace dsc
