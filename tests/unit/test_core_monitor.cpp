// dsc::Monitor (dsc/monitor.hpp, docs/monitor.md): its answers equal the
// batch run's at every sample — field by field, exactly — for the same
// config expressed through the builder: a simulated hallway with sonar and
// laser fused and attribution on (with the truth map: Error, Δ², the advised
// map's Error), and a laser-only run of the real CARMEN log (no truth).
// Exact: both drive the same RunReplay with the same scans in the same
// order, so every floating-point operation is the same; a difference would
// be a wiring error (a parameter read differently, another grid, a device
// bound to the wrong sensor, travel summed otherwise). And the builder's and
// add_scan's bad input: each a dsc::Error naming what is wrong.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <new>
#include <string>
#include <vector>

#include "dsc/carmen.hpp"
#include "dsc/error.hpp"
#include "dsc/experiment.hpp"
#include "dsc/monitor.hpp"
#include "dsc/registry.hpp"
#include "dsc/resolved_plugins.hpp"
#include "dsc/sim/simulator.hpp"
#include "dsc/sim/world.hpp"

namespace fs = std::filesystem;

// Counts the allocations made while g_counting is set (the per-scan path
// must make none: CONTRIBUTING.md, hot paths).
namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
void* counted_alloc(std::size_t n) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1);
  void* p = std::malloc(n == 0 ? 1 : n);
  if (p == nullptr) throw std::bad_alloc();
  return p;
}
}  // namespace
void* operator new(std::size_t n) { return counted_alloc(n); }
void* operator new[](std::size_t n) { return counted_alloc(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace {

const fs::path kNarrow = fs::path(DSC_SOURCE_DIR) / "configs/worlds/narrow.yaml";
const fs::path kCsail = fs::path(DSC_SHARED_DATA_DIR) / "mit-csail/mit-csail.clf";

// The batch run's inputs: the simulator for worlds (as the CLI,
// tools/dsconflict/sources.cpp), the CARMEN reader for logs.
dsc::RunInputs inputs() {
  dsc::RunInputs in;
  in.open_source = [](const dsc::RunConfig& e,
                      std::uint64_t seed) -> std::unique_ptr<dsc::ScanSource> {
    if (e.kind == dsc::RunConfig::Kind::kLog) return std::make_unique<dsc::CarmenReader>(e.path);
    const dsc::sim::SimOptions o =
        e.sim ? dsc::sim::read_sim_options(*e.sim) : dsc::sim::SimOptions{};
    return dsc::sim::make_source(dsc::sim::load_world(e.path), o, seed);
  };
  in.truth = [](const dsc::RunConfig& e, std::uint64_t,
                const dsc::GridGeometry& g) -> std::optional<dsc::LabelMap> {
    if (e.kind == dsc::RunConfig::Kind::kLog) return std::nullopt;
    return dsc::sim::truth_map(dsc::sim::load_world(e.path), g);
  };
  return in;
}

struct Batch {
  dsc::Config config;
  dsc::ResolvedPlugins plugins;
  dsc::RunResult result;
};

Batch run_batch(const std::string& yaml) {
  Batch b;
  b.config = dsc::parse_config(yaml, fs::path(DSC_SOURCE_DIR) / "monitor_test.yaml");
  b.config.plugin_paths = {DSC_TEST_PLUGIN_DIR};
  b.plugins = dsc::resolve_plugins(b.config, dsc::PluginRegistry::instance());
  const dsc::RunInputs in = inputs();
  const std::vector<dsc::RunJob> jobs = dsc::plan_runs(b.config, in);
  EXPECT_EQ(jobs.size(), 1U);
  b.result = dsc::run_job(b.config, b.plugins, in, jobs.at(0), dsc::RunOptions{});
  return b;
}

void expect_same_sample(const dsc::Sample& m, const dsc::Sample& b) {
  EXPECT_EQ(m.index, b.index);
  EXPECT_EQ(m.scans, b.scans);
  EXPECT_EQ(m.readings, b.readings);
  EXPECT_EQ(m.cell_updates, b.cell_updates);
  EXPECT_EQ(m.observed_cells, b.observed_cells);
  EXPECT_EQ(m.error, b.error);
  EXPECT_EQ(m.truth_cells, b.truth_cells);
  ASSERT_EQ(m.indicators.size(), b.indicators.size());
  for (std::size_t i = 0; i < m.indicators.size(); ++i) {
    EXPECT_EQ(m.indicators[i].score, b.indicators[i].score) << "indicator " << i;
    EXPECT_EQ(m.indicators[i].suspect, b.indicators[i].suspect) << "indicator " << i;
    EXPECT_EQ(m.indicators[i].delta2, b.indicators[i].delta2) << "indicator " << i;
  }
  ASSERT_EQ(m.attribution.has_value(), b.attribution.has_value());
  if (m.attribution) {
    const dsc::SampleAttribution& x = *m.attribution;
    const dsc::SampleAttribution& y = *b.attribution;
    EXPECT_EQ(x.self, y.self);
    EXPECT_EQ(x.score, y.score);
    EXPECT_EQ(x.blamed, y.blamed);
    EXPECT_EQ(x.cross, y.cross);
    EXPECT_EQ(x.undecided, y.undecided);
    EXPECT_EQ(x.advice, y.advice);
    EXPECT_EQ(x.advice_error, y.advice_error);
  }
}

// Feeds every scan of `source` (at most max_scans) to the monitor and, with
// the batch run's schedule, takes sample j before the first scan whose
// travel reaches first_m + j·every_m — where the batch run samples. Checks
// each against the batch's, the travel after each sampled scan, and returns
// the number of samples compared.
int replay_and_compare(dsc::Monitor& monitor, dsc::ScanSource& source, const Batch& batch,
                       long long max_scans) {
  const dsc::SamplingConfig& s = batch.config.sampling;
  dsc::Scan scan;
  std::optional<dsc::Point2> last;
  int next = 0;
  while (source.next(scan) && static_cast<long long>(monitor.scans()) < max_scans) {
    if (!last) last = dsc::Point2{scan.robot.x, scan.robot.y};
    const double dx = scan.robot.x - last->x;
    const double dy = scan.robot.y - last->y;
    const double travel = monitor.distance_m() + std::sqrt(dx * dx + dy * dy);
    last = dsc::Point2{scan.robot.x, scan.robot.y};
    const int before = next;
    while (next < s.count && travel >= s.first_m + next * s.every_m) {
      const dsc::Sample m = monitor.sample();
      EXPECT_LT(static_cast<std::size_t>(next), batch.result.samples.size());
      if (static_cast<std::size_t>(next) >= batch.result.samples.size()) return next;
      SCOPED_TRACE("sample " + std::to_string(next));
      expect_same_sample(m, batch.result.samples[static_cast<std::size_t>(next)]);
      ++next;
    }
    monitor.add_scan(scan);
    if (next != before) {
      // The batch's sample distance includes the scan it sampled before.
      EXPECT_EQ(monitor.distance_m(),
                batch.result.samples[static_cast<std::size_t>(next - 1)].distance_m);
    }
  }
  EXPECT_EQ(monitor.scans(), batch.result.scans);
  EXPECT_EQ(monitor.readings(), batch.result.readings);
  EXPECT_EQ(monitor.skipped_readings(), batch.result.skipped_readings);
  EXPECT_EQ(monitor.cell_updates(), batch.result.cell_updates);
  return next;
}

const std::string kHallwayYaml =
    "name: monitor_hallway\n"
    "grid: {size_m: 28.0, resolution_m: 0.1016, centre: start}\n"
    "sensors:\n"
    "  - {name: sonar, plugin: sonar_cone, params: {beta: 15, tolerance: 0.5, max_occupied: 0.98,"
    " max_range: 6.5, no_echo: free, update_rate: 3.125}}\n"
    "  - {name: laser, plugin: laser_beam, params: {max_range: 8.0, max_used_range: 8.0,"
    " angular_resolution: 0.5, update_rate: 5.0}}\n"
    "indicators:\n"
    "  - {plugin: gambino}\n"
    "  - {plugin: total, params: {threshold: [0.5, 1.0, 2.5]}}\n"
    "runs:\n"
    "  - {name: narrow, world: '" +
    kNarrow.string() +
    "', seeds: [1], fuse: true,"
    " sim: {laser: {max_range_m: 8.0, quantum_m: 0.001}}}\n"
    "sampling: {first_m: 1.0, every_m: 0.5, count: 10}\n"
    "evaluation: {score: [mean_suspect, fraction_suspect]}\n"
    "attribution: {threshold: 1.0, ratio: 2.0, min_region_cells: 5, connectivity: 8}\n";

TEST(Monitor, FusedHallwayWithAttributionEqualsTheBatchRunAtEverySample) {
  const Batch batch = run_batch(kHallwayYaml);
  ASSERT_EQ(batch.result.samples.size(), 10U);

  const dsc::RunConfig& entry = batch.config.runs[0];
  std::unique_ptr<dsc::ScanSource> source = inputs().open_source(entry, 1);
  const dsc::sim::World world = dsc::sim::load_world(kNarrow);
  dsc::EvaluationConfig evaluation;
  evaluation.scores = {dsc::ScoreAggregation::kMeanSuspect,
                       dsc::ScoreAggregation::kFractionSuspect};
  dsc::AttributionRule rule;
  rule.threshold = 1.0;
  rule.ratio = 2.0;
  dsc::Monitor monitor =
      dsc::MonitorBuilder()
          .devices(source->devices())
          .plugin_path(DSC_TEST_PLUGIN_DIR)
          .sensor("sonar", "sonar_cone",
                  {{"beta", 15},  // an int: taken as 15.0
                   {"tolerance", 0.5},
                   {"max_occupied", 0.98},
                   {"max_range", 6.5},
                   {"no_echo", "free"},
                   {"update_rate", 3.125}})
          .sensor("laser", "laser_beam",
                  {{"max_range", 8.0},
                   {"max_used_range", 8.0},
                   {"angular_resolution", 0.5},
                   {"update_rate", 5.0}})
          .indicator("gambino")
          .indicator("total", {{"threshold", {0.5, 1.0, 2.5}}})
          .grid(28.0, 0.1016)
          .evaluation(evaluation)
          .attribution(rule)
          .truth([&](const dsc::GridGeometry& g) { return dsc::sim::truth_map(world, g); })
          .build();
  EXPECT_TRUE(monitor.attributing());
  EXPECT_FALSE(monitor.geometry().has_value());  // centred on the first scan
  EXPECT_EQ(monitor.point_count(0), 20U);        // gambino's default sweep 0.5..10
  EXPECT_EQ(monitor.point_count(1), 3U);
  EXPECT_EQ(monitor.point_label(1, 2), "threshold=2.5");
  // Fused grid 64 + 4 bytes, and two shadow states of 40 + 4 (docs/attribution.md).
  EXPECT_EQ(monitor.bytes_per_cell(), 36U + 88U);

  EXPECT_EQ(replay_and_compare(monitor, *source, batch, 1LL << 40), 10);
  ASSERT_TRUE(monitor.geometry().has_value());
  EXPECT_EQ(*monitor.geometry(), batch.result.geometry);

  // Not a vacuous equality: conflict, suspect cells and a verdict. In the
  // narrow hallway the sonar is blamed and the laser advised at every
  // sample (docs/attribution.md, "The advice": laser at 50/50 samples).
  const dsc::Sample& last = batch.result.samples.back();
  ASSERT_TRUE(last.attribution.has_value());
  EXPECT_EQ(last.attribution->advice, std::vector<std::size_t>{1});
  EXPECT_EQ(monitor.advice_label(last.attribution->advice), "laser");
  EXPECT_EQ(monitor.advice_label({0, 1}), "sonar+laser");
  EXPECT_GT(last.attribution->score[0], last.attribution->score[1]);
  EXPECT_GT(last.indicators[1].suspect[0], 0U);
  EXPECT_LT(*last.attribution->advice_error, *last.error);

  // The final state: suspect cells of every indicator at its default point
  // (RunResult::final_suspect), and the rule's map verdict (the sonar).
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(monitor.suspect_cells(i, monitor.default_point(i)).size(),
              batch.result.final_suspect[i]);
  }
  const std::optional<dsc::AttributionResult> a = monitor.attribution();
  ASSERT_TRUE(a.has_value());
  EXPECT_EQ(a->verdict, 0);
  EXPECT_EQ(a->cell_blame.size(), batch.result.geometry.cell_count());
}

TEST(Monitor, AddScanAllocatesNothingOnceWarm) {
  // The narrow hallway, sonar + laser fused, attribution on: after the
  // first 30 of its 165 scans (buffers sized), the other 135 add_scan
  // calls allocate nothing. The counter itself works: one sample() allocates.
  const dsc::Config config =
      dsc::parse_config(kHallwayYaml, fs::path(DSC_SOURCE_DIR) / "monitor_test.yaml");
  std::unique_ptr<dsc::ScanSource> source = inputs().open_source(config.runs[0], 1);
  dsc::Monitor monitor = dsc::MonitorBuilder()
                             .devices(source->devices())
                             .plugin_path(DSC_TEST_PLUGIN_DIR)
                             .sensor("sonar", "sonar_cone")
                             .sensor("laser", "laser_beam", {{"max_range", 8.0}})
                             .indicator("gambino", {{"threshold", 2.0}})
                             .indicator("total", {{"threshold", 1.0}})
                             .attribution()
                             .build();
  dsc::Scan scan;
  for (int i = 0; i < 30 && source->next(scan); ++i) monitor.add_scan(scan);
  long during = 0;
  int added = 0;
  for (; source->next(scan); ++added) {
    g_allocations = 0;
    g_counting = true;
    monitor.add_scan(scan);
    g_counting = false;
    during += g_allocations.load();
  }
  EXPECT_EQ(added, 135);
  EXPECT_EQ(during, 0);
  g_allocations = 0;
  g_counting = true;
  const dsc::Sample s = monitor.sample();
  g_counting = false;
  EXPECT_GT(g_allocations.load(), 0);
  EXPECT_EQ(s.scans, 165U);
}

TEST(Monitor, CarmenLaserOnlyRunEqualsTheBatchRunAtEverySample) {
  if (!fs::exists(kCsail)) GTEST_SKIP() << "needs ../shared/data (" << kCsail << "), absent";
  const std::string yaml =
      "name: monitor_csail\n"
      "grid: {size_m: 40.0, resolution_m: 0.1016}\n"
      "sensors:\n"
      "  - {name: laser, plugin: laser_beam, params: {max_range: 32.0, no_echo: ignore,"
      " max_used_range: 15.0, occupied_mass: 0.8, empty_mass: 0.6, angular_resolution: 0.5}}\n"
      "indicators:\n"
      "  - {plugin: gambino, params: {threshold: [1.0, 2.0, 4.0]}}\n"
      "  - {plugin: total}\n"
      "runs:\n"
      "  - {name: csail, log: '" +
      kCsail.string() +
      "', format: carmen, max_scans: 300}\n"
      "sampling: {first_m: 1.0, every_m: 1.5, count: 20}\n"
      "evaluation: {score: [mean_suspect, mean_observed]}\n";
  const Batch batch = run_batch(yaml);
  ASSERT_EQ(batch.result.samples.size(), 20U);

  dsc::CarmenReader reader(kCsail);
  dsc::EvaluationConfig evaluation;
  evaluation.scores = {dsc::ScoreAggregation::kMeanSuspect, dsc::ScoreAggregation::kMeanObserved};
  dsc::Monitor monitor = dsc::MonitorBuilder()
                             .devices(reader.devices())
                             .plugin_path(DSC_TEST_PLUGIN_DIR)
                             .sensor("laser", "laser_beam",
                                     {{"max_range", 32.0},
                                      {"no_echo", "ignore"},
                                      {"max_used_range", 15.0},
                                      {"occupied_mass", 0.8},
                                      {"empty_mass", 0.6},
                                      {"angular_resolution", 0.5}})
                             .indicator("gambino", {{"threshold", {1, 2, 4}}})
                             .indicator("total")
                             .grid(40.0, 0.1016)
                             .evaluation(evaluation)
                             .build();
  EXPECT_FALSE(monitor.attributing());
  EXPECT_EQ(monitor.bytes_per_cell(), 36U);
  EXPECT_EQ(replay_and_compare(monitor, reader, batch, 300), 20);
  const dsc::Sample& last = batch.result.samples.back();
  EXPECT_FALSE(last.attribution.has_value());
  EXPECT_FALSE(last.error.has_value());
  EXPECT_GT(last.indicators[1].suspect[0], 0U);  // total at 0.25: conflict on a real log
  EXPECT_GT(last.indicators[0].score[0], 0.0);
}

// A one-sensor monitor on a hand-made device: a single beam looking along +x.
dsc::MonitorBuilder one_beam() {
  dsc::MonitorBuilder b;
  b.device(dsc::Device{"laser", "laser", {dsc::Pose2{0, 0, 0}}, 8.0, 0.0})
      .plugin_path(DSC_TEST_PLUGIN_DIR)
      .sensor("laser", "laser_beam")
      .indicator("total", {{"threshold", 1.0}})
      .grid(10.0, 0.1)
      .centre(dsc::Point2{0.0, 0.0});
  return b;
}

template <typename E>
std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("wrong exception type: ") + e.what();
  }
  return "no exception";
}

TEST(Monitor, BadBuilderInputIsAConfigOrPluginError) {
  const auto has = [](const std::string& msg, const char* part) {
    return msg.find(part) != std::string::npos;
  };
  std::string m =
      error_of<dsc::PluginError>([] { (void)one_beam().indicator("no_such_indicator").build(); });
  EXPECT_TRUE(has(m, "no_such_indicator")) << m;
  m = error_of<dsc::ConfigError>([] {
    (void)one_beam().indicator("gambino", {{"threshold", -1.0}}, "g").build();
  });
  EXPECT_TRUE(has(m, "indicators[1].params.threshold")) << m;
  EXPECT_TRUE(has(m, "out of the range")) << m;
  m = error_of<dsc::ConfigError>([] {
    (void)one_beam().indicator("gambino", {{"rise", "steep"}}, "g").build();
  });
  EXPECT_TRUE(has(m, "steep")) << m;
  m = error_of<dsc::ConfigError>([] {
    (void)one_beam().indicator("gambino", {{"treshold", 2.0}}, "g").build();
  });
  EXPECT_TRUE(has(m, "has no parameter 'treshold'")) << m;
  m = error_of<dsc::ConfigError>([] { (void)one_beam().sensor("sonar", "sonar_cone").build(); });
  EXPECT_TRUE(has(m, "reads device 'sonar'")) << m;
  m = error_of<dsc::ConfigError>([] { (void)one_beam().indicator("total").build(); });
  EXPECT_TRUE(has(m, "'total' is used twice")) << m;
  m = error_of<dsc::ConfigError>([] { (void)one_beam().grid(10.0, 0.0).build(); });
  EXPECT_TRUE(has(m, "resolution_m")) << m;
  m = error_of<dsc::ConfigError>([] {
    (void)dsc::MonitorBuilder()
        .device(dsc::Device{"laser", "laser", {dsc::Pose2{0, 0, 0}}, 8.0, 0.0})
        .build();
  });
  EXPECT_TRUE(has(m, "at least one sensor")) << m;
  // A choice by its name is accepted.
  EXPECT_NO_THROW((void)one_beam().indicator("gambino", {{"rise", "relative"}}, "g").build());
}

TEST(Monitor, BadScansAreDataErrorsAndLeaveTheStateUnchanged) {
  dsc::Monitor monitor = one_beam().build();
  ASSERT_TRUE(monitor.geometry().has_value());  // centre given: made at build()
  const std::vector<float> one{2.0F};
  const std::vector<float> two{2.0F, 3.0F};
  monitor.add_scan("laser", dsc::Pose2{0.05, 0.05, 0.0}, one);
  EXPECT_EQ(monitor.scans(), 1U);
  EXPECT_EQ(monitor.readings(), 1U);
  const std::uint64_t updates = monitor.cell_updates();
  EXPECT_GT(updates, 0U);

  std::string m = error_of<dsc::DataError>([&] {
    monitor.add_scan("sonar", dsc::Pose2{0.05, 0.05, 0.0}, one);
  });
  EXPECT_NE(m.find("unknown device 'sonar' (devices: laser)"), std::string::npos) << m;
  m = error_of<dsc::DataError>([&] { monitor.add_scan(3, dsc::Pose2{0.05, 0.05, 0.0}, one); });
  EXPECT_NE(m.find("unknown device 3"), std::string::npos) << m;
  m = error_of<dsc::DataError>([&] { monitor.add_scan("laser", dsc::Pose2{1.0, 0.05, 0.0}, two); });
  EXPECT_NE(m.find("scan has 2 ranges, device 'laser' has 1 beams"), std::string::npos) << m;
  m = error_of<dsc::DataError>([&] {
    monitor.add_scan("laser", dsc::Pose2{std::nan(""), 0.05, 0.0}, one);
  });
  EXPECT_NE(m.find("not finite"), std::string::npos) << m;
  EXPECT_EQ(monitor.scans(), 1U);
  EXPECT_EQ(monitor.cell_updates(), updates);
  EXPECT_EQ(monitor.distance_m(), 0.0);

  // Travel: 0.3 m then 0.4 m along a 3-4-5 triangle's legs is 0.7 m.
  monitor.add_scan("laser", dsc::Pose2{0.35, 0.05, 0.0}, one);
  monitor.add_scan("laser", dsc::Pose2{0.35, 0.45, 0.0}, one);
  EXPECT_NEAR(monitor.distance_m(), 0.7, 1e-12);
  const dsc::Sample s = monitor.sample();
  EXPECT_EQ(s.index, 0);
  EXPECT_EQ(s.scans, 3U);
  EXPECT_FALSE(s.attribution.has_value());
  EXPECT_FALSE(monitor.attribution().has_value());
  const std::string e = error_of<dsc::ConfigError>([&] { (void)monitor.suspect_cells(1, 0); });
  EXPECT_NE(e.find("no indicator 1"), std::string::npos) << e;
}

}  // namespace
