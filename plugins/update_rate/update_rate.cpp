// update_rate — total normalized by the mean update rate of the sensor that
// made each update (SensorTraits::update_rate_hz, scans per second): Σ Con /
// Hz over the updates of a cell (paper §4.1, Table 1;
// dsc/normalized_total.hpp). Unit of the value: s (Con per Hz).
#include <dsc/normalized_total.hpp>

namespace dsc::plugins {

struct UpdateRate final : NormalizedTotal<SensorTrait::kUpdateRateHz> {
  using NormalizedTotal::NormalizedTotal;
  static PluginSchema schema() {
    return normalized_schema("Sum of Con / mean update rate (Hz) of the updating sensor", "s",
                             {.from = 0.025, .to = 0.5, .step = 0.025});
  }
};

}  // namespace dsc::plugins

DSC_EXPORT_INDICATOR(dsc::plugins::UpdateRate, "update_rate")
