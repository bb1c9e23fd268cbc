// The normalized totals (paper §4.1, Table 1): Σ Con / trait over the
// updates of a cell, the trait being the angular resolution (deg), range
// resolution (cm) or mean update rate (Hz) of the sensor that made each
// update (SensorTraits, via dsc::sensor_divisors), so a cell seen by two
// sensors adds each update with its own divisor. A cell is suspect when the
// sum is > 0 and reaches the threshold. The plugins angular_resolution,
// range_resolution and update_rate are this class with their trait, a
// description and the value's unit (one .cpp each, each its own library).
#pragma once

#include <span>
#include <string>
#include <utility>
#include <vector>

#include "dsc/accumulators.hpp"
#include "dsc/plugin.hpp"

namespace dsc {

template <SensorTrait Trait>
class NormalizedTotal : public Indicator {
 public:
  explicit NormalizedTotal(const ParamValues& /*fixed*/) {}

  // One swept threshold, Table 1's sweep `from`, `from + step`, ..., `to`,
  // in `unit` (the sum's unit: Con per unit of the trait).
  struct Sweep {
    double from;
    double to;
    double step;
  };
  static PluginSchema normalized_schema(std::string description, const std::string& unit,
                                        Sweep sweep) {
    PluginSchema s;
    s.version = "1.0";
    s.description = std::move(description);
    s.params = {
        swept_param({.name = "threshold",
                     .from = sweep.from,
                     .to = sweep.to,
                     .step = sweep.step,
                     .min = 0.0,
                     .max = 1e9,
                     .unit = unit,
                     .description = "suspect when the cell's normalized total Con reaches this"})};
    return s;
  }

  void observe(std::span<const CellUpdate> updates) override {
    sum_.observe_divided(updates, divisor_);
  }

  // Exact on the eventful updates (acc::ConSum skips Con = 0).
  [[nodiscard]] Observed observed() const override { return Observed::kEventfulUpdates; }

 protected:
  void reset_state(const IndicatorContext& context) override {
    divisor_ = sensor_divisors(context, Trait, name());
    sum_.reset(context.geometry.cell_count());
  }

  void evaluate_into(ParamPoint point, IndicatorMap& out) const override {
    threshold_map(
        sum_.size(), sum_.conflicted(), point[0], [this](std::size_t i) { return sum_[i]; }, out);
  }

 private:
  std::vector<double> divisor_;  // per sensor: the trait divided by
  acc::ConSum sum_;
};

}  // namespace dsc
