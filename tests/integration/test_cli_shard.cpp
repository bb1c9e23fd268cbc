// `run --shard I/N`, `--resume` and `merge` end to end (docs/cluster.md): a
// small config run whole and as 1, 2, 3 and 8 shards merged in any order
// gives the same files; merge refuses missing, duplicated and foreign shards.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <regex>
#include <set>

#include "cli_util.hpp"

namespace fs = std::filesystem;
using dsc::test::run_cli;
using dsc::test::slurp;
using dsc::test::TempFolder;

namespace {

// The parts appended into one string (GCC 12 warns falsely, -Wrestrict, on
// "literal" + std::string).
template <typename... T>
std::string cat(const T&... parts) {
  std::string s;
  ((s += parts), ...);
  return s;
}

// Six runs: two narrow seeds and one window seed, each with sonar and laser.
std::string config_text(int samples = 3) {
  return cat(
      "name: shards\n"
      "sensors:\n"
      "  - {name: sonar, plugin: sonar_cone, params: {max_range: 6.5}}\n"
      "  - {name: laser, plugin: laser_beam, params: {max_range: 8.0}}\n"
      "indicators:\n"
      "  - {plugin: total}\n"
      "  - {plugin: gambino, params: {threshold: [1, 2]}}\n"
      "runs:\n"
      "  - {name: narrow, world: '",
      DSC_SOURCE_DIR, "/configs/worlds/narrow.yaml', seeds: [1, 2]}\n",
      "  - {name: window, world: '", DSC_SOURCE_DIR, "/configs/worlds/window.yaml', seeds: [1]}\n",
      "sampling: {first_m: 1.0, every_m: 0.5, count: ", std::to_string(samples), "}\n");
}

// Every file under `dir`, relative, sorted.
std::set<std::string> files_of(const fs::path& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file()) out.insert(fs::relative(e.path(), dir).generic_string());
  }
  return out;
}

// The wall times a run measures, which no two runs share (docs/cluster.md):
// runs[].seconds in manifest.json, their sum in report.html.
std::string without_wall_times(const std::string& file, std::string text) {
  if (file == "manifest.json") {
    return std::regex_replace(text, std::regex(R"("seconds": [-0-9.e+]+)"), "\"seconds\": S");
  }
  if (file == "report.html") {
    return std::regex_replace(text, std::regex(R"(runs took [0-9.]+ s in all)"),
                              "runs took S s in all");
  }
  return text;
}

// The same files, the same bytes but for the wall times; `files` of them.
void expect_same_folder(const fs::path& whole, const fs::path& merged, std::size_t count) {
  const std::set<std::string> files = files_of(whole);
  EXPECT_EQ(files, files_of(merged));
  EXPECT_EQ(files.size(), count);
  for (const std::string& f : files) {
    EXPECT_TRUE(without_wall_times(f, slurp(whole / f)) == without_wall_times(f, slurp(merged / f)))
        << f << " differs between " << whole << " and " << merged;
  }
}

nlohmann::json manifest(const fs::path& dir) {
  return nlohmann::json::parse(slurp(dir / "manifest.json"));
}

class CliShard : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    folder_ = new TempFolder("shard");
    config_ = folder_->write("shards.yaml", config_text());
    ASSERT_EQ(run_cli(cat("run --quiet '", config_.string(), "' --out whole"), path()).status, 0);
  }
  static void TearDownTestSuite() {
    delete folder_;
    folder_ = nullptr;
  }
  static const fs::path& path() { return folder_->path(); }
  // Runs shard i/n into <name>; returns its folder.
  static fs::path shard(std::size_t i, std::size_t n, const std::string& name) {
    const auto r = run_cli(cat("run --quiet '", config_.string(), "' --shard ", std::to_string(i),
                               "/", std::to_string(n), " --out ", name),
                           path());
    EXPECT_EQ(r.status, 0) << r.output;
    return path() / name;
  }
  static TempFolder* folder_;
  static fs::path config_;
};
TempFolder* CliShard::folder_ = nullptr;
fs::path CliShard::config_;

TEST_F(CliShard, MergedShardsEqualTheWholeRunInAnyOrder) {
  // Shard orders given to merge: 1 shard; 2 reversed; 3 shuffled; 8 (two of
  // them empty: six runs) shuffled.
  const std::vector<std::vector<std::size_t>> orders = {
      {0}, {1, 0}, {2, 0, 1}, {5, 7, 0, 3, 6, 1, 4, 2}};
  for (const auto& order : orders) {
    const std::size_t n = order.size();
    std::string parts;
    std::size_t runs = 0;
    for (const std::size_t i : order) {
      const fs::path p = shard(i, n, cat("s", std::to_string(n), "_", std::to_string(i)));
      runs += manifest(p)["runs"].size();
      parts += cat(" '", p.string(), "'");
    }
    EXPECT_EQ(runs, 6U) << n << " shards";
    const std::string out = cat("merged", std::to_string(n));
    const auto r = run_cli(cat("merge --quiet ", out, parts), path());
    ASSERT_EQ(r.status, 0) << r.output;
    // 7 files, and per run: grid, grid_gray, truth, error, 2 conflict maps,
    // 2 best-point maps, grid.yaml + .pgm.
    expect_same_folder(path() / "whole", path() / out, 7U + 6U * 10U);
    EXPECT_TRUE(fs::exists(path() / out / "runs/window-s1-laser/conflict_gambino_best.png"));
    // The merged manifest carries each run's seconds from its shard.
    const nlohmann::json merged = manifest(path() / out);
    for (const std::size_t i : order) {
      const nlohmann::json part =
          manifest(path() / cat("s", std::to_string(n), "_", std::to_string(i)));
      for (const auto& run : part["runs"]) {
        bool found = false;
        for (const auto& m : merged["runs"]) {
          if (m["name"] == run["name"]) {
            found = true;
            EXPECT_EQ(m["seconds"], run["seconds"]) << run["name"];
          }
        }
        EXPECT_TRUE(found) << run["name"];
      }
    }
  }
}

// The shard folder: its runs (the assignment by expected work: the six runs'
// estimates are 163.82, 163.82, 163.10, 163.10, 163.82, 163.82 scans; the
// sonar runs first, longest first: 0→A, 4→B, 2→C (163.10); then the laser
// runs: 1→C (least loaded), 5→A, 3→B: B = {3, 4}), the config's hash, the
// plan, no analysis files, and the final cells of each run.
TEST_F(CliShard, AShardFolderHoldsItsRunsAndThePlan) {
  const fs::path s = shard(1, 3, "one_of_three");
  const nlohmann::json m = manifest(s);
  EXPECT_EQ(m["shard"]["index"], 1);
  EXPECT_EQ(m["shard"]["count"], 3);
  EXPECT_EQ(m["shard"]["runs"], nlohmann::json::array({3, 4}));
  ASSERT_EQ(m["runs"].size(), 2U);
  EXPECT_EQ(m["runs"][0]["name"], "narrow-s2-laser");
  EXPECT_EQ(m["runs"][1]["name"], "window-s1-sonar");
  ASSERT_EQ(m["shard"]["plan"].size(), 6U);
  EXPECT_EQ(m["shard"]["plan"][5]["name"], "window-s1-laser");
  EXPECT_EQ(m["config_sha256"].get<std::string>().size(), 64U);
  EXPECT_EQ(m["config_sha256"], manifest(path() / "whole")["config_sha256"]);
  for (const char* f : {"points.csv", "summary.csv", "summary.md", "report.html"}) {
    EXPECT_FALSE(fs::exists(s / f)) << f;
  }
  EXPECT_EQ(m["shard"]["plan"][1]["sensors"], "laser");
  EXPECT_TRUE(fs::exists(s / "runs/window-s1-sonar/final_cells.bin"));
  EXPECT_FALSE(fs::exists(s / "runs/window-s1-sonar/conflict_total_best.png"));
  // samples.csv: 2 runs × 3 samples × 22 points, degraded empty.
  const std::string csv = slurp(s / "samples.csv");
  EXPECT_EQ(dsc::test::lines(csv), 1U + 2U * 3U * 22U);
  EXPECT_EQ(csv.substr(csv.size() - 2), ",\n");
}

TEST_F(CliShard, MergeRefusesMissingDuplicatedAndForeignShards) {
  const fs::path a = shard(0, 3, "m0");
  const fs::path b = shard(1, 3, "m1");
  const fs::path c = shard(2, 3, "m2");
  const auto merge = [&](const std::string& parts) {
    return run_cli(cat("merge --quiet bad", parts), path());
  };
  const auto q = [](const fs::path& p) { return cat(" '", p.string(), "'"); };

  auto r = merge(q(a) + q(c));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("shard 1 of 3 is missing"), std::string::npos) << r.output;

  r = merge(q(a) + q(b) + q(c) + q(b));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("shard 1/3 is given twice"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(b.string()), std::string::npos) << r.output;

  // A shard of another config (one more sample): another hash.
  const fs::path other_cfg = folder_->write("other.yaml", config_text(4));
  ASSERT_EQ(run_cli(cat("run --quiet '", other_cfg.string(), "' --shard 1/3 --out other1"), path())
                .status,
            0);
  r = merge(q(a) + q(path() / "other1") + q(c));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("differ in 'config_sha256' (they come from different configs)"),
            std::string::npos)
      << r.output;

  // A whole run's folder is not a shard.
  r = merge(q(path() / "whole"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("not a shard's folder"), std::string::npos) << r.output;

  // Shards of 2 with shards of 3.
  const fs::path d = shard(1, 2, "of_two");
  r = merge(q(a) + q(d) + q(c));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("different shard counts"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(path() / "bad"));  // nothing written
}

TEST_F(CliShard, BadShardArgumentIsAnError) {
  for (const char* bad : {"3/3", "1/0", "x"}) {
    const auto r =
        run_cli(cat("run --quiet '", config_.string(), "' --shard ", bad, " --out nope"), path());
    EXPECT_EQ(r.status, 2) << bad;
    EXPECT_NE(r.output.find("--shard: expected I/N"), std::string::npos) << r.output;
  }
  EXPECT_FALSE(fs::exists(path() / "nope"));
}

// --resume keeps a complete folder of this shard (its manifest, seconds and
// all, is untouched) and reruns one of another config or shard.
TEST_F(CliShard, ResumeSkipsACompleteShardOnly) {
  const fs::path s = shard(0, 2, "resume");
  const std::string before = slurp(s / "manifest.json");
  auto r = run_cli(cat("run '", config_.string(), "' --shard 0/2 --out resume --resume"), path());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("already complete for this shard 0/2; not run again"), std::string::npos)
      << r.output;
  EXPECT_EQ(slurp(s / "manifest.json"), before);
  // Shard 1/2 into the same folder: not this shard's results, so it runs.
  r = run_cli(cat("run '", config_.string(), "' --shard 1/2 --out resume --resume"), path());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("the results of shard 0/2"), std::string::npos) << r.output;
  EXPECT_EQ(manifest(s)["shard"]["index"], 1);
  // A whole run resumes too.
  r = run_cli(cat("run '", config_.string(), "' --out whole --resume"), path());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("already complete for this config"), std::string::npos) << r.output;
}

// A real-data study (docs/real-data.md): MIT CSAIL's first and last 6 m
// segments with corrected and raw-odometry poses (four runs), truth the
// reference map built from the corrected scans. Its shards each write the
// reference maps; the merged folder holds them and equals the whole run.
TEST(CliShardStudy, RealStudyShardsMergeToTheWholeRun) {
  const fs::path data = DSC_SHARED_DATA_DIR;
  if (!fs::exists(data / "mit-csail" / "mit-csail.clf")) {
    GTEST_SKIP() << "the shared robot logs are absent: no "
                 << (data / "mit-csail" / "mit-csail.clf") << " (docs/real-data.md)";
  }
  TempFolder t("shard_study");
  t.write("c.yaml",
          cat("name: csail_shards\n"
              "grid: {size_m: 20.0, resolution_m: 0.1016}\n"
              "sensors: [{name: laser, plugin: laser_beam, params: {max_range: 32.0, no_echo: "
              "ignore, max_used_range: 15.0}}]\n"
              "indicators: [{plugin: gambino, params: {threshold: [1.0, 2.0]}}]\n"
              "runs:\n"
              "  - {name: csail, log: '",
              (data / "mit-csail/mit-csail.clf").string(), "', corrected: '",
              (data / "mit-csail/csail-corrected.log.gz").string(),
              "', truth: reference, segments: {length_m: 6.0, count: 2}, poses: [corrected, "
              "odometry]}\n"
              "sampling: {first_m: 1.0, every_m: 0.5, count: 4}\n"));
  ASSERT_EQ(run_cli("run --quiet c.yaml --out whole", t.path()).status, 0);
  for (const char* s : {"0/2", "1/2"}) {
    const auto r = run_cli(
        cat("run --quiet c.yaml --shard ", s, " --out part", std::string(1, s[0])), t.path());
    ASSERT_EQ(r.status, 0) << r.output;
  }
  EXPECT_TRUE(fs::exists(t.path() / "part1/reference/csail.yaml"));
  // Each run's work is its segment's scans: four positive whole numbers.
  const auto part0 = manifest(t.path() / "part0");  // kept: the loop reads into it
  for (const auto& p : part0["shard"]["plan"]) {
    const double w = p["work"].get<double>();
    EXPECT_GT(w, 10.0);
    EXPECT_EQ(w, static_cast<double>(static_cast<long long>(w)));
  }
  const auto r = run_cli("merge --quiet merged part1 part0", t.path());
  ASSERT_EQ(r.status, 0) << r.output;
  // 7 files, reference .yaml/.pgm/.png, and per run: grid, grid_gray,
  // truth, error, 1 conflict map, 1 best-point map, grid.yaml + .pgm.
  expect_same_folder(t.path() / "whole", t.path() / "merged", 7U + 3U + 4U * 8U);
}

}  // namespace
