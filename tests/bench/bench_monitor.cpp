// Benchmark of the online monitor (dsc::Monitor, docs/monitor.md; issue 17:
// "under 1 ms per scan on one core, 80 m grid"): a robot drives along the
// corridor of corridor_workload.hpp (walls at y = ±1.2 m, end wall at
// x = 12 m), 0.1 m per pose; at each pose a 16-ping sonar ring (sonar_cone,
// hallways.yaml's parameters) and a 361-beam laser scan over 180°
// (laser_beam, 8 m) go into one fused grid of 80 m at 0.1016 m (787 × 787
// cells), observed by gambino (2 events) and total (Σ Con ≥ 1), with
// attribution on (range(0) = 1) or off (0). The real plugins, through the
// registry, as a user's program would load them.
//
//   BM_MonitorPose    add_scan of one ring and one laser scan: time per pose
//   BM_MonitorSample  sample() after the 100 poses (both indicators, the rule)
//
// Counters: bytes_per_cell (core state: the fused grid and the shadow
// states) and heap_bytes_per_cell (everything the monitor allocated, the
// indicators' per-cell state included: mallinfo2 before and after build()).
// Report CPU time (the machine is shared) with the load average Google
// Benchmark prints.
#include <benchmark/benchmark.h>
#include <malloc.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "corridor_workload.hpp"
#include "dsc/monitor.hpp"

namespace {

using dsc::bench::corridor_detail::corridor_range;
constexpr double kPi = std::numbers::pi;
constexpr int kPoses = dsc::bench::kCorridorPoses;
constexpr double kRingRadius = 0.24;  // metres (the simulator's Nomad 200 ring)

dsc::Device laser_device() {
  dsc::Device d{"laser", "laser", {}, 8.0, 0.0};
  for (int k = 0; k <= 360; ++k)
    d.beams.push_back(dsc::Pose2{0.0, 0.0, -kPi / 2.0 + k * kPi / 360.0});
  return d;
}

dsc::Device sonar_device() {
  dsc::Device d{"sonar", "sonar", {}, 6.5, 0.0};
  for (int k = 0; k < 16; ++k) {
    const double a = k * 2.0 * kPi / 16.0;
    d.beams.push_back(dsc::Pose2{kRingRadius * std::cos(a), kRingRadius * std::sin(a), a});
  }
  return d;
}

// The scans of the run: per pose the ring (device 0), then the laser (1).
struct Workload {
  std::vector<dsc::Device> devices{sonar_device(), laser_device()};
  std::vector<dsc::Scan> scans;
  Workload() {
    for (int i = 0; i < kPoses; ++i) {
      const dsc::Pose2 robot{-3.0 + 0.1 * i, 0.05 * std::sin(0.3 * i), 0.02 * std::sin(0.1 * i)};
      for (std::uint16_t d = 0; d < 2; ++d) {
        dsc::Scan s;
        s.robot = robot;
        s.device = d;
        s.time = 0.2 * i;
        for (const dsc::Pose2& b : devices[d].beams) {
          const dsc::Pose2 p = dsc::compose(robot, b);
          s.ranges.push_back(static_cast<float>(
              corridor_range(dsc::Point2{p.x, p.y}, p.theta, devices[d].max_range_m + 1.0)));
        }
        scans.push_back(std::move(s));
      }
    }
  }
};

const Workload& workload() {
  static const Workload w;
  return w;
}

dsc::Monitor make_monitor(bool attribution) {
  dsc::MonitorBuilder b;
  b.devices(workload().devices)
      .plugin_path(DSC_PLUGIN_BUILD_DIR)
      .sensor("sonar", "sonar_cone",
              {{"beta", 15.0},
               {"tolerance", 0.5},
               {"max_occupied", 0.98},
               {"max_range", 6.5},
               {"no_echo", "free"},
               {"update_rate", 3.125}})
      .sensor("laser", "laser_beam",
              {{"max_range", 8.0}, {"max_used_range", 8.0}, {"angular_resolution", 0.5}})
      .indicator("gambino", {{"threshold", 2.0}})
      .indicator("total", {{"threshold", 1.0}})
      .grid(80.0, 0.1016)
      .centre(dsc::Point2{0.0, 0.0});
  if (attribution) b.attribution();
  return b.build();
}

std::size_t heap_bytes() {
  const struct mallinfo2 m = mallinfo2();
  return m.uordblks + m.hblkhd;
}

void counters(benchmark::State& state, const dsc::Monitor& m, std::size_t heap) {
  const double cells = static_cast<double>(m.geometry()->cell_count());
  state.counters["bytes_per_cell"] = static_cast<double>(m.bytes_per_cell());
  state.counters["heap_bytes_per_cell"] = static_cast<double>(heap) / cells;
  state.counters["cells"] = cells;
}

void BM_MonitorPose(benchmark::State& state) {
  const Workload& w = workload();
  const bool attribution = state.range(0) != 0;
  (void)make_monitor(attribution);  // loads the plugins: not the monitor's memory
  const std::size_t before = heap_bytes();
  dsc::Monitor monitor = make_monitor(attribution);
  const std::size_t heap = heap_bytes() - before;
  std::size_t pose = 0;
  for (auto _ : state) {
    monitor.add_scan(w.scans[2 * pose]);
    monitor.add_scan(w.scans[2 * pose + 1]);
    if (++pose == static_cast<std::size_t>(kPoses)) {
      pose = 0;
      state.PauseTiming();
      monitor = make_monitor(attribution);
      state.ResumeTiming();
    }
  }
  counters(state, monitor, heap);
}
BENCHMARK(BM_MonitorPose)->Arg(0)->Arg(1)->ArgName("attribution")->Unit(benchmark::kMicrosecond);

void BM_MonitorSample(benchmark::State& state) {
  const Workload& w = workload();
  (void)make_monitor(state.range(0) != 0);
  const std::size_t before = heap_bytes();
  dsc::Monitor monitor = make_monitor(state.range(0) != 0);
  const std::size_t heap = heap_bytes() - before;
  for (const dsc::Scan& s : w.scans) monitor.add_scan(s);
  for (auto _ : state) {
    dsc::Sample s = monitor.sample();
    benchmark::DoNotOptimize(s.indicators.data());
  }
  counters(state, monitor, heap);
}
BENCHMARK(BM_MonitorSample)->Arg(0)->Arg(1)->ArgName("attribution")->Unit(benchmark::kMillisecond);

}  // namespace
