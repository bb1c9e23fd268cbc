// maximum_increase — the largest Con of a single update of a cell (paper §4.1,
// Table 1: "the maximum value of Con achieved in a single update"; each update
// increases the cell's total Con by its Con). Suspect when max Con > 0 and
// reaches the threshold.
#include <dsc/accumulators.hpp>
#include <dsc/plugin.hpp>

namespace dsc::plugins {

class MaximumIncrease final : public Indicator {
 public:
  explicit MaximumIncrease(const ParamValues& /*fixed*/) {}

  static PluginSchema schema() {
    PluginSchema s;
    s.version = "1.0";
    s.description = "Maximum Con of a single update of a cell";
    s.params = {swept_param({.name = "threshold",
                             .from = 0.1,
                             .to = 2.0,
                             .step = 0.1,
                             .min = 0.0,
                             .max = 1e9,
                             .unit = "",
                             .description = "suspect when one update's Con reaches this"})};
    return s;
  }

  void reset_state(const IndicatorContext& context) override {
    max_.reset(context.geometry.cell_count());
  }

  void observe(std::span<const CellUpdate> updates) override { max_.observe(updates); }

  // Exact on the eventful updates (see acc:: in dsc/accumulators.hpp).
  [[nodiscard]] Observed observed() const override { return Observed::kEventfulUpdates; }

  void evaluate_into(ParamPoint point, IndicatorMap& out) const override {
    threshold_map(
        max_.size(), max_.conflicted(), point[0], [this](std::size_t i) { return max_[i]; }, out);
  }

 private:
  acc::ConMax max_;
};

}  // namespace dsc::plugins

DSC_EXPORT_INDICATOR(dsc::plugins::MaximumIncrease, "maximum_increase")
