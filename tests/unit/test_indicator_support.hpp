// Helpers shared by the indicator tests (test_indicator_*.cpp and
// test_conformance.cpp): load plugins from the build tree through the real
// registry, build contexts and hand-made CellUpdates, evaluate points.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "dsc/cell_update.hpp"
#include "dsc/indicator.hpp"
#include "dsc/plugin.hpp"
#include "dsc/registry.hpp"

namespace dsc::test {

inline PluginRegistry& registry() {
  static const bool scanned = [] {
    PluginRegistry::instance().scan({DSC_TEST_PLUGIN_DIR});
    return true;
  }();
  (void)scanned;
  return PluginRegistry::instance();
}

inline const LoadedPlugin& plugin(const std::string& name) {
  return registry().find(PluginKind::kIndicator, name);
}

// A plugin object with its schema's default fixed params, overridden by `fixed`.
inline std::unique_ptr<Indicator> make(const std::string& name, const ParamValues& fixed = {}) {
  ParamValues values = default_fixed_params(plugin(name).info->schema);
  for (const auto& [n, v] : fixed.items()) values.set(n, v);
  return registry().create_indicator(name, values);
}

inline IndicatorContext context(int width, int height, std::vector<SensorTraits> sensors = {}) {
  IndicatorContext c;
  c.geometry = GridGeometry(width, height, 0.1, Point2{0.0, 0.0});
  c.sensors = std::move(sensors);
  if (c.sensors.empty()) c.sensors.push_back(SensorTraits{1.0, 1.0, 10.0, 8.0, 0.0});
  return c;
}

// An update of `cell` with conflict `con` (k = 1 − e^−con, Eq. 1 inverted);
// the masses are left vacuous unless set by the caller.
inline CellUpdate update(std::uint32_t cell, double con, std::uint16_t sensor = 0) {
  CellUpdate u;
  u.cell = cell;
  u.sensor = sensor;
  u.con = con;
  u.k = static_cast<float>(1.0 - std::exp(-con));
  return u;
}

inline IndicatorMap evaluate(const Indicator& ind, std::vector<double> point) {
  IndicatorMap out;
  ind.evaluate(ParamPoint{point}, out);
  return out;
}

inline std::size_t suspect_count(const IndicatorMap& m) {
  std::size_t n = 0;
  for (auto s : m.suspect) n += s != 0 ? 1U : 0U;
  return n;
}

// The i-th value of the default sweep of swept parameter `param` of `name`.
inline double sweep_value(const std::string& name, const std::string& param, std::size_t i) {
  for (const ParamSpec& p : plugin(name).info->schema.params) {
    if (p.name == param) return default_sweep(p).at(i);
  }
  ADD_FAILURE() << name << " has no parameter " << param;
  return 0.0;
}

}  // namespace dsc::test
