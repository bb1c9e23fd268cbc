// What a plugin library exports, and the macros that export it (docs/design.md §9).
//
// A plugin is one .cpp with one `final` class and one macro:
//
//   class Total final : public dsc::Indicator {
//    public:
//     explicit Total(const dsc::ParamValues& fixed);
//     static dsc::PluginSchema schema();     // version, description, params
//     ...
//   };
//   DSC_EXPORT_INDICATOR(Total, "total")
//
// The macro exports, with BOOST_DLL_ALIAS, three symbols: the ABI version (a
// plain int function, checked before anything else is touched), the info
// record, and a factory. One plugin per library.
#pragma once

#include <boost/dll/alias.hpp>
#include <memory>
#include <string>
#include <vector>

#include "dsc/indicator.hpp"
#include "dsc/params.hpp"
#include "dsc/sensor_model.hpp"

// Bumped whenever a type that crosses the plugin boundary changes layout or
// meaning (CellUpdate, Reading, SensorTraits, IndicatorMap, the interfaces,
// PluginInfo, ParamSpec, ParamValues). The registry refuses a mismatch.
// 3: sensor models implement rasterize_into(reading, buffer) (was
//    rasterize(reading, vector&)).
// 4: Reading carries prev_end / next_end, end points of neighbouring returns
//    of the same scan (NaN when absent; dsc/beam_neighbours.hpp).
// 5: IndicatorMap carries `nonzero`, the cell range outside which the map
//    is 0 (threshold_map keeps it; map_totals reads only inside);
//    Indicator's reset() and evaluate() are checked wrappers around the
//    plugin's reset_state() and evaluate_into(), and it carries its name.
// 6: Reading carries `direction`, (cos, sin) of the beam axis when the
//    caller computed them (NaN otherwise).
// 7: CellUpdate carries `ordinal` (56 bytes, was 48) and the kEventful flag;
//    IndicatorContext carries `update_counts`; Indicator has observed().
#define DSC_PLUGIN_ABI_VERSION 7

namespace dsc {

enum class PluginKind { kIndicator, kSensorModel };

[[nodiscard]] const char* to_string(PluginKind kind) noexcept;

// What a plugin class declares about itself through its static schema().
struct PluginSchema {
  std::string version = "1.0";
  std::string description;
  std::vector<ParamSpec> params;
  // Indicators: the conflict score is bounded (frequency-like), so the best
  // correlation is the one of largest |r| (paper §5).
  bool bounded = false;
};

// The info record a library exports.
struct PluginInfo {
  int abi_version = DSC_PLUGIN_ABI_VERSION;
  PluginKind kind = PluginKind::kIndicator;
  std::string name;
  PluginSchema schema;
};

using IndicatorFactory = std::unique_ptr<Indicator> (*)(const ParamValues& fixed);
using SensorModelFactory = std::unique_ptr<SensorModel> (*)(const ParamValues& fixed);

namespace plugin_detail {
template <class T>
PluginInfo make_info(PluginKind kind, const char* name) {
  PluginInfo info;
  info.abi_version = DSC_PLUGIN_ABI_VERSION;
  info.kind = kind;
  info.name = name;
  info.schema = T::schema();
  return info;
}
// The number of swept parameters: the values of one point of the sweep.
inline std::size_t swept_count(const PluginSchema& schema) {
  std::size_t n = 0;
  for (const ParamSpec& p : schema.params) n += p.swept ? 1U : 0U;
  return n;
}
}  // namespace plugin_detail

}  // namespace dsc

// Exported symbol names (the aliases the registry looks up).
#define DSC_SYMBOL_ABI "dsc_plugin_abi_version"
#define DSC_SYMBOL_INFO "dsc_plugin_info"
#define DSC_SYMBOL_CREATE_INDICATOR "dsc_plugin_create_indicator"
#define DSC_SYMBOL_CREATE_SENSOR "dsc_plugin_create_sensor_model"

#define DSC_DETAIL_EXPORT_COMMON(Class, NameLiteral, Kind)                \
  namespace dsc_plugin_export {                                           \
  int abi_version() { return DSC_PLUGIN_ABI_VERSION; }                    \
  const ::dsc::PluginInfo* info() {                                       \
    static const ::dsc::PluginInfo record =                               \
        ::dsc::plugin_detail::make_info<Class>(Kind, NameLiteral);        \
    return &record;                                                       \
  }                                                                       \
  }                                                                       \
  BOOST_DLL_ALIAS(dsc_plugin_export::abi_version, dsc_plugin_abi_version) \
  BOOST_DLL_ALIAS(dsc_plugin_export::info, dsc_plugin_info)

// Exports indicator class `Class` under the name `NameLiteral` (a string literal).
#define DSC_EXPORT_INDICATOR(Class, NameLiteral)                                      \
  DSC_DETAIL_EXPORT_COMMON(Class, NameLiteral, ::dsc::PluginKind::kIndicator)         \
  namespace dsc_plugin_export {                                                       \
  std::unique_ptr<::dsc::Indicator> create(const ::dsc::ParamValues& fixed) {         \
    auto made = std::make_unique<Class>(fixed);                                       \
    ::dsc::IndicatorIdentity::set(*made, NameLiteral,                                 \
                                  ::dsc::plugin_detail::swept_count(info()->schema)); \
    return made;                                                                      \
  }                                                                                   \
  }                                                                                   \
  BOOST_DLL_ALIAS(dsc_plugin_export::create, dsc_plugin_create_indicator)

// Exports sensor-model class `Class` under the name `NameLiteral`.
#define DSC_EXPORT_SENSOR_MODEL(Class, NameLiteral)                             \
  DSC_DETAIL_EXPORT_COMMON(Class, NameLiteral, ::dsc::PluginKind::kSensorModel) \
  namespace dsc_plugin_export {                                                 \
  std::unique_ptr<::dsc::SensorModel> create(const ::dsc::ParamValues& fixed) { \
    return std::make_unique<Class>(fixed);                                      \
  }                                                                             \
  }                                                                             \
  BOOST_DLL_ALIAS(dsc_plugin_export::create, dsc_plugin_create_sensor_model)
