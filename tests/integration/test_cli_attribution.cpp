// `dsconflict run` with attribution (docs/attribution.md) on the simulated
// narrow hallway, sonar and laser fused: the pictures, the samples.csv
// columns, attribution.md/csv, and `analyze` reading the columns back.
#include <gtest/gtest.h>

#include <sstream>
#include <vector>

#include "cli_util.hpp"
#include "dsc/sample_table.hpp"

namespace fs = std::filesystem;
using dsc::test::run_cli;
using dsc::test::slurp;
using dsc::test::TempFolder;

namespace {

std::string config_text(bool attribution) {
  return std::string(
             "name: attr\n"
             "sensors:\n"
             "  - {name: sonar, plugin: sonar_cone, params: {max_range: 6.5}}\n"
             "  - {name: laser, plugin: laser_beam, params: {max_range: 8.0, "
             "max_used_range: 8.0}}\n"
             "indicators:\n"
             "  - {plugin: total, params: {threshold: [1, 2]}}\n"
             "runs:\n"
             "  - {name: narrow, fuse: true, sim: {laser: {max_range_m: 8.0}}, world: '") +
         DSC_SOURCE_DIR + "/configs/worlds/narrow.yaml', seeds: [1]}\n" +
         "sampling: {first_m: 1.0, every_m: 1.0, count: 3}\n" +
         (attribution ? "attribution: {threshold: 1.0, ratio: 2.0}\n" : "") +
         "output: {dir: out}\n";
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> f;
  std::stringstream s(line);
  std::string x;
  while (std::getline(s, x, ',')) f.push_back(x);
  if (!line.empty() && line.back() == ',') f.emplace_back();
  return f;
}

TEST(CliAttribution, FusedRunWritesPicturesAndColumns) {
  TempFolder t("attribution");
  const auto cfg = t.write("attr.yaml", config_text(true));
  const auto r = run_cli("run --quiet '" + cfg.string() + "'", t.path());
  ASSERT_EQ(r.status, 0) << r.output;
  const fs::path out = t.path() / "out";
  const fs::path run = out / "runs" / "narrow-s1-sonar+laser";
  for (const char* f : {"blame_sonar.png", "blame_laser.png", "cross_conflict.png"}) {
    EXPECT_TRUE(fs::is_regular_file(run / f)) << f;
  }
  EXPECT_TRUE(fs::is_regular_file(out / "attribution.csv"));
  const std::string md = slurp(out / "attribution.md");
  EXPECT_NE(md.find("| narrow | 1 |"), std::string::npos) << md;
  EXPECT_NE(md.find("always sonar"), std::string::npos) << md;

  std::istringstream csv(slurp(out / "samples.csv"));
  std::string line;
  std::getline(csv, line);
  const std::vector<std::string> head = split(line);
  ASSERT_EQ(head.size(), 19U + 3U * 2U + 4U) << line;
  EXPECT_EQ(head[19], "self_conflict_sonar");
  EXPECT_EQ(head[23], "attribution_laser");
  EXPECT_EQ(head[28], "advice_error");
  std::size_t rows = 0;
  while (std::getline(csv, line)) {
    const std::vector<std::string> f = split(line);
    ASSERT_EQ(f.size(), head.size()) << line;
    // The scores of the run's two sensors sum to 1; self- and cross-conflict
    // are ≥ 0; the advice names the sensors to map with.
    const double a = std::stod(f[20]);
    const double b = std::stod(f[23]);
    EXPECT_NEAR(a + b, 1.0, 1e-12) << line;
    EXPECT_GE(std::stod(f[19]), 0.0);
    EXPECT_GE(std::stod(f[25]), 0.0);
    EXPECT_TRUE(f[27] == "sonar" || f[27] == "laser" || f[27] == "sonar+laser") << f[27];
    // Mapping with both: the advised map is the fused one.
    if (f[27] == "sonar+laser") {
      EXPECT_EQ(f[28], f[11]) << line;
    }
    ++rows;
  }
  EXPECT_EQ(rows, 3U * 2U);  // 3 samples × 2 points × 1 score

  // analyze reads the columns back and writes samples.csv identically.
  const std::string before = slurp(out / "samples.csv");
  ASSERT_EQ(run_cli("analyze --quiet '" + out.string() + "'", t.path()).status, 0);
  EXPECT_EQ(slurp(out / "samples.csv"), before);
  const dsc::SampleTable table = dsc::read_sample_table(out);
  EXPECT_EQ(table.attribution_sensors, (std::vector<std::string>{"sonar", "laser"}));
  ASSERT_EQ(table.samples.size(), 3U);
  EXPECT_FALSE(table.samples[2].attribution.advice.empty());
}

TEST(CliAttribution, OffByDefault) {
  TempFolder t("attribution_off");
  const auto cfg = t.write("attr.yaml", config_text(false));
  ASSERT_EQ(run_cli("run --quiet '" + cfg.string() + "'", t.path()).status, 0);
  const fs::path out = t.path() / "out";
  EXPECT_FALSE(fs::exists(out / "runs" / "narrow-s1-sonar+laser" / "blame_sonar.png"));
  EXPECT_FALSE(fs::exists(out / "attribution.md"));
  std::istringstream csv(slurp(out / "samples.csv"));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(split(line).size(), 19U);
}

TEST(CliAttribution, BadKeyIsExitTwo) {
  TempFolder t("attribution_bad");
  std::string text = config_text(false);
  text += "attribution: {connectivity: 6}\n";
  const auto cfg = t.write("attr.yaml", text);
  const auto r = run_cli("validate '" + cfg.string() + "'", t.path());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("attribution.connectivity"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("expected 4 or 8"), std::string::npos) << r.output;
}

}  // namespace
