#include "dsc/fusion_grid.hpp"

#include <algorithm>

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

// Both rules for one cell and one piece of sensor evidence (e.∅ = 0, e sums
// to 1). Shafer: Dempster's rule; Smets: the same products, unnormalized, and
// m∅' = c.∅ + c.O·e.E + c.E·e.O (DESIGN §2). Con is not computed here (see
// apply()); the result's con is 0.
//
// The fields are stored one by one (the Shafer m∅ stays 0 and is not
// rewritten): assigning whole Mass structs made GCC 12 assemble the last two
// doubles through a stack slot with two 8-byte stores and one 16-byte load, a
// store-forwarding stall that took half the loop's time.
inline DempsterResult combine_cell(CellState& c, const Mass& e) noexcept {
  const DempsterResult d = dempster_without_con(c.shafer, e);
  c.shafer.o = d.mass.o;
  c.shafer.e = d.mass.e;
  c.shafer.theta = d.mass.theta;
  Mass& s = c.smets;
  const double phi = s.empty_set + s.o * e.e + s.e * e.o;
  const double o = s.o * e.o + s.o * e.theta + s.theta * e.o;
  const double em = s.e * e.e + s.e * e.theta + s.theta * e.e;
  const double t = s.theta * e.theta;
  s.o = o;
  s.e = em;
  s.theta = t;
  s.empty_set = phi;
  return d;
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
    const DempsterResult d = combine_cell(c, ev.mass());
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
  std::uint64_t clamped = 0;
  for (const CellEvidence& ev : evidence) {
    const DempsterResult d = combine_cell(cells_[ev.cell], ev.mass());
    clamped += d.clamped ? 1U : 0U;
    ++update_counts_[ev.cell];
  }
  clamped_ += clamped;
  total_ += evidence.size();
}

}  // namespace dsc
