// increase_frequency — the fraction of a cell's updates whose Con reached
// `magnitude`, #(updates with Con ≥ magnitude) / #updates (paper §4.1,
// Table 1); 0 for a cell never updated. Two swept parameters: threshold
// (on the fraction) × magnitude (on each update's Con). Bounded in [0, 1].
//
// Evaluating must not replay data, so the per-cell counts are kept for each
// magnitude of the run's sweep, given at reset (IndicatorContext::sweep, or
// the default sweep 0.5, 1.0, 1.5, 2.0): cells × (magnitudes + 1) counters.
// Con ≥ magnitude is compared exactly; a magnitude ≤ 0 is reached by every
// update. #updates is the grid's count (IndicatorContext::update_counts), so
// only the eventful updates need be observed. Suspect when the fraction is > 0
// and reaches the threshold.
#include <dsc/accumulators.hpp>
#include <dsc/plugin.hpp>

namespace dsc::plugins {

class IncreaseFrequency final : public Indicator {
 public:
  explicit IncreaseFrequency(const ParamValues& /*fixed*/) {}

  static PluginSchema schema() {
    PluginSchema s;
    s.version = "1.0";
    s.description = "Fraction of a cell's updates with Con >= magnitude";
    s.params = {
        swept_param(
            {.name = "threshold",
             .from = 0.05,
             .to = 0.95,
             .step = 0.05,
             .min = 0.0,
             .max = 1.0,
             .unit = "",
             .description =
                 "suspect when the fraction of updates with Con >= magnitude reaches this"}),
        swept_param({.name = "magnitude",
                     .from = 0.5,
                     .to = 2.0,
                     .step = 0.5,
                     .min = 0.0,
                     .max = 1e9,
                     .unit = "",
                     .description = "an update counts when its Con reaches this"})};
    s.bounded = true;
    return s;
  }

  void reset_state(const IndicatorContext& context) override {
    const std::vector<double> magnitudes = prepared_sweep(context, schema().params, "magnitude");
    counts_.reset(context.geometry.cell_count(), magnitudes, context.update_counts);
  }

  void observe(std::span<const CellUpdate> updates) override { counts_.observe(updates); }

  // Exact on the eventful updates (see acc:: in dsc/accumulators.hpp).
  [[nodiscard]] Observed observed() const override { return Observed::kEventfulUpdates; }

  void evaluate_into(ParamPoint point, IndicatorMap& out) const override {
    const std::size_t level = find_level(counts_.levels(), point[1], name(), "magnitude");
    threshold_map(
        counts_.size(), counts_.conflicted(), point[0],
        [this, level](std::size_t i) {
          const std::uint32_t n = counts_.updates(i);
          return n == 0 ? 0.0
                        : static_cast<double>(counts_.at_least(i, level)) / static_cast<double>(n);
        },
        out);
  }

 private:
  acc::AtLeastCounts counts_;
};

}  // namespace dsc::plugins

DSC_EXPORT_INDICATOR(dsc::plugins::IncreaseFrequency, "increase_frequency")
