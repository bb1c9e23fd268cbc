// average — the mean Con per update of a cell, Σ Con / number of updates
// (paper §4.1, Table 1); 0 for a cell never updated. Suspect when the mean is
// > 0 and reaches the threshold. The number of updates is the grid's count
// (IndicatorContext::update_counts), so only the eventful updates need be
// observed.
#include <dsc/accumulators.hpp>
#include <dsc/plugin.hpp>

namespace dsc::plugins {

class Average final : public Indicator {
 public:
  explicit Average(const ParamValues& /*fixed*/) {}

  static PluginSchema schema() {
    PluginSchema s;
    s.version = "1.0";
    s.description = "Mean Con per update of a cell";
    s.params = {
        swept_param({.name = "threshold",
                     .from = 0.025,
                     .to = 0.5,
                     .step = 0.025,
                     .min = 0.0,
                     .max = 1e9,
                     .unit = "",
                     .description = "suspect when the cell's mean Con per update reaches this"})};
    return s;
  }

  void reset_state(const IndicatorContext& context) override {
    acc_.reset(context.geometry.cell_count(), context.update_counts);
  }

  void observe(std::span<const CellUpdate> updates) override { acc_.observe(updates); }

  // Exact on the eventful updates (see acc:: in dsc/accumulators.hpp).
  [[nodiscard]] Observed observed() const override { return Observed::kEventfulUpdates; }

  void evaluate_into(ParamPoint point, IndicatorMap& out) const override {
    threshold_map(
        acc_.size(), acc_.conflicted(), point[0], [this](std::size_t i) { return acc_.mean(i); },
        out);
  }

 private:
  acc::ConSumCount acc_;
};

}  // namespace dsc::plugins

DSC_EXPORT_INDICATOR(dsc::plugins::Average, "average")
