// `dsconflict run` end to end on the simulated narrow hallway: the result
// folder, its row counts, thread-count invariance, and interruption.
#include <gtest/gtest.h>

#include <sstream>

#include "cli_util.hpp"

namespace fs = std::filesystem;
using dsc::test::lines;
using dsc::test::run_cli;
using dsc::test::slurp;
using dsc::test::TempFolder;

namespace {

std::string config_text(const std::string& out) {
  return std::string(
             "name: small\n"
             "sensors:\n"
             "  - {name: sonar, plugin: sonar_cone, params: {max_range: 6.5}}\n"
             "indicators:\n"
             "  - {plugin: total}\n"
             "  - {plugin: gambino, params: {threshold: [1, 2]}}\n"
             "runs:\n"
             "  - {name: narrow, world: '") +
         DSC_SOURCE_DIR + "/configs/worlds/narrow.yaml', seeds: [1, 2]}\n" +
         "sampling: {first_m: 1.0, every_m: 0.5, count: 3}\n"
         "output: {dir: " +
         out + "}\n";
}

TEST(CliRun, WritesTheResultFolder) {
  TempFolder t("run_small");
  const fs::path cfg = t.write("small.yaml", config_text("out"));
  const auto r = run_cli("run --quiet '" + cfg.string() + "'", t.path());
  ASSERT_EQ(r.status, 0) << r.output;
  const fs::path out = t.path() / "out";
  for (const char* f :
       {"samples.csv", "points.csv", "summary.csv", "summary.md", "manifest.json", "config.yaml"}) {
    EXPECT_TRUE(fs::exists(out / f)) << f;
  }
  // 2 runs (seeds 1, 2; one sensor) × 3 samples × (20 total + 2 gambino points).
  EXPECT_EQ(lines(slurp(out / "samples.csv")), 1U + 2U * 3U * 22U);
  // points.csv: 22 points, one aggregation.
  EXPECT_EQ(lines(slurp(out / "points.csv")), 1U + 22U);
  // summary.csv: 2 indicators × 3 tests.
  EXPECT_EQ(lines(slurp(out / "summary.csv")), 1U + 2U * 3U);
  for (const char* run : {"narrow-s1-sonar", "narrow-s2-sonar"}) {
    for (const char* f : {"grid.png", "truth.png", "error.png", "conflict_total.png",
                          "conflict_gambino.png", "grid.yaml", "grid.pgm"}) {
      EXPECT_TRUE(fs::exists(out / "runs" / run / f)) << run << "/" << f;
    }
  }
  EXPECT_NE(slurp(out / "manifest.json").find("\"plugin\": \"gambino\""), std::string::npos);
}

TEST(CliRun, ResultsAreIdenticalForAnyThreadCount) {
  TempFolder t("run_jobs");
  const fs::path cfg = t.write("small.yaml", config_text("out"));
  ASSERT_EQ(run_cli("run --quiet --jobs 1 --out one '" + cfg.string() + "'", t.path()).status, 0);
  // Not quiet: the progress lines of two workers go through the CLI's lock
  // (the ThreadSanitizer run checks it).
  ASSERT_EQ(run_cli("run --jobs 2 --out two '" + cfg.string() + "'", t.path()).status, 0);
  const std::string a = slurp(t.path() / "one" / "samples.csv");
  EXPECT_GT(a.size(), 1000U);
  EXPECT_EQ(a, slurp(t.path() / "two" / "samples.csv"));
  for (const char* f : {"summary.csv", "points.csv", "summary.md"}) {
    EXPECT_EQ(slurp(t.path() / "one" / f), slurp(t.path() / "two" / f)) << f;
  }
}

// `analyze` on a run's folder rewrites every analysis file byte for byte;
// another rule changes them, and going back restores them.
TEST(CliRun, AnalyzeReproducesTheRunsFiles) {
  TempFolder t("run_analyze");
  const fs::path cfg = t.write("small.yaml", config_text("out"));
  ASSERT_EQ(run_cli("run --quiet '" + cfg.string() + "'", t.path()).status, 0);
  const fs::path out = t.path() / "out";
  const char* files[] = {"samples.csv", "points.csv",    "summary.csv",
                         "summary.md",  "manifest.json", "report.html"};
  std::vector<std::string> before;
  for (const char* f : files) before.push_back(slurp(out / f));
  const auto r = run_cli("analyze --quiet '" + out.string() + "'", t.path());
  ASSERT_EQ(r.status, 0) << r.output;
  for (std::size_t i = 0; i < std::size(files); ++i)
    EXPECT_EQ(slurp(out / files[i]), before[i]) << files[i];
  ASSERT_EQ(run_cli("analyze --quiet --error-threshold 1 '" + out.string() + "'", t.path()).status,
            0);
  EXPECT_NE(slurp(out / "summary.md"), before[3]);
  EXPECT_NE(slurp(out / "summary.md").find("Error ≥ 1 (fixed threshold)"), std::string::npos);
  ASSERT_EQ(
      run_cli("analyze --quiet --error-threshold 300 '" + out.string() + "'", t.path()).status, 0);
  for (std::size_t i = 0; i < std::size(files); ++i)
    EXPECT_EQ(slurp(out / files[i]), before[i]) << files[i];
  // Bad input: exit 2, the folder unchanged.
  const auto bad = run_cli("analyze --error-threshold much '" + out.string() + "'", t.path());
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.output.find("--error-threshold"), std::string::npos) << bad.output;
  const auto not_results = run_cli("analyze '" + t.path().string() + "'", t.path());
  EXPECT_EQ(not_results.status, 2);
  EXPECT_NE(not_results.output.find("manifest.json"), std::string::npos) << not_results.output;
  for (std::size_t i = 0; i < std::size(files); ++i)
    EXPECT_EQ(slurp(out / files[i]), before[i]) << files[i];
}

TEST(CliRun, RerunReplacesTheOldResults) {
  TempFolder t("run_rerun");
  const fs::path cfg = t.write("small.yaml", config_text("out"));
  ASSERT_EQ(run_cli("run --quiet '" + cfg.string() + "'", t.path()).status, 0);
  // Inside runs/ (which a run writes) a stale file goes with the old results.
  t.write("out/runs/stale.txt", "old");
  ASSERT_EQ(run_cli("run --quiet '" + cfg.string() + "'", t.path()).status, 0);
  EXPECT_FALSE(fs::exists(t.path() / "out" / "runs" / "stale.txt"));
  // Beside the results, a file a run does not write is the user's: the
  // folder is not replaced (issue 14 row 12).
  t.write("out/thesis.tex", "precious");
  const auto refused = run_cli("run --quiet '" + cfg.string() + "'", t.path());
  EXPECT_EQ(refused.status, 2) << refused.output;
  EXPECT_NE(refused.output.find("thesis.tex"), std::string::npos) << refused.output;
  EXPECT_TRUE(fs::exists(t.path() / "out" / "thesis.tex"));
  fs::remove(t.path() / "out" / "thesis.tex");
  EXPECT_TRUE(fs::exists(t.path() / "out" / "samples.csv"));
  std::size_t entries = 0;
  for (const auto& e : fs::directory_iterator(t.path())) {
    (void)e;
    ++entries;
  }
  EXPECT_EQ(entries, 2U);  // small.yaml and out: no leftover temporary folders
}

TEST(CliRun, RefusesToReplaceAFolderThatIsNotAResultFolder) {
  TempFolder t("run_refuse");
  const fs::path cfg = t.write("small.yaml", config_text("out"));
  fs::create_directories(t.path() / "mine");
  t.write("mine/thesis.tex", "precious");
  t.write("victim.txt", "precious");
  for (const char* out : {"mine", "victim.txt"}) {
    const auto r =
        run_cli("run --quiet --out " + std::string(out) + " '" + cfg.string() + "'", t.path());
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("is not a dsconflict result folder"), std::string::npos) << r.output;
  }
  EXPECT_EQ(slurp(t.path() / "mine" / "thesis.tex"), "precious");
  EXPECT_EQ(slurp(t.path() / "victim.txt"), "precious");
}

TEST(CliRun, OutputFolderWithATrailingSlash) {
  TempFolder t("run_slash");
  const fs::path cfg = t.write("small.yaml", config_text("out"));
  const auto r = run_cli("run --quiet --out res/ '" + cfg.string() + "'", t.path());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::exists(t.path() / "res" / "manifest.json"));
}

TEST(CliRun, InterruptLeavesNoResultFolder) {
  TempFolder t("run_interrupt");
  // Long enough to be interrupted: 80 seeds, one thread (about 0.1 s each).
  std::string cfg = config_text("out");
  const std::string seeds = "seeds: [1, 2]";
  std::string many = "seeds: [1";
  for (int i = 2; i <= 80; ++i) many += ", " + std::to_string(i);
  cfg.replace(cfg.find(seeds), seeds.size(), many + "]");
  const fs::path file = t.write("long.yaml", cfg);
  const std::string cmd = "sh -c \"'" + std::string(DSC_CLI) + "' run --quiet --jobs 1 '" +
                          file.string() + R"(' & p=\$!; sleep 0.5; kill -INT \$p; wait \$p")";
  const int st =
      std::system(("cd '" + t.path().string() + "' && " + cmd + " >/dev/null 2>&1").c_str());
  const int code = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  if (code == 0) GTEST_SKIP() << "the run finished within 0.5 s; nothing to interrupt";
  EXPECT_EQ(code, 130);
  for (const auto& e : fs::directory_iterator(t.path())) {
    EXPECT_EQ(e.path().filename(), "long.yaml") << "left behind: " << e.path();
  }
}

}  // namespace
