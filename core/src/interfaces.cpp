// Out-of-line virtual destructors of the plugin interfaces: their vtables and
// type info live in dsconflict::core, in one place (docs/design.md §9).
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "dsc/accumulators.hpp"
#include "dsc/error.hpp"
#include "dsc/indicator.hpp"
#include "dsc/plugin.hpp"
#include "dsc/scan.hpp"
#include "dsc/sensor_model.hpp"

namespace dsc {

SensorModel::~SensorModel() = default;

namespace {

// A model that returns more entries than max_cells_per_reading() has written
// past the caller's buffer: memory is already corrupt, so stop here, loudly.
void check_count(std::size_t n, std::size_t need) {
  if (n <= need) return;
  std::fprintf(stderr,
               "dsconflict: a sensor model wrote %zu evidence entries, more than its "
               "max_cells_per_reading() = %zu; aborting (a bug in the plugin)\n",
               n, need);
  std::abort();
}

}  // namespace

std::size_t SensorModel::rasterize(const Reading& reading, std::span<CellEvidence> out) const {
  const std::size_t need = max_cells_per_reading();
  if (out.size() < need) {
    throw std::length_error("SensorModel::rasterize: the evidence buffer has " +
                            std::to_string(out.size()) + " entries, the model needs " +
                            std::to_string(need) + " (max_cells_per_reading())");
  }
  const std::size_t n = rasterize_into(reading, out.data());
  check_count(n, need);
  return n;
}

void SensorModel::rasterize_append(const Reading& reading, std::vector<CellEvidence>& out) const {
  const std::size_t base = out.size();
  const std::size_t need = max_cells_per_reading();
  out.resize(base + need);
  const std::size_t n = rasterize_into(reading, out.data() + base);
  check_count(n, need);
  out.resize(base + n);
}
Indicator::~Indicator() = default;

void Indicator::reset(const IndicatorContext& context) {
  if (context.update_counts.size() != context.geometry.cell_count()) {
    throw DataError(name_ + ": IndicatorContext::update_counts has " +
                    std::to_string(context.update_counts.size()) + " counts for a grid of " +
                    std::to_string(context.geometry.cell_count()) + " cells");
  }
  cells_ = context.geometry.cell_count();
  reset_state(context);
}

void Indicator::evaluate(ParamPoint point, IndicatorMap& out) const {
  if (point_size_ != SIZE_MAX) expect_point_size(point, point_size_, name_);
  out.resize(cells_);
  evaluate_into(point, out);
}
ScanSource::~ScanSource() = default;

const char* to_string(PluginKind kind) noexcept {
  switch (kind) {
    case PluginKind::kIndicator:
      return "indicator";
    case PluginKind::kSensorModel:
      return "sensor_model";
  }
  return "unknown";
}

}  // namespace dsc
