// angular_resolution — Σ Con / angular resolution over the updates of a cell (paper §4.1, Table 1:
// total normalized by the sensor's angular resolution). Each update's Con is divided by
// the trait of the sensor that made it (SensorTraits::angular_resolution_deg, in degrees),
// so a cell seen by two sensors adds each update with its own divisor.
// Unit of the value: 1/deg (Con per degree).
// A cell is suspect when the sum is > 0 and reaches the threshold.
#include <dsc/accumulators.hpp>
#include <dsc/plugin.hpp>

namespace dsc::plugins {

class AngularResolution final : public Indicator {
 public:
  explicit AngularResolution(const ParamValues& /*fixed*/) {}

  static PluginSchema schema() {
    PluginSchema s;
    s.version = "1.0";
    s.description = "Sum of Con / angular resolution (degrees) of the updating sensor";
    s.params = {swept_param("threshold", 0.025, 0.5, 0.025, 0.0, 1e9, "1/deg",
                            "suspect when the cell's normalized total Con reaches this")};
    return s;
  }

  void reset(const IndicatorContext& context) override {
    divisor_ = sensor_divisors(context, SensorTrait::kAngularResolutionDeg, "angular_resolution");
    sum_.reset(context.geometry.cell_count());
  }

  void observe(std::span<const CellUpdate> updates) override {
    sum_.observe_divided(updates, divisor_);
  }

  void evaluate(ParamPoint point, IndicatorMap& out) const override {
    expect_point_size(point, 1, "angular_resolution");
    threshold_map(
        sum_.size(), sum_.conflicted(), point[0], [this](std::size_t i) { return sum_[i]; }, out);
  }

 private:
  std::vector<double> divisor_;  // per sensor: the trait divided by
  acc::ConSum sum_;
};

}  // namespace dsc::plugins

DSC_EXPORT_INDICATOR(dsc::plugins::AngularResolution, "angular_resolution")
