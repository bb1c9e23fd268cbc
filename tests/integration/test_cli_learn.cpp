// `dsconflict learn` end to end on a small run over two simulated hallways
// (narrow, wide) with the sonar and the laser: learned.csv / learned.md,
// nothing else touched, thread-count invariance, the held-out section of
// summary.md (and analyze writing it the same way), and bad input.
#include <gtest/gtest.h>

#include <sstream>

#include "cli_util.hpp"

namespace fs = std::filesystem;
using dsc::test::lines;
using dsc::test::run_cli;
using dsc::test::slurp;
using dsc::test::TempFolder;

namespace {

std::string config_text(bool two_environments) {
  std::string s =
      std::string(
          "name: small\n"
          "sensors:\n"
          "  - {name: sonar, plugin: sonar_cone, params: {max_range: 6.5}}\n"
          "  - {name: laser, plugin: laser_beam, params: {max_range: 8.0, max_used_range: 8.0}}\n"
          "indicators:\n"
          "  - {plugin: total, params: {threshold: [0.5, 1]}}\n"
          "  - {plugin: gambino, params: {threshold: [1, 2, 3]}}\n"
          "runs:\n"
          "  - {name: narrow, world: '") +
      DSC_SOURCE_DIR + "/configs/worlds/narrow.yaml', seeds: [1]}\n";
  if (two_environments) {
    s += std::string("  - {name: wide, world: '") + DSC_SOURCE_DIR +
         "/configs/worlds/wide.yaml', seeds: [1]}\n";
  }
  return s +
         "sampling: {first_m: 1.0, every_m: 0.5, count: 3}\n"
         "output: {images: false, maps: false}\n";
}

class CliLearn : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    folder_ = new TempFolder("learn");
    const fs::path cfg = folder_->write("small.yaml", config_text(true));
    const auto r = run_cli("run --quiet --out out '" + cfg.string() + "'", folder_->path());
    run_status_ = r.status;
    run_output_ = r.output;
  }
  static void TearDownTestSuite() {
    delete folder_;
    folder_ = nullptr;
  }
  // A failed suite run fails every test (an ASSERT in SetUpTestSuite would
  // only mark them skipped).
  void SetUp() override { ASSERT_EQ(run_status_, 0) << run_output_; }
  static fs::path out() { return folder_->path() / "out"; }
  static TempFolder* folder_;
  static int run_status_;
  static std::string run_output_;
};
TempFolder* CliLearn::folder_ = nullptr;
int CliLearn::run_status_ = -1;
std::string CliLearn::run_output_;

TEST_F(CliLearn, WritesLearnedFilesAndNothingElse) {
  const char* files[] = {"samples.csv", "points.csv", "summary.csv", "summary.md", "manifest.json"};
  std::vector<std::string> before;
  for (const char* f : files) before.push_back(slurp(out() / f));
  const auto r = run_cli("learn --quiet '" + out().string() + "'");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output, "");
  // 2 folds (narrow, wide) × 1 score × 2 indicators × 3 tests.
  const std::string csv = slurp(out() / "learned.csv");
  EXPECT_EQ(lines(csv), 1U + 2U * 2U * 3U) << csv;
  EXPECT_EQ(csv.rfind("fold,held_out,indicator,score,test,point,threshold,", 0), 0U);
  EXPECT_NE(csv.find("\n1,narrow,total,mean_suspect,estimation,threshold="), std::string::npos);
  EXPECT_NE(csv.find("\n2,wide,gambino,mean_suspect,classification,threshold="), std::string::npos);
  const std::string md = slurp(out() / "learned.md");
  EXPECT_NE(md.find("leave one environment out (2 folds)"), std::string::npos) << md;
  EXPECT_NE(md.find("**Gambino at 2.0, chosen honestly"), std::string::npos);
  for (std::size_t i = 0; i < std::size(files); ++i)
    EXPECT_EQ(slurp(out() / files[i]), before[i]) << files[i];
  for (const auto& e : fs::directory_iterator(out())) {
    EXPECT_NE(e.path().filename().string().front(), '.') << "left behind: " << e.path();
  }
  // Not quiet: learned.md on stdout.
  const auto loud = run_cli("learn --test classification '" + out().string() + "'");
  ASSERT_EQ(loud.status, 0) << loud.output;
  EXPECT_NE(loud.output.find("# small: thresholds chosen"), std::string::npos) << loud.output;
  EXPECT_EQ(lines(slurp(out() / "learned.csv")), 1U + 2U * 2U);
}

TEST_F(CliLearn, IdenticalForAnyThreadCount) {
  for (const char* by : {"environment", "run", "sensor"}) {
    ASSERT_EQ(
        run_cli(std::string("learn --quiet --jobs 1 --by ") + by + " '" + out().string() + "'")
            .status,
        0);
    const std::string csv = slurp(out() / "learned.csv");
    const std::string md = slurp(out() / "learned.md");
    ASSERT_EQ(
        run_cli(std::string("learn --quiet --jobs 2 --by ") + by + " '" + out().string() + "'")
            .status,
        0);
    EXPECT_EQ(slurp(out() / "learned.csv"), csv) << by;
    EXPECT_EQ(slurp(out() / "learned.md"), md) << by;
  }
}

TEST_F(CliLearn, RulesAndTests) {
  ASSERT_EQ(run_cli("learn --quiet --rule fixed:1 --test estimation --test isolation '" +
                    out().string() + "'")
                .status,
            0);
  EXPECT_NE(slurp(out() / "learned.md").find("Error ≥ 1 (fixed threshold)"), std::string::npos);
  EXPECT_EQ(lines(slurp(out() / "learned.csv")), 1U + 2U * 2U * 2U);
  ASSERT_EQ(run_cli("learn --quiet --rule kmeans '" + out().string() + "'").status, 0);
  EXPECT_NE(slurp(out() / "learned.md").find("k-means"), std::string::npos);
  ASSERT_EQ(run_cli("learn --quiet --rule best '" + out().string() + "'").status, 0);
  EXPECT_NE(slurp(out() / "learned.md").find("Error ≥ 300 (fixed threshold)"), std::string::npos);
}

// The run's summary.md and report.html carry the held-out classification;
// analyze writes them the same way.
TEST_F(CliLearn, HeldOutSectionInSummaryAndAnalyze) {
  const std::string summary = slurp(out() / "summary.md");
  EXPECT_NE(summary.find("## Held-out classification (leave one environment out)"),
            std::string::npos);
  EXPECT_LT(summary.find("Table 4(a)"), summary.find("## Held-out classification"));
  EXPECT_LT(summary.find("## Held-out classification"), summary.find("## Runs"));
  const std::string report = slurp(out() / "report.html");
  EXPECT_NE(report.find("<h2 id=held-out>Held-out classification (leave one environment out)</h2>"),
            std::string::npos);
  EXPECT_NE(report.find("threshold 2.0 in "), std::string::npos);  // the Gambino paragraph
  ASSERT_EQ(run_cli("analyze --quiet '" + out().string() + "'").status, 0);
  EXPECT_EQ(slurp(out() / "summary.md"), summary);
  EXPECT_EQ(slurp(out() / "report.html"), report);
}

TEST_F(CliLearn, BadInput) {
  const auto by = run_cli("learn --by planet '" + out().string() + "'");
  EXPECT_EQ(by.status, 2);
  EXPECT_NE(by.output.find("--by: expected environment, run or sensor, got 'planet'"),
            std::string::npos)
      << by.output;
  const auto rule = run_cli("learn --rule fixed:-3 '" + out().string() + "'");
  EXPECT_EQ(rule.status, 2);
  EXPECT_NE(rule.output.find("--rule"), std::string::npos) << rule.output;
  const auto test = run_cli("learn --test guessing '" + out().string() + "'");
  EXPECT_EQ(test.status, 2);
  EXPECT_NE(test.output.find("--test"), std::string::npos) << test.output;
  const auto score = run_cli("learn --score mean_grid '" + out().string() + "'");
  EXPECT_EQ(score.status, 2);
  EXPECT_NE(score.output.find("not a conflict score of this folder"), std::string::npos)
      << score.output;
  const auto not_results = run_cli("learn '" + folder_->path().string() + "'");
  EXPECT_EQ(not_results.status, 2);
  EXPECT_NE(not_results.output.find("manifest.json"), std::string::npos) << not_results.output;
}

// A folder whose samples.csv has no Error (no truth): one clear line.
TEST_F(CliLearn, FolderWithoutTruth) {
  TempFolder t("learn_no_truth");
  fs::copy(out(), t.path() / "out", fs::copy_options::recursive);
  std::istringstream in(slurp(out() / "samples.csv"));
  std::string line, text;
  bool header = true;
  while (std::getline(in, line)) {
    if (!header) {
      // Blank field 12 (error) and the degraded flag (last).
      std::vector<std::string> f;
      std::stringstream ss(line);
      std::string cell;
      while (std::getline(ss, cell, ',')) f.push_back(cell);
      if (line.back() == ',') f.emplace_back("");
      f[11].clear();
      f.back().clear();
      line.clear();
      for (std::size_t i = 0; i < f.size(); ++i) line += (i ? "," : "") + f[i];
    }
    header = false;
    text += line + "\n";
  }
  t.write("out/samples.csv", text);
  const auto r = run_cli("learn '" + (t.path() / "out").string() + "'");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("no sample has an Error"), std::string::npos) << r.output;
  EXPECT_EQ(lines(r.output), 1U) << r.output;
}

TEST(CliLearnOneEnvironment, SingleEnvironmentIsAClearError) {
  TempFolder t("learn_single");
  const fs::path cfg = t.write("small.yaml", config_text(false));
  ASSERT_EQ(run_cli("run --quiet --out out '" + cfg.string() + "'", t.path()).status, 0);
  // One environment: no held-out section in the run's summary.
  EXPECT_EQ(slurp(t.path() / "out" / "summary.md").find("Held-out"), std::string::npos);
  const auto r = run_cli("learn '" + (t.path() / "out").string() + "'");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("--by environment: the folder has a single environment with truth "
                          "('narrow'); leave-one-out needs at least two"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(lines(r.output), 1U);
  // Leave one sensor out works on it.
  EXPECT_EQ(run_cli("learn --quiet --by sensor '" + (t.path() / "out").string() + "'").status, 0);
}

}  // namespace
