// angular_resolution — total normalized by the angular resolution of the
// sensor that made each update (SensorTraits::angular_resolution_deg, in
// degrees): Σ Con / deg over the updates of a cell (paper §4.1, Table 1;
// dsc/normalized_total.hpp). Unit of the value: 1/deg (Con per degree).
#include <dsc/normalized_total.hpp>

namespace dsc::plugins {

struct AngularResolution final : NormalizedTotal<SensorTrait::kAngularResolutionDeg> {
  using NormalizedTotal::NormalizedTotal;
  static PluginSchema schema() {
    return normalized_schema("Sum of Con / angular resolution (degrees) of the updating sensor",
                             "1/deg", {.from = 0.025, .to = 0.5, .step = 0.025});
  }
};

}  // namespace dsc::plugins

DSC_EXPORT_INDICATOR(dsc::plugins::AngularResolution, "angular_resolution")
