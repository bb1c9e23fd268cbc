// Helpers shared by the indicator tests (test_indicator_*.cpp and
// test_conformance.cpp): load plugins from the build tree through the real
// registry, build contexts and hand-made CellUpdates, evaluate points.
//
// The record stream of a test: context() starts it for its grid (every update
// count 0) and gives the context its update counts; update() numbers each
// update as the fusion grid does (ordinal = ++count of its cell). So a test
// makes its updates in time order after the context() they belong to; every
// update made counts, whether or not it is observed (the eventful-only tests
// observe a subset). One stream per test process (tests run one at a time).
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

// The stream's update counts. Their storage is reserved once for the largest
// grid a test may use, so that a new context() never moves it (an indicator
// reset with an older context keeps valid counts).
inline std::vector<std::uint32_t>& stream_counts() {
  static constexpr std::size_t kMaxCells = std::size_t{1} << 16;
  static std::vector<std::uint32_t> counts = [] {
    std::vector<std::uint32_t> c;
    c.reserve(kMaxCells);
    return c;
  }();
  return counts;
}

inline IndicatorContext context(int width, int height, std::vector<SensorTraits> sensors = {}) {
  IndicatorContext c;
  c.geometry = GridGeometry(width, height, 0.1, Point2{0.0, 0.0});
  c.sensors = std::move(sensors);
  if (c.sensors.empty()) c.sensors.push_back(SensorTraits{1.0, 1.0, 10.0, 8.0, 0.0});
  std::vector<std::uint32_t>& counts = stream_counts();
  if (c.geometry.cell_count() > counts.capacity()) {
    ADD_FAILURE() << "test grids have at most " << counts.capacity() << " cells";
  }
  counts.assign(c.geometry.cell_count(), 0U);
  c.update_counts = counts;
  return c;
}

// An update of `cell` with conflict `con` (k = 1 − e^−con, Eq. 1 inverted),
// the next update of its cell in the stream (ordinal = ++count); the masses
// are left vacuous unless set by the caller.
inline CellUpdate update(std::uint32_t cell, double con, std::uint16_t sensor = 0) {
  CellUpdate u;
  u.cell = cell;
  u.sensor = sensor;
  u.con = con;
  u.k = static_cast<float>(1.0 - std::exp(-con));
  std::vector<std::uint32_t>& counts = stream_counts();
  if (cell < counts.size()) {
    u.ordinal = ++counts[cell];
  } else {
    ADD_FAILURE() << "update of cell " << cell << " outside the context's " << counts.size()
                  << " cells (make updates after context())";
  }
  return u;
}

// The eventful part of `updates` for hand-made records, which carry no
// kEventful flag: those with Con ≠ 0 (the hand-made masses leave m∅ as is).
inline std::vector<CellUpdate> conflicting(const std::vector<CellUpdate>& updates) {
  std::vector<CellUpdate> out;
  for (const CellUpdate& u : updates) {
    if (u.con != 0.0) out.push_back(u);
  }
  return out;
}

inline IndicatorMap evaluate(const Indicator& ind, std::vector<double> point) {
  IndicatorMap out;
  ind.evaluate(ParamPoint{point}, out);
  return out;
}

// The eventful-only contract on a hand-worked case: `ind` (reset with `ctx`)
// has observed `updates`; a new `name` object reset with `ctx`, observing
// only conflicting(updates), must say kEventfulUpdates and give the same maps
// at every point of `points` (the stream's counts already hold every update).
inline void expect_same_on_conflicting(const std::string& name, const IndicatorContext& ctx,
                                       const Indicator& ind, const std::vector<CellUpdate>& updates,
                                       const std::vector<std::vector<double>>& points) {
  const std::unique_ptr<Indicator> eventful = make(name);
  eventful->reset(ctx);
  EXPECT_EQ(eventful->observed(), Observed::kEventfulUpdates) << name;
  eventful->observe(conflicting(updates));
  for (const std::vector<double>& point : points) {
    const IndicatorMap a = evaluate(ind, point);
    const IndicatorMap e = evaluate(*eventful, point);
    EXPECT_EQ(e.value, a.value) << name << " at " << point[0];
    EXPECT_EQ(e.suspect, a.suspect) << name << " at " << point[0];
  }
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
