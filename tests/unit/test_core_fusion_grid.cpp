// The fusion grid: Shafer and Smets state per cell, CellUpdate records
// (docs/design.md §2), counts, reset, and no allocation per reading.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <new>
#include <numeric>
#include <random>
#include <span>
#include <stdexcept>
#include <vector>

#include "dsc/cell_update.hpp"
#include "dsc/combine.hpp"
#include "dsc/fusion_grid.hpp"
#include "dsc/grid.hpp"
#include "dsc/mass.hpp"

// Counting replacements of the global allocation functions, so that tests can
// assert that a code path allocates nothing (not just that one vector kept
// its buffer).
namespace {
std::atomic<std::uint64_t> g_allocations{0};
}  // namespace

// GCC 12 flags free() of memory from this very operator new as a mismatch
// once it inlines both; the pairing is correct (malloc/free throughout).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t /*n*/) noexcept { std::free(p); }
#pragma GCC diagnostic pop

namespace {

using dsc::CellEvidence;
using dsc::CellUpdate;
using dsc::FusionGrid;
using dsc::FusionSimd;
using dsc::GridGeometry;
using dsc::Mass;
using dsc::Point2;

GridGeometry geometry_4x4() { return GridGeometry(4, 4, 0.5, Point2{0.0, 0.0}); }

TEST(FusionGrid, StartsVacuous) {
  const FusionGrid g(geometry_4x4());
  ASSERT_EQ(g.cells().size(), 16U);
  ASSERT_EQ(g.update_counts().size(), 16U);
  for (const dsc::CellState& c : g.cells()) {
    EXPECT_EQ(c.shafer(), Mass{});
    EXPECT_EQ(c.smets(), Mass{});
    EXPECT_EQ(c.conflict, 0.0);
  }
  for (std::uint32_t n : g.update_counts()) EXPECT_EQ(n, 0U);
  EXPECT_EQ(g.total_updates(), 0U);
  EXPECT_EQ(g.clamped_updates(), 0U);
  EXPECT_EQ(g.geometry(), geometry_4x4());
}

// Three readings into cell 5, dyadic evidence so every Smets value is exact:
//  e1 = {O .5, E .25, Θ .25} on the vacuous cell: k = 0, both states = e1.
//  e2 = e1: k = .5·.25 + .25·.5 = .25, Con = ln(4/3);
//    Smets {O .25+.125+.125 = .5, E 3·.0625 = .1875, Θ .0625, ∅ .25};
//    Shafer = Smets non-∅ / .75 = {O 2/3, E 1/4, Θ 1/12}.
//  e3 = {O .25, E .5, Θ .25}: k = (2/3)(.5) + (1/4)(.25) = 19/48,
//    Con = ln(48/29); Smets ∅ = .25 + .5·.5 + .1875·.25 = .546875,
//    O = .5·.25 + .5·.25 + .0625·.25 = .265625 (17/64),
//    E = .1875·.5 + .1875·.25 + .0625·.5 = .171875 (11/64), Θ = .015625 (1/64);
//    Shafer = {17/29, 11/29, 1/29} (the Smets non-∅ part is 29/64).
// The grid keeps the Smets state as its m∅ (m∅' = m∅ + (1 − m∅)·k: .25, then
// .25 + .75·19/48 = .546875) and gives the rest as (1 − m∅)·Shafer; only the
// first m∅ is exact in doubles (k = 19/48 is not a double).
TEST(FusionGrid, HandSequenceRecordsAndStates) {
  FusionGrid g(geometry_4x4());
  std::vector<CellUpdate> out;
  const CellEvidence e1{5, 0.5F, 0.25F};
  const CellEvidence e3{5, 0.25F, 0.5F};

  EXPECT_EQ(g.apply(2, 10, std::span(&e1, 1), out), 1U);
  ASSERT_EQ(out.size(), 1U);
  EXPECT_EQ(out[0].k, 0.0F);
  EXPECT_EQ(out[0].con, 0.0);
  EXPECT_EQ(out[0].o_before, 0.0F);
  EXPECT_EQ(out[0].o_after, 0.5F);
  EXPECT_EQ(out[0].e_after, 0.25F);
  EXPECT_EQ(out[0].phi_after, 0.0F);

  g.apply(2, 11, std::span(&e1, 1), out);
  ASSERT_EQ(out.size(), 2U);
  EXPECT_EQ(out[1].k, 0.25F);
  EXPECT_NEAR(out[1].con, std::log(4.0 / 3.0), 1e-15);
  EXPECT_EQ(out[1].o_before, 0.5F);
  EXPECT_EQ(out[1].e_before, 0.25F);
  EXPECT_FLOAT_EQ(out[1].o_after, 2.0F / 3.0F);
  EXPECT_EQ(out[1].e_after, 0.25F);
  EXPECT_EQ(out[1].phi_before, 0.0F);
  EXPECT_EQ(out[1].phi_after, 0.25F);
  EXPECT_EQ(g.cell(5).conflict, 0.25);
  EXPECT_NEAR(g.cell(5).smets().o, 0.5, 1e-16);
  EXPECT_NEAR(g.cell(5).smets().e, 0.1875, 1e-16);
  EXPECT_NEAR(g.cell(5).smets().theta, 0.0625, 1e-16);
  EXPECT_EQ(g.cell(5).smets().empty_set, 0.25);
  EXPECT_NEAR(g.cell(5).shafer().o, 2.0 / 3.0, 1e-16);
  EXPECT_NEAR(g.cell(5).shafer().e, 0.25, 1e-16);
  EXPECT_NEAR(g.cell(5).shafer().theta, 1.0 / 12.0, 1e-16);

  g.apply(3, 12, std::span(&e3, 1), out);
  ASSERT_EQ(out.size(), 3U);
  const CellUpdate& u = out[2];
  EXPECT_EQ(u.cell, 5U);
  EXPECT_EQ(u.sensor, 3U);
  EXPECT_EQ(u.reading, 12U);
  EXPECT_EQ(u.flags, CellUpdate::kEventful);  // k > 0
  EXPECT_EQ(out[0].flags, 0U);                // k = 0, m∅ stays 0: quiet
  EXPECT_EQ(out[1].flags, CellUpdate::kEventful);
  EXPECT_EQ(out[0].ordinal, 1U);
  EXPECT_EQ(out[1].ordinal, 2U);
  EXPECT_EQ(u.ordinal, 3U);
  EXPECT_FLOAT_EQ(u.k, 19.0F / 48.0F);
  EXPECT_NEAR(u.con, std::log(48.0 / 29.0), 1e-15);
  EXPECT_FLOAT_EQ(u.o_before, 2.0F / 3.0F);
  EXPECT_EQ(u.e_before, 0.25F);
  EXPECT_FLOAT_EQ(u.o_after, 17.0F / 29.0F);
  EXPECT_FLOAT_EQ(u.e_after, 11.0F / 29.0F);
  EXPECT_EQ(u.phi_before, 0.25F);
  EXPECT_EQ(u.phi_after, 0.546875F);
  EXPECT_NEAR(g.cell(5).conflict, 0.546875, 1e-16);
  EXPECT_NEAR(g.cell(5).smets().o, 0.265625, 1e-16);
  EXPECT_NEAR(g.cell(5).smets().e, 0.171875, 1e-16);
  EXPECT_NEAR(g.cell(5).smets().theta, 0.015625, 1e-16);
  EXPECT_NEAR(g.cell(5).shafer().o, 17.0 / 29.0, 1e-16);
  EXPECT_NEAR(g.cell(5).shafer().e, 11.0 / 29.0, 1e-16);
  EXPECT_NEAR(g.cell(5).shafer().theta, 1.0 / 29.0, 1e-16);

  EXPECT_EQ(g.update_counts()[5], 3U);
  EXPECT_EQ(g.total_updates(), 3U);
  for (std::uint32_t i = 0; i < 16; ++i) {
    if (i != 5) {
      EXPECT_EQ(g.cell(i).shafer(), Mass{}) << i;
    }
  }
}

TEST(FusionGrid, OneRecordPerEvidenceInEvidenceOrderAppended) {
  FusionGrid g(geometry_4x4());
  std::vector<CellUpdate> out(1);  // an earlier record the call must keep
  out[0].cell = 99;
  const std::vector<CellEvidence> reading = {{3, 0.0F, 0.6F}, {7, 0.5F, 0.0F}, {1, 0.0F, 0.6F}};
  EXPECT_EQ(g.apply(1, 42, reading, out), 3U);
  ASSERT_EQ(out.size(), 4U);
  EXPECT_EQ(out[0].cell, 99U);
  EXPECT_EQ(out[1].cell, 3U);
  EXPECT_EQ(out[2].cell, 7U);
  EXPECT_EQ(out[3].cell, 1U);
  for (std::size_t i = 1; i < 4; ++i) {
    EXPECT_EQ(out[i].sensor, 1U);
    EXPECT_EQ(out[i].reading, 42U);
  }
  // Fresh cells: the after masses are the evidence (in float), k = 0.
  EXPECT_EQ(out[1].e_after, 0.6F);
  EXPECT_EQ(out[2].o_after, 0.5F);
  EXPECT_EQ(out[1].k, 0.0F);
  // A second reading on cells 7 and 3 (E .6 against O .5 in cell 7:
  // k = .5·.6 = .3 up to the float rounding of .6).
  const std::vector<CellEvidence> second = {{7, 0.0F, 0.6F}, {3, 0.0F, 0.6F}};
  g.apply(0, 43, second, out);
  ASSERT_EQ(out.size(), 6U);
  EXPECT_EQ(out[4].cell, 7U);
  EXPECT_NEAR(out[4].k, 0.3F, 1e-7F);
  EXPECT_NEAR(out[4].con, -std::log(1.0 - 0.5 * static_cast<double>(0.6F)), 1e-15);
  EXPECT_EQ(out[5].k, 0.0F);  // E after E: no conflict
  const std::vector<std::uint32_t> want = {0, 1, 0, 2, 0, 0, 0, 2, 0, 0, 0, 0, 0, 0, 0, 0};
  EXPECT_TRUE(std::equal(want.begin(), want.end(), g.update_counts().begin()));
  EXPECT_EQ(g.total_updates(), 5U);
  // An empty reading appends nothing.
  EXPECT_EQ(g.apply(0, 44, std::span<const CellEvidence>{}, out), 0U);
  EXPECT_EQ(out.size(), 6U);
}

// apply_into writes the same records as apply, bit for bit, into the
// leading slots of the caller's buffer, leaves the slots after them as they
// were, and refuses a buffer with fewer slots than updates (the grid is then
// unchanged). Cell 7 gets O .5 then E .6: k = .5·.6 = .3 in the second call.
TEST(FusionGrid, ApplyIntoWritesApplysRecordsIntoTheBuffer) {
  FusionGrid a(geometry_4x4());
  FusionGrid b(geometry_4x4());
  const std::vector<CellEvidence> first = {{3, 0.0F, 0.6F}, {7, 0.5F, 0.0F}, {1, 0.0F, 0.6F}};
  const std::vector<CellEvidence> second = {{7, 0.0F, 0.6F}, {3, 0.0F, 0.6F}};
  std::vector<CellUpdate> appended;
  a.apply(1, 42, first, appended);
  a.apply(1, 43, second, appended);
  std::vector<CellUpdate> buffer(6);
  buffer[5].cell = 99;  // beyond the 5 updates: must stay
  std::size_t made = b.apply_into(1, 42, first, buffer);
  made += b.apply_into(1, 43, second, std::span<CellUpdate>(buffer).subspan(made));
  ASSERT_EQ(made, 5U);
  // Bit for bit: the object representation is what is compared.
  // NOLINTNEXTLINE(bugprone-suspicious-memory-comparison)
  ASSERT_EQ(std::memcmp(buffer.data(), appended.data(), 5 * sizeof(CellUpdate)), 0);
  EXPECT_EQ(buffer[5].cell, 99U);
  EXPECT_NEAR(buffer[3].k, 0.3F, 1e-7F);
  EXPECT_EQ(b.total_updates(), 5U);
  std::vector<CellUpdate> small(1);
  EXPECT_THROW(b.apply_into(0, 44, second, small), std::length_error);
  EXPECT_EQ(b.total_updates(), 5U);
  // NOLINTNEXTLINE(bugprone-suspicious-memory-comparison)
  EXPECT_EQ(std::memcmp(&b.cell(7), &a.cell(7), sizeof(dsc::CellState)), 0);
}

// apply_eventful_into writes, for every loop the CPU runs, exactly the
// records of apply_into flagged kEventful, bit for bit and in order, and
// leaves the grid as apply_into does. A random stream with quiet updates
// (agreeing evidence on a cell without the other mass: k = 0, m∅ unchanged),
// conflicting ones and clamped ones (masses up to 1).
TEST(FusionGrid, EventfulRecordsAreTheEventfulSubsetBitForBit) {
  const GridGeometry geo(6, 6, 0.25, Point2{0.0, 0.0});
  FusionGrid full(geo);
  std::vector<FusionGrid> compact;
  for (const FusionSimd simd : {FusionSimd::kBaseline, FusionSimd::kAvx2}) {
    if (simd > full.simd()) continue;
    compact.emplace_back(geo);
    compact.back().set_simd(simd);
  }
  std::vector<std::uint32_t> cells(geo.cell_count());
  std::iota(cells.begin(), cells.end(), 0U);
  std::mt19937_64 rng(77);
  std::uniform_int_distribution<int> count(1, 9);
  std::uniform_int_distribution<int> level(1, 64);  // masses in 64ths, up to 1
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<CellEvidence> reading;
  std::vector<CellUpdate> all(16);
  std::vector<CellUpdate> subset;
  std::vector<CellUpdate> written(16);
  std::size_t quiet = 0;
  std::size_t eventful = 0;
  for (std::uint32_t r = 0; r < 4000; ++r) {
    std::shuffle(cells.begin(), cells.end(), rng);
    reading.clear();
    const int n = count(rng);
    for (int i = 0; i < n; ++i) {
      const std::uint32_t c = cells[static_cast<std::size_t>(i)];
      const bool says_occupied = (c % 3 == 0) != (u(rng) < 0.1);
      const float m = static_cast<float>(level(rng)) / 64.0F;
      reading.push_back(says_occupied ? CellEvidence{c, m, 0.0F} : CellEvidence{c, 0.0F, m});
    }
    const std::size_t made = full.apply_into(2, r, reading, all);
    subset.clear();
    for (std::size_t i = 0; i < made; ++i) {
      if ((all[i].flags & CellUpdate::kEventful) != 0) subset.push_back(all[i]);
    }
    quiet += made - subset.size();
    eventful += subset.size();
    for (FusionGrid& c : compact) {
      const std::size_t w = c.apply_eventful_into(2, r, reading, written);
      ASSERT_EQ(w, subset.size()) << "reading " << r;
      if (w == 0) continue;  // subset.data() may be null: memcmp needs pointers
      ASSERT_EQ(std::memcmp(written.data(), subset.data(), w * sizeof(CellUpdate)), 0)
          << "reading " << r << ", loop " << static_cast<int>(c.simd());
    }
  }
  EXPECT_GT(quiet, 1000U);  // the stream exercises both kinds
  EXPECT_GT(eventful, 1000U);
  for (const FusionGrid& c : compact) {
    EXPECT_EQ(c.total_updates(), full.total_updates());
    EXPECT_EQ(c.clamped_updates(), full.clamped_updates());
    EXPECT_GT(c.clamped_updates(), 0U);
    EXPECT_TRUE(std::ranges::equal(c.update_counts(), full.update_counts()));
    // NOLINTNEXTLINE(bugprone-suspicious-memory-comparison)
    EXPECT_EQ(std::memcmp(c.cells().data(), full.cells().data(), c.cells().size_bytes()), 0);
  }
  std::vector<CellUpdate> small(2);
  const std::vector<CellEvidence> three = {{0, 0.5F, 0.0F}, {1, 0.5F, 0.0F}, {2, 0.5F, 0.0F}};
  EXPECT_THROW((void)compact.front().apply_eventful_into(0, 0, three, small), std::length_error);
}

TEST(FusionGrid, TotalConflictIsClampedCountedAndFinite) {
  // {O 1} then {E 1}: k = 1, nothing survives: the Shafer state becomes
  // vacuous, Con = ln(1/1e-12) = 27.631..., the record is flagged; the Smets
  // state puts everything on ∅.
  FusionGrid g(geometry_4x4());
  std::vector<CellUpdate> out;
  const CellEvidence occ{0, 1.0F, 0.0F};
  const CellEvidence emp{0, 0.0F, 1.0F};
  g.apply(0, 0, std::span(&occ, 1), out);
  g.apply(0, 1, std::span(&emp, 1), out);
  ASSERT_EQ(out.size(), 2U);
  EXPECT_EQ(out[0].flags, 0U);
  EXPECT_EQ(out[1].flags, CellUpdate::kClamped | CellUpdate::kEventful);
  EXPECT_EQ(out[1].k, 1.0F);
  EXPECT_NEAR(out[1].con, 27.631021115928547, 1e-12);
  EXPECT_EQ(out[1].o_before, 1.0F);
  EXPECT_EQ(out[1].o_after, 0.0F);
  EXPECT_EQ(out[1].e_after, 0.0F);
  EXPECT_EQ(out[1].phi_after, 1.0F);
  EXPECT_EQ(g.cell(0).shafer(), Mass{});
  EXPECT_EQ(g.cell(0).smets(), (Mass{0.0, 0.0, 0.0, 1.0}));
  EXPECT_EQ(g.clamped_updates(), 1U);
  // The record-free path counts the same way, and so do all loops, also when
  // the clamped update is one of a pair of cells (the AVX2 loop takes 2 at a
  // time and updates such a pair one cell at a time).
  for (const FusionSimd simd : {FusionSimd::kBaseline, FusionSimd::kAvx2}) {
    FusionGrid h(geometry_4x4());
    h.set_simd(simd);
    h.apply(std::span(&occ, 1));
    h.apply(std::span(&emp, 1));
    EXPECT_EQ(h.clamped_updates(), 1U);
    EXPECT_EQ(h.total_updates(), 2U);
    const std::vector<CellEvidence> occ5 = {
        {0, 1.0F, 0.0F}, {1, 1.0F, 0.0F}, {2, 0.5F, 0.0F}, {3, 0.5F, 0.0F}, {4, 0.5F, 0.0F}};
    const std::vector<CellEvidence> emp5 = {
        {2, 0.0F, 0.5F}, {1, 0.0F, 1.0F}, {0, 0.0F, 0.5F}, {3, 0.0F, 0.5F}, {4, 0.0F, 0.5F}};
    h.apply(occ5);
    std::vector<CellUpdate> recs;
    h.apply(0, 2, emp5, recs);
    ASSERT_EQ(recs.size(), 5U);
    EXPECT_EQ(recs[0].flags, CellUpdate::kEventful);
    EXPECT_EQ(recs[1].flags, CellUpdate::kClamped | CellUpdate::kEventful);
    EXPECT_EQ(recs[2].flags, CellUpdate::kEventful);
    EXPECT_EQ(recs[0].k, 0.25F);
    EXPECT_EQ(recs[1].k, 1.0F);
    EXPECT_EQ(recs[2].k, 0.5F);
    EXPECT_EQ(recs[3].k, 0.25F);
    EXPECT_EQ(recs[4].k, 0.25F);
    EXPECT_EQ(h.clamped_updates(), 2U);
    EXPECT_EQ(h.cell(1).shafer(), Mass{});
    EXPECT_EQ(h.cell(1).smets(), (Mass{0.0, 0.0, 0.0, 1.0}));
  }
}

TEST(FusionGrid, ResetReturnsToVacuous) {
  FusionGrid g(geometry_4x4());
  const std::vector<CellEvidence> r = {{0, 1.0F, 0.0F}, {5, 0.2F, 0.3F}};
  const std::vector<CellEvidence> s = {{0, 0.0F, 1.0F}};
  g.apply(r);
  g.apply(s);
  ASSERT_EQ(g.total_updates(), 3U);
  ASSERT_EQ(g.clamped_updates(), 1U);
  g.reset();
  EXPECT_EQ(g.total_updates(), 0U);
  EXPECT_EQ(g.clamped_updates(), 0U);
  for (const dsc::CellState& c : g.cells()) {
    EXPECT_EQ(c.shafer(), Mass{});
    EXPECT_EQ(c.smets(), Mass{});
    EXPECT_EQ(c.conflict, 0.0);
  }
  for (std::uint32_t n : g.update_counts()) EXPECT_EQ(n, 0U);
  EXPECT_EQ(g.cells().size(), 16U);
}

TEST(FusionGrid, NoAllocationPerReadingOnceTheBufferHasCapacity) {
  const GridGeometry geo = GridGeometry::centered(28.0, 0.1016, Point2{});
  FusionGrid g(geo);
  std::mt19937_64 rng(5);
  // 200 readings of up to 500 cells each, built before measuring.
  std::vector<std::vector<CellEvidence>> readings(200);
  std::uniform_int_distribution<std::uint32_t> start(
      0, static_cast<std::uint32_t>(geo.cell_count() - 501));
  std::uniform_int_distribution<int> len(1, 500);
  for (auto& r : readings) {
    const std::uint32_t s0 = start(rng);
    const int n = len(rng);
    for (int i = 0; i < n; ++i) {
      r.push_back(CellEvidence{s0 + static_cast<std::uint32_t>(i), i % 7 == 0 ? 0.7F : 0.0F,
                               i % 7 == 0 ? 0.0F : 0.3F});
    }
  }
  std::vector<CellUpdate> out;
  out.reserve(500);
  const CellUpdate* data = out.data();
  const std::size_t capacity = out.capacity();
  const std::uint64_t before = g_allocations.load();
  for (int pass = 0; pass < 5; ++pass) {
    for (std::uint32_t i = 0; i < readings.size(); ++i) {
      out.clear();
      g.apply(0, i, readings[i], out);
      ASSERT_EQ(out.size(), readings[i].size());
      ASSERT_EQ(out.data(), data);
      ASSERT_EQ(out.capacity(), capacity);
      g.apply(readings[i]);
    }
  }
  EXPECT_EQ(g_allocations.load(), before) << "FusionGrid::apply allocated";
  // Sanity of the counter itself: a vector growth is counted.
  std::vector<int> v;
  v.push_back(1);
  EXPECT_GT(g_allocations.load(), before);
}

// The identity of docs/design.md §2 through the fusion grid: many readings of several
// cells each into an 8 × 8 grid. Every cell's Shafer state must equal an
// independent chain of dempster() over that cell's evidence (bit for bit: the
// grid must route each evidence to its cell, in order, with no other
// arithmetic), its Smets state (m∅ and (1 − m∅)·Shafer) an independent chain
// of the general rule smets() (1e-12: the grid keeps only m∅ and updates it
// as m∅ + (1 − m∅)·k), and the normalized chain the Shafer state (tolerance
// derivation as in
// test_core_combine: ≤ 2·4·N·2^-53 relative for N ≈ 10^3 updates per cell,
// here 1e-11 absolute). Every record must carry the chain's values. Every
// narrower loop the CPU runs (FusionSimd) must give the same states and
// records, bit for bit, as the default (widest) one.
TEST(FusionGrid, IdentityNormalizedSmetsEqualsShaferThroughTheGrid) {
  const GridGeometry geo(8, 8, 0.25, Point2{-1.0, -1.0});
  FusionGrid g(geo);
  FusionGrid no_records(geo);
  std::vector<FusionGrid> narrow;  // {records, no records} per narrower loop
  for (const FusionSimd simd : {FusionSimd::kBaseline, FusionSimd::kAvx2}) {
    if (simd >= g.simd()) continue;
    for (int i = 0; i < 2; ++i) {
      narrow.emplace_back(geo);
      narrow.back().set_simd(simd);
    }
  }
  std::vector<Mass> shafer(geo.cell_count());
  std::vector<Mass> sm(geo.cell_count());
  std::vector<double> sum_con(geo.cell_count(), 0.0);
  std::vector<std::uint32_t> ordinals(geo.cell_count(), 0U);
  std::vector<std::uint32_t> cells(geo.cell_count());
  std::iota(cells.begin(), cells.end(), 0U);
  std::mt19937_64 rng(2024);
  std::uniform_int_distribution<int> count(1, 8);
  std::uniform_int_distribution<int> level(1, 48);  // masses in 64ths, ≤ .75
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<CellEvidence> reading;
  std::vector<CellUpdate> out;
  out.reserve(8);
  std::vector<CellUpdate> narrow_out;
  narrow_out.reserve(8);
  std::size_t updates = 0;
  for (std::uint32_t r = 0; r < 10000; ++r) {
    std::shuffle(cells.begin(), cells.end(), rng);  // distinct cells per reading
    reading.clear();
    const int n = count(rng);
    for (int i = 0; i < n; ++i) {
      const std::uint32_t c = cells[static_cast<std::size_t>(i)];
      // Even cells are occupied, odd ones empty; 15% of readings disagree.
      const bool says_occupied = (c % 2 == 0) != (u(rng) < 0.15);
      const float m = static_cast<float>(level(rng)) / 64.0F;
      reading.push_back(says_occupied ? CellEvidence{c, m, 0.0F} : CellEvidence{c, 0.0F, m});
    }
    out.clear();
    ASSERT_EQ(g.apply(7, r, reading, out), reading.size());
    no_records.apply(reading);
    for (std::size_t j = 0; j < narrow.size(); j += 2) {
      narrow_out.clear();
      narrow[j].apply(7, r, reading, narrow_out);
      narrow[j + 1].apply(reading);
      ASSERT_EQ(narrow_out.size(), out.size());
      ASSERT_EQ(std::memcmp(narrow_out.data(), out.data(), out.size() * sizeof(CellUpdate)), 0);
    }
    for (std::size_t i = 0; i < reading.size(); ++i) {
      const CellEvidence& ev = reading[i];
      const Mass before = shafer[ev.cell];
      const double phi_before = sm[ev.cell].empty_set;
      const dsc::DempsterResult d = dsc::dempster(before, ev.mass());
      shafer[ev.cell] = d.mass;
      sm[ev.cell] = dsc::smets(sm[ev.cell], ev.mass());
      sum_con[ev.cell] += d.con;
      const CellUpdate& rec = out[i];
      // Eventful: Con ≠ +0 (the reference's dempster()) or the m∅ float changed.
      const bool eventful =
          std::bit_cast<std::uint64_t>(d.con) != 0U ||
          static_cast<float>(sm[ev.cell].empty_set) != static_cast<float>(phi_before);
      ASSERT_EQ(rec.flags, eventful ? CellUpdate::kEventful : 0U);
      ASSERT_EQ(rec.ordinal, ++ordinals[ev.cell]);
      ASSERT_EQ(rec.cell, ev.cell);
      ASSERT_EQ(rec.sensor, 7U);
      ASSERT_EQ(rec.reading, r);
      ASSERT_EQ(rec.k, static_cast<float>(d.k));
      ASSERT_EQ(rec.con, d.con);
      ASSERT_EQ(rec.o_before, static_cast<float>(before.o));
      ASSERT_EQ(rec.e_before, static_cast<float>(before.e));
      ASSERT_EQ(rec.o_after, static_cast<float>(d.mass.o));
      ASSERT_EQ(rec.e_after, static_cast<float>(d.mass.e));
      ASSERT_NEAR(rec.phi_before, phi_before, 1e-7);
      ASSERT_NEAR(rec.phi_after, sm[ev.cell].empty_set, 1e-7);
      ++updates;
    }
  }
  ASSERT_EQ(g.total_updates(), updates);
  for (std::uint32_t c = 0; c < geo.cell_count(); ++c) {
    const dsc::CellState& s = g.cell(c);
    EXPECT_EQ(s.shafer(), shafer[c]) << c;
    EXPECT_EQ(no_records.cell(c).shafer(), s.shafer()) << c;  // both paths, same bits
    EXPECT_EQ(no_records.cell(c).smets(), s.smets()) << c;
    // Bit-identity (a −0 against a +0 must fail), hence memcmp.
    // NOLINTNEXTLINE(bugprone-suspicious-memory-comparison)
    EXPECT_EQ(std::memcmp(&no_records.cell(c), &s, sizeof s), 0) << c;
    for (const FusionGrid& n : narrow) {
      // NOLINTNEXTLINE(bugprone-suspicious-memory-comparison)
      EXPECT_EQ(std::memcmp(&n.cell(c), &s, sizeof s), 0) << c;
    }
    EXPECT_NEAR(s.smets().o, sm[c].o, 1e-12) << c;
    EXPECT_NEAR(s.smets().e, sm[c].e, 1e-12) << c;
    EXPECT_NEAR(s.smets().theta, sm[c].theta, 1e-12) << c;
    EXPECT_NEAR(s.smets().empty_set, sm[c].empty_set, 1e-12) << c;
    // Regime check: the non-∅ Smets mass e^-ΣCon is a normal double.
    ASSERT_LT(sum_con[c], 600.0) << c;
    const Mass n = dsc::normalize(sm[c]);
    EXPECT_NEAR(n.o, s.shafer().o, 1e-11) << c;
    EXPECT_NEAR(n.e, s.shafer().e, 1e-11) << c;
    EXPECT_NEAR(n.theta, s.shafer().theta, 1e-11) << c;
    EXPECT_NEAR(s.shafer().sum(), 1.0, 1e-15) << c;
    EXPECT_GT(g.update_counts()[c], 500U) << c;  // ~10^4·4.5/64 ≈ 700 each
  }
  EXPECT_EQ(g.clamped_updates(), 0U);
}

}  // namespace

namespace {

// The Smets m∅ the grid keeps, against an independent formula: the non-∅ mass
// of the unnormalized rule is Π(1 − kᵢ) = exp(−Σ Con) over the cell's updates
// (Con = −ln(1 − k), paper Eq. 1), so m∅ = 1 − exp(−Σ Con), Σ Con summed from
// the records. The grid's m∅' = m∅ + (1 − m∅)·k shrinks an error by (1 − k)
// per step and adds ≤ 2 roundings (2⁻⁵³ absolute), and exp(−Σ Con) carries
// Σ Con's own rounding: 1e-12 is a safe bound over 400 updates. Once Σ Con
// exceeds ln(2⁵³) ≈ 36.7, m∅ is within 2⁻⁵³ of 1 and stays there, smets()'s
// non-∅ masses are below 2⁻⁵³, and the Shafer state goes on (a normalized,
// firm state that evidence keeps moving).
TEST(FusionGrid, SmetsConflictIsOneMinusExpOfMinusSumCon) {
  for (const FusionSimd simd : {FusionSimd::kBaseline, FusionSimd::kAvx2}) {
    FusionGrid g(geometry_4x4());
    g.set_simd(simd);
    std::vector<CellUpdate> out;
    double sum_con = 0.0;
    double last_phi = 0.0;
    for (std::uint32_t r = 0; r < 400; ++r) {
      // Two cells per reading so that the AVX2 loop takes them as a pair;
      // cell 3 alternates occupied / empty evidence, cell 9 only agrees.
      const CellEvidence pair[2] = {
          r % 2 == 0 ? CellEvidence{3, 0.6F, 0.0F} : CellEvidence{3, 0.0F, 0.6F},
          CellEvidence{9, 0.3F, 0.0F}};
      out.clear();
      ASSERT_EQ(g.apply(0, r, pair, out), 2U);
      sum_con += out[0].con;
      const double phi = g.cell(3).conflict;
      ASSERT_GE(phi, last_phi) << r;  // m∅ never decreases
      last_phi = phi;
      ASSERT_NEAR(phi, 1.0 - std::exp(-sum_con), 1e-12) << r;
      ASSERT_EQ(out[0].phi_after, static_cast<float>(phi)) << r;
      ASSERT_EQ(g.cell(9).conflict, 0.0) << r;  // agreeing evidence: k = 0
    }
    EXPECT_GT(sum_con, 40.0);
    // 1 − 2⁻⁵³ (the double below 1) or 1: m∅ + (1 − m∅)·k rounds to 1 only
    // for k > 1/2.
    EXPECT_GE(g.cell(3).conflict, 1.0 - 0x1p-53);
    EXPECT_EQ(out[0].phi_after, 1.0F);
    const Mass sm = g.cell(3).smets();
    EXPECT_LE(sm.o + sm.e + sm.theta, 0x1p-53);
    EXPECT_EQ(sm.empty_set, g.cell(3).conflict);
    const Mass s = g.cell(3).shafer();
    EXPECT_NEAR(s.sum(), 1.0, 1e-15);
    // Θ has shrunk to (near) 0; mO and mE go on alternating (the last
    // evidence, r = 399, was empty).
    EXPECT_LT(s.theta, 1e-50);
    EXPECT_GT(s.e, 0.5);
    EXPECT_GT(s.o, 0.05);
  }
}

}  // namespace
