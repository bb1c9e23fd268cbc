// The experiment config: structure, strictness, locations in errors, and the
// checking of plugin params against plugin schemas.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "dsc/config.hpp"
#include "dsc/error.hpp"
#include "dsc/resolved_plugins.hpp"

namespace fs = std::filesystem;

namespace {

class ConfigTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("dsc_config_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
            "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    std::ofstream(dir_ / "log.dsclog") << "dsclog 1\n";
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write(const std::string& text) {
    fs::path p = dir_ / "x.yaml";
    std::ofstream(p) << text;
    return p;
  }

  // The message of the ConfigError that loading `text` throws ("" if none).
  std::string error_of(const std::string& text) {
    try {
      (void)dsc::load_config(write(text));
    } catch (const dsc::ConfigError& e) {
      return e.what();
    }
    return "";
  }

  fs::path dir_;
};

const char* kMinimal =
    "sensors:\n"
    "  - {name: laser, plugin: fixture_point}\n"
    "runs:\n"
    "  - {log: log.dsclog}\n";

TEST_F(ConfigTest, MinimalConfigTakesTheDocumentedDefaults) {
  const dsc::Config c = dsc::load_config(write(kMinimal));
  EXPECT_EQ(c.name, "x");
  EXPECT_DOUBLE_EQ(c.grid.size_m, 28.0);
  EXPECT_DOUBLE_EQ(c.grid.resolution_m, 0.1016);
  EXPECT_FALSE(c.grid.centre.has_value());
  EXPECT_DOUBLE_EQ(c.sampling.first_m, 1.0);
  EXPECT_DOUBLE_EQ(c.sampling.every_m, 0.5);
  EXPECT_EQ(c.sampling.count, 10);
  ASSERT_EQ(c.evaluation.scores.size(), 1U);
  EXPECT_EQ(c.evaluation.scores[0], dsc::ScoreAggregation::kMeanSuspect);
  EXPECT_EQ(c.evaluation.binarize, dsc::EvaluationConfig::Binarize::kOtsu);
  EXPECT_EQ(c.evaluation.baddeley_x, dsc::eval::BaddeleyX::kUnion);
  ASSERT_TRUE(c.evaluation.error_threshold.has_value());
  EXPECT_DOUBLE_EQ(*c.evaluation.error_threshold, 300.0);
  EXPECT_DOUBLE_EQ(c.evaluation.baddeley_c, 100.0);
  ASSERT_EQ(c.sensors.size(), 1U);
  EXPECT_EQ(c.sensors[0].model.plugin, "fixture_point");
  EXPECT_EQ(c.sensors[0].device, "laser");
  ASSERT_EQ(c.runs.size(), 1U);
  EXPECT_EQ(c.runs[0].kind, dsc::RunConfig::Kind::kLog);
  EXPECT_EQ(c.runs[0].path, (dir_ / "log.dsclog").lexically_normal());  // relative to the config
  EXPECT_EQ(c.runs[0].name, "log");
  EXPECT_EQ(c.output.dir, fs::path("results") / "x");
}

TEST_F(ConfigTest, UnknownKeyIsNamedWithLineAndColumn) {
  const std::string msg = error_of(std::string(kMinimal) + "grid:\n  size_m: 20\n  colour: red\n");
  // "colour" is on line 7, column 3 (1-based).
  EXPECT_NE(msg.find("x.yaml:7:3: grid: unknown key 'colour'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("allowed:"), std::string::npos) << msg;
}

TEST_F(ConfigTest, WrongTypeIsNamedWithKeyPath) {
  const std::string msg = error_of(std::string(kMinimal) + "sampling:\n  count: many\n");
  EXPECT_NE(msg.find("x.yaml:6:10: sampling.count: expected an integer, got 'many'"),
            std::string::npos)
      << msg;
}

TEST_F(ConfigTest, OutOfRangeValueIsRejected) {
  const std::string msg = error_of(std::string(kMinimal) + "sampling: {every_m: -1}\n");
  EXPECT_NE(msg.find("sampling.every_m: value -1 is out of range"), std::string::npos) << msg;
}

TEST_F(ConfigTest, MissingRequiredKeyIsNamed) {
  const std::string msg = error_of("runs:\n  - {log: log.dsclog}\n");
  EXPECT_NE(msg.find("x.yaml:1:1: missing required key 'sensors'"), std::string::npos) << msg;
}

TEST_F(ConfigTest, YamlSyntaxErrorHasItsLocation) {
  const std::string msg = error_of("sensors: [\n  {name: a\n");
  EXPECT_NE(msg.find("x.yaml:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("invalid YAML"), std::string::npos) << msg;
}

TEST_F(ConfigTest, RunNeedsExactlyOneSource) {
  EXPECT_NE(error_of("sensors: [{plugin: fixture_point}]\nruns: [{name: a}]\n")
                .find("exactly one of 'log' or 'world'"),
            std::string::npos);
  EXPECT_NE(error_of("sensors: [{plugin: fixture_point}]\nruns: [{log: a, world: b}]\n")
                .find("exactly one of 'log' or 'world'"),
            std::string::npos);
}

TEST_F(ConfigTest, RunSensorsMustBeConfigured) {
  const std::string msg = error_of(
      "sensors: [{name: laser, plugin: fixture_point}]\n"
      "runs: [{log: log.dsclog, sensors: [sonar]}]\n");
  EXPECT_NE(msg.find("no sensor named 'sonar'"), std::string::npos) << msg;
}

TEST_F(ConfigTest, DuplicateNamesAreRejected) {
  const std::string msg = error_of(
      "sensors: [{name: a, plugin: fixture_point}, {name: a, plugin: fixture_point}]\n"
      "runs: [{log: log.dsclog}]\n");
  EXPECT_NE(msg.find("two sensors are named 'a'"), std::string::npos) << msg;
}

TEST_F(ConfigTest, DataDirVariableNeedsAValue) {
  ::unsetenv("DSC_DATA_DIR");
  const std::string msg =
      error_of("sensors: [{plugin: fixture_point}]\nruns: [{log: '${data_dir}/a.clf'}]\n");
  EXPECT_NE(msg.find("${data_dir} is used but not set"), std::string::npos) << msg;
  // With data_dir set (relative to the config), it expands.
  const dsc::Config c = dsc::load_config(write(
      "data_dir: data\nsensors: [{plugin: fixture_point}]\nruns: [{log: '${data_dir}/a.clf'}]\n"));
  EXPECT_EQ(c.runs[0].path, (dir_ / "data" / "a.clf").lexically_normal());
  // The command-line override wins.
  dsc::LoadOptions opt;
  opt.data_dir = "/somewhere";
  const dsc::Config d = dsc::load_config(dir_ / "x.yaml", opt);
  EXPECT_EQ(d.runs[0].path, fs::path("/somewhere/a.clf"));
}

TEST_F(ConfigTest, WorldRunsExpandSeeds) {
  const dsc::Config c = dsc::load_config(
      write("sensors: [{plugin: fixture_point}]\nruns: [{world: w.yaml, seeds: [3, 4]}]\n"));
  EXPECT_EQ(c.runs[0].kind, dsc::RunConfig::Kind::kWorld);
  EXPECT_EQ(c.runs[0].seeds, (std::vector<std::uint64_t>{3, 4}));
}

// ---- plugin params against schemas (needs the built plugins) ----

class ResolveTest : public ConfigTest {
 protected:
  dsc::ResolvedPlugins resolve(const std::string& indicators) {
    const std::string text =
        "plugin_paths: ['" + std::string(DSC_TEST_FIXTURE_DIR) + "', '" +
        std::string(DSC_TEST_PLUGIN_DIR) +
        "']\n"
        "sensors: [{name: laser, plugin: fixture_point, params: {occupied: 0.7}}]\n"
        "runs: [{log: log.dsclog}]\n" +
        indicators;
    return dsc::resolve_plugins(dsc::load_config(write(text)), dsc::PluginRegistry::instance());
  }
  std::string resolve_error(const std::string& indicators) {
    try {
      (void)resolve(indicators);
    } catch (const dsc::Error& e) {
      return e.what();
    }
    return "";
  }
};

TEST_F(ResolveTest, DefaultSweepIsTable1) {
  const dsc::ResolvedPlugins r = resolve("indicators: [{plugin: total}]\n");
  ASSERT_EQ(r.sensors.size(), 1U);
  EXPECT_DOUBLE_EQ(r.sensors[0].fixed.get("occupied"), 0.7);
  EXPECT_DOUBLE_EQ(r.sensors[0].fixed.get("max_range"), 8.0);  // schema default
  ASSERT_EQ(r.indicators.size(), 1U);
  const dsc::ResolvedPlugin& t = r.indicators[0];
  ASSERT_EQ(t.swept_names, std::vector<std::string>{"threshold"});
  ASSERT_EQ(t.point_count(), 20U);  // 0.25..5.0 step 0.25
  std::vector<double> v;
  t.point(0, v);
  EXPECT_DOUBLE_EQ(v[0], 0.25);
  t.point(19, v);
  EXPECT_DOUBLE_EQ(v[0], 5.0);
  EXPECT_EQ(dsc::format_point(t, v), "threshold=5");
}

TEST_F(ResolveTest, SweepForms) {
  const dsc::ResolvedPlugins r = resolve(
      "indicators:\n"
      "  - {plugin: total, name: fixed, params: {threshold: 1.5}}\n"
      "  - {plugin: total, name: list, params: {threshold: [1, 2, 4]}}\n"
      "  - {plugin: total, name: range, params: {threshold: {min: 1, max: 2, step: 0.5}}}\n");
  ASSERT_EQ(r.indicators.size(), 3U);
  EXPECT_EQ(r.indicators[0].sweep[0], std::vector<double>{1.5});
  EXPECT_EQ(r.indicators[1].sweep[0], (std::vector<double>{1, 2, 4}));
  EXPECT_EQ(r.indicators[2].sweep[0], (std::vector<double>{1, 1.5, 2}));
}

TEST_F(ResolveTest, UnknownParamListsTheDeclaredOnes) {
  // The value of the unknown key is at column 49 of line 4 (1-based).
  const std::string msg = resolve_error("indicators: [{plugin: total, params: {treshold: 1}}]\n");
  EXPECT_NE(msg.find("x.yaml:4:49: indicators[0].params.treshold: plugin 'total' has no "
                     "parameter 'treshold' (its parameters: threshold"),
            std::string::npos)
      << msg;
}

TEST_F(ResolveTest, OutOfRangeParamIsRejected) {
  const std::string msg = resolve_error("indicators: [{plugin: total, params: {threshold: -2}}]\n");
  EXPECT_NE(msg.find("value -2 is out of the range"), std::string::npos) << msg;
}

TEST_F(ResolveTest, UnknownPluginListsWhatWasFoundAndWhere) {
  // The plugin use (its map) starts at column 14 of line 4.
  const std::string msg = resolve_error("indicators: [{plugin: nosuch}]\n");
  EXPECT_NE(msg.find("x.yaml:4:14: no indicator"), std::string::npos) << msg;
  EXPECT_NE(msg.find("no indicator plugin named 'nosuch'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("total ("), std::string::npos) << msg;
  EXPECT_NE(msg.find("Searched:"), std::string::npos) << msg;
  EXPECT_NE(msg.find(DSC_TEST_PLUGIN_DIR), std::string::npos) << msg;
}

TEST_F(ResolveTest, ConstructorChecksAreReportedAtTheConfigLocation) {
  // connectivity 6 is inside the schema's integer range [4, 8] but the area
  // plugin accepts only 4 or 8; the plugin use starts at line 4, column 14.
  const std::string msg =
      resolve_error("indicators: [{plugin: area, params: {connectivity: 6}}]\n");
  EXPECT_NE(msg.find("x.yaml:4:14: plugin 'area' refuses its parameters:"), std::string::npos)
      << msg;
  EXPECT_NE(msg.find("connectivity must be 4 or 8, got 6"), std::string::npos) << msg;
}

TEST_F(ResolveTest, DefaultPointIsTheSchemaDefault) {
  const dsc::ResolvedPlugins r = resolve("indicators: [{plugin: total}]\n");
  // total's schema default is its first sweep value, 0.25.
  EXPECT_EQ(r.indicators[0].default_point(), 0U);
}

}  // namespace
