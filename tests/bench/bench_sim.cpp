// Simulator throughput (issue 5 performance target: one 6 m run with both
// sensors in under 1 s on one core).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <sstream>

#include "dsc/sim/simulator.hpp"
#include "dsc/sim/world.hpp"

namespace {

const std::filesystem::path kWorlds = std::filesystem::path(DSC_SOURCE_DIR) / "configs" / "worlds";

// One whole run through the in-memory ScanSource (sonar ring + 361-beam laser).
void run_source(benchmark::State& state, const char* world_name) {
  const dsc::sim::World w = dsc::sim::load_world(kWorlds / world_name);
  std::uint64_t seed = 1;
  std::size_t scans = 0;
  for (auto _ : state) {
    auto src = dsc::sim::make_source(w, dsc::sim::SimOptions{}, seed++);
    dsc::Scan s;
    while (src->next(s)) {
      benchmark::DoNotOptimize(s.ranges.data());
      ++scans;
    }
  }
  state.counters["scans/run"] =
      benchmark::Counter(static_cast<double>(scans) / static_cast<double>(state.iterations()));
}

void BM_SimRunNarrow(benchmark::State& s) { run_source(s, "narrow.yaml"); }
void BM_SimRunWindow(benchmark::State& s) { run_source(s, "window.yaml"); }

// The same run written as a dsclog (what `dsconflict simulate` does, minus the disk).
void BM_SimWriteLogWindow(benchmark::State& state) {
  const dsc::sim::World w = dsc::sim::load_world(kWorlds / "window.yaml");
  for (auto _ : state) {
    std::ostringstream out;
    dsc::sim::write_log(w, dsc::sim::SimOptions{}, 1, out);
    benchmark::DoNotOptimize(out.str().size());
  }
}

// The truth map on the paper's 276 × 276 grid.
void BM_SimTruthMapWindow(benchmark::State& state) {
  const dsc::sim::World w = dsc::sim::load_world(kWorlds / "window.yaml");
  const dsc::GridGeometry g = dsc::sim::default_geometry(w);
  for (auto _ : state) benchmark::DoNotOptimize(dsc::sim::truth_map(w, g).labels.data());
}

}  // namespace

BENCHMARK(BM_SimRunNarrow)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SimRunWindow)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SimWriteLogWindow)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SimTruthMapWindow)->Unit(benchmark::kMillisecond);
