// The plugin registry (docs/design.md §9): loading real plugins and the test
// fixtures, refusals with messages naming the file, the unknown-name message,
// search path, and lifetime of plugin objects up to process exit.
//
// Real plugins are in DSC_TEST_PLUGIN_DIR (<build>/plugins), fixtures in
// DSC_TEST_FIXTURE_DIR (<build>/test-plugins); both must be built (they are
// part of the default build target). The registry is process-wide, so tests
// only assert what holds whatever other tests of this program ran before.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <numbers>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "dsc/cell_update.hpp"
#include "dsc/combine.hpp"
#include "dsc/error.hpp"
#include "dsc/fusion_grid.hpp"
#include "dsc/indicator.hpp"
#include "dsc/plugin.hpp"
#include "dsc/registry.hpp"
#include "dsc/sensor_model.hpp"

namespace {

namespace fs = std::filesystem;
using dsc::PluginError;
using dsc::PluginKind;
using dsc::PluginRegistry;

const fs::path kPlugins = DSC_TEST_PLUGIN_DIR;
const fs::path kFixtures = DSC_TEST_FIXTURE_DIR;

bool contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

// The message of the PluginError that `f` throws ("" if it throws none).
template <class F>
std::string plugin_error_of(F&& f) {
  try {
    f();
  } catch (const PluginError& e) {
    return e.what();
  }
  return "";
}

std::string canonical_string(const fs::path& p) { return fs::weakly_canonical(p).string(); }

class Registry : public ::testing::Test {
 protected:
  void SetUp() override {
    for (const char* f : {"dsc_total.so"}) {
      if (!fs::exists(kPlugins / f)) FAIL() << (kPlugins / f) << " is not built";
    }
    for (const char* f :
         {"dsc_fixture_point.so", "dsc_fixture_bad_abi.so", "dsc_fixture_no_symbols.so"}) {
      if (!fs::exists(kFixtures / f)) FAIL() << (kFixtures / f) << " is not built";
    }
  }
  PluginRegistry& registry = PluginRegistry::instance();
};

TEST_F(Registry, LoadsTheTotalIndicatorAndUsesIt) {
  const dsc::LoadedPlugin& p = registry.load_file(kPlugins / "dsc_total.so");
  ASSERT_NE(p.info, nullptr);
  EXPECT_EQ(p.info->name, "total");
  EXPECT_EQ(p.info->kind, PluginKind::kIndicator);
  EXPECT_EQ(p.info->abi_version, DSC_PLUGIN_ABI_VERSION);
  ASSERT_EQ(p.info->schema.params.size(), 1U);
  EXPECT_EQ(p.info->schema.params[0].name, "threshold");
  EXPECT_TRUE(p.info->schema.params[0].swept);
  EXPECT_EQ(p.path, fs::path(canonical_string(kPlugins / "dsc_total.so")));
  ASSERT_NE(p.create_indicator, nullptr);
  EXPECT_EQ(p.create_sensor, nullptr);

  // Updates from the fusion grid (4 × 4 grid): cell 5 gets {O .4}, {E .6},
  // {O .4}; cell 6 gets {O .4}, {E .6}. With the float evidence
  // (.4F·.6F = .24000000596...): cell 6's Con is ln(1/.76) = .274437;
  // cell 5 adds, on the state {O .16/.76, E .36/.76, Θ .24/.76}, the O .4
  // reading: k = .4·.36/.76 = .189474, Con = −ln(.810526) = .210071;
  // Σ = .484508.
  const dsc::GridGeometry geo(4, 4, 1.0, dsc::Point2{});
  dsc::FusionGrid grid(geo);
  std::vector<dsc::CellUpdate> updates;
  const std::vector<std::vector<dsc::CellEvidence>> readings = {
      {{5, 0.4F, 0.0F}, {6, 0.4F, 0.0F}}, {{5, 0.0F, 0.6F}}, {{5, 0.4F, 0.0F}, {6, 0.0F, 0.6F}}};
  std::unique_ptr<dsc::Indicator> total =
      p.create_indicator(dsc::default_fixed_params(p.info->schema));
  ASSERT_TRUE(total);
  total->reset(dsc::IndicatorContext{geo, {}, {}, grid.update_counts()});
  for (std::uint32_t r = 0; r < readings.size(); ++r) {
    updates.clear();
    grid.apply(0, r, readings[r], updates);
    total->observe(updates);
  }
  const double con6 = std::log(1.0 / 0.76);
  const double con5 = con6 + -std::log(1.0 - 0.4 * 0.36 / 0.76);
  EXPECT_NEAR(con5, 0.484508, 1e-6);

  dsc::IndicatorMap map;
  const double t1[] = {0.3};
  total->evaluate(dsc::ParamPoint{t1}, map);
  ASSERT_EQ(map.value.size(), 16U);
  ASSERT_EQ(map.suspect.size(), 16U);
  EXPECT_EQ(map.suspect[5], 1);
  EXPECT_NEAR(map.value[5], con5, 1e-6);  // float evidence: ~1e-8 off the decimals
  EXPECT_EQ(map.suspect[6], 0);           // .274 < .3
  EXPECT_EQ(map.value[6], 0.0F);
  const double t2[] = {0.25};
  total->evaluate(dsc::ParamPoint{t2}, map);
  EXPECT_EQ(map.suspect[6], 1);
  EXPECT_NEAR(map.value[6], con6, 1e-6);
  for (std::size_t i = 0; i < 16; ++i) {
    if (i != 5 && i != 6) {
      EXPECT_EQ(map.suspect[i], 0) << i;
      EXPECT_EQ(map.value[i], 0.0F) << i;
    }
  }
  total.reset();  // destroyed after use; the library stays loaded
  std::unique_ptr<dsc::Indicator> again =
      p.create_indicator(dsc::default_fixed_params(p.info->schema));
  ASSERT_TRUE(again);
}

TEST_F(Registry, LoadsTheFixtureSensorModelAndRasterizesOneReading) {
  const dsc::LoadedPlugin& p = registry.load_file(kFixtures / "dsc_fixture_point.so");
  EXPECT_EQ(p.info->name, "fixture_point");
  EXPECT_EQ(p.info->kind, PluginKind::kSensorModel);
  ASSERT_NE(p.create_sensor, nullptr);
  EXPECT_EQ(p.create_indicator, nullptr);
  dsc::ParamValues params = dsc::default_fixed_params(p.info->schema);
  EXPECT_EQ(params.get("occupied"), 0.6);
  EXPECT_EQ(params.get("max_range"), 8.0);
  params.set("occupied", 0.75);
  std::unique_ptr<dsc::SensorModel> model = p.create_sensor(params);
  ASSERT_TRUE(model);
  EXPECT_EQ(model->traits().max_range_m, 8.0);
  // 10 × 8 grid of 0.5 m cells from (−2.5, −2): a sensor at the origin
  // looking along +y (bearing π/2) with range 1.2 hits (≈0, 1.2), i.e.
  // cell x = ⌊2.5/0.5⌋ = 5, y = ⌊3.2/0.5⌋ = 6, index 6·10 + 5 = 65.
  const dsc::GridGeometry geo(10, 8, 0.5, dsc::Point2{-2.5, -2.0});
  model->bind(geo);
  EXPECT_EQ(model->max_cells_per_reading(), 1U);
  std::vector<dsc::CellEvidence> out;
  dsc::Reading r;
  r.bearing = std::numbers::pi / 2.0;
  r.range = 1.2;
  model->rasterize_append(r, out);
  ASSERT_EQ(out.size(), 1U);
  EXPECT_EQ(out[0].cell, 65U);
  EXPECT_EQ(out[0].o, 0.75F);
  EXPECT_EQ(out[0].e, 0.0F);
  // No echo: nothing; a hit outside the grid: nothing.
  r.no_echo = true;
  model->rasterize_append(r, out);
  r.no_echo = false;
  r.range = 7.0;
  model->rasterize_append(r, out);
  EXPECT_EQ(out.size(), 1U);
  // The hot path: the same evidence at the front of a caller's buffer of
  // max_cells_per_reading() entries, the count returned; a smaller buffer is
  // refused before the model writes anything.
  r.range = 1.2;
  std::vector<dsc::CellEvidence> buffer(1, dsc::CellEvidence{7U, 0.1F, 0.2F});
  ASSERT_EQ(model->rasterize(r, std::span<dsc::CellEvidence>(buffer)), 1U);
  EXPECT_EQ(buffer[0].cell, 65U);
  EXPECT_EQ(buffer[0].o, 0.75F);
  r.no_echo = true;
  EXPECT_EQ(model->rasterize(r, std::span<dsc::CellEvidence>(buffer)), 0U);
  try {
    (void)model->rasterize(r, std::span<dsc::CellEvidence>());
    ADD_FAILURE() << "an empty buffer was accepted";
  } catch (const std::length_error& e) {
    EXPECT_NE(std::string(e.what()).find("has 0 entries, the model needs 1"), std::string::npos)
        << e.what();
  }
}

TEST_F(Registry, RefusesAWrongAbiNamingTheFileAndBothVersions) {
  const fs::path f = kFixtures / "dsc_fixture_bad_abi.so";
  const std::string msg = plugin_error_of([&] { (void)registry.load_file(f); });
  ASSERT_FALSE(msg.empty()) << "loaded a plugin with ABI version 999";
  EXPECT_TRUE(contains(msg, f.string())) << msg;
  EXPECT_TRUE(contains(msg, "ABI version 999")) << msg;  // the plugin's
  EXPECT_TRUE(contains(msg, "ABI version " + std::to_string(DSC_PLUGIN_ABI_VERSION) + ";")) << msg;
  // Refused again on a second attempt (nothing half-registered).
  EXPECT_FALSE(plugin_error_of([&] { (void)registry.load_file(f); }).empty());
}

TEST_F(Registry, RefusesALibraryWithoutOurSymbolsNamingTheFile) {
  const fs::path f = kFixtures / "dsc_fixture_no_symbols.so";
  const std::string msg = plugin_error_of([&] { (void)registry.load_file(f); });
  ASSERT_FALSE(msg.empty());
  EXPECT_TRUE(contains(msg, f.string())) << msg;
  EXPECT_TRUE(contains(msg, "not a dsconflict plugin")) << msg;
  EXPECT_TRUE(contains(msg, DSC_SYMBOL_ABI)) << msg;
}

TEST_F(Registry, RefusesAMissingFileNamingIt) {
  const fs::path f = kFixtures / "dsc_does_not_exist.so";
  const std::string msg = plugin_error_of([&] { (void)registry.load_file(f); });
  EXPECT_TRUE(contains(msg, f.string())) << msg;
  EXPECT_TRUE(contains(msg, "does not exist")) << msg;
}

TEST_F(Registry, LoadingTheSameFileTwiceReturnsTheSameEntry) {
  const dsc::LoadedPlugin& a = registry.load_file(kPlugins / "dsc_total.so");
  const dsc::LoadedPlugin& b = registry.load_file(kPlugins / "dsc_total.so");
  // The same file spelled another way (through "..") is the same library.
  const dsc::LoadedPlugin& c =
      registry.load_file(kPlugins / ".." / kPlugins.filename() / "dsc_total.so");
  EXPECT_EQ(&a, &b);
  EXPECT_EQ(&a, &c);
  std::size_t totals = 0;
  for (const dsc::LoadedPlugin* p : registry.plugins()) {
    if (p->info->name == "total" && p->path == a.path) ++totals;
  }
  EXPECT_EQ(totals, 1U);
}

TEST_F(Registry, ScanFindsPluginsAndRecordsTheFixturesItCannotUse) {
  registry.scan({kPlugins, kFixtures, kFixtures / "no_such_folder"});
  const dsc::LoadedPlugin& total = registry.find(PluginKind::kIndicator, "total");
  EXPECT_EQ(total.path.parent_path(), fs::path(canonical_string(kPlugins)));
  EXPECT_EQ(registry.find(PluginKind::kSensorModel, "fixture_point").info->name, "fixture_point");
  EXPECT_EQ(registry.try_find(PluginKind::kSensorModel, "total"), nullptr);  // wrong kind
  bool bad_abi = false;
  bool no_symbols = false;
  for (const dsc::PluginProblem& pr : registry.problems()) {
    bad_abi = bad_abi || pr.path.filename() == "dsc_fixture_bad_abi.so";
    no_symbols = no_symbols || pr.path.filename() == "dsc_fixture_no_symbols.so";
  }
  EXPECT_TRUE(bad_abi);
  EXPECT_TRUE(no_symbols);
  // Missing folders are searched (and listed) but not an error.
  bool listed = false;
  for (const fs::path& s : registry.searched()) listed = listed || s.filename() == "no_such_folder";
  EXPECT_TRUE(listed);
  // create_* by name goes through find().
  EXPECT_TRUE(registry.create_indicator("total", dsc::default_fixed_params(total.info->schema)));
}

TEST_F(Registry, UnknownNameListsThePluginsFoundAndTheFoldersSearched) {
  registry.scan({kPlugins, kFixtures});
  const std::string msg =
      plugin_error_of([&] { (void)registry.find(PluginKind::kIndicator, "no_such_indicator"); });
  ASSERT_FALSE(msg.empty());
  EXPECT_TRUE(contains(msg, "no indicator plugin named 'no_such_indicator'")) << msg;
  EXPECT_TRUE(contains(msg, "total (" + canonical_string(kPlugins / "dsc_total.so") + ")")) << msg;
  EXPECT_TRUE(contains(msg, canonical_string(kPlugins))) << msg;
  EXPECT_TRUE(contains(msg, canonical_string(kFixtures))) << msg;
  EXPECT_TRUE(contains(msg, "dsc_fixture_bad_abi.so")) << msg;  // the problems met
  EXPECT_TRUE(contains(msg, "DSC_PLUGIN_PATH")) << msg;         // and how to add a folder
  // Sensor models are listed for a sensor-model name; indicators are not.
  const std::string smsg =
      plugin_error_of([&] { (void)registry.find(PluginKind::kSensorModel, "sonar_cone_x"); });
  EXPECT_TRUE(contains(smsg, "fixture_point (")) << smsg;
  EXPECT_FALSE(contains(smsg, "total (")) << smsg;
  EXPECT_THROW((void)registry.create_indicator("no_such_indicator", dsc::ParamValues{}),
               PluginError);
}

TEST(PluginSearchPath, HonoursDscPluginPathInOrder) {
  const char* old = std::getenv("DSC_PLUGIN_PATH");
  const std::string saved = old != nullptr ? old : "";
  ASSERT_EQ(setenv("DSC_PLUGIN_PATH", "/opt/a:/opt/b::/opt/c:", 1), 0);
  const std::vector<fs::path> p = dsc::plugin_search_path({"/cfg/one", "/cfg/two"});
  if (old != nullptr) {
    setenv("DSC_PLUGIN_PATH", saved.c_str(), 1);
  } else {
    unsetenv("DSC_PLUGIN_PATH");
  }
  // Order: the extra (config) folders, then $DSC_PLUGIN_PATH (empty parts
  // skipped), then the build tree's plugins folder — and nothing else: a
  // program run from the build tree does not search an install tree (and an
  // installed one not the build tree), so no plugin is found twice.
  ASSERT_EQ(p.size(), 6U);
  EXPECT_EQ(p[0], fs::path("/cfg/one"));
  EXPECT_EQ(p[1], fs::path("/cfg/two"));
  EXPECT_EQ(p[2], fs::path("/opt/a"));
  EXPECT_EQ(p[3], fs::path("/opt/b"));
  EXPECT_EQ(p[4], fs::path("/opt/c"));
  EXPECT_EQ(p[5], kPlugins);
}

TEST(PluginSearchPath, WithoutTheVariableStartsWithExtraThenTheBuildTree) {
  const char* old = std::getenv("DSC_PLUGIN_PATH");
  const std::string saved = old != nullptr ? old : "";
  unsetenv("DSC_PLUGIN_PATH");
  const std::vector<fs::path> p = dsc::plugin_search_path({"/cfg/one"});
  if (old != nullptr) setenv("DSC_PLUGIN_PATH", saved.c_str(), 1);
  ASSERT_GE(p.size(), 2U);
  EXPECT_EQ(p[0], fs::path("/cfg/one"));
  EXPECT_EQ(p[1], kPlugins);
}

// Lifetime (docs/design.md §9): plugin objects may be destroyed at any time,
// including by static destructors at exit, because the registry never unloads
// a library. Each death test runs the statement in a child process and
// requires a clean exit (status 0) — a crash during static destruction (an
// unloaded library's destructor) would be a signal, not status 0.
void hold_plugin_objects_until_exit() {
  PluginRegistry& r = PluginRegistry::instance();
  const dsc::LoadedPlugin& total = r.load_file(kPlugins / "dsc_total.so");
  const dsc::LoadedPlugin& point = r.load_file(kFixtures / "dsc_fixture_point.so");
  static std::unique_ptr<dsc::Indicator> indicator;
  static std::unique_ptr<dsc::SensorModel> model;
  indicator = total.create_indicator(dsc::default_fixed_params(total.info->schema));
  static const std::vector<std::uint32_t> counts(4, 0U);
  indicator->reset(
      dsc::IndicatorContext{dsc::GridGeometry(2, 2, 1.0, dsc::Point2{}), {}, {}, counts});
  model = point.create_sensor(dsc::default_fixed_params(point.info->schema));
  // A plugin object destroyed before exit, too.
  auto temporary = total.create_indicator(dsc::default_fixed_params(total.info->schema));
  temporary.reset();
  std::exit(0);  // runs static destructors: indicator and model die here
}

TEST(RegistryLifetime, ObjectsAliveAtExitDoNotCrash) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  ASSERT_TRUE(fs::exists(kPlugins / "dsc_total.so"));
  ASSERT_TRUE(fs::exists(kFixtures / "dsc_fixture_point.so"));
  EXPECT_EXIT(hold_plugin_objects_until_exit(), ::testing::ExitedWithCode(0), "");
}

TEST(RegistryLifetime, ScanThenExitWithLiveObjectsDoesNotCrash) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        PluginRegistry& r = PluginRegistry::instance();
        r.scan({kPlugins, kFixtures});
        static auto keep = r.create_indicator("total", dsc::ParamValues{});
        std::exit(keep ? 0 : 3);
      },
      ::testing::ExitedWithCode(0), "");
}

}  // namespace
