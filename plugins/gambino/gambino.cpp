// gambino — the heuristic of Gambino, Ulivi & Vendittelli (1997) as the paper
// uses it (§4.1): "if either occupied or empty were at least 50% and Smets'
// conflict belief mass increased by at least 10% in a single reading then
// something is wrong"; the number of such updates of a cell is thresholded.
//
// Our reading (docs/indicators.md): an update counts when
//   (Shafer mO before ≥ belief_level  or  Shafer mE before ≥ belief_level)
//   and  Smets m∅ after − Smets m∅ before ≥ increase,
// i.e. the cell already held a firm belief and this reading's evidence put at
// least `increase` of new mass on ∅. "10%" is read as an absolute rise of 0.1
// in m∅ (not a relative one). belief_level = 0.5 and increase = 0.1 are fixed
// (not swept) parameters. CellUpdate carries these masses in single
// precision, so the two comparisons allow a slack of 1e-6 (far above float
// rounding, ~1e-7, far below any meaningful difference): an m∅ rise of exactly
// 0.1 counts however it was rounded. Suspect when the count is > 0 and
// reaches the threshold.
#include <dsc/accumulators.hpp>
#include <dsc/plugin.hpp>

namespace dsc::plugins {

class Gambino final : public Indicator {
 public:
  static constexpr double kFloatSlack = 1e-6;

  explicit Gambino(const ParamValues& fixed)
      : belief_cut_(fixed.get("belief_level") - kFloatSlack),
        increase_cut_(fixed.get("increase") - kFloatSlack) {}

  static PluginSchema schema() {
    PluginSchema s;
    s.version = "1.0";
    s.description =
        "Number of updates where Shafer mO or mE was >= belief_level before and Smets m_empty "
        "rose by >= increase";
    s.params = {swept_param("threshold", 0.5, 10.0, 0.5, 0.0, 1e9, "updates",
                            "suspect when the number of Gambino events reaches this"),
                real_param("belief_level", 0.5, 0.0, 1.0, "",
                           "Shafer mO or mE before the update must be at least this"),
                real_param("increase", 0.1, 0.0, 1.0, "",
                           "Smets m_empty must rise by at least this in the update")};
    return s;
  }

  void reset(const IndicatorContext& context) override {
    events_.reset(context.geometry.cell_count());
  }

  void observe(std::span<const CellUpdate> updates) override {
    const double belief = belief_cut_;
    const double increase = increase_cut_;
    events_.observe_if(updates, [belief, increase](const CellUpdate& u) {
      const bool firm =
          static_cast<double>(u.o_before) >= belief || static_cast<double>(u.e_before) >= belief;
      const double rise = static_cast<double>(u.phi_after) - static_cast<double>(u.phi_before);
      return firm && rise >= increase;
    });
  }

  void evaluate(ParamPoint point, IndicatorMap& out) const override {
    expect_point_size(point, 1, "gambino");
    threshold_map(
        events_.size(), point[0], [this](std::size_t i) { return static_cast<double>(events_[i]); },
        out);
  }

 private:
  double belief_cut_;
  double increase_cut_;
  acc::EventCount events_;
};

}  // namespace dsc::plugins

DSC_EXPORT_INDICATOR(dsc::plugins::Gambino, "gambino")
