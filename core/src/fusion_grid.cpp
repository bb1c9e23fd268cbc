#include "dsc/fusion_grid.hpp"

#include <algorithm>
#include <bit>
#include <cstddef>
#include <cstring>
#include <stdexcept>
#include <string>

#include "dsc/combine.hpp"

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define DSC_FUSION_X86 1
#else
#define DSC_FUSION_X86 0
#endif

namespace dsc {

namespace {

// The widest loop this CPU runs.
[[nodiscard]] FusionSimd cpu_simd() noexcept {
#if DSC_FUSION_X86
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx2") != 0) return FusionSimd::kAvx2;
#endif
  return FusionSimd::kBaseline;
}

}  // namespace

FusionGrid::FusionGrid(const GridGeometry& geometry)
    : geometry_(geometry),
      cells_(geometry.cell_count()),
      update_counts_(geometry.cell_count(), 0U),
      simd_(cpu_simd()) {}

void FusionGrid::reset() {
  std::fill(cells_.begin(), cells_.end(), CellState{});
  std::fill(update_counts_.begin(), update_counts_.end(), 0U);
  clamped_ = 0;
  total_ = 0;
}

void FusionGrid::set_simd(FusionSimd wanted) noexcept { simd_ = std::min(wanted, cpu_simd()); }

namespace {

// Two doubles in one SSE register (GCC/Clang vector extension; element-wise
// + − * / with IEEE double semantics, exactly as the scalar operators).
using V2 = double __attribute__((vector_size(16)));

// The pairs (O, E) and (Θ, m∅) of a CellState, the evidence pair (o, e) and
// the record fields written together are adjacent in memory.
static_assert(offsetof(CellState, e) == offsetof(CellState, o) + sizeof(double));
static_assert(offsetof(CellState, conflict) == offsetof(CellState, theta) + sizeof(double));
static_assert(offsetof(CellEvidence, e) == offsetof(CellEvidence, o) + sizeof(float));
static_assert(offsetof(CellUpdate, e_before) == offsetof(CellUpdate, o_before) + sizeof(float));
static_assert(offsetof(CellUpdate, o_after) == offsetof(CellUpdate, e_before) + sizeof(float));
static_assert(offsetof(CellUpdate, e_after) == offsetof(CellUpdate, o_after) + sizeof(float));
static_assert(offsetof(CellUpdate, phi_after) == offsetof(CellUpdate, phi_before) + sizeof(float));

[[nodiscard]] inline V2 load2(const double* p) noexcept {
  V2 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline void store2(double* p, V2 v) noexcept { std::memcpy(p, &v, sizeof v); }

// (ev.o, ev.e) converted to double.
[[nodiscard]] inline V2 evidence_pair(const CellEvidence& ev) noexcept {
#if DSC_FUSION_X86
  double bits;  // the two floats o, e
  std::memcpy(&bits, &ev.o, sizeof bits);
  return _mm_cvtps_pd(_mm_castpd_ps(_mm_set_sd(bits)));
#else
  return V2{ev.o, ev.e};
#endif
}

// Any update with 1 − k < kMinOneMinusK has k above this; the exact test is
// only evaluated beyond it.
constexpr double kClampScreen = 0.999;
static_assert(1.0 - kClampScreen > 1e3 * kMinOneMinusK);

struct CellResult {
  double k;      // conflict mass of the Shafer update
  bool clamped;  // 1 − k < kMinOneMinusK
};

// Both rules for one cell and one piece of sensor evidence b (b.∅ = 0,
// b.Θ = 1 − b.O − b.E as CellEvidence::mass()). Shafer: Dempster's rule.
// Smets: the unnormalized rule's non-∅ part is (1 − m∅) times the Shafer
// state, so only m∅ is updated: m∅' = m∅ + (1 − m∅)·k, k the Shafer update's
// conflict (docs/math.md, "The Smets state from the Shafer state"). Con is
// not computed here (see apply()).
//
// Contract: c.shafer() after is bit-identical to dempster_without_con(
// c.shafer(), ev.mass()).mass (checked by test_core_fusion_grid against
// dempster(); c.smets() against an independent chain of smets()). The O
// and E lanes are computed side by side in one register with exactly the
// scalar formulas' operations and order (a.O·(b.O + b.Θ) + a.Θ·b.O in lane
// 0, the E analogue in lane 1); the cross products of k (a.O·b.E, a.E·b.O)
// come from the swapped evidence pair.
inline CellResult combine_cell(CellState& c, const CellEvidence& ev) noexcept {
  const V2 b = evidence_pair(ev);  // (b.O, b.E)
  const V2 b_swapped = __builtin_shufflevector(b, b, 1, 0);
  const double bt = ((V2{1.0, 1.0} - b) - b_swapped)[0];  // (1 − b.O) − b.E
  const V2 bt2 = {bt, bt};
  const V2 keep = b + bt2;  // (b.O + b.Θ, b.E + b.Θ)

  // Shafer (Dempster, combine.hpp): survivors (O, E), Θ, k, O + E + Θ.
  const V2 a = load2(&c.o);
  const double at = c.theta;
  const V2 cross = a * b_swapped;  // (a.O·b.E, a.E·b.O)
  const double k = cross[0] + cross[1];
  const V2 oe = a * keep + V2{at, at} * b;
  const double t = at * bt;
  const double survived = oe[0] + oe[1] + t;
  if (survived > 0.0) [[likely]] {
    store2(&c.o, oe / V2{survived, survived});
    c.theta = t / survived;
  } else {  // nothing survived: vacuous
    store2(&c.o, V2{0.0, 0.0});
    c.theta = 1.0;
  }
  // Smets: m∅' = m∅ + (1 − m∅)·k.
  c.conflict = c.conflict + (1.0 - c.conflict) * k;

  if (k > kClampScreen) [[unlikely]]
    return CellResult{k, 1.0 - k < kMinOneMinusK};
  return CellResult{k, false};
}

// A reading's cells are scattered over a grid of several MB (a laser beam
// steps by a whole row, 32·width bytes, per y step), so most updates miss L1
// and many miss L2. The evidence list says which cells come next: the state
// line and the update counter of the cell kPrefetchAhead entries ahead are
// requested for writing while the current cell is combined. (A hint only;
// results do not depend on it.)
constexpr std::size_t kPrefetchAhead = 16;
inline void prefetch_cell(const CellState* cells, const std::uint32_t* counts,
                          std::uint32_t cell) noexcept {
  __builtin_prefetch(cells + cell, 1, 3);
  __builtin_prefetch(counts + cell, 1, 3);
}

// Which records a loop writes: none (apply() without records), one per
// update in slot i (kAll), or only the eventful ones, compactly: update i's
// record goes to slot n, and n advances by 1 if the update was eventful, else
// by 0, so the next record overwrites a quiet one (kEventful; branch-free).
enum class Records : std::uint8_t { kNone, kAll, kEventful };

// What one loop over a reading works on. `out` is null for Records::kNone;
// otherwise it has one slot per evidence entry.
struct Batch {
  CellState* cells;
  std::uint32_t* counts;
  const CellEvidence* ev;
  std::size_t n;
  CellUpdate* out;
  std::uint32_t reading;
  std::uint16_t sensor;
};

// What a loop over a reading reports: the number of clamped updates and, with
// records, whether any update had a k other than +0, i.e. a record whose
// parked k is not already its Con (con_of_k(+0) = +0; see apply()), and the
// number of records written (the next free slot).
struct Tally {
  std::uint64_t clamped = 0;
  bool conflict = false;
  std::size_t written = 0;
};

// CellUpdate::kEventful of one update: its Con is not +0, or the record's
// Smets m∅ (float) changed. Con = con_of_k(k) = 0 − ln(max(1 − k, ·)) is +0
// exactly when 1 − k rounds to 1 (k = ±0 or k < 2⁻⁵³), so the test needs no
// log. The AVX2 loop computes the same per lane. (Not k ≠ 0 nor the double
// m∅: on firm cells a k of 1e-300 and moves of m∅ in its last double bits,
// which leave Con and the record's m∅ as they are, are common: 25.6 % of the
// CSAIL log's updates against 7.9 % with Con > 0.)
[[nodiscard]] inline bool eventful(double k, float phi_before, float phi_after) noexcept {
  return ((1.0 - k) != 1.0) | (phi_after != phi_before);
}

// One update with its record (in slot tally.written; see Records); `Con` is
// left as k (see apply()).
template <Records kRecords>
inline void update_one(const Batch& b, std::size_t i, Tally& tally) noexcept {
  const CellEvidence& ev = b.ev[i];
  CellState& c = b.cells[ev.cell];
  if constexpr (kRecords != Records::kNone) {
    CellUpdate& u = b.out[tally.written];
    u.cell = ev.cell;
    u.reading = b.reading;
    u.sensor = b.sensor;
    u.o_before = static_cast<float>(c.o);
    u.e_before = static_cast<float>(c.e);
    u.phi_before = static_cast<float>(c.conflict);
    const CellResult d = combine_cell(c, ev);
    u.phi_after = static_cast<float>(c.conflict);
    u.k = static_cast<float>(d.k);
    const bool is_eventful = eventful(d.k, u.phi_before, u.phi_after);
    u.con = d.k;
    u.flags = static_cast<std::uint16_t>((d.clamped ? CellUpdate::kClamped : 0U) |
                                         (is_eventful ? CellUpdate::kEventful : 0U));
    u.o_after = static_cast<float>(c.o);
    u.e_after = static_cast<float>(c.e);
    u.ordinal = ++b.counts[ev.cell];
    u.unused = 0;
    tally.clamped += d.clamped ? 1U : 0U;
    tally.conflict |= std::bit_cast<std::uint64_t>(d.k) != 0U;
    tally.written += kRecords == Records::kAll ? 1U : static_cast<std::size_t>(is_eventful);
  } else {
    const CellResult d = combine_cell(c, ev);
    ++b.counts[ev.cell];
    tally.clamped += d.clamped ? 1U : 0U;
  }
}

// The baseline loop: one cell at a time.
template <Records kRecords>
Tally update_all_baseline(const Batch b) noexcept {
  Tally tally;
  for (std::size_t i = 0; i < b.n; ++i) {
    if (i + kPrefetchAhead < b.n) prefetch_cell(b.cells, b.counts, b.ev[i + kPrefetchAhead].cell);
    update_one<kRecords>(b, i, tally);
  }
  return tally;
}

#if DSC_FUSION_X86

// The AVX2 loop below runs combine_cell() for 2 cells at once: cell j of the
// pair in lanes 2j, 2j + 1 of each register, with the
// same operations in the same order per value as combine_cell(), so results
// are bit-identical to it (every shuffle stays within a cell's 128-bit half;
// no FMA). A group stores nothing and reports false if any of its updates
// needs combine_cell()'s rare branches (nothing survived, or k above
// kClampScreen); the loop then updates those cells one at a time.

#define DSC_AVX2_INLINE __attribute__((target("avx2"), always_inline)) inline

// The two 16-byte halves of a 4-double register at p (lanes 0, 1) and q
// (lanes 2, 3).
DSC_AVX2_INLINE __m256d load2x2(const double* p, const double* q) noexcept {
  return _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(p)), _mm_loadu_pd(q), 1);
}
DSC_AVX2_INLINE void store2x2(double* p, double* q, __m256d v) noexcept {
  _mm_storeu_pd(p, _mm256_castpd256_pd128(v));
  _mm_storeu_pd(q, _mm256_extractf128_pd(v, 1));
}
DSC_AVX2_INLINE void store_float2(float* p, __m128 v) noexcept {
  std::memcpy(p, &v, 2 * sizeof(float));
}

// The records of the two updates i, i + 1 from a pair's registers: a = the
// Shafer (O, E) before and q after, k, and the cell's tails (Shafer Θ, Smets
// m∅) before and after.
// `no_conflict` keeps, per lane, whether every k so far was +0 (all bits 0).
// `ordinals` are the two cells' update counts after the updates. The records
// go to slots tally.written and on, as update_one() places them (Records).
// One store per field or group of adjacent fields (faster than whole
// records as vector stores: docs/fusion-grid.md).
template <Records kRecords>
DSC_AVX2_INLINE void write_pair_records(const Batch& bt_, std::size_t i, __m256d a, __m256d q,
                                        __m256d k, __m256d tail, __m256d new_tail,
                                        const std::uint32_t (&ordinals)[2], __m256i& no_conflict,
                                        Tally& tally) noexcept {
  // The record floats m∅ (before, after) of each cell, as update_one()
  // rounds them, and k in floats (lanes 0, 2).
  const __m128 phis = _mm256_cvtpd_ps(_mm256_unpackhi_pd(tail, new_tail));
  const __m128 kf = _mm256_cvtpd_ps(k);
  // eventful() per lane: 1 − k ≠ 1 (k in lanes 0, 2), or the m∅ float after
  // differs from the one before (lanes 0, 2 of the comparison with the pairs
  // swapped); NEQ_UQ is the scalar !=.
  const __m256d one = _mm256_set1_pd(1.0);
  const int con_bits = _mm256_movemask_pd(_mm256_cmp_pd(one - k, one, _CMP_NEQ_UQ));
  const __m128 phis_swapped = _mm_shuffle_ps(phis, phis, 0b10110001);
  const int phi_bits = _mm_movemask_ps(_mm_cmp_ps(phis, phis_swapped, _CMP_NEQ_UQ));
  const bool ev1 = ((con_bits & 0b0001) != 0) | ((phi_bits & 0b0001) != 0);
  const bool ev2 = ((con_bits & 0b0100) != 0) | ((phi_bits & 0b0100) != 0);
  const __m256i k_zero = _mm256_cmpeq_epi64(_mm256_castpd_si256(k), _mm256_setzero_si256());
  no_conflict = _mm256_and_si256(no_conflict, k_zero);
  // Most pairs of a reading are quiet (92 % of the updates are): then there
  // is nothing to write.
  if constexpr (kRecords == Records::kEventful) {
    if (!(ev1 | ev2)) return;
  }
  const std::size_t slot1 = tally.written;
  const std::size_t slot2 =
      slot1 + (kRecords == Records::kAll ? 1U : static_cast<std::size_t>(ev1));
  tally.written = slot2 + (kRecords == Records::kAll ? 1U : static_cast<std::size_t>(ev2));
  CellUpdate& u1 = bt_.out[slot1];
  CellUpdate& u2 = bt_.out[slot2];
  const __m128d before = _mm_castps_pd(_mm256_cvtpd_ps(a));  // (O, E) floats per cell
  const __m128d after = _mm_castps_pd(_mm256_cvtpd_ps(q));
  u1.cell = bt_.ev[i].cell;
  u2.cell = bt_.ev[i + 1].cell;
  u1.reading = bt_.reading;
  u2.reading = bt_.reading;
  u1.sensor = bt_.sensor;
  u2.sensor = bt_.sensor;
  u1.flags = ev1 ? CellUpdate::kEventful : std::uint16_t{0};
  u2.flags = ev2 ? CellUpdate::kEventful : std::uint16_t{0};
  u1.ordinal = ordinals[0];
  u2.ordinal = ordinals[1];
  u1.unused = 0;
  u2.unused = 0;
  u1.k = _mm_cvtss_f32(kf);
  u2.k = _mm_cvtss_f32(_mm_movehl_ps(kf, kf));
  u1.con = k[0];
  u2.con = k[2];
  const __m128d ba1 = _mm_unpacklo_pd(before, after);
  const __m128d ba2 = _mm_unpackhi_pd(before, after);
  std::memcpy(&u1.o_before, &ba1, sizeof ba1);
  std::memcpy(&u2.o_before, &ba2, sizeof ba2);
  store_float2(&u1.phi_before, phis);
  store_float2(&u2.phi_before, _mm_movehl_ps(phis, phis));
}

// Updates i and i + 1 (AVX2).
template <Records kRecords>
DSC_AVX2_INLINE bool update_pair(const Batch& bt_, std::size_t i, __m256i& no_conflict,
                                 Tally& tally) noexcept {
  const CellEvidence& e1 = bt_.ev[i];
  const CellEvidence& e2 = bt_.ev[i + 1];
  CellState& c1 = bt_.cells[e1.cell];
  CellState& c2 = bt_.cells[e2.cell];
  double bits1;
  double bits2;
  std::memcpy(&bits1, &e1.o, sizeof bits1);
  std::memcpy(&bits2, &e2.o, sizeof bits2);
  const __m256d b = _mm256_cvtps_pd(_mm_castpd_ps(_mm_set_pd(bits2, bits1)));
  const __m256d b_swapped = _mm256_permute_pd(b, 0b0101);
  const __m256d one = _mm256_set1_pd(1.0);
  const __m256d d = (one - b) - b_swapped;  // lanes 0, 2: b.Θ
  const __m256d bt = _mm256_movedup_pd(d);  // b.Θ in every lane of its cell
  const __m256d keep = b + bt;

  const __m256d a = load2x2(&c1.o, &c2.o);
  const __m256d a_tail = load2x2(&c1.theta, &c2.theta);  // (Θ, m∅) per cell
  const __m256d at = _mm256_movedup_pd(a_tail);
  const __m256d cross = a * b_swapped;
  const __m256d k = cross + _mm256_permute_pd(cross, 0b0101);
  const __m256d oe = a * keep + at * b;
  const __m256d t = at * bt;
  const __m256d survived = (oe + _mm256_permute_pd(oe, 0b0101)) + t;
  const __m256d rare = _mm256_or_pd(_mm256_cmp_pd(survived, _mm256_setzero_pd(), _CMP_NGT_UQ),
                                    _mm256_cmp_pd(k, _mm256_set1_pd(kClampScreen), _CMP_GT_OQ));
  if (_mm256_movemask_pd(rare) != 0) [[unlikely]]
    return false;
  const __m256d q = oe / survived;
  // Lanes 0, 2: Θ / survived; lanes 1, 3: m∅ + (1 − m∅)·k (k is in every lane).
  const __m256d new_tail = _mm256_blend_pd(t / survived, a_tail + (one - a_tail) * k, 0b1010);

  const std::uint32_t ordinals[2] = {++bt_.counts[e1.cell], ++bt_.counts[e2.cell]};
  if constexpr (kRecords != Records::kNone) {
    write_pair_records<kRecords>(bt_, i, a, q, k, a_tail, new_tail, ordinals, no_conflict, tally);
  }
  store2x2(&c1.o, &c2.o, q);
  store2x2(&c1.theta, &c2.theta, new_tail);
  return true;
}

// The AVX2 loop: two cells at a time (the cells of a reading are distinct, so
// a group never aliases).
template <Records kRecords>
__attribute__((target("avx2"))) Tally update_all_avx2(const Batch b) noexcept {
  Tally tally;
  __m256i no_conflict = _mm256_set1_epi64x(-1);
  std::size_t i = 0;
  for (; i + 1 < b.n; i += 2) {
    if (i + kPrefetchAhead + 1 < b.n) {
      prefetch_cell(b.cells, b.counts, b.ev[i + kPrefetchAhead].cell);
      prefetch_cell(b.cells, b.counts, b.ev[i + kPrefetchAhead + 1].cell);
    }
    if (!update_pair<kRecords>(b, i, no_conflict, tally)) [[unlikely]] {
      update_one<kRecords>(b, i, tally);
      update_one<kRecords>(b, i + 1, tally);
    }
  }
  if (i < b.n) update_one<kRecords>(b, i, tally);
  tally.conflict |= _mm256_movemask_pd(_mm256_castsi256_pd(no_conflict)) != 0b1111;
  return tally;
}

#endif  // DSC_FUSION_X86

template <Records kRecords>
Tally update_all(const Batch& b, FusionSimd simd) noexcept {
#if DSC_FUSION_X86
  if (simd == FusionSimd::kAvx2) return update_all_avx2<kRecords>(b);
#else
  (void)simd;
#endif
  return update_all_baseline<kRecords>(b);
}

}  // namespace

// Two passes over the reading. The first combines every cell and writes its
// record with the double k parked in the `con` field; the second turns each
// parked k into Con = con_of_k(k) in place, and is skipped when every k was +0
// (then con_of_k(k) = k; most readings). The results are those of dempster()
// exactly; the split only keeps the call to log out of the combination loop,
// where every live register would be spilled around it.
std::size_t FusionGrid::apply(std::uint16_t sensor, std::uint32_t reading,
                              std::span<const CellEvidence> evidence,
                              std::vector<CellUpdate>& out) {
  const std::size_t first = out.size();
  out.resize(first + evidence.size());
  return apply_into(sensor, reading, evidence, std::span<CellUpdate>(out).subspan(first));
}

namespace {

// apply_into() and apply_eventful_into(): the loop, then Con of the records
// written (only when some k was not +0).
template <Records kRecords>
std::size_t apply_records(const Batch& b, FusionSimd simd, const char* caller, std::size_t slots,
                          std::uint64_t& clamped) {
  if (slots < b.n) {
    throw std::length_error(std::string("FusionGrid::") + caller + ": " + std::to_string(slots) +
                            " record slots for " + std::to_string(b.n) + " updates");
  }
  const Tally tally = update_all<kRecords>(b, simd);
  if (tally.conflict) {
    for (std::size_t i = 0; i < tally.written; ++i) b.out[i].con = con_of_k(b.out[i].con);
  }
  clamped += tally.clamped;
  return tally.written;
}

}  // namespace

std::size_t FusionGrid::apply_into(std::uint16_t sensor, std::uint32_t reading,
                                   std::span<const CellEvidence> evidence,
                                   std::span<CellUpdate> out) {
  const Batch b{
      cells_.data(), update_counts_.data(), evidence.data(), evidence.size(), out.data(), reading,
      sensor};
  const std::size_t n = apply_records<Records::kAll>(b, simd_, "apply_into", out.size(), clamped_);
  total_ += evidence.size();
  return n;
}

std::size_t FusionGrid::apply_eventful_into(std::uint16_t sensor, std::uint32_t reading,
                                            std::span<const CellEvidence> evidence,
                                            std::span<CellUpdate> out) {
  const Batch b{
      cells_.data(), update_counts_.data(), evidence.data(), evidence.size(), out.data(), reading,
      sensor};
  const std::size_t n =
      apply_records<Records::kEventful>(b, simd_, "apply_eventful_into", out.size(), clamped_);
  total_ += evidence.size();
  return n;
}

void FusionGrid::apply(std::span<const CellEvidence> evidence) noexcept {
  const Batch b{
      cells_.data(), update_counts_.data(), evidence.data(), evidence.size(), nullptr, 0, 0};
  clamped_ += update_all<Records::kNone>(b, simd_).clamped;
  total_ += evidence.size();
}

}  // namespace dsc
