// average_sequence — the mean Con over the last contiguous run of conflicting
// updates of a cell (paper §4.1, Table 1: "the average Con generated per
// update ... restricted to the last contiguous set of conflicting updates").
//
// A run is a maximal sequence of consecutive updates of the cell with Con > 0;
// an update with Con = 0 (quiet) ends it. The value is the mean Con of the
// most recent run, whether it is still open or was ended by quiet updates:
// quiet updates after a run do not erase it, the next conflicting update
// starts a new run that replaces it. 0 if the cell never had conflict. Runs
// are told apart by CellUpdate::ordinal (acc::LastRun), so the quiet updates
// need not be observed.
// Suspect when the mean is > 0 and reaches the threshold.
#include <dsc/accumulators.hpp>
#include <dsc/plugin.hpp>

namespace dsc::plugins {

class AverageSequence final : public Indicator {
 public:
  explicit AverageSequence(const ParamValues& /*fixed*/) {}

  static PluginSchema schema() {
    PluginSchema s;
    s.version = "1.0";
    s.description = "Mean Con over the last run of consecutive conflicting updates of a cell";
    s.params = {swept_param(
        {.name = "threshold",
         .from = 0.05,
         .to = 1.0,
         .step = 0.05,
         .min = 0.0,
         .max = 1e9,
         .unit = "",
         .description =
             "suspect when the mean Con of the cell's last conflicting run reaches this"})};
    return s;
  }

  void reset_state(const IndicatorContext& context) override {
    run_.reset(context.geometry.cell_count());
  }

  void observe(std::span<const CellUpdate> updates) override { run_.observe(updates); }

  // Exact on the eventful updates (see acc:: in dsc/accumulators.hpp).
  [[nodiscard]] Observed observed() const override { return Observed::kEventfulUpdates; }

  void evaluate_into(ParamPoint point, IndicatorMap& out) const override {
    threshold_map(
        run_.size(), run_.conflicted(), point[0], [this](std::size_t i) { return run_.mean(i); },
        out);
  }

 private:
  acc::LastRun run_;
};

}  // namespace dsc::plugins

DSC_EXPORT_INDICATOR(dsc::plugins::AverageSequence, "average_sequence")
