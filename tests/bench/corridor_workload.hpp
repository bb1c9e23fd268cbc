// The synthetic workload shared by the benchmarks (bench_fusion,
// bench_indicators): a robot drives along the x axis of a 2.4 m wide corridor
// (walls at y = ±1.2 m, end wall at x = 12 m, which is what the readings hit);
// at each of kCorridorPoses poses, 0.1 m apart, it takes
//  * a 16-ping sonar ring (pings every 22.5°, Murphy's cone: R = 10 m,
//    β = 15°, tolerance 0.5 m, Max_occupied 0.98; Region II empty evidence,
//    Region I occupied evidence), and
//  * a 361-beam laser scan over 180° (0.5° apart), each beam a ray of empty
//    evidence 0.3 up to the hit and occupied evidence 0.7 at the hit cell,
// on the paper's 276 × 276 grid (28 m at 0.1016 m). The real sensor models are
// plugins (sensors/); these footprints only need the right size and a
// realistic mix of agreeing and conflicting evidence. Built once, outside any
// timed loop.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "dsc/grid.hpp"
#include "dsc/mass.hpp"

namespace dsc::bench {

inline constexpr int kCorridorPoses = 100;

// The evidence of each reading of one scan.
using ScanEvidence = std::vector<std::vector<CellEvidence>>;

struct CorridorRun {
  GridGeometry geometry = GridGeometry::centered(28.0, 0.1016, Point2{0.0, 0.0});
  std::vector<ScanEvidence> sonar;  // one 16-ping ring per pose
  std::vector<ScanEvidence> laser;  // one 361-beam scan per pose
};

namespace corridor_detail {

constexpr double kHalfWidth = 1.2;
constexpr double kCorridorEnd = 12.0;
constexpr double kPi = std::numbers::pi;

// Range along direction a from p to the first corridor wall (or max_range).
inline double corridor_range(Point2 p, double a, double max_range) {
  double r = max_range;
  const double dx = std::cos(a);
  const double dy = std::sin(a);
  if (dy > 1e-12) r = std::min(r, (kHalfWidth - p.y) / dy);
  if (dy < -1e-12) r = std::min(r, (-kHalfWidth - p.y) / dy);
  if (dx > 1e-12) r = std::min(r, (kCorridorEnd - p.x) / dx);
  return r;
}

// Murphy's sonar cone over the cells whose centres lie in it (docs/design.md §3).
inline std::vector<CellEvidence> sonar_cone(const GridGeometry& g, Point2 p, double axis,
                                            double s) {
  constexpr double kR = 10.0;
  constexpr double kBeta = 15.0 * kPi / 180.0;
  constexpr double kTol = 0.5;
  constexpr double kMaxOcc = 0.98;
  const double reach = std::min(kR, s + kTol);
  std::vector<CellEvidence> out;
  const CellCoord lo = g.cell_of(Point2{p.x - reach, p.y - reach});
  const CellCoord hi = g.cell_of(Point2{p.x + reach, p.y + reach});
  for (int y = std::max(lo.y, 0); y <= std::min(hi.y, g.height() - 1); ++y) {
    for (int x = std::max(lo.x, 0); x <= std::min(hi.x, g.width() - 1); ++x) {
      const Point2 c = g.center(CellCoord{x, y});
      const double r = std::hypot(c.x - p.x, c.y - p.y);
      if (r > reach || r < 1e-9) continue;
      const double alpha =
          std::abs(std::remainder(std::atan2(c.y - p.y, c.x - p.x) - axis, 2.0 * kPi));
      if (alpha > kBeta) continue;
      const double w = ((kR - r) / kR + (kBeta - alpha) / kBeta) / 2.0;
      CellEvidence ev;
      ev.cell = g.index(CellCoord{x, y});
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
inline std::vector<CellEvidence> laser_beam(const GridGeometry& g, Point2 p, double a, double s) {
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

}  // namespace corridor_detail

// The whole run: kCorridorPoses sonar rings and laser scans.
inline CorridorRun corridor_run() {
  using namespace corridor_detail;
  CorridorRun run;
  for (int i = 0; i < kCorridorPoses; ++i) {
    const Point2 p{-3.0 + 0.1 * i, 0.05 * std::sin(0.3 * i)};
    const double heading = 0.02 * std::sin(0.1 * i);
    ScanEvidence ring;
    for (int k = 0; k < 16; ++k) {
      const double axis = heading + k * (2.0 * kPi / 16.0);
      ring.push_back(sonar_cone(run.geometry, p, axis, corridor_range(p, axis, 10.0)));
    }
    ScanEvidence scan;
    for (int k = 0; k <= 360; ++k) {
      const double a = heading - kPi / 2.0 + k * (kPi / 360.0);
      scan.push_back(laser_beam(run.geometry, p, a, corridor_range(p, a, 8.0)));
    }
    run.sonar.push_back(std::move(ring));
    run.laser.push_back(std::move(scan));
  }
  return run;
}

}  // namespace dsc::bench
