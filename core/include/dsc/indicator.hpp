// Interface of indicator plugins (DESIGN §4).
//
// An indicator labels each cell *suspect* or *normal* from features of its
// conflict history. Two phases:
//  * observe(): called with each batch of CellUpdates (one reading, or a few
//    readings in time order) to update plugin-owned per-cell state sized at
//    reset(). Hot path: no allocation, no virtual call per cell.
//  * evaluate(): at a sample point, for one point of the parameter sweep,
//    writes the per-cell value after thresholding and the suspect mask. It
//    must not change the state, so any number of points can be evaluated
//    without replaying data.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "dsc/cell_update.hpp"
#include "dsc/grid.hpp"
#include "dsc/params.hpp"
#include "dsc/sensor_model.hpp"

namespace dsc {

// What an indicator knows about the run it observes: the grid, and the traits
// of each sensor (indexed by CellUpdate::sensor) for per-update normalizers.
struct IndicatorContext {
  GridGeometry geometry;
  std::vector<SensorTraits> sensors;
};

// The result of evaluating one parameter point over the grid.
//  value[i]   — the indicator's per-cell function if cell i is suspect, else 0
//  suspect[i] — 1 if cell i is suspect (the conflict map), else 0
struct IndicatorMap {
  std::vector<float> value;
  std::vector<std::uint8_t> suspect;

  void resize(std::size_t cells) {
    value.resize(cells);
    suspect.resize(cells);
  }
};

class Indicator {
 public:
  Indicator() = default;
  Indicator(const Indicator&) = delete;
  Indicator& operator=(const Indicator&) = delete;
  virtual ~Indicator();

  // Sizes and clears the per-cell state for a new run.
  virtual void reset(const IndicatorContext& context) = 0;

  // Accumulates a batch of updates, in time order.
  virtual void observe(std::span<const CellUpdate> updates) = 0;

  // Writes the thresholded values and suspect mask for one sweep point.
  // `out` is resized to the grid's cell count (reusing its storage).
  virtual void evaluate(ParamPoint point, IndicatorMap& out) const = 0;
};

}  // namespace dsc
