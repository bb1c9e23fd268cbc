// The CLI's plugins and validate commands, and its handling of bad input.
#include <gtest/gtest.h>

#include "cli_util.hpp"

namespace fs = std::filesystem;
using dsc::test::run_cli;
using dsc::test::TempFolder;

namespace {

TEST(Cli, PluginsListsTheBuiltPluginsWithTheirSchemas) {
  const auto r = run_cli("plugins");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("indicator total"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("threshold"), std::string::npos);
  EXPECT_NE(r.output.find("sweep 0.25..5 step 0.25 (20 values)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("sensor_model sonar_cone"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("sensor_model laser_beam"), std::string::npos) << r.output;
}

TEST(Cli, PluginsJsonIsMachineReadable) {
  const auto r = run_cli("plugins --json");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("\"name\": \"total\""), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("\"count\": 20"), std::string::npos) << r.output;
}

// check-plugin: a built-in indicator keeps the contract (exit 0); the
// fixture that breaks it is reported check by check (exit 1); a sensor model
// or a missing file is bad input (exit 2).
TEST(Cli, CheckPluginHoldsAPluginToTheIndicatorContract) {
  const std::string plugins = DSC_PLUGIN_BUILD_DIR;
  const std::string fixtures = plugins + "/../test-plugins";
  auto r = run_cli("check-plugin '" + plugins + "/dsc_total.so'");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("ok   monotone"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("ok   eventful"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("total: keeps the contract"), std::string::npos) << r.output;
  r = run_cli("check-plugin '" + plugins + "/dsc_total.so' '" + fixtures +
              "/dsc_fixture_broken_indicator.so'");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("FAIL no_conflict: 300 suspect cells at point 0 without any conflict"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("fixture_broken_indicator: BREAKS the contract"), std::string::npos)
      << r.output;
  r = run_cli("check-plugin '" + plugins + "/dsc_laser_beam.so'");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("is a sensor_model plugin"), std::string::npos) << r.output;
  r = run_cli("check-plugin /nonexistent/dsc_x.so");
  EXPECT_EQ(r.status, 2) << r.output;
}

TEST(Cli, ValidateRejectsABrokenConfigWithFileLineColumn) {
  TempFolder t("validate_broken");
  const fs::path cfg = t.write("broken.yaml",
                               "sensors:\n"
                               "  - {name: laser, plugin: laser_beam, params: {max_range: -3}}\n"
                               "runs: [{world: w.yaml}]\n");
  const auto r = run_cli("validate '" + cfg.string() + "'");
  EXPECT_EQ(r.status, 2) << r.output;
  // The value -3 is at line 2, column 59 (1-based).
  EXPECT_NE(
      r.output.find("broken.yaml:2:59: sensors[0].params.max_range: value -3 is out of the range"),
      std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find('\n'), r.output.size() - 1) << "one line: " << r.output;
}

TEST(Cli, MissingConfigIsExit2) {
  const auto r = run_cli("validate /nonexistent/x.yaml");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("/nonexistent/x.yaml: cannot open file"), std::string::npos) << r.output;
}

TEST(Cli, UsageErrorIsExit2) {
  EXPECT_EQ(run_cli("frobnicate").status, 2);
  EXPECT_EQ(run_cli("run").status, 2);  // CONFIG missing
}

TEST(Cli, RunWithBadInputLeavesNoResultFolder) {
  TempFolder t("run_bad");
  const fs::path cfg = t.write("bad.yaml",
                               "sensors: [{name: laser, plugin: laser_beam}]\n"
                               "runs: [{log: missing.dsclog, format: dsclog}]\n"
                               "output: {dir: out}\n");
  const auto r = run_cli("run --quiet '" + cfg.string() + "'", t.path());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("missing.dsclog"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(t.path() / "out"));
  for (const auto& e : fs::directory_iterator(t.path())) {
    EXPECT_EQ(e.path().filename().string().find(".out.partial"), std::string::npos) << e.path();
  }
}

TEST(Cli, ValidateAcceptsTheExampleConfig) {
  const auto r =
      run_cli(std::string("validate '") + DSC_SOURCE_DIR + "/configs/examples/hallways.yaml'");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("ok"), std::string::npos) << r.output;
}

}  // namespace
