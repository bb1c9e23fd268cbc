// Combination rules over Θ = {O, E} and the conflict Con (docs/design.md §2, paper Eq. 1).
//
// All functions are inline: they are the innermost loop of the fusion grid.
#pragma once

#include <algorithm>
#include <cmath>

#include "dsc/mass.hpp"

namespace dsc {

// 1 − k is clamped to at least this value before taking the log, so that
// total conflict (k = 1) gives the finite Con = ln(1/ε) ≈ 27.63 instead of
// inf. (The masses never divide by 1 − k itself; see dempster().) A clamped
// update is reported as such (CellUpdate::kClamped).
inline constexpr double kMinOneMinusK = 1e-12;

// The conflict mass k of two normalized masses: the products that fall on ∅.
[[nodiscard]] inline double conflict_k(const Mass& a, const Mass& b) noexcept {
  return a.o * b.e + a.e * b.o;
}

// Con = ln(1/(1−k)) (paper Eq. 1), with 1 − k clamped at kMinOneMinusK.
// Computed as 0 − ln(max(1 − k, ε)); k = 0 (no conflict, most updates)
// returns 0 without calling log. Both give +0 rather than −ln(1) = −0 when
// there is no conflict, so no "-0" reaches sums, maxima or CSV files; every
// other value is bit-identical to −ln(max(1 − k, ε)).
[[nodiscard]] inline double con_of_k(double k) noexcept {
  if (k == 0.0) return 0.0;
  return 0.0 - std::log(std::max(1.0 - k, kMinOneMinusK));
}

struct DempsterResult {
  Mass mass;             // normalized combination, m∅ = 0
  double k = 0.0;        // conflict mass before normalization, in [0, 1]
  double con = 0.0;      // ln(1/(1−k)), finite
  bool clamped = false;  // 1 − k was below kMinOneMinusK
};

// Dempster's rule for two normalized masses (their m∅ is ignored, taken as 0):
//   k = a.O·b.E + a.E·b.O
//   O = (a.O·b.O + a.O·b.Θ + a.Θ·b.O)/(1−k), E likewise, Θ = a.Θ·b.Θ/(1−k),
// with the agreeing products of O computed as a.O·(b.O + b.Θ) + a.Θ·b.O
// (E likewise): the same sum, factored, for one multiplication less (the
// result may differ from the unfactored form in the last bit).
// The divisor is computed as the sum of the surviving products
// (O + E + Θ before division), which equals 1 − k exactly in real arithmetic
// for normalized inputs. It is NOT computed as 1 − k: with 1 − k the rounding
// error of a state's sum is multiplied by 1/(1−k) on every update, so a cell
// that keeps receiving conflicting evidence (k ≈ 0.8 repeatedly) drifts
// geometrically away from Σ = 1 (masses > 1 after a few dozen updates were
// observed). Dividing by the survivors' own sum renormalizes each update.
// Con uses k: Con = con_of_k(k) = ln(1/max(1−k, kMinOneMinusK)); `clamped` is
// set when 1 − k < kMinOneMinusK (near-total conflict). If nothing survived
// (e.g. {O:1} ⊕ {E:1}) the result is vacuous, mΘ = 1.
[[nodiscard]] inline DempsterResult dempster(const Mass& a, const Mass& b) noexcept;

// dempster() without Con (left 0): the masses, k and the clamp flag. For
// callers that compute Con = con_of_k(k) later or not at all (the fusion grid
// computes it after storing the states, so that nothing else is live across
// the call to log).
[[nodiscard]] inline DempsterResult dempster_without_con(const Mass& a, const Mass& b) noexcept {
  DempsterResult r;
  r.k = conflict_k(a, b);
  const double o = a.o * (b.o + b.theta) + a.theta * b.o;
  const double e = a.e * (b.e + b.theta) + a.theta * b.e;
  const double t = a.theta * b.theta;
  const double survived = o + e + t;  // = 1 − k
  r.clamped = 1.0 - r.k < kMinOneMinusK;
  // Nothing survived (then o = e = t = 0): divide by 1 instead and put all
  // mass on Θ — no belief. Selects, not a branch.
  const bool none = !(survived > 0.0);
  const double divisor = none ? 1.0 : survived;
  r.mass = Mass{o / divisor, e / divisor, none ? 1.0 : t / divisor, 0.0};
  return r;
}

inline DempsterResult dempster(const Mass& a, const Mass& b) noexcept {
  DempsterResult r = dempster_without_con(a, b);
  r.con = con_of_k(r.k);
  return r;
}

// Smets' unnormalized conjunctive rule (TBM). Each focal product goes to the
// intersection of its sets; everything that falls on ∅ accumulates in m∅:
//   ∅ = a.∅·(b.∅+b.O+b.E+b.Θ) + (a.O+a.E+a.Θ)·b.∅ + a.O·b.E + a.E·b.O
//   O = a.O·b.O + a.O·b.Θ + a.Θ·b.O,  E likewise,  Θ = a.Θ·b.Θ,
// O computed as a.O·(b.O + b.Θ) + a.Θ·b.O (E likewise), as in dempster().
// For sensor evidence (b.∅ = 0, b sums to 1) this is m∅' = a.∅ + k.
[[nodiscard]] inline Mass smets(const Mass& a, const Mass& b) noexcept {
  Mass r;
  r.o = a.o * (b.o + b.theta) + a.theta * b.o;
  r.e = a.e * (b.e + b.theta) + a.theta * b.e;
  r.theta = a.theta * b.theta;
  r.empty_set = a.empty_set * (b.empty_set + b.o + b.e + b.theta) +
                (a.o + a.e + a.theta) * b.empty_set + a.o * b.e + a.e * b.o;
  return r;
}

// The Shafer mass of a Smets mass: divide the non-∅ part by 1 − m∅ (computed
// as the sum of the non-∅ masses). A mass entirely on ∅ normalizes to vacuous.
[[nodiscard]] inline Mass normalize(const Mass& m) noexcept {
  const double s = m.o + m.e + m.theta;
  if (!(s > 0.0)) return Mass{};
  return Mass{m.o / s, m.e / s, m.theta / s, 0.0};
}

}  // namespace dsc
