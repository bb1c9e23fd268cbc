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
// m∅' = c.∅ + c.O·e.E + c.E·e.O (DESIGN §2).
inline DempsterResult combine_cell(CellState& c, const Mass& e) noexcept {
  const DempsterResult d = dempster(c.shafer, e);
  c.shafer = d.mass;
  Mass& s = c.smets;
  const double phi = s.empty_set + s.o * e.e + s.e * e.o;
  const double o = s.o * e.o + s.o * e.theta + s.theta * e.o;
  const double em = s.e * e.e + s.e * e.theta + s.theta * e.e;
  const double t = s.theta * e.theta;
  s = Mass{o, em, t, phi};
  return d;
}

}  // namespace

std::size_t FusionGrid::apply(std::uint16_t sensor, std::uint32_t reading,
                              std::span<const CellEvidence> evidence,
                              std::vector<CellUpdate>& out) {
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
    u.con = d.con;
    u.flags = d.clamped ? CellUpdate::kClamped : std::uint16_t{0};
    u.o_after = static_cast<float>(c.shafer.o);
    u.e_after = static_cast<float>(c.shafer.e);
    u.phi_after = static_cast<float>(c.smets.empty_set);
    clamped_ += d.clamped ? 1U : 0U;
    ++update_counts_[ev.cell];
    out.push_back(u);
  }
  total_ += evidence.size();
  return evidence.size();
}

void FusionGrid::apply(std::span<const CellEvidence> evidence) noexcept {
  for (const CellEvidence& ev : evidence) {
    const DempsterResult d = combine_cell(cells_[ev.cell], ev.mass());
    clamped_ += d.clamped ? 1U : 0U;
    ++update_counts_[ev.cell];
  }
  total_ += evidence.size();
}

}  // namespace dsc
