// total — Σ Con over every update of a cell (paper §4.1, Table 1).
// A cell is suspect when its sum reaches the threshold: Σ Con ≥ threshold.
#include <dsc/plugin.hpp>
#include <vector>

namespace dsc::plugins {

class Total final : public Indicator {
 public:
  explicit Total(const ParamValues& /*fixed*/) {}

  static PluginSchema schema() {
    PluginSchema s;
    s.version = "1.0";
    s.description = "Sum of Con = ln(1/(1-k)) over all updates of a cell";
    s.params = {swept_param("threshold", 0.25, 5.0, 0.25, 0.0, 1e9, "",
                            "suspect when the cell's total Con reaches this")};
    return s;
  }

  void reset(const IndicatorContext& context) override {
    sum_.assign(context.geometry.cell_count(), 0.0);
  }

  void observe(std::span<const CellUpdate> updates) override {
    for (const CellUpdate& u : updates) sum_[u.cell] += u.con;
  }

  void evaluate(ParamPoint point, IndicatorMap& out) const override {
    const double threshold = point[0];
    out.resize(sum_.size());
    for (std::size_t i = 0; i < sum_.size(); ++i) {
      const bool suspect = sum_[i] > 0.0 && sum_[i] >= threshold;
      out.suspect[i] = suspect ? 1 : 0;
      out.value[i] = suspect ? static_cast<float>(sum_[i]) : 0.0F;
    }
  }

 private:
  std::vector<double> sum_;
};

}  // namespace dsc::plugins

DSC_EXPORT_INDICATOR(dsc::plugins::Total, "total")
