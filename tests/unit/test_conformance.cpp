// Conformance: every indicator plugin built into DSC_TEST_PLUGIN_DIR, loaded
// from its .so through the registry, is held to the shared contract of
// dsc/indicator.hpp (one checker for all plugins, as Ceres checks its loss
// functions):
//   * schema: the first swept parameter is "threshold"; defaults and default
//     sweeps lie inside the declared [min, max]; the eleven plugins of the
//     paper declare Table 1's sweep sizes N, 355 points in all;
//   * a history without conflict (Con = 0, Smets m∅ unchanged) leaves nothing
//     suspect at any sweep point;
//   * values are finite, 0 off the conflict map and > 0 on it;
//   * the conflict map only shrinks when any swept parameter grows;
//   * evaluate is repeatable, order-independent and does not change the
//     state; observing in batches equals observing at once; reset clears.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "dsc/fusion_grid.hpp"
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

constexpr int kW = 40;
constexpr int kH = 30;

IndicatorContext run_context() {
  return test::context(
      kW, kH, {SensorTraits{15.0, 1.0, 2.0, 10.0, 0.0}, SensorTraits{0.5, 5.0, 37.5, 8.0, 0.0}});
}

// Cell updates from the real fusion grid. Readings alternate between the two
// sensors; each touches 60 distinct random cells. With `conflict`, cells with
// x ≥ 16 get occupied and empty evidence at random (they become firm, then
// contradicted: Con > 0 and Gambino events), the others only empty evidence;
// without, every cell gets only empty evidence (k = 0: Con = 0, m∅ unchanged).
std::vector<std::vector<CellUpdate>> history(bool conflict, int readings, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<std::uint32_t> cell(0, kW * kH - 1);
  std::uniform_real_distribution<float> mass(0.3F, 0.9F);
  std::bernoulli_distribution occupied(0.5);
  FusionGrid grid(GridGeometry(kW, kH, 0.1, Point2{0.0, 0.0}));
  std::vector<std::vector<CellUpdate>> out;
  std::vector<std::uint8_t> used(kW * kH);
  for (int r = 0; r < readings; ++r) {
    std::vector<CellEvidence> ev;
    std::fill(used.begin(), used.end(), 0);
    while (ev.size() < 60) {
      const std::uint32_t c = cell(rng);
      if (used[c] != 0) continue;
      used[c] = 1;
      const bool hot = conflict && static_cast<int>(c % kW) >= 16;
      const float m = mass(rng);
      ev.push_back(hot && occupied(rng) ? CellEvidence{c, m, 0.0F} : CellEvidence{c, 0.0F, m});
    }
    std::vector<CellUpdate> updates;
    grid.apply(static_cast<std::uint16_t>(r % 2), static_cast<std::uint32_t>(r), ev, updates);
    out.push_back(std::move(updates));
  }
  return out;
}

std::vector<const ParamSpec*> swept(const PluginSchema& s) {
  std::vector<const ParamSpec*> out;
  for (const ParamSpec& p : s.params) {
    if (p.swept) out.push_back(&p);
  }
  return out;
}

// Every point of the default sweep, last parameter fastest.
std::vector<std::vector<double>> all_points(const PluginSchema& s) {
  std::vector<std::vector<double>> points = {{}};
  for (const ParamSpec* p : swept(s)) {
    std::vector<std::vector<double>> next;
    for (const auto& prefix : points) {
      for (double v : default_sweep(*p)) {
        next.push_back(prefix);
        next.back().push_back(v);
      }
    }
    points = std::move(next);
  }
  return points;
}

std::vector<IndicatorMap> evaluate_all(const Indicator& ind,
                                       const std::vector<std::vector<double>>& points) {
  std::vector<IndicatorMap> maps;
  for (const auto& p : points) maps.push_back(test::evaluate(ind, p));
  return maps;
}

bool same(const IndicatorMap& a, const IndicatorMap& b) {
  return a.value == b.value && a.suspect == b.suspect;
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
    found[p->info->name] = all_points(p->info->schema).size();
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

TEST(Conformance, SchemasAreWellFormed) {
  for (const LoadedPlugin* p : indicator_plugins()) {
    SCOPED_TRACE(p->info->name);
    const PluginSchema& s = p->info->schema;
    const auto sw = swept(s);
    ASSERT_FALSE(sw.empty());
    EXPECT_EQ(sw.front()->name, "threshold");
    for (const ParamSpec& spec : s.params) {
      SCOPED_TRACE(spec.name);
      EXPECT_FALSE(spec.description.empty());
      EXPECT_GE(spec.default_value, spec.min);
      EXPECT_LE(spec.default_value, spec.max);
      for (double v : default_sweep(spec)) {
        EXPECT_GE(v, spec.min);
        EXPECT_LE(v, spec.max);
      }
    }
  }
}

TEST(Conformance, NoConflictNothingSuspect) {
  const auto quiet = history(false, 120, 7);
  for (const LoadedPlugin* p : indicator_plugins()) {
    SCOPED_TRACE(p->info->name);
    auto ind = test::make(p->info->name);
    ind->reset(run_context());
    for (const auto& batch : quiet) {
      for (const CellUpdate& u : batch) ASSERT_EQ(u.con, 0.0);
      ind->observe(batch);
    }
    for (const auto& point : all_points(p->info->schema)) {
      const IndicatorMap m = test::evaluate(*ind, point);
      ASSERT_EQ(m.suspect.size(), static_cast<std::size_t>(kW * kH));
      EXPECT_EQ(test::suspect_count(m), 0U);
      EXPECT_TRUE(std::all_of(m.value.begin(), m.value.end(), [](float v) { return v == 0.0F; }));
    }
  }
}

TEST(Conformance, ValuesMonotonicityAndStatelessEvaluation) {
  const auto data = history(true, 400, 11);
  const std::size_t half = data.size() / 2;
  for (const LoadedPlugin* p : indicator_plugins()) {
    SCOPED_TRACE(p->info->name);
    const PluginSchema& s = p->info->schema;
    const auto points = all_points(s);
    auto ind = test::make(p->info->name);
    ind->reset(run_context());
    for (std::size_t i = 0; i < half; ++i) ind->observe(data[i]);
    (void)evaluate_all(*ind, points);  // a sample point mid-run must not disturb the state
    for (std::size_t i = half; i < data.size(); ++i) ind->observe(data[i]);
    const std::vector<IndicatorMap> maps = evaluate_all(*ind, points);

    // Values: finite, > 0 exactly on the conflict map.
    for (std::size_t k = 0; k < maps.size(); ++k) {
      for (std::size_t c = 0; c < maps[k].value.size(); ++c) {
        const float v = maps[k].value[c];
        ASSERT_TRUE(std::isfinite(v));
        ASSERT_EQ(maps[k].suspect[c] != 0, v > 0.0F) << "point " << k << " cell " << c;
      }
    }
    EXPECT_GT(test::suspect_count(maps.front()), 0U) << "the test history must reach the "
                                                        "lowest sweep point";
    EXPECT_LT(test::suspect_count(maps.front()), static_cast<std::size_t>(kW * kH));

    // Monotone: the next value of any swept parameter gives a subset.
    const auto sw = swept(s);
    std::vector<std::size_t> sizes;
    for (const ParamSpec* q : sw) sizes.push_back(default_sweep(*q).size());
    for (std::size_t k = 0; k < points.size(); ++k) {
      std::size_t stride = 1;
      for (std::size_t q = sw.size(); q-- > 0;) {
        const std::size_t digit = (k / stride) % sizes[q];
        if (digit + 1 < sizes[q]) {
          const IndicatorMap& lo = maps[k];
          const IndicatorMap& hi = maps[k + stride];
          for (std::size_t c = 0; c < lo.suspect.size(); ++c) {
            ASSERT_LE(hi.suspect[c], lo.suspect[c])
                << sw[q]->name << " grew at point " << k << ", cell " << c;
          }
        }
        stride *= sizes[q];
      }
    }

    // Repeatable and order-independent: evaluate in reverse order, into reused maps.
    IndicatorMap reused;
    for (std::size_t k = points.size(); k-- > 0;) {
      ind->evaluate(ParamPoint{points[k]}, reused);
      ASSERT_TRUE(same(reused, maps[k])) << "point " << k;
    }

    // Batching does not matter, and evaluate left the state alone: a fresh
    // object observing everything at once gives the same maps.
    std::vector<CellUpdate> all;
    for (const auto& b : data) all.insert(all.end(), b.begin(), b.end());
    auto fresh = test::make(p->info->name);
    fresh->reset(run_context());
    fresh->observe(all);
    const std::vector<IndicatorMap> again = evaluate_all(*fresh, points);
    for (std::size_t k = 0; k < points.size(); ++k) {
      ASSERT_TRUE(same(again[k], maps[k])) << "point " << k;
    }

    // reset clears everything.
    ind->reset(run_context());
    for (const IndicatorMap& m : evaluate_all(*ind, points)) {
      ASSERT_EQ(test::suspect_count(m), 0U);
    }
  }
}

}  // namespace
}  // namespace dsc
