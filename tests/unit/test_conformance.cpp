// Conformance: every indicator plugin built into DSC_TEST_PLUGIN_DIR, loaded
// from its .so through the registry, is held to the shared contract of
// dsc/indicator.hpp by dsc::check_indicator_contract (dsc/plugin_contract.hpp:
// schema, no conflict ⇒ nothing suspect, finite values > 0 exactly on the
// map, monotone in every swept parameter, repeatable and stateless
// evaluation, batching, reset) — the same checker `dsconflict check-plugin`
// runs on anyone's plugin; a fixture that breaks the contract must fail it.
// The eleven plugins of the paper also declare Table 1's sweeps (355 points).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "dsc/plugin_contract.hpp"
#include "test_indicator_support.hpp"

namespace dsc {
namespace {

// Paper Table 1 (the N columns of Tables 2–4): sweep points per indicator.
const std::map<std::string, std::size_t>& table1() {
  static const std::map<std::string, std::size_t> n = {{"total", 20},
                                                       {"angular_resolution", 20},
                                                       {"range_resolution", 20},
                                                       {"update_rate", 20},
                                                       {"maximum_increase", 20},
                                                       {"average", 20},
                                                       {"average_sequence", 20},
                                                       {"frequency", 19},
                                                       {"increase_frequency", 76},
                                                       {"gambino", 20},
                                                       {"area", 100}};
  return n;
}

std::vector<const ParamSpec*> swept(const PluginSchema& s) {
  std::vector<const ParamSpec*> out;
  for (const ParamSpec& p : s.params) {
    if (p.swept) out.push_back(&p);
  }
  return out;
}

// The number of points of the default sweep.
std::size_t point_count(const PluginSchema& s) {
  std::size_t n = 1;
  for (const ParamSpec* p : swept(s)) n *= default_sweep(*p).size();
  return n;
}

std::vector<const LoadedPlugin*> indicator_plugins() {
  std::vector<const LoadedPlugin*> out;
  for (const LoadedPlugin* p : test::registry().plugins()) {
    if (p->info->kind == PluginKind::kIndicator) out.push_back(p);
  }
  return out;
}

TEST(Conformance, AllElevenPluginsAreBuiltWithTable1Sweeps) {
  std::size_t total = 0;
  std::map<std::string, std::size_t> found;
  for (const LoadedPlugin* p : indicator_plugins()) {
    found[p->info->name] = point_count(p->info->schema);
  }
  for (const auto& [name, n] : table1()) {
    ASSERT_TRUE(found.count(name)) << name << " was not built into " << DSC_TEST_PLUGIN_DIR;
    EXPECT_EQ(found[name], n) << name;
    total += found[name];
  }
  EXPECT_EQ(total, 355U);
  EXPECT_TRUE(test::plugin("frequency").info->schema.bounded);
  EXPECT_TRUE(test::plugin("increase_frequency").info->schema.bounded);
  for (const char* name : {"total", "gambino", "area", "average"}) {
    EXPECT_FALSE(test::plugin(name).info->schema.bounded) << name;
  }
}

// Paper Table 1, row by row: each swept parameter's range and step.
TEST(Conformance, SweepsAreTable1RangesAndSteps) {
  struct Row {
    const char* plugin;
    const char* param;
    double min, max, step;
  };
  const Row rows[] = {
      {"area", "threshold", 0.25, 5.0, 0.25},
      {"area", "size", 50, 250, 50},
      {"average", "threshold", 0.025, 0.5, 0.025},
      {"average_sequence", "threshold", 0.05, 1.0, 0.05},
      {"frequency", "threshold", 0.05, 0.95, 0.05},
      {"gambino", "threshold", 0.5, 10.0, 0.5},
      {"increase_frequency", "threshold", 0.05, 0.95, 0.05},
      {"increase_frequency", "magnitude", 0.5, 2.0, 0.5},
      {"maximum_increase", "threshold", 0.1, 2.0, 0.1},
      {"angular_resolution", "threshold", 0.025, 0.5, 0.025},
      {"range_resolution", "threshold", 0.25, 5.0, 0.25},
      {"update_rate", "threshold", 0.025, 0.5, 0.025},
      {"total", "threshold", 0.25, 5.0, 0.25},
  };
  for (const Row& row : rows) {
    SCOPED_TRACE(std::string(row.plugin) + "." + row.param);
    const ParamSpec* spec = nullptr;
    for (const ParamSpec& p : test::plugin(row.plugin).info->schema.params) {
      if (p.name == row.param) spec = &p;
    }
    ASSERT_NE(spec, nullptr);
    EXPECT_TRUE(spec->swept);
    EXPECT_DOUBLE_EQ(spec->sweep_min, row.min);
    EXPECT_DOUBLE_EQ(spec->sweep_max, row.max);
    EXPECT_DOUBLE_EQ(spec->sweep_step, row.step);
    const std::vector<double> v = default_sweep(*spec);
    EXPECT_DOUBLE_EQ(v.front(), row.min);
    EXPECT_DOUBLE_EQ(v.back(), row.max);
  }
}

TEST(Conformance, EveryPluginKeepsTheContract) {
  const auto plugins = indicator_plugins();
  ASSERT_GE(plugins.size(), 11U);
  for (const LoadedPlugin* p : plugins) {
    const ContractReport report = check_indicator_contract(*p);
    EXPECT_EQ(report.plugin, p->info->name);
    EXPECT_EQ(report.checks.size(), 9U) << report.text();
    EXPECT_TRUE(report.passed()) << p->info->name << "\n" << report.text();
  }
}

// The fixture suspects cells without conflict and grows its map with the
// threshold: exactly no_conflict and monotone fail, naming what they saw.
TEST(Conformance, TheCheckerCatchesABrokenPlugin) {
  const LoadedPlugin& broken = PluginRegistry::instance().load_file(
      std::filesystem::path(DSC_TEST_FIXTURE_DIR) / "dsc_fixture_broken_indicator.so");
  const ContractReport report = check_indicator_contract(broken);
  EXPECT_FALSE(report.passed());
  std::vector<std::string> failed;
  for (const ContractCheck& c : report.checks) {
    if (!c.passed) failed.push_back(c.name);
  }
  EXPECT_EQ(failed, (std::vector<std::string>{"no_conflict", "monotone"})) << report.text();
  EXPECT_NE(report.text().find("without any conflict"), std::string::npos) << report.text();
  EXPECT_NE(report.text().find("when 'threshold' grows"), std::string::npos) << report.text();
}

}  // namespace
}  // namespace dsc
