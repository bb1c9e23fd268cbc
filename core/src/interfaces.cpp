// Out-of-line virtual destructors of the plugin interfaces: their vtables and
// type info live in dsconflict::core, in one place (DESIGN §9).
#include <stdexcept>
#include <string>

#include "dsc/indicator.hpp"
#include "dsc/plugin.hpp"
#include "dsc/scan.hpp"
#include "dsc/sensor_model.hpp"

namespace dsc {

SensorModel::~SensorModel() = default;

std::size_t SensorModel::rasterize(const Reading& reading, std::span<CellEvidence> out) const {
  const std::size_t need = max_cells_per_reading();
  if (out.size() < need) {
    throw std::length_error("SensorModel::rasterize: the evidence buffer has " +
                            std::to_string(out.size()) + " entries, the model needs " +
                            std::to_string(need) + " (max_cells_per_reading())");
  }
  return rasterize_into(reading, out.data());
}

void SensorModel::rasterize(const Reading& reading, std::vector<CellEvidence>& out) const {
  const std::size_t base = out.size();
  out.resize(base + max_cells_per_reading());
  const std::size_t n = rasterize_into(reading, out.data() + base);
  out.resize(base + n);
}
Indicator::~Indicator() = default;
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
