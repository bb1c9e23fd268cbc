// sonar_cone — Murphy's (2000) Dempster-Shafer sonar model over a cone
// (docs/design.md §3; Murphy, "Introduction to AI Robotics", §11.4).
//
// One reading (one ping, range s) spreads evidence over the cells whose
// centres lie in the cone of half-angle β and radius min(R, s + tolerance)
// around the beam axis, with the masses of dsc::sonar::murphy_mass:
// Region II (r < s − tolerance) empty, Region I (|r − s| ≤ tolerance)
// occupied, nothing beyond. A reading at or beyond R, or flagged no_echo,
// gives Region II over the cone out to min(R, range) (`no_echo: free`) or nothing
// (`no_echo: ignore`). Every cell is visited once per reading.
#include <cmath>
#include <dsc/plugin.hpp>
#include <dsc/raster.hpp>
#include <numbers>

#include "murphy_model.hpp"

namespace dsc::plugins {

class SonarCone final : public SensorModel {
 public:
  enum class NoEcho { kFree, kIgnore };  // the `no_echo` choices, in order
  explicit SonarCone(const ParamValues& p)
      : no_echo_free_(p.get_choice<NoEcho>("no_echo") == NoEcho::kFree),
        range_resolution_cm_(p.get("range_resolution")),
        update_rate_hz_(p.get("update_rate")),
        angular_resolution_deg_(p.get("angular_resolution")),
        min_range_m_(p.get("min_range")) {
    model_.max_range = p.get("max_range");
    model_.half_angle = p.get("beta") * std::numbers::pi / 180.0;
    model_.tolerance = p.get("tolerance");
    model_.max_occupied = p.get("max_occupied");
  }

  static PluginSchema schema() {
    PluginSchema s;
    s.version = "1.0";
    s.description =
        "Murphy's DS sonar cone: Region II empty, Region I occupied, defaults from the book";
    s.params = {
        real_param({.name = "beta",
                    .value = 15.0,
                    .min = 0.1,
                    .max = 89.0,
                    .unit = "deg",
                    .description = "half-angle of the cone (beam width 2 beta)"}),
        real_param({.name = "tolerance",
                    .value = 0.5,
                    .min = 0.0,
                    .max = 10.0,
                    .unit = "m",
                    .description = "half-width of Region I around the reading"}),
        real_param({.name = "max_occupied",
                    .value = 0.98,
                    .min = 0.0,
                    .max = 1.0,
                    .unit = "",
                    .description = "Max_occupied: scale of mO in Region I"}),
        real_param({.name = "max_range",
                    .value = 10.0,
                    .min = 0.1,
                    .max = 100.0,
                    .unit = "m",
                    .description = "R: cone radius; a reading >= R is a no-echo reading"}),
        choice_param({.name = "no_echo",
                      .choices = {"free", "ignore"},
                      .value = 0,
                      .description =
                          "readings without echo: Region II over the whole cone, or no evidence"}),
        real_param({.name = "min_range",
                    .value = 0.0,
                    .min = 0.0,
                    .max = 10.0,
                    .unit = "m",
                    .description = "readings below this give no evidence"}),
    };
    for (ParamSpec& p :
         trait_params({.angular_resolution = 0.0,
         .angular_min = 0.0,
         .angular_note = "trait for the angular_resolution indicator; 0 = the beam width 2 beta",
         .range_resolution = 1.0,
         .update_rate = 10.0,
         .update_rate_note = "mean scans per second: firing cycles of the ring, every "
                             "transducer once (trait for the update_rate indicator)"})) {
      s.params.push_back(std::move(p));
    }
    return s;
  }

  SensorTraits traits() const override {
    SensorTraits t;
    t.angular_resolution_deg = angular_resolution_deg_ > 0.0
                                   ? angular_resolution_deg_
                                   : 2.0 * model_.half_angle * 180.0 / std::numbers::pi;
    t.range_resolution_cm = range_resolution_cm_;
    t.update_rate_hz = update_rate_hz_;
    t.max_range_m = model_.max_range;
    t.min_range_m = min_range_m_;
    return t;
  }

  void bind(const GridGeometry& g) override {
    geometry_ = g;
    bound_ = raster::cone_cell_bound(g, model_.max_range);
  }

  std::size_t max_cells_per_reading() const override { return bound_; }

  std::size_t rasterize_into(const Reading& reading, CellEvidence* out) const override {
    const double s = reading.range;
    if (!std::isfinite(s) || s < 0.0 || s < min_range_m_) return 0;
    const bool no_echo = reading.no_echo || s >= model_.max_range;
    if (no_echo && !no_echo_free_) return 0;
    raster::Sector sector;
    sector.apex = Point2{reading.pose.x, reading.pose.y};
    sector.axis = reading.pose.theta + reading.bearing;
    sector.half_angle = model_.half_angle;
    // No echo: the cone is known empty out to the range the device reported
    // (its maximum) or R, whichever is shorter — never past what it can see.
    sector.radius =
        no_echo ? std::min(model_.max_range, s) : std::min(model_.max_range, s + model_.tolerance);
    const sonar::MurphyKernel mass_of(model_);
    // Every cone cell is written; the count advances past non-vacuous ones.
    std::size_t n = 0;
    raster::for_each_cone_cell(geometry_, sector, [&](std::uint32_t cell, double r, double alpha) {
      const sonar::OccEmpty mass = mass_of(s, r, alpha, no_echo);
      out[n] = CellEvidence{cell, static_cast<float>(mass.o), static_cast<float>(mass.e)};
      n += (mass.o > 0.0 || mass.e > 0.0) ? 1U : 0U;
    });
    return n;
  }

 private:
  sonar::MurphyParams model_;
  bool no_echo_free_;
  double range_resolution_cm_;
  double update_rate_hz_;
  double angular_resolution_deg_;
  double min_range_m_;
  GridGeometry geometry_;
  std::size_t bound_ = 0;
};

}  // namespace dsc::plugins

DSC_EXPORT_SENSOR_MODEL(dsc::plugins::SonarCone, "sonar_cone")
