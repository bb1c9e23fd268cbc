// Sensor-model throughput (issue 3 targets, one core):
//  * a sonar ping: sonar_cone with the book's defaults, reading 6.0 m
//    (cone radius 6.0 + 0.5 tolerance = 6.5 m, β = 15°, about 1,070 cells of
//    0.1016 m): rasterize + combine into both fusion states, target < 20 µs;
//  * a laser scan: laser_beam, 361 beams over 180° at 0.5°, every beam a hit
//    at 8 m (about 28,500 cell updates): target < 200 µs.
// Variants: rasterize only; combine with CellUpdate records (what a run does).
// The plugins are found on the default search path (the build tree's plugins).
#include <benchmark/benchmark.h>

#include <cmath>
#include <dsc/beam_neighbours.hpp>
#include <dsc/fusion_grid.hpp>
#include <dsc/registry.hpp>
#include <memory>
#include <numbers>
#include <span>
#include <vector>

namespace {

std::unique_ptr<dsc::SensorModel> make(const char* name) {
  auto& reg = dsc::PluginRegistry::instance();
  if (reg.try_find(dsc::PluginKind::kSensorModel, name) == nullptr) {
    reg.scan(dsc::plugin_search_path());
  }
  const dsc::LoadedPlugin& p = reg.find(dsc::PluginKind::kSensorModel, name);
  return p.create_sensor(dsc::default_fixed_params(p.info->schema));
}

const dsc::GridGeometry& paper_grid() {
  static const dsc::GridGeometry g = dsc::GridGeometry::centered(28.0, 0.1016, {0.0, 0.0});
  return g;
}

// 16 sonar headings (a Nomad 200 ring), sensor slightly off a cell centre.
std::vector<dsc::Reading> sonar_pings() {
  std::vector<dsc::Reading> v;
  for (int i = 0; i < 16; ++i) {
    dsc::Reading r;
    r.pose = dsc::Pose2{0.013, -0.021, i * 22.5 * std::numbers::pi / 180.0};
    r.range = 6.0;
    v.push_back(r);
  }
  return v;
}

std::vector<dsc::Reading> laser_scan(double heading) {
  std::vector<dsc::Reading> v;
  for (int i = 0; i < 361; ++i) {
    dsc::Reading r;
    r.pose = dsc::Pose2{0.013, -0.021, heading};
    r.bearing = (-90.0 + 0.5 * i) * std::numbers::pi / 180.0;
    r.range = 8.0;
    v.push_back(r);
  }
  return v;
}

// The same scan with Reading::prev_end / next_end filled as the replay loop
// fills them (dsc::BeamEnds): the surface rule's path (a circle of hits at
// 8 m: every beam at normal incidence, e = s − (res + 0.05 m)).
std::vector<dsc::Reading> laser_scan_with_neighbours(double heading) {
  std::vector<dsc::Reading> v = laser_scan(heading);
  dsc::Device device;
  device.max_range_m = 80.0;
  std::vector<float> ranges;
  for (const dsc::Reading& r : v) {
    device.beams.push_back(dsc::Pose2{0.0, 0.0, r.bearing});
    ranges.push_back(static_cast<float>(r.range));
  }
  dsc::BeamEnds ends;
  ends.compute(dsc::Pose2{0.013, -0.021, heading}, device, ranges);
  for (std::size_t b = 0; b < v.size(); ++b) ends.fill(b, v[b]);
  return v;
}

enum class Mode { kRasterize, kCombine, kRecords };

void run_sonar(benchmark::State& state, Mode mode) {
  auto model = make("sonar_cone");
  model->bind(paper_grid());
  dsc::FusionGrid grid(paper_grid());
  const auto pings = sonar_pings();
  std::vector<dsc::CellEvidence> buffer(model->max_cells_per_reading());
  std::vector<dsc::CellUpdate> updates;
  updates.reserve(model->max_cells_per_reading());
  std::size_t i = 0;
  std::size_t cells = 0;
  for (auto _ : state) {
    const std::size_t n =
        model->rasterize(pings[i++ % pings.size()], std::span<dsc::CellEvidence>(buffer));
    const std::span<const dsc::CellEvidence> ev(buffer.data(), n);
    if (mode == Mode::kCombine) grid.apply(ev);
    if (mode == Mode::kRecords) {
      updates.clear();
      grid.apply(0, 0, ev, updates);
    }
    cells += ev.size();
    benchmark::DoNotOptimize(buffer.data());
  }
  state.counters["cells/ping"] =
      benchmark::Counter(static_cast<double>(cells) / static_cast<double>(state.iterations()));
  state.SetItemsProcessed(static_cast<std::int64_t>(cells));
}

void run_laser(benchmark::State& state, Mode mode, bool neighbours = false) {
  auto model = make("laser_beam");
  model->bind(paper_grid());
  dsc::FusionGrid grid(paper_grid());
  const auto scan = neighbours ? laser_scan_with_neighbours : laser_scan;
  const std::vector<std::vector<dsc::Reading>> scans = {scan(0.0), scan(0.7), scan(2.0),
                                                        scan(-1.3)};
  std::vector<dsc::CellEvidence> buffer(model->max_cells_per_reading());
  std::vector<dsc::CellUpdate> updates;
  updates.reserve(model->max_cells_per_reading());
  std::size_t k = 0;
  std::size_t cells = 0;
  for (auto _ : state) {
    for (const dsc::Reading& r : scans[k++ % scans.size()]) {
      const std::size_t n = model->rasterize(r, std::span<dsc::CellEvidence>(buffer));
      const std::span<const dsc::CellEvidence> ev(buffer.data(), n);
      if (mode == Mode::kCombine) grid.apply(ev);
      if (mode == Mode::kRecords) {
        updates.clear();
        grid.apply(0, 0, ev, updates);
      }
      cells += ev.size();
    }
    benchmark::DoNotOptimize(buffer.data());
  }
  state.counters["cells/scan"] =
      benchmark::Counter(static_cast<double>(cells) / static_cast<double>(state.iterations()));
  state.SetItemsProcessed(static_cast<std::int64_t>(cells));
}

void BM_SonarPing_Rasterize(benchmark::State& s) { run_sonar(s, Mode::kRasterize); }
void BM_SonarPing_RasterizeCombine(benchmark::State& s) { run_sonar(s, Mode::kCombine); }
void BM_SonarPing_RasterizeCombineRecords(benchmark::State& s) { run_sonar(s, Mode::kRecords); }
void BM_LaserScan361_Rasterize(benchmark::State& s) { run_laser(s, Mode::kRasterize); }
void BM_LaserScan361_RasterizeCombine(benchmark::State& s) { run_laser(s, Mode::kCombine); }
void BM_LaserScan361_RasterizeCombineRecords(benchmark::State& s) { run_laser(s, Mode::kRecords); }
void BM_LaserScan361Neighbours_Rasterize(benchmark::State& s) {
  run_laser(s, Mode::kRasterize, true);
}
void BM_LaserScan361Neighbours_RasterizeCombine(benchmark::State& s) {
  run_laser(s, Mode::kCombine, true);
}
void BM_LaserScan361Neighbours_RasterizeCombineRecords(benchmark::State& s) {
  run_laser(s, Mode::kRecords, true);
}

BENCHMARK(BM_SonarPing_Rasterize)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SonarPing_RasterizeCombine)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SonarPing_RasterizeCombineRecords)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_LaserScan361_Rasterize)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_LaserScan361_RasterizeCombine)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_LaserScan361_RasterizeCombineRecords)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_LaserScan361Neighbours_Rasterize)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_LaserScan361Neighbours_RasterizeCombine)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_LaserScan361Neighbours_RasterizeCombineRecords)->Unit(benchmark::kMicrosecond);

}  // namespace
