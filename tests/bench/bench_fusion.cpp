// Benchmark of the fusion-grid update (issue 2, item 7): one reading's cell
// evidence combined into both states of a 276 × 276 grid (28 m at 0.1016 m,
// the paper's grid), with and without emitting CellUpdate records.
//
// The evidence is the synthetic corridor run of corridor_workload.hpp (a
// 16-ping sonar ring and a 361-beam laser scan at each of 100 poses), built
// once, outside the timed loop.
//
// Items processed = cell updates, so the "items_per_second" column is cell
// updates per second. Each iteration applies one whole scan (16 or 361
// readings) at the next pose; after the last pose the grid is reset with the
// timer paused, so the states stay those of a realistic run. `simd` selects
// the combination loop (FusionSimd): 0 baseline x86-64, 1 AVX2 (on a CPU
// without AVX2 the baseline runs; the `simd` counter says which ran).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "corridor_workload.hpp"
#include "dsc/cell_update.hpp"
#include "dsc/fusion_grid.hpp"
#include "dsc/grid.hpp"
#include "dsc/mass.hpp"

namespace {

using dsc::CellEvidence;
using dsc::GridGeometry;

struct Scan {
  std::vector<std::vector<CellEvidence>> readings;
  std::size_t cells = 0;  // total evidence entries of the scan
};

struct Workload {
  GridGeometry geometry;
  std::vector<Scan> sonar;  // one 16-ping ring per pose
  std::vector<Scan> laser;  // one 361-beam scan per pose
  std::size_t max_scan_cells = 0;

  Workload() {
    dsc::bench::CorridorRun run = dsc::bench::corridor_run();
    geometry = run.geometry;
    const auto take = [&](std::vector<dsc::bench::ScanEvidence>& from, std::vector<Scan>& to) {
      for (auto& readings : from) {
        Scan sc{std::move(readings), 0};
        for (const auto& r : sc.readings) sc.cells += r.size();
        max_scan_cells = std::max(max_scan_cells, sc.cells);
        to.push_back(std::move(sc));
      }
    };
    take(run.sonar, sonar);
    take(run.laser, laser);
  }
};

const Workload& workload() {
  static const Workload w;
  return w;
}

// state.range(0): 1 = emit CellUpdate records into a reused buffer, 0 = not.
// state.range(1): the FusionSimd loop.
void run_scans(benchmark::State& state, const std::vector<Scan>& scans) {
  const Workload& w = workload();
  dsc::FusionGrid grid(w.geometry);
  grid.set_simd(static_cast<dsc::FusionSimd>(state.range(1)));
  std::vector<dsc::CellUpdate> out;
  out.reserve(w.max_scan_cells);
  const bool records = state.range(0) != 0;
  std::size_t pose = 0;
  std::int64_t updates = 0;
  for (auto _ : state) {
    const Scan& scan = scans[pose];
    out.clear();
    std::uint32_t index = 0;
    for (const auto& reading : scan.readings) {
      if (records) {
        grid.apply(0, index++, reading, out);
      } else {
        grid.apply(reading);
      }
    }
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
    updates += static_cast<std::int64_t>(scan.cells);
    if (++pose == scans.size()) {
      pose = 0;
      state.PauseTiming();
      grid.reset();
      state.ResumeTiming();
    }
  }
  state.SetItemsProcessed(updates);
  state.counters["cells_per_scan"] =
      static_cast<double>(updates) / static_cast<double>(state.iterations());
  state.counters["clamped"] = static_cast<double>(grid.clamped_updates());
  state.counters["simd"] = static_cast<double>(grid.simd());
}

void BM_SonarRing(benchmark::State& state) { run_scans(state, workload().sonar); }
void BM_LaserScan(benchmark::State& state) { run_scans(state, workload().laser); }

// Every cell of the grid once, in index order, with a fixed mix of evidence:
// the memory-friendliest case, for comparison with the footprints above.
void BM_DenseGrid(benchmark::State& state) {
  const Workload& w = workload();
  dsc::FusionGrid grid(w.geometry);
  grid.set_simd(static_cast<dsc::FusionSimd>(state.range(1)));
  std::vector<CellEvidence> evidence(w.geometry.cell_count());
  for (std::uint32_t i = 0; i < evidence.size(); ++i) {
    evidence[i] = (i % 3 == 0) ? CellEvidence{i, 0.6F, 0.0F} : CellEvidence{i, 0.0F, 0.4F};
  }
  std::vector<dsc::CellUpdate> out;
  out.reserve(evidence.size());
  const bool records = state.range(0) != 0;
  int passes = 0;
  for (auto _ : state) {
    out.clear();
    if (records) {
      grid.apply(0, 0, evidence, out);
    } else {
      grid.apply(evidence);
    }
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
    if (++passes == 20) {  // keep the states away from saturation
      passes = 0;
      state.PauseTiming();
      grid.reset();
      state.ResumeTiming();
    }
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(evidence.size()));
}

}  // namespace

BENCHMARK(BM_SonarRing)->ArgNames({"records", "simd"})->ArgsProduct({{0, 1}, {1, 0}});
BENCHMARK(BM_LaserScan)->ArgNames({"records", "simd"})->ArgsProduct({{0, 1}, {1, 0}});
BENCHMARK(BM_DenseGrid)->ArgNames({"records", "simd"})->ArgsProduct({{0, 1}, {1, 0}});
