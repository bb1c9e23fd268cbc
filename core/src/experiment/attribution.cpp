// Conflict attribution (attribution.hpp, docs/attribution.md).
#include "dsc/attribution.hpp"

#include <fmt/core.h>

#include <algorithm>

#include "dsc/accumulators.hpp"
#include "dsc/combine.hpp"
#include "dsc/map_error.hpp"

namespace dsc {

std::string blame_file(const std::string& sensor) { return fmt::format("blame_{}.png", sensor); }

ShadowStates::ShadowStates(std::size_t sensors, std::size_t cells)
    : sensors_(sensors), cells_(cells), state_(sensors * cells), counts_(sensors * cells, 0) {}

void ShadowStates::apply(std::uint16_t sensor, std::span<const CellEvidence> evidence,
                         std::span<const CellUpdate> fused) noexcept {
  ShadowCell* base = state_.data() + static_cast<std::size_t>(sensor) * cells_;
  std::uint32_t* counts = counts_.data() + static_cast<std::size_t>(sensor) * cells_;
  for (std::size_t i = 0; i < evidence.size(); ++i) {
    ShadowCell& c = base[evidence[i].cell];
    const DempsterResult r = dempster(shadow_mass(c), evidence[i].mass());
    c.o = r.mass.o;
    c.e = r.mass.e;
    c.theta = r.mass.theta;
    c.self_con += r.con;
    c.fused_con += fused[i].con;
    ++counts[evidence[i].cell];
  }
}

double cross_conflict(std::span<const Mass> masses) noexcept {
  if (masses.empty()) return 0.0;
  Mass acc = masses[0];
  double x = 0.0;
  for (std::size_t i = 1; i < masses.size(); ++i) {
    const DempsterResult r = dempster(acc, masses[i]);
    x += r.con;
    acc = r.mass;
  }
  return x;
}

void blame_shares(std::span<const double> self, double cross, std::span<double> out) noexcept {
  double total = 0.0;
  for (const double s : self) total += s;
  const double n = static_cast<double>(self.size());
  for (std::size_t s = 0; s < self.size(); ++s) {
    const double w = total > 0.0 ? self[s] / total : 1.0 / n;
    out[s] = self[s] + cross * w;
  }
}

int judge(std::span<const double> shares, double ratio) noexcept {
  for (std::size_t s = 0; s < shares.size(); ++s) {
    if (!(shares[s] > 0.0)) continue;
    bool dominates = true;
    for (std::size_t t = 0; t < shares.size(); ++t) {
      if (t != s && !(shares[s] >= ratio * shares[t] && shares[s] > shares[t])) dominates = false;
    }
    if (dominates) return static_cast<int>(s);
  }
  return kUndecided;
}

int strict_argmax(std::span<const double> values) noexcept {
  int best = kUndecided;
  double top = 0.0;
  bool tie = false;
  for (std::size_t s = 0; s < values.size(); ++s) {
    if (best == kUndecided || values[s] > top) {
      best = static_cast<int>(s);
      top = values[s];
      tie = false;
    } else if (values[s] == top) {
      tie = true;
    }
  }
  return tie ? kUndecided : best;
}

namespace {

std::uint8_t label_of(int verdict) {
  return verdict == kUndecided ? kBlameUndecided : static_cast<std::uint8_t>(1 + verdict);
}

// The cells of the region of `start` in a w × h grid: the cells marked 1 in
// `marks` connected to it (4- or 8-`connectivity`), each marked 2 as it is
// taken, in ascending order in `cells`. `stack` is scratch.
void flood_region(std::vector<std::uint8_t>& marks, int w, int h, int connectivity,
                  std::uint32_t start, std::vector<std::uint32_t>& stack,
                  std::vector<std::uint32_t>& cells) {
  marks[start] = 2;
  stack.assign(1, start);
  while (!stack.empty()) {
    const std::uint32_t c = stack.back();
    stack.pop_back();
    cells.push_back(c);
    const int cx = static_cast<int>(c % static_cast<std::uint32_t>(w));
    const int cy = static_cast<int>(c / static_cast<std::uint32_t>(w));
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if ((dx == 0 && dy == 0) || (connectivity == 4 && dx != 0 && dy != 0)) continue;
        const int x = cx + dx;
        const int y = cy + dy;
        if (x < 0 || y < 0 || x >= w || y >= h) continue;
        const auto m = static_cast<std::uint32_t>(y * w + x);
        if (marks[m] == 1) {
          marks[m] = 2;
          stack.push_back(m);
        }
      }
    }
  }
  std::sort(cells.begin(), cells.end());
}

// Judges every region of conflicted cells (marks == 1, those of regions
// ≥ rule.min_region_cells) by the sum of its cells' shares (`shares`: n per
// cell), in the order of each region's first cell; fills r.regions,
// r.region_blame, r.blamed_cells and r.undecided_cells.
void judge_regions(const ShadowStates& shadows, const GridGeometry& geometry,
                   const AttributionRule& rule, std::span<const double> shares,
                   std::vector<std::uint8_t>& marks, AttributionResult& r) {
  const std::size_t n = shadows.sensors();
  const auto cells = static_cast<std::uint32_t>(shadows.cells());
  std::vector<std::uint32_t> stack;
  for (std::uint32_t start = 0; start < cells; ++start) {
    if (marks[start] != 1) continue;
    BlameRegion region;
    region.shares.assign(n, 0.0);
    region.fused.assign(n, 0.0);
    flood_region(marks, geometry.width(), geometry.height(), rule.connectivity, start, stack,
                 region.cells);
    for (const std::uint32_t c : region.cells) {
      for (std::size_t s = 0; s < n; ++s) {
        region.shares[s] += shares[static_cast<std::size_t>(c) * n + s];
        region.fused[s] += shadows.at(s, c).fused_con;
      }
    }
    region.verdict = judge(region.shares, rule.ratio);
    const std::uint8_t label = label_of(region.verdict);
    for (const std::uint32_t c : region.cells) r.region_blame[c] = label;
    if (region.verdict == kUndecided) {
      r.undecided_cells += region.cells.size();
    } else {
      r.blamed_cells[static_cast<std::size_t>(region.verdict)] += region.cells.size();
    }
    r.regions.push_back(std::move(region));
  }
}

}  // namespace

AttributionResult attribute(const ShadowStates& shadows, const GridGeometry& geometry,
                            const AttributionRule& rule) {
  const std::size_t n = shadows.sensors();
  const std::size_t cells = shadows.cells();
  AttributionResult r;
  r.self.assign(n, 0.0);
  r.fused.assign(n, 0.0);
  r.score.assign(n, 0.0);
  r.blamed_cells.assign(n, 0);
  r.cell_blame.assign(cells, kBlameNone);
  r.region_blame.assign(cells, kBlameNone);
  r.cross_map.assign(cells, 0.0F);

  // Per cell: S, F, X, the shares b (kept for the regions) and the cell rule.
  std::vector<double> shares(cells * n, 0.0);
  std::vector<std::uint8_t> conflicted(cells, 0);
  std::vector<Mass> masses(n);
  std::vector<double> self(n);
  std::vector<double> total_shares(n, 0.0);
  for (std::uint32_t c = 0; c < cells; ++c) {
    double fused = 0.0;
    std::size_t seen = 0;
    for (std::size_t s = 0; s < n; ++s) {
      const ShadowCell& sc = shadows.at(s, c);
      masses[s] = shadow_mass(sc);
      self[s] = sc.self_con;
      fused += sc.fused_con;
      r.self[s] += sc.self_con;
      r.fused[s] += sc.fused_con;
      if (shadows.updates(s, c) > 0) ++seen;
    }
    if (seen == 0) continue;
    const double x = seen > 1 ? cross_conflict(masses) : 0.0;
    r.cross += x;
    r.cross_map[c] = static_cast<float>(x);
    std::span<double> b(shares.data() + static_cast<std::size_t>(c) * n, n);
    blame_shares(self, x, b);
    for (std::size_t s = 0; s < n; ++s) total_shares[s] += b[s];
    if (fused >= rule.threshold && fused > 0.0) {
      conflicted[c] = 1;
      r.cell_blame[c] = label_of(judge(b, rule.ratio));
    }
  }
  double all = 0.0;
  for (const double v : total_shares) all += v;
  for (std::size_t s = 0; s < n; ++s) r.score[s] = all > 0.0 ? total_shares[s] / all : 0.0;
  r.verdict = judge(r.score, rule.ratio);

  // Regions: the conflicted cells of regions ≥ min_region_cells
  // (keep_large_regions), then each region labelled by a flood fill in cell
  // order, so regions come in the order of their first cell.
  std::vector<std::uint32_t> scratch;
  keep_large_regions(conflicted, geometry.width(), geometry.height(), rule.connectivity,
                     rule.min_region_cells, scratch);
  judge_regions(shadows, geometry, rule, shares, conflicted, r);
  return r;
}

double shadow_error(const ShadowStates& shadows, std::span<const std::size_t> use,
                    const LabelMap& truth, std::span<const std::uint32_t> only) {
  double sum = 0.0;
  const auto one = [&](std::uint32_t c) {
    const CellLabel label = truth.labels[c];
    if (label == CellLabel::unknown) return;
    bool seen = false;
    Mass m;
    for (const std::size_t s : use) {
      if (shadows.updates(s, c) == 0) continue;
      m = seen ? dempster(m, shadow_mass(shadows.at(s, c))).mass : shadow_mass(shadows.at(s, c));
      seen = true;
    }
    if (seen) sum += cell_error(m, label);
  };
  if (only.empty()) {
    for (std::uint32_t c = 0; c < shadows.cells(); ++c) one(c);
  } else {
    for (const std::uint32_t c : only) one(c);
  }
  return sum;
}

std::vector<std::size_t> advise(int verdict, std::size_t sensors) {
  std::vector<std::size_t> use;
  for (std::size_t s = 0; s < sensors; ++s) {
    if (static_cast<int>(s) != verdict || sensors == 1) use.push_back(s);
  }
  return use;
}

AttributionOutcome attribution_outcome(const ShadowStates& shadows, const AttributionResult& result,
                                       const LabelMap& truth) {
  const std::size_t n = shadows.sensors();
  AttributionOutcome o;
  o.rule = result.verdict;
  o.larger_con = strict_argmax(result.fused);
  for (std::size_t s = 0; s < n; ++s) {
    const std::size_t one[] = {s};
    o.error.push_back(shadow_error(shadows, one, truth));
  }
  o.truth = strict_argmax(o.error);
  for (const BlameRegion& region : result.regions) {
    RegionOutcome ro;
    ro.cells = region.cells.size();
    for (std::size_t s = 0; s < n; ++s) {
      const std::size_t one[] = {s};
      ro.error.push_back(shadow_error(shadows, one, truth, region.cells));
    }
    ro.truth = strict_argmax(ro.error);
    ro.rule = region.verdict;
    ro.larger_con = strict_argmax(region.fused);
    o.regions.push_back(std::move(ro));
  }
  o.cells.assign(n, CellCounts{});
  for (std::uint32_t c = 0; c < shadows.cells(); ++c) {
    const CellLabel label = truth.labels[c];
    for (std::size_t s = 0; s < n; ++s) {
      const bool blamed = result.region_blame[c] == 1 + s;
      const bool wrong = label != CellLabel::unknown && shadows.updates(s, c) > 0 &&
                         cell_error(shadow_mass(shadows.at(s, c)), label) > kWrongCellError;
      o.cells[s].blamed += blamed ? 1 : 0;
      o.cells[s].wrong += wrong ? 1 : 0;
      o.cells[s].both += blamed && wrong ? 1 : 0;
    }
  }
  return o;
}

}  // namespace dsc
