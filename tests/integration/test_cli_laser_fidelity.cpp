// Laser sensor-model fidelity (issue 10): good laser data must not look
// degraded. `dsconflict run` on the simulated hallways with the laser only
// (SICK 8 m mode, as configs/examples/hallways.yaml), Gambino at the paper's
// threshold 2.0, the replay on the true poses (no odometry noise):
//  * narrow and wide, noise-free ranges, five seeds: at most 5 suspect cells
//    in every sample, conflict score 0 in ≥ 90 % of the samples, Error ≤ 10
//    in every sample and ≤ 2 at the last (the old tolerance rule: 167–218
//    cells in every sample, Error 7–87 at the last);
//  * the same with the simulator's default range noise (σ = 1 cm): score > 0
//    in at most 10 % of the samples (old rule: 100 %);
//  * window: the glass panes still conflict — at least 50 suspect cells on
//    the window wall's row, at most 5 on the opposite sheetrock wall's row
//    (old rule: the sheetrock wall is flagged along its whole length).
// Measured with the default laser_beam model (empty_until: surface); the
// numbers are in docs/sensors.md. About 1 s.
#include <gtest/gtest.h>

#include <dsc/image.hpp>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "cli_util.hpp"

namespace fs = std::filesystem;
using dsc::test::run_cli;
using dsc::test::TempFolder;

namespace {

std::string config_text() {
  const std::string worlds = std::string(DSC_SOURCE_DIR) + "/configs/worlds/";
  const std::string exact =
      "{sonar: {enabled: false}, laser: {max_range_m: 8.0, quantum_m: 0.001, noise_sigma_m: 0.0}}";
  const std::string noisy =
      "{sonar: {enabled: false}, laser: {max_range_m: 8.0, quantum_m: 0.001}}";
  const std::string seeds = "seeds: [1, 2, 3, 4, 5]";
  return "name: fidelity\n"
         "sensors:\n"
         "  - {name: laser, plugin: laser_beam, params: {max_range: 8.0, max_used_range: 8.0}}\n"
         "indicators:\n"
         "  - {plugin: gambino, params: {threshold: 2.0}}\n"
         "runs:\n"
         "  - {name: narrow-exact, world: '" +
         worlds + "narrow.yaml', " + seeds + ", sim: " + exact + "}\n" +
         "  - {name: wide-exact, world: '" + worlds + "wide.yaml', " + seeds + ", sim: " + exact +
         "}\n" + "  - {name: narrow, world: '" + worlds + "narrow.yaml', " + seeds +
         ", sim: " + noisy + "}\n" + "  - {name: wide, world: '" + worlds + "wide.yaml', " + seeds +
         ", sim: " + noisy + "}\n" + "  - {name: window, world: '" + worlds +
         "window.yaml', seeds: [1], sim: " + noisy + "}\n" +
         "sampling: {first_m: 1.0, every_m: 0.5, count: 10}\n"
         "output: {dir: out, maps: false}\n";
}

struct Row {
  std::string entry;
  int seed = 0;
  int sample = 0;
  double error = 0.0;
  double score = 0.0;
  int suspect = 0;
};

// samples.csv: run,entry,sensors,seed,sample,distance_m,scans,readings,
// cell_updates,observed_cells,truth_cells,error,indicator,point,score,
// conflict_score,suspect_cells,delta2,degraded
std::vector<Row> read_samples(const fs::path& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
    if (line.back() == ',') f.emplace_back();  // an empty last field (degraded)
    if (f.size() != 19U) continue;
    rows.push_back(Row{f[1], std::stoi(f[3]), std::stoi(f[4]), std::stod(f[11]), std::stod(f[15]),
                       std::stoi(f[16])});
  }
  return rows;
}

// The image row (from the top) with the most truth-occupied (black) pixels
// among rows [from, to), and the suspect (red) pixels of the conflict map on
// that row.
int red_on_densest_wall_row(const dsc::RgbImage& truth, const dsc::RgbImage& conflict, int from,
                            int to) {
  int best_row = from;
  int best = -1;
  for (int y = from; y < to; ++y) {
    int n = 0;
    for (int x = 0; x < truth.width; ++x) {
      const dsc::Rgb c = truth.pixel(x, y);
      n += c == dsc::Rgb{0, 0, 0} ? 1 : 0;
    }
    if (n > best) {
      best = n;
      best_row = y;
    }
  }
  int red = 0;
  for (int x = 0; x < conflict.width; ++x) {
    const dsc::Rgb c = conflict.pixel(x, best_row);
    red += c == dsc::Rgb{255, 0, 0} ? 1 : 0;
  }
  return red;
}

TEST(LaserFidelity, GoodLaserDataIsNotDegradedAndGlassStillIs) {
  TempFolder t("laser_fidelity");
  const fs::path cfg = t.write("fidelity.yaml", config_text());
  const auto r = run_cli("run --quiet '" + cfg.string() + "'", t.path());
  ASSERT_EQ(r.status, 0) << r.output;
  const std::vector<Row> rows = read_samples(t.path() / "out" / "samples.csv");
  ASSERT_EQ(rows.size(), 4U * 5U * 10U + 10U);

  std::map<std::string, int> samples;
  std::map<std::string, int> positive;
  for (const Row& row : rows) {
    ++samples[row.entry];
    positive[row.entry] += row.score > 0.0 ? 1 : 0;
    const std::string where =
        row.entry + " seed " + std::to_string(row.seed) + " sample " + std::to_string(row.sample);
    if (row.entry == "narrow-exact" || row.entry == "wide-exact") {
      EXPECT_LE(row.suspect, 5) << where;
      EXPECT_LE(row.error, 10.0) << where;
      if (row.sample == 9) {
        EXPECT_LE(row.error, 2.0) << where;
      }
    }
  }
  for (const char* e : {"narrow-exact", "wide-exact"}) {
    EXPECT_EQ(samples[e], 50);
    EXPECT_LE(positive[e], 5) << e << ": score > 0 in more than 10 % of the samples";
  }
  for (const char* e : {"narrow", "wide"}) {
    EXPECT_EQ(samples[e], 50);
    EXPECT_LE(positive[e], 5) << e << ": false positives in more than 10 % of the samples";
  }
  EXPECT_EQ(positive["window"], 10) << "the window hallway must stay degraded";

  // Window: the glass wall (y = +1, the upper half of the picture) conflicts,
  // the sheetrock wall (y = −1, lower half) does not.
  const fs::path run = t.path() / "out" / "runs" / "window-s1-laser";
  const dsc::RgbImage truth = dsc::read_png(run / "truth.png");
  const dsc::RgbImage conflict = dsc::read_png(run / "conflict_gambino.png");
  ASSERT_EQ(truth.width, conflict.width);
  const int h = truth.height;
  // The walls lie within 1.3 m (13 cells) of the grid's centre row.
  const int glass = red_on_densest_wall_row(truth, conflict, h / 2 - 13, h / 2);
  const int sheetrock = red_on_densest_wall_row(truth, conflict, h / 2, h / 2 + 13);
  EXPECT_GE(glass, 50) << "suspect cells on the window wall";
  EXPECT_LE(sheetrock, 5) << "suspect cells on the sheetrock wall";
}

}  // namespace
