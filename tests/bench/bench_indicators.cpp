// Benchmarks of the eleven indicator plugins (issue 4, "Performance"):
//  * BM_Fusion/<scan>       the fusion-grid update of one scan with CellUpdate
//                           records (the reference cost);
//  * BM_ObserveAll/<scan>/<batch>  observe() of all eleven plugins on the same
//                           scan's updates, one call per reading and plugin or
//                           one per scan and plugin (as the experiment runner
//                           does). Target: ≤ 2 × BM_Fusion.
//  * BM_Observe/<plugin>  observe() of one plugin, one call per laser scan;
//  * BM_Evaluate/<plugin>   evaluate() of one parameter point (the plugin's
//                           first default point: the lowest thresholds, the
//                           most suspect cells) on the 276 × 276 grid after a
//                           whole run. Target: < 100 µs, area < 1 ms.
//  * BM_Score               conflict_score (mean_suspect) of one map.
//
// Workload: the synthetic corridor run of corridor_workload.hpp (shared with
// bench_fusion.cpp): 100 poses 0.1 m apart, each a 361-beam laser scan and a
// 16-ping sonar ring. The plugins are loaded from
// the build tree through the registry (plugin_search_path()). Items processed
// are cell updates.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "corridor_workload.hpp"
#include "dsc/fusion_grid.hpp"
#include "dsc/indicator.hpp"
#include "dsc/registry.hpp"
#include "dsc/score.hpp"

namespace {

using dsc::CellEvidence;
using dsc::CellUpdate;
using dsc::GridGeometry;

constexpr std::size_t kChunk = 1024;  // updates per observe() call in per_scan:2

const std::vector<std::string>& plugin_names() {
  static const std::vector<std::string> names = {
      "total",   "angular_resolution", "range_resolution", "update_rate",        "maximum_increase",
      "average", "average_sequence",   "frequency",        "increase_frequency", "gambino",
      "area"};
  return names;
}

using Scan = dsc::bench::ScanEvidence;                     // readings of one scan
using ScanUpdates = std::vector<std::vector<CellUpdate>>;  // their updates

struct Workload {
  GridGeometry geometry;
  std::vector<Scan> laser, sonar;
  std::vector<ScanUpdates> laser_updates, sonar_updates;  // recorded by a real run
  // The update counts of the grid after every laser scan: the context's
  // (IndicatorContext::update_counts; evaluate() reads them, observe() not).
  std::vector<std::uint32_t> laser_counts;
  std::size_t max_scan_cells = 0;

  Workload() {
    dsc::bench::CorridorRun run = dsc::bench::corridor_run();
    geometry = run.geometry;
    laser = std::move(run.laser);
    sonar = std::move(run.sonar);
    laser_counts = record(laser, laser_updates);
    record(sonar, sonar_updates);
  }

  // Returns the grid's update counts at the end.
  std::vector<std::uint32_t> record(const std::vector<Scan>& scans, std::vector<ScanUpdates>& out) {
    dsc::FusionGrid grid(geometry);
    for (const Scan& scan : scans) {
      ScanUpdates su;
      std::size_t cells = 0;
      std::uint32_t index = 0;
      for (const auto& reading : scan) {
        su.emplace_back();
        grid.apply(0, index++, reading, su.back());
        cells += reading.size();
      }
      max_scan_cells = std::max(max_scan_cells, cells);
      out.push_back(std::move(su));
    }
    return {grid.update_counts().begin(), grid.update_counts().end()};
  }
};

const Workload& workload() {
  static const Workload w;
  return w;
}

dsc::IndicatorContext context() {
  dsc::IndicatorContext c;
  c.geometry = workload().geometry;
  c.sensors.push_back(dsc::SensorTraits{0.5, 1.0, 37.5, 8.0, 0.0});
  c.update_counts = workload().laser_counts;
  return c;
}

std::unique_ptr<dsc::Indicator> make(const std::string& name) {
  static const bool scanned = [] {
    dsc::PluginRegistry::instance().scan(dsc::plugin_search_path());
    return true;
  }();
  (void)scanned;
  auto& reg = dsc::PluginRegistry::instance();
  const auto& p = reg.find(dsc::PluginKind::kIndicator, name);
  auto ind = p.create_indicator(dsc::default_fixed_params(p.info->schema));
  ind->reset(context());
  return ind;
}

std::vector<double> first_point(const std::string& name) {
  const auto& p = dsc::PluginRegistry::instance().find(dsc::PluginKind::kIndicator, name);
  std::vector<double> point;
  for (const auto& spec : p.info->schema.params) {
    if (spec.swept) point.push_back(dsc::default_sweep(spec).front());
  }
  return point;
}

// state.range(0): 0 = laser scans, 1 = sonar rings.
void BM_Fusion(benchmark::State& state) {
  const Workload& w = workload();
  const std::vector<Scan>& scans = state.range(0) == 0 ? w.laser : w.sonar;
  dsc::FusionGrid grid(w.geometry);
  std::vector<CellUpdate> out;
  out.reserve(w.max_scan_cells);
  std::size_t pose = 0;
  std::int64_t updates = 0;
  for (auto _ : state) {
    out.clear();
    std::uint32_t index = 0;
    for (const auto& reading : scans[pose]) grid.apply(0, index++, reading, out);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
    updates += static_cast<std::int64_t>(out.size());
    if (++pose == scans.size()) {
      pose = 0;
      state.PauseTiming();
      grid.reset();
      state.ResumeTiming();
    }
  }
  state.SetItemsProcessed(updates);
}

void BM_ObserveAll(benchmark::State& state) {
  const Workload& w = workload();
  const std::vector<ScanUpdates>& scans = state.range(0) == 0 ? w.laser_updates : w.sonar_updates;
  std::vector<std::unique_ptr<dsc::Indicator>> plugins;
  for (const auto& n : plugin_names()) plugins.push_back(make(n));
  const dsc::IndicatorContext ctx = context();
  std::size_t pose = 0;
  std::int64_t updates = 0;
  // state.range(1): 0 = one observe() per reading, 1 = one per scan (what the
  // experiment runner does: the scan's updates in one buffer), 2 = the scan's
  // buffer in chunks of kChunk updates (each chunk stays in L1/L2 while all
  // eleven plugins read it).
  const bool per_scan = state.range(1) != 0;
  std::vector<std::vector<CellUpdate>> joined;
  for (const auto& scan : scans) {
    joined.emplace_back();
    for (const auto& reading : scan)
      joined.back().insert(joined.back().end(), reading.begin(), reading.end());
  }
  for (auto _ : state) {
    if (per_scan) {
      const std::span<const CellUpdate> all(joined[pose]);
      const std::size_t chunk = state.range(1) == 1 ? all.size() : kChunk;
      for (std::size_t at = 0; at < all.size(); at += chunk) {
        const auto part = all.subspan(at, std::min(chunk, all.size() - at));
        for (auto& p : plugins) p->observe(part);
      }
      updates += static_cast<std::int64_t>(all.size());
    } else {
      for (const auto& reading : scans[pose]) {
        for (auto& p : plugins) p->observe(reading);
        updates += static_cast<std::int64_t>(reading.size());
      }
    }
    benchmark::ClobberMemory();
    if (++pose == scans.size()) {
      pose = 0;
      state.PauseTiming();
      for (auto& p : plugins) p->reset(ctx);
      state.ResumeTiming();
    }
  }
  state.SetItemsProcessed(updates);
}

// observe() of one plugin on the laser scans, one call per scan.
// state.range(0): index into plugin_names().
void BM_Observe(benchmark::State& state) {
  const std::string& name = plugin_names()[static_cast<std::size_t>(state.range(0))];
  state.SetLabel(name);
  const Workload& w = workload();
  std::vector<std::vector<CellUpdate>> joined;
  for (const auto& scan : w.laser_updates) {
    joined.emplace_back();
    for (const auto& reading : scan)
      joined.back().insert(joined.back().end(), reading.begin(), reading.end());
  }
  auto ind = make(name);
  const dsc::IndicatorContext ctx = context();
  std::size_t pose = 0;
  std::int64_t updates = 0;
  for (auto _ : state) {
    ind->observe(joined[pose]);
    updates += static_cast<std::int64_t>(joined[pose].size());
    benchmark::ClobberMemory();
    if (++pose == joined.size()) {
      pose = 0;
      state.PauseTiming();
      ind->reset(ctx);
      state.ResumeTiming();
    }
  }
  state.SetItemsProcessed(updates);
}

// state.range(0): index into plugin_names(); state after the whole laser run.
void BM_Evaluate(benchmark::State& state) {
  const std::string& name = plugin_names()[static_cast<std::size_t>(state.range(0))];
  state.SetLabel(name);
  auto ind = make(name);
  for (const auto& scan : workload().laser_updates) {
    for (const auto& reading : scan) ind->observe(reading);
  }
  const std::vector<double> point = first_point(name);
  dsc::IndicatorMap map;
  ind->evaluate(dsc::ParamPoint{point}, map);  // sizes the map once
  std::size_t suspect = 0;
  for (auto s : map.suspect) suspect += s;
  for (auto _ : state) {
    ind->evaluate(dsc::ParamPoint{point}, map);
    benchmark::DoNotOptimize(map.value.data());
    benchmark::ClobberMemory();
  }
  state.counters["suspect_cells"] = static_cast<double>(suspect);
}

void BM_Score(benchmark::State& state) {
  auto ind = make("total");
  for (const auto& scan : workload().laser_updates) {
    for (const auto& reading : scan) ind->observe(reading);
  }
  const std::vector<double> point = {0.25};
  dsc::IndicatorMap map;
  ind->evaluate(dsc::ParamPoint{point}, map);
  for (auto _ : state) {
    benchmark::DoNotOptimize(dsc::conflict_score(map, dsc::ScoreAggregation::kMeanSuspect));
  }
}

}  // namespace

BENCHMARK(BM_Fusion)->ArgName("sonar")->Arg(0)->Arg(1);
BENCHMARK(BM_ObserveAll)->ArgNames({"sonar", "per_scan"})->ArgsProduct({{0, 1}, {0, 1, 2}});
BENCHMARK(BM_Observe)->ArgName("plugin")->DenseRange(0, 10);
BENCHMARK(BM_Evaluate)->ArgName("plugin")->DenseRange(0, 10)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Score)->Unit(benchmark::kMicrosecond);
