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

#include "dsc/fusion_grid.hpp"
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
    // The eleven need only the eventful updates: a tenth check, "eventful".
    EXPECT_EQ(report.checks.size(), 10U) << report.text();
    EXPECT_EQ(report.checks.back().name, "eventful") << p->info->name;
    EXPECT_TRUE(report.passed()) << p->info->name << "\n" << report.text();
  }
}

// A random stream from a real fusion grid on 24 × 16 cells, three sensors in
// turn, 30 distinct cells per reading: cells with x < 8 see empty evidence
// only (quiet after the first), the others occupied or empty evidence at
// random with masses up to 1 (conflict, runs of conflict broken by quiet
// updates — agreeing evidence on a firm cell — and clamped updates).
std::vector<std::vector<CellUpdate>> random_stream(const GridGeometry& geo, unsigned seed) {
  FusionGrid grid(geo);
  std::mt19937 rng(seed);
  std::vector<std::uint32_t> cells(geo.cell_count());
  for (std::uint32_t i = 0; i < cells.size(); ++i) cells[i] = i;
  std::uniform_int_distribution<int> level(8, 64);
  std::bernoulli_distribution occupied(0.5);
  std::vector<std::vector<CellUpdate>> out;
  for (std::uint32_t r = 0; r < 600; ++r) {
    std::shuffle(cells.begin(), cells.end(), rng);
    std::vector<CellEvidence> ev;
    for (std::size_t i = 0; i < 30; ++i) {
      const std::uint32_t c = cells[i];
      const float m = static_cast<float>(level(rng)) / 64.0F;
      const bool o = static_cast<int>(c) % geo.width() >= 8 && occupied(rng);
      ev.push_back(o ? CellEvidence{c, m, 0.0F} : CellEvidence{c, 0.0F, m});
    }
    out.emplace_back();
    grid.apply(static_cast<std::uint16_t>(r % 3), r, ev, out.back());
  }
  return out;
}

// Every point of the default sweep of `schema`.
std::vector<std::vector<double>> sweep_points(const PluginSchema& schema) {
  std::vector<std::vector<double>> points = {{}};
  for (const ParamSpec* p : swept(schema)) {
    std::vector<std::vector<double>> next;
    for (const auto& prefix : points) {
      for (const double v : default_sweep(*p)) {
        next.push_back(prefix);
        next.back().push_back(v);
      }
    }
    points = std::move(next);
  }
  return points;
}

// For each built plugin that says Observed::kEventfulUpdates (with its
// default fixed parameters and, for gambino, relative rise and an absolute
// `increase` ≤ 1e-6, which must say kAllUpdates): observing only the
// eventful updates of random_stream, the update counts following every
// update, gives the same value and suspect maps at every sweep point, after
// every 100 readings, as observing every update.
TEST(Conformance, EventfulOnlyPluginsGiveTheSameMapsOnTheEventfulUpdates) {
  const GridGeometry geo(24, 16, 0.1, Point2{0.0, 0.0});
  const auto stream = random_stream(geo, 5);
  struct Variant {
    std::string name;
    ParamValues fixed;
  };
  std::vector<Variant> variants;
  for (const LoadedPlugin* p : indicator_plugins()) variants.push_back({p->info->name, {}});
  ParamValues relative;
  relative.set("rise", 1.0);  // the second choice, relative
  variants.push_back({"gambino", relative});
  ParamValues tiny;
  tiny.set("increase", 1e-7);
  variants.push_back({"gambino", tiny});
  std::size_t checked = 0;
  for (const Variant& v : variants) {
    SCOPED_TRACE(v.name);
    const auto all = test::make(v.name, v.fixed);
    const auto eventful = test::make(v.name, v.fixed);
    UpdateCounter counter;
    counter.reset(geo.cell_count());
    IndicatorContext ctx;
    ctx.geometry = geo;
    ctx.sensors = {SensorTraits{1.0, 1.0, 10.0, 8.0, 0.0}, SensorTraits{0.5, 5.0, 37.5, 8.0, 0.0},
                   SensorTraits{15.0, 2.0, 2.0, 10.0, 0.0}};
    ctx.update_counts = counter.counts();
    all->reset(ctx);
    eventful->reset(ctx);
    if (v.name == "gambino" && v.fixed.has("increase")) {
      EXPECT_EQ(all->observed(), Observed::kAllUpdates);
      continue;
    }
    if (all->observed() != Observed::kEventfulUpdates) continue;
    ++checked;
    const auto points = sweep_points(test::plugin(v.name).info->schema);
    std::vector<CellUpdate> kept;
    for (std::size_t r = 0; r < stream.size(); ++r) {
      counter.follow(stream[r]);
      all->observe(stream[r]);
      kept.clear();
      for (const CellUpdate& u : stream[r]) {
        if ((u.flags & CellUpdate::kEventful) != 0) kept.push_back(u);
      }
      eventful->observe(kept);
      if ((r + 1) % 100 != 0) continue;
      for (const auto& point : points) {
        const IndicatorMap a = test::evaluate(*all, point);
        const IndicatorMap e = test::evaluate(*eventful, point);
        ASSERT_EQ(e.value, a.value) << "reading " << r << ", point " << point[0];
        ASSERT_EQ(e.suspect, a.suspect) << "reading " << r << ", point " << point[0];
      }
    }
  }
  EXPECT_EQ(checked, 12U);  // the eleven and gambino's relative rise
}

// The fixture suspects cells without conflict, grows its map with the
// threshold and says it needs only the eventful updates while it counts the
// quiet ones: exactly no_conflict, monotone and eventful fail, naming what
// they saw.
TEST(Conformance, TheCheckerCatchesABrokenPlugin) {
  const LoadedPlugin& broken = PluginRegistry::instance().load_file(
      std::filesystem::path(DSC_TEST_FIXTURE_DIR) / "dsc_fixture_broken_indicator.so");
  const ContractReport report = check_indicator_contract(broken);
  EXPECT_FALSE(report.passed());
  std::vector<std::string> failed;
  for (const ContractCheck& c : report.checks) {
    if (!c.passed) failed.push_back(c.name);
  }
  EXPECT_EQ(failed, (std::vector<std::string>{"no_conflict", "monotone", "eventful"}))
      << report.text();
  EXPECT_NE(report.text().find("the eventful updates only give another map midway"),
            std::string::npos)
      << report.text();
  EXPECT_NE(report.text().find("without any conflict"), std::string::npos) << report.text();
  EXPECT_NE(report.text().find("when 'threshold' grows"), std::string::npos) << report.text();
}

}  // namespace
}  // namespace dsc
