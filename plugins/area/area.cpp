// area — total's conflict map with small regions removed (paper §4.1,
// Table 1): cells with Σ Con > 0 and Σ Con ≥ threshold (total's rule) are
// grouped into connected regions, and a region is kept only if it has at
// least `size` cells ("applies the size threshold to remove smaller regions":
// a region of exactly `size` cells stays). Two swept parameters: threshold
// (on Σ Con) × size (cells). Neighbourhood: `connectivity` 8 (default: edges
// and corners, so a diagonal wall is one region) or 4 (edges only), fixed.
// value = Σ Con on kept cells, 0 elsewhere.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <dsc/accumulators.hpp>
#include <dsc/error.hpp>
#include <dsc/plugin.hpp>
#include <span>
#include <string>

namespace dsc::plugins {

class Area final : public Indicator {
 public:
  explicit Area(const ParamValues& fixed) : connectivity_(fixed.get_int("connectivity")) {
    if (connectivity_ != 4 && connectivity_ != 8) {
      throw ConfigError("connectivity must be 4 or 8, got " + std::to_string(connectivity_));
    }
  }

  static PluginSchema schema() {
    PluginSchema s;
    s.version = "1.0";
    s.description =
        "total's conflict map with connected regions of fewer than `size` cells removed";
    s.params = {
        swept_param(
            {.name = "threshold",
             .from = 0.25,
             .to = 5.0,
             .step = 0.25,
             .min = 0.0,
             .max = 1e9,
             .unit = "",
             .description =
                 "total's threshold: a cell is a candidate when its total Con reaches this"}),
        swept_param({.name = "size",
                     .from = 50,
                     .to = 250,
                     .step = 50,
                     .min = 1.0,
                     .max = 1e9,
                     .unit = "cells",
                     .description = "regions of fewer cells than this are removed",
                     .integer = true}),
        integer_param({.name = "connectivity",
                       .value = 8,
                       .min = 4,
                       .max = 8,
                       .description = "neighbourhood of the connected regions: 4 or 8"})};
    return s;
  }

  void reset_state(const IndicatorContext& context) override {
    width_ = context.geometry.width();
    height_ = context.geometry.height();
    sum_.reset(context.geometry.cell_count());
  }

  void observe(std::span<const CellUpdate> updates) override { sum_.observe(updates); }

  // Exact on the eventful updates (see acc:: in dsc/accumulators.hpp).
  [[nodiscard]] Observed observed() const override { return Observed::kEventfulUpdates; }

  void evaluate_into(ParamPoint point, IndicatorMap& out) const override {
    const double size = point[1];
    const auto min_size = size <= 0.0 ? std::size_t{0} : static_cast<std::size_t>(std::ceil(size));
    threshold_map(
        sum_.size(), sum_.conflicted(), point[0], [this](std::size_t i) { return sum_[i]; }, out);
    // The whole rows that hold out.nonzero: every cell outside them is 0, so
    // the regions found in this band are the regions of the whole raster.
    const auto w = static_cast<std::size_t>(width_);
    const std::size_t first_row = out.nonzero.begin / w;
    const std::size_t end_row =
        std::min((out.nonzero.end + w - 1) / w, static_cast<std::size_t>(height_));
    if (out.nonzero.empty() || end_row <= first_row) return;
    const std::span<std::uint8_t> band(out.suspect.data() + first_row * w,
                                       (end_row - first_row) * w);
    keep_large_regions(band, width_, static_cast<int>(end_row - first_row), connectivity_, min_size,
                       out.scratch);
    for (std::size_t i = first_row * w; i < end_row * w; ++i) {
      if (out.suspect[i] == 0) out.value[i] = 0.0F;
    }
  }

 private:
  int connectivity_;
  int width_ = 0;
  int height_ = 0;
  acc::ConSum sum_;
};

}  // namespace dsc::plugins

DSC_EXPORT_INDICATOR(dsc::plugins::Area, "area")
