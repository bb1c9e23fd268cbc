// Benchmark of conflict attribution (docs/attribution.md): the per-scan cost
// of feeding the shadow states beside the fused grid, and the cost of the
// rule (attribute()) at a sample, on the synthetic corridor run of
// corridor_workload.hpp (16-ping sonar ring + 361-beam laser scan at each of
// 100 poses, 276 × 276 grid), built once outside the timed loop.
#include <benchmark/benchmark.h>

#include <vector>

#include "corridor_workload.hpp"
#include "dsc/attribution.hpp"
#include "dsc/fusion_grid.hpp"

namespace {

struct Workload {
  dsc::GridGeometry geometry;
  // Per pose: the sonar ring's readings (sensor 0), then the laser's (1).
  std::vector<std::vector<std::vector<dsc::CellEvidence>>> sonar, laser;
  Workload() {
    dsc::bench::CorridorRun run = dsc::bench::corridor_run();
    geometry = run.geometry;
    sonar = std::move(run.sonar);
    laser = std::move(run.laser);
  }
};

const Workload& workload() {
  static const Workload w;
  return w;
}

// Both scans of every pose into the fused grid (with records, as the
// replay), and with state.range(0) = 1 also into the two shadow states.
// Time per pose (one ring + one laser scan).
void BM_FusedPose(benchmark::State& state) {
  const Workload& w = workload();
  dsc::FusionGrid grid(w.geometry);
  dsc::ShadowStates shadows(2, w.geometry.cell_count());
  const bool shadow = state.range(0) != 0;
  std::vector<dsc::CellUpdate> out;
  std::size_t pose = 0;
  for (auto _ : state) {
    out.clear();
    std::uint32_t index = 0;
    for (std::uint16_t s = 0; s < 2; ++s) {
      for (const auto& reading : (s == 0 ? w.sonar : w.laser)[pose]) {
        const std::size_t n = grid.apply(s, index++, reading, out);
        if (shadow) shadows.apply(s, reading, std::span<const dsc::CellUpdate>(out).last(n));
      }
    }
    benchmark::DoNotOptimize(out.data());
    if (++pose == w.sonar.size()) {
      pose = 0;
      state.PauseTiming();
      grid.reset();
      shadows = dsc::ShadowStates(2, w.geometry.cell_count());
      state.ResumeTiming();
    }
  }
  state.counters["shadow_bytes_per_cell"] = static_cast<double>(shadows.bytes_per_cell());
}

// The rule on the state after the whole run (one sample's attribution).
void BM_Attribute(benchmark::State& state) {
  const Workload& w = workload();
  dsc::FusionGrid grid(w.geometry);
  dsc::ShadowStates shadows(2, w.geometry.cell_count());
  std::vector<dsc::CellUpdate> out;
  std::uint32_t index = 0;
  for (std::size_t pose = 0; pose < w.sonar.size(); ++pose) {
    for (std::uint16_t s = 0; s < 2; ++s) {
      for (const auto& reading : (s == 0 ? w.sonar : w.laser)[pose]) {
        out.clear();
        const std::size_t n = grid.apply(s, index++, reading, out);
        shadows.apply(s, reading, std::span<const dsc::CellUpdate>(out).last(n));
      }
    }
  }
  const dsc::AttributionRule rule;
  for (auto _ : state) {
    dsc::AttributionResult r = dsc::attribute(shadows, w.geometry, rule);
    benchmark::DoNotOptimize(r.score.data());
  }
}

}  // namespace

BENCHMARK(BM_FusedPose)->ArgNames({"shadow"})->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Attribute)->Unit(benchmark::kMicrosecond);
