// Belief masses and combination rules (docs/design.md §2, paper Eq. 1).
//
// Values are worked out by hand in the comments. Tolerances: a combination is
// a handful of products and sums of non-negative numbers (no cancellation) and
// one division, so each mass component carries a relative error of a few
// units of 2^-53 ≈ 1.1e-16; 1e-15 absolute covers one combination of masses
// ≤ 1, and the long-sequence bound is derived where it is used.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "dsc/combine.hpp"
#include "dsc/mass.hpp"

namespace {

using dsc::dempster;
using dsc::DempsterResult;
using dsc::kMinOneMinusK;
using dsc::Mass;
using dsc::smets;

constexpr double kTol = 1e-15;

Mass om(double o) { return Mass{o, 0.0, 1.0 - o, 0.0}; }  // {O o, Θ 1−o}
Mass em(double e) { return Mass{0.0, e, 1.0 - e, 0.0}; }  // {E e, Θ 1−e}

void expect_mass_near(const Mass& got, const Mass& want, double tol, const char* what = "") {
  EXPECT_NEAR(got.o, want.o, tol) << what;
  EXPECT_NEAR(got.e, want.e, tol) << what;
  EXPECT_NEAR(got.theta, want.theta, tol) << what;
  EXPECT_NEAR(got.empty_set, want.empty_set, tol) << what;
}

bool finite(const Mass& m) {
  return std::isfinite(m.o) && std::isfinite(m.e) && std::isfinite(m.theta) &&
         std::isfinite(m.empty_set);
}

// A random normalized mass (m∅ = 0): o, e, Θ uniform on the simplex
// (sorted uniforms). Θ is 1 − o − e computed as the evidence is, ≥ 0.
Mass random_mass(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  double a = u(rng);
  double b = u(rng);
  if (a > b) std::swap(a, b);
  return Mass{a, b - a, 1.0 - a - (b - a), 0.0};
}

// A random Smets mass with all four parts (for the general conjunctive rule).
Mass random_smets_mass(std::mt19937_64& rng) {
  std::exponential_distribution<double> x(1.0);
  const double p[4] = {x(rng), x(rng), x(rng), x(rng)};
  const double s = p[0] + p[1] + p[2] + p[3];
  return Mass{p[0] / s, p[1] / s, p[2] / s, p[3] / s};
}

TEST(Mass, DefaultIsVacuous) {
  const Mass m;
  EXPECT_EQ(m.theta, 1.0);
  EXPECT_EQ(m.o, 0.0);
  EXPECT_EQ(m.e, 0.0);
  EXPECT_EQ(m.empty_set, 0.0);
  EXPECT_EQ(m.sum(), 1.0);
}

TEST(CellEvidence, MassHasThetaFromFloatsAndNoEmptySet) {
  // 0.5 and 0.25 are exact in float: Θ = 1 − 0.5 − 0.25 = 0.25 exactly.
  const dsc::CellEvidence ev{7, 0.5F, 0.25F};
  EXPECT_EQ(ev.mass(), (Mass{0.5, 0.25, 0.25, 0.0}));
  // 0.6F is 0.60000002384185791...; Θ is computed in double from that value.
  const dsc::CellEvidence ev2{0, 0.6F, 0.0F};
  EXPECT_EQ(ev2.mass().theta, 1.0 - static_cast<double>(0.6F));
  EXPECT_EQ(ev2.mass().empty_set, 0.0);
}

// --- Murphy's book vectors (docs/design.md §3) ------------------------------------

TEST(Dempster, MurphyAgreeingOccupied) {
  // {O .4, Θ .6} ⊕ {O .6, Θ .4}: k = 0;
  // O = .4·.6 + .4·.4 + .6·.6 = .24 + .16 + .36 = .76, Θ = .6·.4 = .24.
  const DempsterResult r = dempster(om(0.4), om(0.6));
  EXPECT_EQ(r.k, 0.0);
  EXPECT_EQ(r.con, 0.0);
  EXPECT_FALSE(r.clamped);
  expect_mass_near(r.mass, Mass{0.76, 0.0, 0.24, 0.0}, kTol);
}

TEST(Dempster, MurphyConflictingOccupiedEmpty) {
  // {O .4, Θ .6} ⊕ {E .6, Θ .4}: k = .4·.6 = .24, 1 − k = .76;
  // O = .4·.4/.76 = .16/.76 = .210526..., E = .6·.6/.76 = .36/.76 = .473684...,
  // Θ = .6·.4/.76 = .24/.76 = .315789... (the book's {O .21, E .47, Θ .32});
  // Con = ln(1/.76) = .274436845...
  const DempsterResult r = dempster(om(0.4), em(0.6));
  EXPECT_NEAR(r.k, 0.24, kTol);
  EXPECT_NEAR(r.mass.o, 0.16 / 0.76, kTol);
  EXPECT_NEAR(r.mass.e, 0.36 / 0.76, kTol);
  EXPECT_NEAR(r.mass.theta, 0.24 / 0.76, kTol);
  EXPECT_NEAR(r.mass.o, 0.2105263157894737, kTol);
  EXPECT_NEAR(r.mass.e, 0.4736842105263158, kTol);
  EXPECT_NEAR(r.mass.theta, 0.3157894736842105, kTol);
  EXPECT_NEAR(r.mass.o, 0.21, 0.005);  // the book's rounded values
  EXPECT_NEAR(r.mass.e, 0.47, 0.005);
  EXPECT_NEAR(r.mass.theta, 0.32, 0.005);
  EXPECT_EQ(r.mass.empty_set, 0.0);
  EXPECT_NEAR(r.con, std::log(1.0 / 0.76), kTol);
  EXPECT_NEAR(r.con, 0.2744368457017603, kTol);
  EXPECT_FALSE(r.clamped);
}

TEST(Smets, MurphyConflictingKeepsTheConflictOnTheEmptySet) {
  // Same pair, unnormalized: ∅ = k = .24, O = .16, E = .36, Θ = .24.
  const Mass r = smets(om(0.4), em(0.6));
  expect_mass_near(r, Mass{0.16, 0.36, 0.24, 0.24}, kTol);
  // Normalizing divides the non-∅ part by 1 − .24 = .76: Dempster's result.
  expect_mass_near(dsc::normalize(r), dempster(om(0.4), em(0.6)).mass, kTol);
}

// --- Con ---------------------------------------------------------------------

TEST(Con, OfKIsLnOneOverOneMinusK) {
  EXPECT_EQ(dsc::con_of_k(0.0), 0.0);
  EXPECT_NEAR(dsc::con_of_k(0.5), std::log(2.0), kTol);         // ln 2 = .693147...
  EXPECT_NEAR(dsc::con_of_k(0.75), 2.0 * std::log(2.0), kTol);  // ln 4
  EXPECT_NEAR(dsc::con_of_k(1.0 - 1e-6), 6.0 * std::log(10.0), 1e-9);
  // Total conflict: 1 − k is clamped at 1e-12, Con = ln(1e12) = 12·ln 10.
  EXPECT_NEAR(dsc::con_of_k(1.0), 27.631021115928547, 1e-12);
  EXPECT_NEAR(dsc::con_of_k(1.0), std::log(1.0 / kMinOneMinusK), 1e-12);
  EXPECT_EQ(dsc::con_of_k(1.5), dsc::con_of_k(1.0));  // beyond 1: still clamped
}

TEST(Con, NoConflictIsPositiveZero) {
  // −ln(1) would be −0, which prints as "-0"; Con of no conflict is +0, also
  // when k is so small that 1 − k rounds to 1.
  EXPECT_FALSE(std::signbit(dsc::con_of_k(0.0)));
  EXPECT_FALSE(std::signbit(dsc::con_of_k(1e-20)));
  EXPECT_EQ(dsc::con_of_k(1e-20), 0.0);
  EXPECT_FALSE(std::signbit(dempster(om(0.4), om(0.6)).con));
}

TEST(Dempster, WithoutConIsDempsterWithConZero) {
  std::mt19937_64 rng(99);
  for (int i = 0; i < 1000; ++i) {
    const Mass a = random_mass(rng);
    const Mass b = random_mass(rng);
    const DempsterResult full = dempster(a, b);
    const DempsterResult part = dsc::dempster_without_con(a, b);
    EXPECT_EQ(part.mass, full.mass);
    EXPECT_EQ(part.k, full.k);
    EXPECT_EQ(part.clamped, full.clamped);
    EXPECT_EQ(part.con, 0.0);
    EXPECT_EQ(dsc::con_of_k(part.k), full.con);
  }
}

// The precise property: k = a.O·b.E + a.E·b.O = 0, hence Con = 0, whenever
// the two masses have no opposing focal elements (a.O·b.E = 0 and
// a.E·b.O = 0). For two identical masses k = 2·a.O·a.E, so Con of identical
// masses is 0 exactly when the mass has no O/E split — and only then.
TEST(Con, ZeroWhenNoOpposingFocalElements) {
  for (double a : {0.0, 0.1, 0.4, 0.5, 0.9, 1.0}) {
    const DempsterResult ro = dempster(om(a), om(a));  // {O a, Θ 1−a} twice
    EXPECT_EQ(ro.k, 0.0) << a;
    EXPECT_EQ(ro.con, 0.0) << a;
    const DempsterResult re = dempster(em(a), em(a));  // {E a, Θ 1−a} twice
    EXPECT_EQ(re.k, 0.0) << a;
    EXPECT_EQ(re.con, 0.0) << a;
    // Different masses without opposing elements: {O a} with {O b} or vacuous.
    EXPECT_EQ(dempster(om(a), om(0.3)).con, 0.0) << a;
    EXPECT_EQ(dempster(em(a), Mass{}).con, 0.0) << a;
    // Smets: nothing falls on ∅ either.
    EXPECT_EQ(smets(om(a), om(a)).empty_set, 0.0) << a;
  }
}

TEST(Con, IdenticalMassesWithAnOESplitConflict) {
  // {O .5, E .5} twice: k = 2·.5·.5 = .5, Con = ln 2; O = E = .25/.5 = .5.
  const Mass m{0.5, 0.5, 0.0, 0.0};
  const DempsterResult r = dempster(m, m);
  EXPECT_EQ(r.k, 0.5);
  EXPECT_NEAR(r.con, std::log(2.0), kTol);
  expect_mass_near(r.mass, Mass{0.5, 0.5, 0.0, 0.0}, kTol);
  // {O .2, E .3, Θ .5} twice: k = 2·.2·.3 = .12.
  const Mass n{0.2, 0.3, 0.5, 0.0};
  EXPECT_NEAR(dempster(n, n).k, 0.12, kTol);
}

// --- Smets m∅ for sensor evidence ------------------------------------------

TEST(Smets, EmptySetFormulaForSensorEvidence) {
  // m∅' = c.∅ + c.O·e.E + c.E·e.O with dyadic values, so every product and
  // sum is exact in binary and the equalities are exact:
  // c = {∅ .25, O .25, E .25, Θ .25}, e = {O .5, E .25, Θ .25}:
  //   ∅ = .25 + .25·.25 + .25·.5 = .4375
  //   O = .25·.5 + .25·.25 + .25·.5 = .3125
  //   E = .25·.25 + .25·.25 + .25·.25 = .1875
  //   Θ = .25·.25 = .0625           (sum 1)
  const Mass c{0.25, 0.25, 0.25, 0.25};
  const Mass e{0.5, 0.25, 0.25, 0.0};
  EXPECT_EQ(smets(c, e), (Mass{0.3125, 0.1875, 0.0625, 0.4375}));
  // c = {∅ .5, O .5}, e = {E .75, Θ .25}: ∅ = .5 + .5·.75 = .875, O = .5·.25.
  EXPECT_EQ(smets(Mass{0.5, 0.0, 0.0, 0.5}, em(0.75)), (Mass{0.125, 0.0, 0.0, 0.875}));
}

TEST(Smets, GeneralRuleWithEmptySetOnBothSides) {
  // a = {∅ .5, O .5}, b = {∅ .25, E .75}: everything meets ∅ except nothing:
  // O = .5·0 + .5·0 + 0 = 0, E = 0, Θ = 0,
  // ∅ = .5·1 + (.5)·.25 + .5·.75 + 0 = .5 + .125 + .375 = 1.
  EXPECT_EQ(smets(Mass{0.5, 0.0, 0.0, 0.5}, Mass{0.0, 0.75, 0.0, 0.25}),
            (Mass{0.0, 0.0, 0.0, 1.0}));
  // a = {∅ .25, Θ .75}, b = {∅ .5, O .5}: O = .75·.5 = .375,
  // ∅ = .25·1 + .75·.5 = .625.
  EXPECT_EQ(smets(Mass{0.0, 0.0, 0.75, 0.25}, Mass{0.5, 0.0, 0.0, 0.5}),
            (Mass{0.375, 0.0, 0.0, 0.625}));
}

TEST(Normalize, DividesTheNonEmptyPartAndMapsAllEmptyToVacuous) {
  EXPECT_EQ(dsc::normalize(Mass{0.25, 0.125, 0.125, 0.5}), (Mass{0.5, 0.25, 0.25, 0.0}));
  EXPECT_EQ(dsc::normalize(Mass{0.0, 0.0, 0.0, 1.0}), Mass{});
}

// --- Algebraic properties ---------------------------------------------------

TEST(Dempster, CommutativeOnRandomMasses) {
  std::mt19937_64 rng(20240601);
  for (int i = 0; i < 10000; ++i) {
    const Mass a = random_mass(rng);
    const Mass b = random_mass(rng);
    const DempsterResult ab = dempster(a, b);
    const DempsterResult ba = dempster(b, a);
    EXPECT_EQ(ab.k, ba.k);  // the same two products, summed in swapped order
    EXPECT_EQ(ab.con, ba.con);
    // k ≤ 1 − 1e-6 for all but vanishing-probability draws; the division then
    // keeps the relative error at a few ulps.
    expect_mass_near(ab.mass, ba.mass, 1e-13, "a⊕b vs b⊕a");
  }
}

TEST(Dempster, AssociativeOnRandomMasses) {
  // (a⊕b)⊕c = a⊕(b⊕c): both sides are the normalized product of the same
  // three masses. Rounding: two combinations, each a few ulps relative per
  // component (no cancellation), then a division by a sum of survivors that
  // is ≥ 1e-3 here (rejected draws otherwise): 1e-12 absolute is ample.
  std::mt19937_64 rng(7);
  int checked = 0;
  for (int i = 0; i < 10000; ++i) {
    const Mass a = random_mass(rng);
    const Mass b = random_mass(rng);
    const Mass c = random_mass(rng);
    const DempsterResult ab = dempster(a, b);
    const DempsterResult bc = dempster(b, c);
    const DempsterResult left = dempster(ab.mass, c);
    const DempsterResult right = dempster(a, bc.mass);
    // Total conflict of the triple: (1 − k_ab)(1 − k_ab,c) = (1 − k_bc)(1 − k_a,bc).
    const double survive = (1.0 - ab.k) * (1.0 - left.k);
    if (survive < 1e-3) continue;
    ++checked;
    expect_mass_near(left.mass, right.mass, 1e-12, "(a⊕b)⊕c vs a⊕(b⊕c)");
    EXPECT_NEAR(survive, (1.0 - bc.k) * (1.0 - right.k), 1e-12);
    // Con is additive along a sequence: Con(a,b) + Con(ab,c) = Con(b,c) + Con(a,bc).
    EXPECT_NEAR(ab.con + left.con, bc.con + right.con, 1e-9);
  }
  EXPECT_GT(checked, 9000);
}

TEST(Smets, CommutativeAndAssociativeOnRandomMasses) {
  // The conjunctive rule on general masses (all four parts present).
  std::mt19937_64 rng(11);
  for (int i = 0; i < 10000; ++i) {
    const Mass a = random_smets_mass(rng);
    const Mass b = random_smets_mass(rng);
    const Mass c = random_smets_mass(rng);
    expect_mass_near(smets(a, b), smets(b, a), 1e-15, "a∩b vs b∩a");
    expect_mass_near(smets(smets(a, b), c), smets(a, smets(b, c)), 1e-15, "associativity");
    // Mass is conserved: the result sums to 1 (inputs sum to 1).
    EXPECT_NEAR(smets(a, b).sum(), 1.0, 1e-15);
  }
}

TEST(Smets, NormalizedEqualsDempsterForOneCombination) {
  std::mt19937_64 rng(3);
  for (int i = 0; i < 10000; ++i) {
    const Mass a = random_mass(rng);
    const Mass b = random_mass(rng);
    const Mass s = smets(a, b);
    const DempsterResult d = dempster(a, b);
    if (1.0 - d.k < 1e-6) continue;  // (probability ~1e-6)
    expect_mass_near(dsc::normalize(s), d.mass, 1e-13);
    EXPECT_NEAR(s.empty_set, d.k, 1e-15);  // m∅ of fresh Smets masses is k
  }
}

// The identity of docs/design.md §2 over a long sequence into one cell: the Shafer
// state (Dempster after every update) equals the normalized Smets state.
//
// Evidence: a cell that is mostly seen occupied — 90% {O u·0.98}, 10%
// {E u·0.5}, u uniform — so conflict is frequent and strong (k up to 0.5 when
// the state is nearly certain O), as in a real map with misreadings.
//
// Numerical regime: the Smets non-∅ mass is Π(1 − k_i) = exp(−Σ Con), which
// must stay a normal double (> 2.2e-308, Σ Con < 708) for normalize() to be
// exact; beyond, it underflows and the identity cannot hold (m∅ is then 1).
// The test asserts Σ Con < 600 so it knows it is in that regime.
//
// Tolerance: each update adds at most ~4 roundings (2^-53 each) of relative
// error to each component of each state, and errors do not amplify (the
// rules are products and sums of non-negative numbers, and Dempster divides
// by the survivors' own sum). After N = 10^4 updates the components differ by
// at most ~2·4·N·2^-53 ≈ 9e-12 relative; masses are ≤ 1, so 1e-10 absolute.
TEST(Identity, NormalizedSmetsEqualsShaferOverTenThousandUpdates) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Mass shafer;
  Mass sm;
  double sum_con = 0.0;
  double log_survive = 0.0;  // ln Π(1 − k_i), from Dempster's k
  double worst = 0.0;
  for (int i = 0; i < 10000; ++i) {
    const Mass ev = u(rng) < 0.9 ? om(0.98 * u(rng)) : em(0.5 * u(rng));
    const DempsterResult d = dempster(shafer, ev);
    ASSERT_TRUE(finite(d.mass));
    ASSERT_FALSE(d.clamped);
    shafer = d.mass;
    sm = smets(sm, ev);
    sum_con += d.con;
    log_survive += std::log1p(-d.k);
    const Mass n = dsc::normalize(sm);
    worst = std::max({worst, std::abs(n.o - shafer.o), std::abs(n.e - shafer.e),
                      std::abs(n.theta - shafer.theta)});
    ASSERT_NEAR(n.o, shafer.o, 1e-10) << "update " << i;
    ASSERT_NEAR(n.e, shafer.e, 1e-10) << "update " << i;
    ASSERT_NEAR(n.theta, shafer.theta, 1e-10) << "update " << i;
    ASSERT_NEAR(shafer.sum(), 1.0, 1e-15) << "update " << i;
  }
  ASSERT_LT(sum_con, 600.0);
  EXPECT_GT(sum_con, 50.0);  // the sequence really was conflicting
  // Independent check of the Smets state: its non-∅ mass is Π(1 − k_i) =
  // exp(−Σ Con) (relative tolerance: 10^4 updates × a few ulps, and
  // log1p/exp each a few ulps of Σ ≈ 10^2 → 1e-9), and m∅ = 1 − that.
  const double non_empty = sm.o + sm.e + sm.theta;
  EXPECT_NEAR(std::log(non_empty), log_survive, 1e-9 * std::abs(log_survive));
  EXPECT_NEAR(std::log(non_empty), -sum_con, 1e-9 * sum_con);
  // m∅ is a running sum of 10^4 terms near 1: each addition rounds by ≤
  // 2^-53, so |m∅ − (1 − non-∅)| ≤ 10^4·1.1e-16 ≈ 1.1e-12 (non-∅ ≈ e^-Σ Con ≈ 0).
  EXPECT_NEAR(sm.empty_set, 1.0, 1.2e-12);
  EXPECT_LT(worst, 1e-10);
  RecordProperty("sum_con", std::to_string(sum_con));
  std::ostringstream w;
  w << std::scientific << worst;
  RecordProperty("worst_abs_difference", w.str());
}

// --- Total and near-total conflict: never NaN or inf -------------------------

TEST(Dempster, TotalConflictIsVacuousClampedAndFinite) {
  // {O 1} ⊕ {E 1}: k = 1, nothing survives: vacuous, clamped,
  // Con = ln(1/kMinOneMinusK) = ln(1e12) = 27.631021...
  const DempsterResult r = dempster(Mass{1.0, 0.0, 0.0, 0.0}, Mass{0.0, 1.0, 0.0, 0.0});
  EXPECT_EQ(r.k, 1.0);
  EXPECT_TRUE(r.clamped);
  EXPECT_EQ(r.mass, Mass{});
  EXPECT_NEAR(r.con, std::log(1.0 / kMinOneMinusK), 1e-12);
  EXPECT_NEAR(r.con, 27.631021115928547, 1e-12);
  // Smets: everything on ∅.
  EXPECT_EQ(smets(Mass{1.0, 0.0, 0.0, 0.0}, Mass{0.0, 1.0, 0.0, 0.0}), (Mass{0, 0, 0, 1.0}));
}

TEST(Dempster, NearTotalConflictAboveTheClamp) {
  // {O 1−δ, Θ δ} ⊕ {E 1−δ, Θ δ}, δ = 1e-7: k = (1−δ)², 1 − k = δ(2 − δ);
  // O = E = (1−δ)δ/(δ(2−δ)) = (1−δ)/(2−δ), Θ = δ²/(δ(2−δ)) = δ/(2−δ).
  // 1 − k is not clamped (2e-7 > 1e-12). Con = −ln(δ(2−δ)); computing 1 − k
  // from k loses ~16 − 7 digits, so Con is good to ~1e-9 relative.
  const double d = 1e-7;
  const DempsterResult r = dempster(om(1.0 - d), em(1.0 - d));
  EXPECT_FALSE(r.clamped);
  EXPECT_NEAR(r.mass.o, (1.0 - d) / (2.0 - d), 1e-12);
  EXPECT_NEAR(r.mass.e, (1.0 - d) / (2.0 - d), 1e-12);
  EXPECT_NEAR(r.mass.theta, d / (2.0 - d), 1e-15);
  EXPECT_NEAR(r.mass.sum(), 1.0, 1e-15);
  EXPECT_NEAR(r.con, -std::log(d * (2.0 - d)), 1e-8);
}

TEST(Dempster, NearTotalConflictBelowTheClamp) {
  // δ = 1e-13: 1 − k ≈ 2e-13 < 1e-12, so Con is clamped at ln(1e12) and the
  // flag is set, but the surviving products (≈ 1e-13 each for O and E) still
  // normalize to O = E ≈ (1−δ)/(2−δ) ≈ 0.5, Θ ≈ δ/2.
  const double d = 1e-13;
  const DempsterResult r = dempster(om(1.0 - d), em(1.0 - d));
  EXPECT_TRUE(r.clamped);
  EXPECT_NEAR(r.con, std::log(1.0 / kMinOneMinusK), 1e-12);
  EXPECT_NEAR(r.mass.o, 0.5, 1e-12);
  EXPECT_NEAR(r.mass.e, 0.5, 1e-12);
  EXPECT_NEAR(r.mass.theta, d / 2.0, 1e-16);
  EXPECT_NEAR(r.mass.sum(), 1.0, 1e-15);
}

TEST(Dempster, DogmaticStateAgainstDogmaticEvidenceStaysFinite) {
  // A saturated state {O 1} against strong but not total empty evidence:
  // k = .999, survivors O = 1·.001, so O = 1 (certainty is absorbing).
  const DempsterResult r = dempster(Mass{1.0, 0.0, 0.0, 0.0}, em(0.999));
  EXPECT_NEAR(r.k, 0.999, kTol);
  EXPECT_FALSE(r.clamped);
  EXPECT_EQ(r.mass, (Mass{1.0, 0.0, 0.0, 0.0}));
  EXPECT_NEAR(r.con, std::log(1000.0), 1e-11);  // 1 − .999 is 1e-3·(1 + 8.9e-13) in double
}

// Every pair of masses on a 1/20 grid of the simplex (231 masses, 53361
// ordered pairs), including every 0 and 1: results are finite, in [0, 1],
// sum to 1 (or are vacuous after total conflict), k ∈ [0, 1], Con ≥ 0 and ≤
// the clamp value.
TEST(Dempster, NoNanOrInfOnAGridOfAllInputs) {
  std::vector<Mass> grid;
  for (int i = 0; i <= 20; ++i) {
    for (int j = 0; i + j <= 20; ++j) {
      const double o = i / 20.0;
      const double e = j / 20.0;
      grid.push_back(Mass{o, e, std::max(0.0, 1.0 - o - e), 0.0});
    }
  }
  ASSERT_EQ(grid.size(), 231U);
  const double con_max = std::log(1.0 / kMinOneMinusK) + 1e-12;
  int total_conflicts = 0;
  for (const Mass& a : grid) {
    for (const Mass& b : grid) {
      const DempsterResult r = dempster(a, b);
      ASSERT_TRUE(finite(r.mass));
      ASSERT_TRUE(std::isfinite(r.k) && std::isfinite(r.con));
      ASSERT_GE(r.k, 0.0);
      ASSERT_LE(r.k, 1.0 + 1e-15);
      ASSERT_GE(r.con, 0.0);
      ASSERT_LE(r.con, con_max);
      for (double m : {r.mass.o, r.mass.e, r.mass.theta}) {
        ASSERT_GE(m, 0.0);
        ASSERT_LE(m, 1.0 + 1e-15);
      }
      ASSERT_EQ(r.mass.empty_set, 0.0);
      ASSERT_NEAR(r.mass.sum(), 1.0, 1e-15);
      if (r.clamped) ++total_conflicts;
      const Mass s = smets(a, b);
      ASSERT_TRUE(finite(s));
      ASSERT_NEAR(s.sum(), 1.0, 1e-15);
      ASSERT_NEAR(s.empty_set, r.k, 1e-15);
      ASSERT_TRUE(finite(dsc::normalize(s)));
    }
  }
  // Clamped pairs are those with k = 1: ({O 1}, {E 1}) and ({E 1}, {O 1}).
  EXPECT_EQ(total_conflicts, 2);
}

}  // namespace
