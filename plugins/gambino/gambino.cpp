// gambino — the heuristic of Gambino, Ulivi & Vendittelli (1997) as the paper
// uses it (§4.1): "if either occupied or empty were at least 50% and Smets'
// conflict belief mass increased by at least 10% in a single reading then
// something is wrong"; the number of such updates of a cell is thresholded.
//
// Our reading (docs/indicators.md): an update counts when
//   (Shafer mO before ≥ belief_level  or  Shafer mE before ≥ belief_level)
//   and  Smets m∅ after − Smets m∅ before ≥ increase,
// i.e. the cell already held a firm belief and this reading's evidence put at
// least `increase` of new mass on ∅. "Increased by at least 10%" is
// ambiguous; `rise` chooses (docs/indicators.md):
//   absolute (default)  m∅ after − m∅ before ≥ increase (a rise of 0.1 in m∅)
//   relative            m∅ after − m∅ before ≥ increase · m∅ before, and > 0
//                       (10 % of what m∅ already held; from m∅ = 0 any rise)
// belief_level = 0.5 and increase = 0.1 are fixed (not swept) parameters. CellUpdate carries these
// masses in single precision, so the two comparisons allow a slack of 1e-6 (far above float
// rounding, ~1e-7, far below any meaningful difference): an m∅ rise of exactly
// 0.1 counts however it was rounded. Suspect when the count is > 0 and
// reaches the threshold.
#include <dsc/accumulators.hpp>
#include <dsc/plugin.hpp>

namespace dsc::plugins {

class Gambino final : public Indicator {
 public:
  enum class Rise { kAbsolute, kRelative };  // the `rise` choices, in order
  static constexpr double kFloatSlack = 1e-6;

  explicit Gambino(const ParamValues& fixed)
      : belief_cut_(fixed.get("belief_level") - kFloatSlack),
        increase_(fixed.get("increase")),
        relative_(fixed.get_choice<Rise>("rise") == Rise::kRelative) {}

  static PluginSchema schema() {
    PluginSchema s;
    s.version = "1.0";
    s.description =
        "Number of updates where Shafer mO or mE was >= belief_level before and Smets m_empty "
        "rose by >= increase";
    s.params = {
        swept_param({.name = "threshold",
                     .from = 0.5,
                     .to = 10.0,
                     .step = 0.5,
                     .min = 0.0,
                     .max = 1e9,
                     .unit = "updates",
                     .description = "suspect when the number of Gambino events reaches this"}),
        real_param({.name = "belief_level",
                    .value = 0.5,
                    .min = 0.0,
                    .max = 1.0,
                    .unit = "",
                    .description = "Shafer mO or mE before the update must be at least this"}),
        real_param({.name = "increase",
                    .value = 0.1,
                    .min = 0.0,
                    .max = 1.0,
                    .unit = "",
                    .description = "Smets m_empty must rise by at least this in the update"}),
        choice_param({.name = "rise",
                      .choices = {"absolute", "relative"},
                      .value = 0,
                      .description = "absolute: the rise is at least `increase`; relative: at "
                                     "least `increase` times m_empty before (and positive)"})};
    return s;
  }

  void reset_state(const IndicatorContext& context) override {
    events_.reset(context.geometry.cell_count());
  }

  void observe(std::span<const CellUpdate> updates) override {
    const double belief = belief_cut_;
    const double increase = increase_;
    const auto firm = [belief](const CellUpdate& u) {
      return static_cast<double>(u.o_before) >= belief || static_cast<double>(u.e_before) >= belief;
    };
    const auto rise = [](const CellUpdate& u) {
      return static_cast<double>(u.phi_after) - static_cast<double>(u.phi_before);
    };
    if (relative_) {
      events_.observe_if(updates, [&](const CellUpdate& u) {
        const double r = rise(u);
        return firm(u) && r > kFloatSlack &&
               r >= increase * static_cast<double>(u.phi_before) - kFloatSlack;
      });
    } else {
      events_.observe_if(updates, [&](const CellUpdate& u) {
        return firm(u) && rise(u) >= increase - kFloatSlack;
      });
    }
  }

  // A quiet update leaves Smets m∅ unchanged (CellUpdate::kEventful), so
  // its rise is exactly 0: never an event in relative mode (rise > 1e-6),
  // and an event in absolute mode only if 0 ≥ increase − 1e-6, i.e. for
  // increase ≤ 1e-6; then every update must be observed.
  [[nodiscard]] Observed observed() const override {
    const bool quiet_can_count = !relative_ && 0.0 >= increase_ - kFloatSlack;
    return quiet_can_count ? Observed::kAllUpdates : Observed::kEventfulUpdates;
  }

  void evaluate_into(ParamPoint point, IndicatorMap& out) const override {
    threshold_map(
        events_.size(), events_.conflicted(), point[0],
        [this](std::size_t i) { return static_cast<double>(events_[i]); }, out);
  }

 private:
  double belief_cut_;
  double increase_;
  bool relative_;
  acc::EventCount events_;
};

}  // namespace dsc::plugins

DSC_EXPORT_INDICATOR(dsc::plugins::Gambino, "gambino")
