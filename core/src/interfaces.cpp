// Out-of-line virtual destructors of the plugin interfaces: their vtables and
// type info live in dsconflict::core, in one place (DESIGN §9).
#include "dsc/indicator.hpp"
#include "dsc/plugin.hpp"
#include "dsc/scan.hpp"
#include "dsc/sensor_model.hpp"

namespace dsc {

SensorModel::~SensorModel() = default;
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
