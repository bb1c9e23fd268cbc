// The replay of a real log taken apart (issue 13): each step of what the
// replay does per scan, timed alone on the 1,988 scans of MIT CSAIL with raw
// odometry (mit-csail.clf), in the geometry of bench_mrpt (0.1016 m cells, an
// 80 m grid centred on the first pose, laser_beam with ranges used up to 8 m,
// a range ≥ 32 m a no-echo beam that clears free space):
//  * BM_BeamEnds: dsc::BeamEnds::compute() once per scan and fill() once
//    per beam (the neighbouring returns of the surface rule);
//  * BM_Rasterize: laser_beam's rasterize() of every reading, the readings
//    built beforehand exactly as the replay builds them;
//  * BM_Combine/records:0: FusionGrid::apply() of every reading's evidence
//    into a fresh grid, without records (the evidence made beforehand);
//  * BM_Combine/records:1: the same through apply_into(), one record per
//    update (a run with attribution, or with an indicator that needs every
//    update);
//  * BM_Combine/records:2: through apply_eventful_into(), the records of the
//    eventful updates only (a run whose indicators all say so: the main
//    job's, the CSAIL studies').
// The sum of the parts is the replay without indicators (bench_mrpt's
// BM_Dsc/2, or BM_Dsc/0 with records). Counters give the CPU time per beam
// and per cell update, the figures
// docs/performance.md ("Where the time goes") quotes. The program prints an
// FNV-1a fingerprint of all the evidence, so that a change to the laser
// model can be checked bit for bit against the build before it.
//
// The log: $DSC_CSAIL_LOG, else <shared data>/mit-csail/mit-csail.clf; the
// program says so and exits 0 when it is missing.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <dsc/beam_neighbours.hpp>
#include <dsc/carmen.hpp>
#include <dsc/fusion_grid.hpp>
#include <dsc/params.hpp>
#include <dsc/registry.hpp>
#include <filesystem>
#include <memory>
#include <span>
#include <vector>

#include "csail_log.hpp"

namespace {

// The log, the laser model bound to the grid, and every reading of the
// replay with its evidence, made once.
struct Replay {
  std::vector<dsc::Scan> scans;
  dsc::Device device;
  dsc::GridGeometry geometry;
  std::unique_ptr<dsc::SensorModel> model;
  std::vector<dsc::Reading> readings;
  std::vector<dsc::CellEvidence> evidence;  // all readings', in order
  std::vector<std::size_t> first;           // reading i: evidence[first[i], first[i + 1])
};

// Calls f(reading) for the readings of one scan, built as the replay builds
// them (integrate_scan, core/src/experiment/replay.cpp).
template <class F>
void scan_readings(const dsc::Scan& scan, const dsc::Device& device, dsc::BeamEnds& ends,
                   std::uint32_t& index, F&& f) {
  ends.compute(scan.robot, device, scan.ranges);
  for (std::size_t b = 0; b < scan.ranges.size(); ++b) {
    const double range = scan.ranges[b];
    if (!std::isfinite(range) || range < device.min_range_m) continue;
    dsc::Reading r = ends.reading(b, range, device);
    r.time = scan.time;
    r.index = index++;
    f(r);
  }
}

const Replay& replay() {
  static const Replay r = [] {
    Replay out;
    const csail::Log& log = csail::the_log();
    out.scans = log.scans;
    out.device = log.device;
    out.geometry = log.geometry;
    out.model = csail::laser_model(out.geometry);
    dsc::BeamEnds ends;
    std::uint32_t index = 0;
    for (const dsc::Scan& s : out.scans) {
      scan_readings(s, out.device, ends, index,
                    [&](const dsc::Reading& reading) { out.readings.push_back(reading); });
    }
    std::vector<dsc::CellEvidence> buffer(out.model->max_cells_per_reading());
    for (const dsc::Reading& reading : out.readings) {
      const std::size_t n = out.model->rasterize(reading, buffer);
      out.first.push_back(out.evidence.size());
      out.evidence.insert(out.evidence.end(), buffer.begin(),
                          buffer.begin() + static_cast<std::ptrdiff_t>(n));
    }
    out.first.push_back(out.evidence.size());
    return out;
  }();
  return r;
}

std::span<const dsc::CellEvidence> evidence_of(const Replay& r, std::size_t i) {
  return std::span<const dsc::CellEvidence>(r.evidence)
      .subspan(r.first[i], r.first[i + 1] - r.first[i]);
}

// Per-item costs: CPU time per beam and per cell update of one pass.
void per_item(benchmark::State& state, const Replay& r) {
  const auto passes = static_cast<double>(state.iterations());
  const auto inverse = benchmark::Counter::kIsRate | benchmark::Counter::kInvert;
  state.counters["per_beam"] =
      benchmark::Counter(passes * static_cast<double>(r.readings.size()), inverse);
  state.counters["per_update"] =
      benchmark::Counter(passes * static_cast<double>(r.evidence.size()), inverse);
}

void BM_BeamEnds(benchmark::State& state) {
  const Replay& r = replay();
  dsc::BeamEnds ends;
  for (auto _ : state) {
    std::uint32_t index = 0;
    for (const dsc::Scan& s : r.scans) {
      scan_readings(s, r.device, ends, index,
                    [](const dsc::Reading& reading) { benchmark::DoNotOptimize(reading); });
    }
  }
  per_item(state, r);
}

void BM_Rasterize(benchmark::State& state) {
  const Replay& r = replay();
  std::vector<dsc::CellEvidence> buffer(r.model->max_cells_per_reading());
  for (auto _ : state) {
    for (const dsc::Reading& reading : r.readings) {
      benchmark::DoNotOptimize(r.model->rasterize(reading, buffer));
    }
    benchmark::ClobberMemory();
  }
  per_item(state, r);
}

void BM_Combine(benchmark::State& state) {
  const Replay& r = replay();
  const bool records = state.range(0) >= 1;
  const bool eventful = state.range(0) == 2;
  std::vector<dsc::CellUpdate> out(records ? r.model->max_cells_per_reading() : 0);
  for (auto _ : state) {
    state.PauseTiming();
    auto grid = std::make_unique<dsc::FusionGrid>(r.geometry);
    state.ResumeTiming();
    for (std::size_t i = 0; i + 1 < r.first.size(); ++i) {
      if (eventful) {
        grid->apply_eventful_into(0, static_cast<std::uint32_t>(i), evidence_of(r, i), out);
      } else if (records) {
        grid->apply_into(0, static_cast<std::uint32_t>(i), evidence_of(r, i), out);
      } else {
        grid->apply(evidence_of(r, i));
      }
    }
    benchmark::DoNotOptimize(grid->cells().data());
    state.PauseTiming();
    grid.reset();
    state.ResumeTiming();
  }
  per_item(state, r);
}

BENCHMARK(BM_BeamEnds)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Rasterize)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Combine)->ArgName("records")->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  if (!std::filesystem::exists(csail::log_path())) {
    std::printf("bench_replay_parts: skipped, no log at %s (set DSC_CSAIL_LOG)\n",
                csail::log_path().c_str());
    return 0;
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  const Replay& r = replay();
  // FNV-1a of every evidence entry's bytes.
  const std::uint64_t h = csail::fnv1a(csail::kFnvBasis, r.evidence.data(),
                                       r.evidence.size() * sizeof(dsc::CellEvidence));
  std::printf("log: %s, %zu scans, %zu readings, %zu cell updates; evidence fingerprint %016llx\n",
              csail::log_path().c_str(), r.scans.size(), r.readings.size(), r.evidence.size(),
              static_cast<unsigned long long>(h));
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
