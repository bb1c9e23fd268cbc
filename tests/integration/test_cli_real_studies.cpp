// The real-data studies (issue 12, docs/real-data.md) on the shared robot
// logs, small enough for the test suite: the two shipped configs validate to
// their documented run lists, and reduced runs of each study — MIT CSAIL's
// first and last 6 m segment with corrected and raw-odometry poses, one
// orebro segment at severities 0 and 4 — replay with the reference map as
// truth. Each test is skipped, saying why, when ../shared/data is absent.
#include <gtest/gtest.h>

#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli_util.hpp"
#include "dsc/map_io.hpp"

namespace fs = std::filesystem;
using dsc::test::run_cli;
using dsc::test::TempFolder;

namespace {

const fs::path kData = DSC_SHARED_DATA_DIR;

#define SKIP_WITHOUT(path) \
  if (!fs::exists(path))   \
  GTEST_SKIP() << "the shared robot logs are absent: no " << (path) << " (docs/real-data.md)"

// One sample row of samples.csv at one indicator point.
struct Row {
  int sample = 0;
  long long scans = 0;
  double error = 0.0;
};

// run → its rows of samples.csv for `indicator` at `point` (mean_suspect).
std::map<std::string, std::vector<Row>> samples(const fs::path& dir, const std::string& indicator,
                                                const std::string& point) {
  std::istringstream in(dsc::test::slurp(dir / "samples.csv"));
  std::string line;
  std::getline(
      in,
      line);  // run,entry,sensors,seed,sample,distance_m,scans,...,error,indicator,point,score,...
  std::map<std::string, std::vector<Row>> out;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
    if (f.size() < 15 || f[12] != indicator || f[13] != point || f[14] != "mean_suspect") continue;
    out[f[0]].push_back(Row{std::stoi(f[4]), std::stoll(f[6]), std::stod(f[11])});
  }
  return out;
}

TEST(RealStudies, ShippedConfigsPlanTheirRuns) {
  SKIP_WITHOUT(kData / "mit-csail" / "mit-csail.clf");
  SKIP_WITHOUT(kData / "radish-corrected");
  const std::string dir = "--data-dir '" + kData.string() + "'";
  const auto csail = run_cli("validate " + std::string(DSC_SOURCE_DIR) +
                             "/configs/real/csail_odometry.yaml " + dir);
  EXPECT_EQ(csail.status, 0) << csail.output;
  // 24 of the 57 segments × corrected, odometry.
  EXPECT_NE(csail.output.find("355 parameter points), 48 runs"), std::string::npos) << csail.output;
  const auto radish = run_cli("validate " + std::string(DSC_SOURCE_DIR) +
                              "/configs/real/radish_degraded.yaml " + dir);
  EXPECT_EQ(radish.status, 0) << radish.output;
  // 9 logs × 2 segments × 3 severities.
  EXPECT_NE(radish.output.find("355 parameter points), 54 runs"), std::string::npos)
      << radish.output;
}

TEST(RealStudies, CsailRawOdometryDriftsFromTheReferenceMap) {
  SKIP_WITHOUT(kData / "mit-csail" / "mit-csail.clf");
  TempFolder t("real_csail");
  t.write("c.yaml",
          "name: csail_smoke\n"
          "grid: {size_m: 20.0, resolution_m: 0.1016}\n"
          "sensors: [{name: laser, plugin: laser_beam, params: {max_range: 32.0, no_echo: "
          "ignore, max_used_range: 15.0}}]\n"
          "indicators: [{plugin: gambino, params: {threshold: 2.0}}]\n"
          "runs:\n"
          "  - {name: csail, log: '" +
              (kData / "mit-csail/mit-csail.clf").string() + "', corrected: '" +
              (kData / "mit-csail/csail-corrected.log.gz").string() +
              "', truth: reference, segments: {length_m: 6.0, count: 2}, poses: [corrected, "
              "odometry]}\n"
              "sampling: {first_m: 1.0, every_m: 0.5, count: 10}\n"
              "output: {dir: out, images: false, maps: false}\n");
  const auto res = run_cli("run --quiet c.yaml", t.path());
  ASSERT_EQ(res.status, 0) << res.output;
  const fs::path out = t.path() / "out";
  // The reference map: a map_server map of the building, beside its picture.
  ASSERT_TRUE(fs::exists(out / "reference" / "csail.png"));
  const dsc::MapServerMap ref = dsc::read_map_server(out / "reference" / "csail.yaml");
  const double occ = static_cast<double>(ref.map.count(dsc::CellLabel::occupied));
  const double fre = static_cast<double>(ref.map.count(dsc::CellLabel::free));
  EXPECT_GT(occ, 2000.0);                             // walls of a whole floor at 0.1 m
  EXPECT_GT(fre, 5.0 * occ);                          // rooms and corridors
  EXPECT_LT(occ + fre, 0.9 * ref.map.labels.size());  // beyond the walls: unlabelled
  // Segments 0 and 56 (first and last of 57), each with both pose modes; the
  // same scans at each sample; raw odometry ends with the larger Error.
  const auto rows = samples(out, "gambino", "threshold=2");
  ASSERT_EQ(rows.size(), 4u);
  for (const std::string seg : {"seg00", "seg56"}) {
    const auto& c = rows.at("csail-" + seg + "-corrected-laser");
    const auto& o = rows.at("csail-" + seg + "-odometry-laser");
    ASSERT_EQ(c.size(), 10u);
    ASSERT_EQ(o.size(), 10u);
    for (std::size_t j = 0; j < c.size(); ++j) EXPECT_EQ(c[j].scans, o[j].scans) << seg << " " << j;
    EXPECT_GT(o.back().error, 1.3 * c.back().error) << seg;
  }
}

TEST(RealStudies, RadishNoiseRaisesTheError) {
  const fs::path log = kData / "radish-corrected" / "orebro-corrected.log.gz";
  SKIP_WITHOUT(log);
  TempFolder t("real_radish");
  t.write("c.yaml",
          "name: radish_smoke\n"
          "seed: 12\n"
          "grid: {size_m: 20.0, resolution_m: 0.1016}\n"
          "sensors: [{name: laser, plugin: laser_beam, params: {max_range: 32.0, no_echo: "
          "ignore, max_used_range: 15.0}}]\n"
          "indicators: [{plugin: total, params: {threshold: 1.0}}]\n"
          "runs:\n"
          "  - {name: orebro, log: '" +
              log.string() +
              "', log_poses: corrected, truth: reference, poses: corrected, segments: "
              "{length_m: 6.0, count: 1}, odometry_noise: {alpha: [0.05, 0.002, 0.01, 0.001], "
              "severities: [0, 4]}}\n"
              "sampling: {first_m: 1.0, every_m: 0.5, count: 10}\n"
              "output: {dir: out, images: false, maps: false}\n");
  const auto res = run_cli("run --quiet c.yaml", t.path());
  ASSERT_EQ(res.status, 0) << res.output;
  const auto rows = samples(t.path() / "out", "total", "threshold=1");
  ASSERT_EQ(rows.size(), 2u);
  const auto& clean = rows.at("orebro-seg00-corrected-n0-laser");
  const auto& noisy = rows.at("orebro-seg00-corrected-n4-laser");
  ASSERT_EQ(clean.size(), 10u);
  ASSERT_EQ(noisy.size(), 10u);
  for (std::size_t j = 0; j < clean.size(); ++j) EXPECT_EQ(clean[j].scans, noisy[j].scans);
  EXPECT_GT(noisy.back().error, 1.3 * clean.back().error);
  // Same config, same numbers on one thread: the noise is fixed by the seed
  // and the run's name, not by the order the runs are taken in.
  const auto again = run_cli("run --quiet --jobs 1 c.yaml --out out2", t.path());
  ASSERT_EQ(again.status, 0) << again.output;
  EXPECT_EQ(dsc::test::slurp(t.path() / "out" / "samples.csv"),
            dsc::test::slurp(t.path() / "out2" / "samples.csv"));
}

}  // namespace
