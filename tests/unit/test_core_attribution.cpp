// Conflict attribution (attribution.hpp, docs/attribution.md): the split of
// the fused conflict into self- and cross-conflict, the blame rule, the
// accuracy against a truth map and the samples.csv columns, on cells worked
// out by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <vector>

#include "dsc/attribution.hpp"
#include "dsc/combine.hpp"
#include "dsc/error.hpp"
#include "dsc/fusion_grid.hpp"
#include "dsc/map_error.hpp"
#include "dsc/sample_table.hpp"

namespace {

constexpr double kTol = 1e-6;  // evidence masses are floats (0.4F ≠ 0.4)

// Feeds one reading of `sensor` to the fused grid and the shadow states.
void feed(dsc::FusionGrid& grid, dsc::ShadowStates& shadows, std::uint16_t sensor,
          std::uint32_t reading, std::vector<dsc::CellEvidence> evidence) {
  std::vector<dsc::CellUpdate> out;
  const std::size_t n = grid.apply(sensor, reading, evidence, out);
  shadows.apply(sensor, evidence, std::span<const dsc::CellUpdate>(out).last(n));
}

// A 3 × 1 grid. Cell 0: sensor A says {O .4} then {E .6} (it contradicts
// itself), B says {O .6}. Cell 2 the mirror image (B contradicts itself).
// Cell 1 gets nothing. Readings: A{0: O .4, 2: O .6}, B{0: O .6, 2: O .4},
// A{0: E .6}, B{2: E .6}.
struct TwoCells {
  dsc::GridGeometry geometry{3, 1, 1.0, dsc::Point2{0.0, 0.0}};
  dsc::FusionGrid grid{geometry};
  dsc::ShadowStates shadows{2, 3};

  TwoCells() {
    feed(grid, shadows, 0, 0, {{0, 0.4F, 0.0F}, {2, 0.6F, 0.0F}});
    feed(grid, shadows, 1, 1, {{0, 0.6F, 0.0F}, {2, 0.4F, 0.0F}});
    feed(grid, shadows, 0, 2, {{0, 0.0F, 0.6F}});
    feed(grid, shadows, 1, 3, {{2, 0.0F, 0.6F}});
  }
};

// By hand, cell 0: fused {O .4} ⊕ {O .6} = {O .76, Θ .24}; ⊕ {E .6}: k = .456,
// Con = ln(1/.544). A's shadow {O .4} ⊕ {E .6}: k = .24, S_A = ln(1/.76), mass
// {O .16/.76, E .36/.76, Θ .24/.76}. B's shadow {O .6}, S_B = 0. Cross:
// k = (.36/.76)·.6 = .216/.76, X = ln(1/(1 − .216/.76)) = ln(.76/.544).
const double kFused = std::log(1.0 / 0.544);
const double kSelf = std::log(1.0 / 0.76);
const double kCross = std::log(0.76 / 0.544);

TEST(Attribution, SelfAndCrossConflictSplitTheFusedConflictByHand) {
  TwoCells t;
  const dsc::ShadowCell& a0 = t.shadows.at(0, 0);
  const dsc::ShadowCell& b0 = t.shadows.at(1, 0);
  EXPECT_NEAR(a0.o, 0.16 / 0.76, kTol);
  EXPECT_NEAR(a0.e, 0.36 / 0.76, kTol);
  EXPECT_NEAR(a0.theta, 0.24 / 0.76, kTol);
  EXPECT_NEAR(a0.self_con, kSelf, kTol);
  EXPECT_NEAR(b0.o, 0.6, kTol);
  EXPECT_EQ(b0.self_con, 0.0);
  // F: the fused update that conflicted was A's third reading.
  EXPECT_NEAR(a0.fused_con, kFused, kTol);
  EXPECT_EQ(b0.fused_con, 0.0);
  EXPECT_EQ(t.shadows.updates(0, 0), 2U);
  EXPECT_EQ(t.shadows.updates(1, 0), 1U);
  EXPECT_EQ(t.shadows.updates(0, 1), 0U);
  const dsc::Mass m[] = {dsc::shadow_mass(a0), dsc::shadow_mass(b0)};
  EXPECT_NEAR(dsc::cross_conflict(m), kCross, kTol);
  // The identity Σ F = Σ S + X (docs/attribution.md), and the fused grid's
  // own masses equal the combination of the two shadows.
  EXPECT_NEAR(a0.fused_con + b0.fused_con, a0.self_con + b0.self_con + dsc::cross_conflict(m),
              1e-12);
  const dsc::Mass fused = dsc::dempster(m[0], m[1]).mass;
  EXPECT_NEAR(t.grid.cell(0).shafer().o, fused.o, 1e-12);
  EXPECT_NEAR(t.grid.cell(0).shafer().e, fused.e, 1e-12);
  // Cell 2 is the mirror image.
  EXPECT_NEAR(t.shadows.at(1, 2).self_con, kSelf, kTol);
  EXPECT_NEAR(t.shadows.at(1, 2).fused_con, kFused, kTol);
  EXPECT_EQ(t.shadows.at(0, 2).fused_con, 0.0);
  EXPECT_EQ(t.shadows.bytes_per_cell(), 2U * 44U);
}

TEST(Attribution, SharesAndVerdictsByHand) {
  std::vector<double> b(2);
  // No self-conflict: the cross-conflict is split evenly.
  dsc::blame_shares(std::vector<double>{0.0, 0.0}, 2.0, b);
  EXPECT_EQ(b, (std::vector<double>{1.0, 1.0}));
  // S = {1, 3}: X = 4 is split 1 : 3.
  dsc::blame_shares(std::vector<double>{1.0, 3.0}, 4.0, b);
  EXPECT_EQ(b, (std::vector<double>{2.0, 6.0}));
  EXPECT_EQ(dsc::judge(std::vector<double>{3.0, 1.0}, 2.0), 0);
  EXPECT_EQ(dsc::judge(std::vector<double>{2.0, 6.0}, 2.0), 1);
  EXPECT_EQ(dsc::judge(std::vector<double>{3.0, 2.0}, 2.0), dsc::kUndecided);  // 3 < 2·2
  EXPECT_EQ(dsc::judge(std::vector<double>{4.0, 2.0}, 2.0), 0);                // 4 ≥ 2·2
  EXPECT_EQ(dsc::judge(std::vector<double>{1.0, 1.0}, 1.0), dsc::kUndecided);  // a tie never blames
  EXPECT_EQ(dsc::judge(std::vector<double>{0.0, 0.0}, 2.0), dsc::kUndecided);
  EXPECT_EQ(dsc::judge(std::vector<double>{0.5, 0.0}, 2.0), 0);
  EXPECT_EQ(dsc::strict_argmax(std::vector<double>{1.0, 1.0}), dsc::kUndecided);
  EXPECT_EQ(dsc::strict_argmax(std::vector<double>{1.0, 2.0}), 1);
  EXPECT_EQ(dsc::advise(0, 2), (std::vector<std::size_t>{1}));
  EXPECT_EQ(dsc::advise(dsc::kUndecided, 2), (std::vector<std::size_t>{0, 1}));
}

TEST(Attribution, CellAndRegionRuleByHand) {
  TwoCells t;
  dsc::AttributionRule rule;
  rule.threshold = 0.5;  // kFused = 0.609 ≥ 0.5: cells 0 and 2 conflicted
  rule.min_region_cells = 1;
  const dsc::AttributionResult r = dsc::attribute(t.shadows, t.geometry, rule);
  // Cell 0: b_A = S_A + X·1 = kFused, b_B = 0 → A. Cell 2 → B.
  EXPECT_EQ(r.cell_blame, (std::vector<std::uint8_t>{1, dsc::kBlameNone, 2}));
  EXPECT_EQ(r.region_blame, (std::vector<std::uint8_t>{1, dsc::kBlameNone, 2}));
  ASSERT_EQ(r.regions.size(), 2U);  // not 8-adjacent: two regions
  EXPECT_EQ(r.regions[0].cells, (std::vector<std::uint32_t>{0}));
  EXPECT_NEAR(r.regions[0].shares[0], kFused, kTol);
  EXPECT_EQ(r.regions[0].shares[1], 0.0);
  EXPECT_NEAR(r.cross, 2 * kCross, kTol);
  EXPECT_NEAR(r.self[0], kSelf, kTol);
  EXPECT_NEAR(r.cross_map[0], kCross, kTol);
  EXPECT_EQ(r.cross_map[1], 0.0F);
  // Each sensor carries half of the conflict: no verdict for the whole map.
  EXPECT_NEAR(r.score[0], 0.5, 1e-12);
  EXPECT_EQ(r.verdict, dsc::kUndecided);
  EXPECT_EQ(r.blamed_cells, (std::vector<std::uint64_t>{1, 1}));
  // Above the fused conflict nothing is judged.
  rule.threshold = 0.7;
  const dsc::AttributionResult quiet = dsc::attribute(t.shadows, t.geometry, rule);
  EXPECT_EQ(quiet.cell_blame, (std::vector<std::uint8_t>{0, 0, 0}));
  EXPECT_TRUE(quiet.regions.empty());
  // Regions smaller than min_region_cells are not judged (cell rule kept).
  rule.threshold = 0.5;
  rule.min_region_cells = 2;
  const dsc::AttributionResult small = dsc::attribute(t.shadows, t.geometry, rule);
  EXPECT_EQ(small.region_blame, (std::vector<std::uint8_t>{0, 0, 0}));
  EXPECT_EQ(small.cell_blame, (std::vector<std::uint8_t>{1, 0, 2}));
}

TEST(Attribution, AccuracyAgainstATruthMapByHand) {
  TwoCells t;
  dsc::LabelMap truth(t.geometry);
  truth.labels = {dsc::CellLabel::occupied, dsc::CellLabel::free, dsc::CellLabel::occupied};
  dsc::AttributionRule rule;
  rule.threshold = 0.5;
  rule.min_region_cells = 1;
  const dsc::AttributionResult r = dsc::attribute(t.shadows, t.geometry, rule);
  const dsc::AttributionOutcome o = dsc::attribution_outcome(t.shadows, r, truth);
  // A's own map at cell 0: max(|.16/.76 − 1|, .36/.76) = .6/.76; at cell 2
  // {O .6}: .4. B's the mirror image. Whole maps tie: no truth verdict.
  const double wrong = 0.6 / 0.76;
  ASSERT_EQ(o.error.size(), 2U);
  EXPECT_NEAR(o.error[0], wrong + 0.4, kTol);
  EXPECT_NEAR(o.error[1], wrong + 0.4, kTol);
  EXPECT_EQ(o.truth, dsc::kUndecided);
  ASSERT_EQ(o.regions.size(), 2U);
  EXPECT_NEAR(o.regions[0].error[0], wrong, kTol);
  EXPECT_NEAR(o.regions[0].error[1], 0.4, kTol);
  EXPECT_EQ(o.regions[0].truth, 0);
  EXPECT_EQ(o.regions[0].rule, 0);
  EXPECT_EQ(o.regions[0].larger_con, 0);
  EXPECT_EQ(o.regions[1].truth, 1);
  EXPECT_EQ(o.regions[1].rule, 1);
  // Per cell: A is blamed at cell 0, where its map is wrong (.79 > .5).
  EXPECT_EQ(o.cells[0].blamed, 1U);
  EXPECT_EQ(o.cells[0].wrong, 1U);
  EXPECT_EQ(o.cells[0].both, 1U);
  // Advice with A blamed: B alone, whose map has Error .4 + .6/.76 ... over
  // both cells; over cell 0 only .4.
  const std::size_t use_b[] = {1};
  const std::uint32_t cell0[] = {0};
  EXPECT_NEAR(dsc::shadow_error(t.shadows, use_b, truth, cell0), 0.4, kTol);
  // Both sensors combined at cell 0 = the fused mass there.
  const std::size_t both[] = {0, 1};
  EXPECT_NEAR(dsc::shadow_error(t.shadows, both, truth, cell0),
              dsc::cell_error(t.grid.cell(0).shafer(), dsc::CellLabel::occupied), 1e-12);
}

// A result folder written by hand (manifest) and by write_samples_csv
// reads back with its attribution columns; without `attribution` in the
// manifest the old layout still reads.
TEST(Attribution, SamplesCsvRoundTrip) {
  const auto dir = std::filesystem::temp_directory_path() / "dsc_test_attribution_roundtrip";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const auto manifest = [&](bool attribution) {
    std::ofstream m(dir / "manifest.json");
    m << R"({"dsconflict_version": "1", "name": "x", "evaluation": {"scores": ["mean_suspect"]},
      "indicators": [{"name": "total", "plugin": "total", "version": "1", "bounded": false,
                      "swept": ["threshold"], "sweep": {"threshold": [1.0]}, "default_point": 0}],
      "runs": [{"name": "r-sonar+laser", "entry": "r", "sensors": "sonar+laser", "seed": 1,
                "has_truth": true, "distance_m": 1, "scans": 2, "readings": 3,
                "cell_updates": 4, "clamped_updates": 0, "skipped_readings": 0,
                "grid": {"width": 3, "height": 1}, "final_suspect": [0], "samples": 2}])";
    if (attribution) m << R"(, "attribution": {"sensors": ["sonar", "laser"]})";
    m << "}\n";
  };
  dsc::SampleTable t;
  t.name = "x";
  t.scores = {dsc::ScoreAggregation::kMeanSuspect};
  t.attribution_sensors = {"sonar", "laser"};
  dsc::TableIndicator ind;
  ind.name = ind.plugin = "total";
  ind.version = "1";
  ind.swept = {"threshold"};
  ind.sweep = {{1.0}};
  t.indicators = {ind};
  dsc::TableRun run;
  run.name = "r-sonar+laser";
  run.entry = "r";
  run.sensors = "sonar+laser";
  run.seed = 1;
  run.has_truth = true;
  run.width = 3;
  run.height = 1;
  run.final_suspect = {0};
  t.runs = {run};
  for (int k = 0; k < 2; ++k) {
    dsc::TableSample s;
    s.index = k;
    s.error = 10.0 + k;
    s.attribution.self = {1.25 + k, 0.1};
    s.attribution.score = {0.75, 0.25};
    s.attribution.blamed = {12.0, std::nan("")};
    s.attribution.cross = 3.5;
    s.attribution.undecided = 4.0;
    s.attribution.advice = k == 0 ? "laser" : "sonar+laser";
    s.attribution.advice_error = k == 0 ? 1.0 / 3.0 : std::nan("");
    t.samples.push_back(s);
  }
  t.allocate();
  t.score(0, 0, 0) = 0.5;
  manifest(true);
  dsc::write_samples_csv(dir / "samples.csv", t, {true, false});
  const dsc::SampleTable back = dsc::read_sample_table(dir);
  ASSERT_EQ(back.attribution_sensors, t.attribution_sensors);
  ASSERT_EQ(back.samples.size(), 2U);
  for (int k = 0; k < 2; ++k) {
    const dsc::TableAttribution& a = back.samples[k].attribution;
    const dsc::TableAttribution& w = t.samples[k].attribution;
    EXPECT_EQ(a.self, w.self);
    EXPECT_EQ(a.score, w.score);
    EXPECT_EQ(a.blamed[0], 12.0);
    EXPECT_TRUE(std::isnan(a.blamed[1]));
    EXPECT_EQ(a.cross, 3.5);
    EXPECT_EQ(a.undecided, 4.0);
    EXPECT_EQ(a.advice, w.advice);
  }
  EXPECT_EQ(back.samples[0].attribution.advice_error, 1.0 / 3.0);
  EXPECT_TRUE(std::isnan(back.samples[1].attribution.advice_error));
  EXPECT_EQ(back.score(0, 0, 0), 0.5);
  // The header names the columns.
  std::ifstream in(dir / "samples.csv");
  std::string header;
  std::getline(in, header);
  EXPECT_NE(header.find(",degraded,self_conflict_sonar,attribution_sonar,blamed_cells_sonar,"
                        "self_conflict_laser,attribution_laser,blamed_cells_laser,cross_conflict,"
                        "undecided_cells,advice,advice_error"),
            std::string::npos);
  // Without attribution: the old layout, read as before.
  t.attribution_sensors.clear();
  manifest(false);
  dsc::write_samples_csv(dir / "samples.csv", t, {true, false});
  const dsc::SampleTable old = dsc::read_sample_table(dir);
  EXPECT_TRUE(old.attribution_sensors.empty());
  EXPECT_TRUE(old.samples[0].attribution.self.empty());
  EXPECT_EQ(old.samples[1].error, 11.0);
  // A manifest with attribution over a file without the columns is refused.
  manifest(true);
  EXPECT_THROW((void)dsc::read_sample_table(dir), dsc::DataError);
  std::filesystem::remove_all(dir);
}

}  // namespace
