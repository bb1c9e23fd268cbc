// range_resolution — total normalized by the range resolution of the
// sensor that made each update (SensorTraits::range_resolution_cm, in
// centimetres): Σ Con / cm over the updates of a cell (paper §4.1, Table 1;
// dsc/normalized_total.hpp). Unit of the value: 1/cm (Con per centimetre;
// with 1 cm resolution it equals total).
#include <dsc/normalized_total.hpp>

namespace dsc::plugins {

struct RangeResolution final : NormalizedTotal<SensorTrait::kRangeResolutionCm> {
  using NormalizedTotal::NormalizedTotal;
  static PluginSchema schema() {
    return normalized_schema("Sum of Con / range resolution (centimetres) of the updating sensor",
                             "1/cm", {.from = 0.25, .to = 5.0, .step = 0.25});
  }
};

}  // namespace dsc::plugins

DSC_EXPORT_INDICATOR(dsc::plugins::RangeResolution, "range_resolution")
