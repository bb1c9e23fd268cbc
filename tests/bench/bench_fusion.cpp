// Benchmark of the fusion-grid update (issue 2, item 7): one reading's cell
// evidence combined into both states of a 276 × 276 grid (28 m at 0.1016 m,
// the paper's grid), with and without emitting CellUpdate records.
//
// The evidence is synthetic and built once, outside the timed loop: a robot
// drives along the x axis of a 2.4 m wide corridor (walls at y = ±1.2 m, which
// is what the range readings hit); at each of kPoses poses it takes
//  * a 16-ping sonar ring (pings every 22.5°, Murphy's cone: R = 10 m,
//    β = 15°, tolerance 0.5 m, Max_occupied 0.98; Region II empty evidence,
//    Region I occupied evidence), and
//  * a 361-beam laser scan over 180° (0.5° apart), each beam a ray of empty
//    evidence 0.3 up to the hit and occupied evidence 0.7 at the hit cell.
// The real sensor models are plugins (sensors/); these footprints only need to
// have the right size and a realistic mix of agreeing and conflicting evidence.
//
// Items processed = cell updates, so the "items_per_second" column is cell
// updates per second. Each iteration applies one whole scan (16 or 361
// readings) at the next pose; after the last pose the grid is reset with the
// timer paused, so the states stay those of a realistic run.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "dsc/cell_update.hpp"
#include "dsc/fusion_grid.hpp"
#include "dsc/grid.hpp"
#include "dsc/mass.hpp"

namespace {

using dsc::CellEvidence;
using dsc::GridGeometry;
using dsc::Point2;

constexpr int kPoses = 100;            // poses along the corridor, 0.1 m apart
constexpr double kHalfWidth = 1.2;     // corridor walls at y = ±1.2 m
constexpr double kCorridorEnd = 12.0;  // end wall at x = 12 m
constexpr double kPi = std::numbers::pi;

// Range along direction a from p to the first corridor wall (or max_range).
double corridor_range(Point2 p, double a, double max_range) {
  double r = max_range;
  const double dx = std::cos(a);
  const double dy = std::sin(a);
  if (dy > 1e-12) r = std::min(r, (kHalfWidth - p.y) / dy);
  if (dy < -1e-12) r = std::min(r, (-kHalfWidth - p.y) / dy);
  if (dx > 1e-12) r = std::min(r, (kCorridorEnd - p.x) / dx);
  return r;
}

// Murphy's sonar cone over the cells whose centres lie in it (DESIGN §3).
std::vector<CellEvidence> sonar_cone(const GridGeometry& g, Point2 p, double axis, double s) {
  constexpr double kR = 10.0;
  constexpr double kBeta = 15.0 * kPi / 180.0;
  constexpr double kTol = 0.5;
  constexpr double kMaxOcc = 0.98;
  const double reach = std::min(kR, s + kTol);
  std::vector<CellEvidence> out;
  const dsc::CellCoord lo = g.cell_of(Point2{p.x - reach, p.y - reach});
  const dsc::CellCoord hi = g.cell_of(Point2{p.x + reach, p.y + reach});
  for (int y = std::max(lo.y, 0); y <= std::min(hi.y, g.height() - 1); ++y) {
    for (int x = std::max(lo.x, 0); x <= std::min(hi.x, g.width() - 1); ++x) {
      const Point2 c = g.center(dsc::CellCoord{x, y});
      const double r = std::hypot(c.x - p.x, c.y - p.y);
      if (r > reach || r < 1e-9) continue;
      const double alpha =
          std::abs(std::remainder(std::atan2(c.y - p.y, c.x - p.x) - axis, 2.0 * kPi));
      if (alpha > kBeta) continue;
      const double w = ((kR - r) / kR + (kBeta - alpha) / kBeta) / 2.0;
      CellEvidence ev;
      ev.cell = g.index(dsc::CellCoord{x, y});
      if (std::abs(r - s) <= kTol) {
        ev.o = static_cast<float>(w * kMaxOcc);  // Region I
      } else {
        ev.e = static_cast<float>(w);  // Region II
      }
      out.push_back(ev);
    }
  }
  return out;
}

// A laser beam: empty evidence along the ray, occupied evidence at the hit.
// Sampling the ray every resolution/8 and dropping repeats visits each cell
// once (a straight ray cannot re-enter a convex cell).
std::vector<CellEvidence> laser_beam(const GridGeometry& g, Point2 p, double a, double s) {
  std::vector<CellEvidence> out;
  const double step = g.resolution() / 8.0;
  const int n = static_cast<int>(s / step);
  for (int i = 0; i <= n; ++i) {
    const double t = i * step;
    const auto cell = g.index_of(Point2{p.x + t * std::cos(a), p.y + t * std::sin(a)});
    if (!cell) break;
    if (!out.empty() && out.back().cell == *cell) continue;
    out.push_back(CellEvidence{*cell, 0.0F, 0.3F});
  }
  if (!out.empty()) out.back() = CellEvidence{out.back().cell, 0.7F, 0.0F};
  return out;
}

struct Scan {
  std::vector<std::vector<CellEvidence>> readings;
  std::size_t cells = 0;  // total evidence entries of the scan
};

struct Workload {
  GridGeometry geometry = GridGeometry::centred(28.0, 0.1016, Point2{0.0, 0.0});
  std::vector<Scan> sonar;  // one 16-ping ring per pose
  std::vector<Scan> laser;  // one 361-beam scan per pose
  std::size_t max_scan_cells = 0;

  Workload() {
    for (int i = 0; i < kPoses; ++i) {
      const Point2 p{-3.0 + 0.1 * i, 0.05 * std::sin(0.3 * i)};
      const double heading = 0.02 * std::sin(0.1 * i);
      Scan ring;
      for (int k = 0; k < 16; ++k) {
        const double axis = heading + k * (2.0 * kPi / 16.0);
        ring.readings.push_back(sonar_cone(geometry, p, axis, corridor_range(p, axis, 10.0)));
      }
      Scan scan;
      for (int k = 0; k <= 360; ++k) {
        const double a = heading - kPi / 2.0 + k * (kPi / 360.0);
        scan.readings.push_back(laser_beam(geometry, p, a, corridor_range(p, a, 8.0)));
      }
      for (Scan* sc : {&ring, &scan}) {
        for (const auto& r : sc->readings) sc->cells += r.size();
        max_scan_cells = std::max(max_scan_cells, sc->cells);
      }
      sonar.push_back(std::move(ring));
      laser.push_back(std::move(scan));
    }
  }
};

const Workload& workload() {
  static const Workload w;
  return w;
}

// state.range(0): 1 = emit CellUpdate records into a reused buffer, 0 = not.
void run_scans(benchmark::State& state, const std::vector<Scan>& scans) {
  const Workload& w = workload();
  dsc::FusionGrid grid(w.geometry);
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
}

void BM_SonarRing(benchmark::State& state) { run_scans(state, workload().sonar); }
void BM_LaserScan(benchmark::State& state) { run_scans(state, workload().laser); }

// Every cell of the grid once, in index order, with a fixed mix of evidence:
// the memory-friendliest case, for comparison with the footprints above.
void BM_DenseGrid(benchmark::State& state) {
  const Workload& w = workload();
  dsc::FusionGrid grid(w.geometry);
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

BENCHMARK(BM_SonarRing)->ArgName("records")->Arg(0)->Arg(1);
BENCHMARK(BM_LaserScan)->ArgName("records")->Arg(0)->Arg(1);
BENCHMARK(BM_DenseGrid)->ArgName("records")->Arg(0)->Arg(1);
