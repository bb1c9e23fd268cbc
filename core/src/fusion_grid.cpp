#include "dsc/fusion_grid.hpp"

#include <algorithm>
#include <cstddef>
#include <cstring>

#include "dsc/combine.hpp"

namespace dsc {

FusionGrid::FusionGrid(const GridGeometry& geometry)
    : geometry_(geometry),
      cells_(geometry.cell_count()),
      update_counts_(geometry.cell_count(), 0U) {}

void FusionGrid::reset() {
  std::fill(cells_.begin(), cells_.end(), CellState{});
  std::fill(update_counts_.begin(), update_counts_.end(), 0U);
  clamped_ = 0;
  total_ = 0;
}

namespace {

// Two doubles in one SSE register (GCC/Clang vector extension; element-wise
// + − * / with IEEE double semantics, exactly as the scalar operators).
using V2 = double __attribute__((vector_size(16)));

// The pairs (O, E) and (Θ, ∅) of a Mass, as adjacent doubles.
static_assert(offsetof(Mass, e) == offsetof(Mass, o) + sizeof(double));
static_assert(offsetof(Mass, empty_set) == offsetof(Mass, theta) + sizeof(double));
[[nodiscard]] inline V2 load_pair(const Mass& m, std::size_t offset) noexcept {
  V2 v;
  std::memcpy(&v, reinterpret_cast<const unsigned char*>(&m) + offset, sizeof v);
  return v;
}
inline void store_pair(Mass& m, std::size_t offset, V2 v) noexcept {
  std::memcpy(reinterpret_cast<unsigned char*>(&m) + offset, &v, sizeof v);
}
constexpr std::size_t kOE = offsetof(Mass, o);
constexpr std::size_t kThetaEmpty = offsetof(Mass, theta);

struct CellResult {
  double k;      // conflict mass of the Shafer update
  bool clamped;  // 1 − k < kMinOneMinusK
};

// Both rules for one cell and one piece of sensor evidence (e.∅ = 0, e sums
// to 1). Shafer: Dempster's rule; Smets: the same products, unnormalized, and
// m∅' = c.∅ + c.O·e.E + c.E·e.O (DESIGN §2). Con is not computed here (see
// apply()).
//
// Contract: bit-identical to c.shafer = dempster_without_con(c.shafer,
// e.mass()).mass and c.smets = smets(c.smets, e.mass()) (checked by
// test_core_fusion_grid against dempster()/smets()). The O and E lanes are
// computed side by side in one register with exactly the scalar formulas'
// operations and order (a.O·b.O + a.O·b.Θ + a.Θ·b.O in lane 0, the E
// analogue in lane 1), which halves the instruction count of the loop that
// GCC otherwise assembles with many shuffles. The cross products of k and ∅
// (a.O·b.E, a.E·b.O) come from the swapped evidence pair.
inline CellResult combine_cell(CellState& c, const CellEvidence& ev) noexcept {
  const double bo = ev.o;
  const double be = ev.e;
  const double bt = 1.0 - bo - be;  // as CellEvidence::mass()
  const V2 b = {bo, be};
  const V2 b_swapped = {be, bo};
  const V2 bt2 = {bt, bt};

  // Shafer (Dempster, combine.hpp): survivors (O, E), Θ, k, 1/(O + E + Θ).
  const V2 a = load_pair(c.shafer, kOE);
  const double at = c.shafer.theta;
  const V2 at2 = {at, at};
  const V2 cross = a * b_swapped;  // (a.O·b.E, a.E·b.O)
  const double k = cross[0] + cross[1];
  const V2 oe = a * b + a * bt2 + at2 * b;
  const double t = at * bt;
  const double survived = oe[0] + oe[1] + t;
  const bool none = !(survived > 0.0);  // nothing survived: vacuous result
  const double divisor = none ? 1.0 : survived;
  store_pair(c.shafer, kOE, oe / V2{divisor, divisor});
  c.shafer.theta = none ? 1.0 : t / divisor;

  // Smets (smets(), combine.hpp, with b.∅ = 0).
  const V2 s = load_pair(c.smets, kOE);
  const V2 s_tail = load_pair(c.smets, kThetaEmpty);  // (Θ, ∅)
  const double st = s_tail[0];
  const V2 st2 = {st, st};
  const V2 s_cross = s * b_swapped;  // (s.O·b.E, s.E·b.O)
  const double phi = s_tail[1] + s_cross[0] + s_cross[1];
  store_pair(c.smets, kOE, s * b + s * bt2 + st2 * b);
  store_pair(c.smets, kThetaEmpty, V2{st * bt, phi});

  return CellResult{k, 1.0 - k < kMinOneMinusK};
}

// A reading's cells are scattered over a grid of several MB (a laser beam
// steps by a whole row, 64·width bytes, per y step), so most updates miss L1
// and many miss L2; the loop is bound by that latency, not by arithmetic.
// The evidence list says which cells come next: the state line and the
// update counter of the cell kPrefetchAhead entries ahead are requested for
// writing while the current cell is combined. (A hint only; results do not
// depend on it.)
constexpr std::size_t kPrefetchAhead = 16;
inline void prefetch_cell(const CellState* cells, const std::uint32_t* counts,
                          std::uint32_t cell) noexcept {
  __builtin_prefetch(cells + cell, 1, 3);
  __builtin_prefetch(counts + cell, 1, 3);
}

}  // namespace

// Two passes over the reading. The first combines every cell and writes its
// record with the double k parked in the `con` field; the second turns each
// parked k into Con = con_of_k(k) in place. The results are those of
// dempster() exactly; the split only keeps the call to log out of the
// combination loop, where every live register would be spilled around it.
std::size_t FusionGrid::apply(std::uint16_t sensor, std::uint32_t reading,
                              std::span<const CellEvidence> evidence,
                              std::vector<CellUpdate>& out) {
  const std::size_t first = out.size();
  std::uint64_t clamped = 0;
  for (const CellEvidence& ev : evidence) {
    CellState& c = cells_[ev.cell];
    CellUpdate u;
    u.cell = ev.cell;
    u.reading = reading;
    u.sensor = sensor;
    u.o_before = static_cast<float>(c.shafer.o);
    u.e_before = static_cast<float>(c.shafer.e);
    u.phi_before = static_cast<float>(c.smets.empty_set);
    const CellResult d = combine_cell(c, ev);
    u.k = static_cast<float>(d.k);
    u.con = d.k;  // parked; replaced by Con below
    u.flags = d.clamped ? CellUpdate::kClamped : std::uint16_t{0};
    u.o_after = static_cast<float>(c.shafer.o);
    u.e_after = static_cast<float>(c.shafer.e);
    u.phi_after = static_cast<float>(c.smets.empty_set);
    clamped += d.clamped ? 1U : 0U;
    ++update_counts_[ev.cell];
    out.push_back(u);
  }
  for (auto it = out.begin() + static_cast<std::ptrdiff_t>(first); it != out.end(); ++it) {
    it->con = con_of_k(it->con);
  }
  clamped_ += clamped;
  total_ += evidence.size();
  return evidence.size();
}

void FusionGrid::apply(std::span<const CellEvidence> evidence) noexcept {
  // Local copies of the storage pointers: combine_cell's stores (memcpy, i.e.
  // through unsigned char) could otherwise alias the vectors' own members and
  // force a reload of both pointers per cell.
  CellState* const cells = cells_.data();
  std::uint32_t* const counts = update_counts_.data();
  const CellEvidence* const ev = evidence.data();
  const std::size_t n = evidence.size();
  std::uint64_t clamped = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (i + kPrefetchAhead < n) prefetch_cell(cells, counts, ev[i + kPrefetchAhead].cell);
    const CellResult d = combine_cell(cells[ev[i].cell], ev[i]);
    clamped += d.clamped ? 1U : 0U;
    ++counts[ev[i].cell];
  }
  clamped_ += clamped;
  total_ += n;
}

}  // namespace dsc
