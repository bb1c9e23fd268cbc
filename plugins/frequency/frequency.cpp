// frequency — the fraction of a cell's updates that generated conflict,
// #(updates with Con > 0) / #updates (paper §4.1, Table 1); 0 for a cell
// never updated. Bounded in [0, 1] (paper §5: its best correlation is the one
// of largest |r|). Suspect when the fraction is > 0 and reaches the threshold.
// #updates is the grid's count (IndicatorContext::update_counts), so only the
// eventful updates need be observed.
#include <dsc/accumulators.hpp>
#include <dsc/plugin.hpp>

namespace dsc::plugins {

class Frequency final : public Indicator {
 public:
  explicit Frequency(const ParamValues& /*fixed*/) {}

  static PluginSchema schema() {
    PluginSchema s;
    s.version = "1.0";
    s.description = "Fraction of a cell's updates with Con > 0";
    s.params = {swept_param(
        {.name = "threshold",
         .from = 0.05,
         .to = 0.95,
         .step = 0.05,
         .min = 0.0,
         .max = 1.0,
         .unit = "",
         .description = "suspect when the fraction of conflicting updates reaches this"})};
    s.bounded = true;
    return s;
  }

  void reset_state(const IndicatorContext& context) override {
    counts_.reset(context.geometry.cell_count(), context.update_counts);
  }

  void observe(std::span<const CellUpdate> updates) override { counts_.observe(updates); }

  // Exact on the eventful updates (see acc:: in dsc/accumulators.hpp).
  [[nodiscard]] Observed observed() const override { return Observed::kEventfulUpdates; }

  void evaluate_into(ParamPoint point, IndicatorMap& out) const override {
    threshold_map(
        counts_.size(), counts_.conflicted(), point[0],
        [this](std::size_t i) {
          const acc::UpdateCounts::Cell c = counts_[i];
          return c.updates == 0
                     ? 0.0
                     : static_cast<double>(c.conflicting) / static_cast<double>(c.updates);
        },
        out);
  }

 private:
  acc::UpdateCounts counts_;
};

}  // namespace dsc::plugins

DSC_EXPORT_INDICATOR(dsc::plugins::Frequency, "frequency")
