// Helpers shared by the sensor-model tests: a model loaded from its built .so
// through the registry, a reading at a pose, and evidence indexed by cell.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "dsc/registry.hpp"
#include "dsc/sensor_model.hpp"

namespace dsc::test {

// The plugin library DSC_TEST_PLUGIN_DIR/`file`, loaded through the registry.
inline const LoadedPlugin& sensor_plugin(const char* file) {
  return PluginRegistry::instance().load_file(std::filesystem::path(DSC_TEST_PLUGIN_DIR) / file);
}

// The sensor model in DSC_TEST_PLUGIN_DIR/`file` with its schema defaults,
// `overrides` replacing some of them.
inline std::unique_ptr<SensorModel> make_sensor(
    const char* file, const std::vector<std::pair<std::string, double>>& overrides = {}) {
  const LoadedPlugin& p = sensor_plugin(file);
  ParamValues v = default_fixed_params(p.info->schema);
  for (const auto& [k, x] : overrides) v.set(k, x);
  return p.create_sensor(v);
}

// A reading from a sensor at (x, y) looking along `heading` (radians).
inline Reading reading_at(double x, double y, double heading, double range, bool no_echo = false) {
  Reading r;
  r.pose = Pose2{x, y, heading};
  r.range = range;
  r.no_echo = no_echo;
  return r;
}

// Evidence by cell; fails the test if a cell appears twice (the sensor-model
// contract: each cell at most once per reading).
inline std::map<std::uint32_t, CellEvidence> by_cell(const std::vector<CellEvidence>& ev) {
  std::map<std::uint32_t, CellEvidence> m;
  for (const auto& e : ev) {
    EXPECT_TRUE(m.emplace(e.cell, e).second) << "cell " << e.cell << " got evidence twice";
  }
  return m;
}

}  // namespace dsc::test
