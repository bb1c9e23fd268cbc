// total — Σ Con over every update of a cell (paper §4.1, Table 1), with
// Con = ln(1/(1−k)) of each update (paper Eq. 1). A cell is suspect when
// Σ Con > 0 and Σ Con ≥ threshold (dsc::reaches).
#include <dsc/accumulators.hpp>
#include <dsc/plugin.hpp>

namespace dsc::plugins {

class Total final : public Indicator {
 public:
  explicit Total(const ParamValues& /*fixed*/) {}

  static PluginSchema schema() {
    PluginSchema s;
    s.version = "1.1";
    s.description = "Sum of Con = ln(1/(1-k)) over all updates of a cell";
    s.params = {swept_param({.name = "threshold",
                             .from = 0.25,
                             .to = 5.0,
                             .step = 0.25,
                             .min = 0.0,
                             .max = 1e9,
                             .unit = "",
                             .description = "suspect when the cell's total Con reaches this"})};
    return s;
  }

  void reset_state(const IndicatorContext& context) override {
    sum_.reset(context.geometry.cell_count());
  }

  void observe(std::span<const CellUpdate> updates) override { sum_.observe(updates); }

  // Exact on the eventful updates (see acc:: in dsc/accumulators.hpp).
  [[nodiscard]] Observed observed() const override { return Observed::kEventfulUpdates; }

  void evaluate_into(ParamPoint point, IndicatorMap& out) const override {
    threshold_map(
        sum_.size(), sum_.conflicted(), point[0], [this](std::size_t i) { return sum_[i]; }, out);
  }

 private:
  acc::ConSum sum_;
};

}  // namespace dsc::plugins

DSC_EXPORT_INDICATOR(dsc::plugins::Total, "total")
