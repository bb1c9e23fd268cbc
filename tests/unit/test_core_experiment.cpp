// The replay loop end to end on a scenario small enough to work out by hand:
// sampling schedule, evidence → both fusion states → indicators, Error against
// a truth map, and identical results for any thread count.
#include <gtest/gtest.h>

#include <cmath>

#include "dsc/experiment.hpp"
#include "dsc/registry.hpp"
#include "dsc/resolved_plugins.hpp"

namespace {

// A sensor model local to this test: the cell at the end of the beam gets
// {O .6} on even readings and {E .5} on odd ones.
class Alternating final : public dsc::SensorModel {
 public:
  explicit Alternating(const dsc::ParamValues&) {}
  dsc::SensorTraits traits() const override { return {1.0, 1.0, 10.0, 10.0, 0.0}; }
  void bind(const dsc::GridGeometry& g) override { geometry_ = g; }
  std::size_t max_cells_per_reading() const override { return 1; }
  std::size_t rasterize_into(const dsc::Reading& r, dsc::CellEvidence* out) const override {
    const double a = r.pose.theta + r.bearing;
    const dsc::Point2 hit{r.pose.x + r.range * std::cos(a), r.pose.y + r.range * std::sin(a)};
    const auto cell = geometry_.index_of(hit);
    if (!cell) return 0;
    out[0] = r.index % 2 == 0 ? dsc::CellEvidence{*cell, 0.6F, 0.0F}
                              : dsc::CellEvidence{*cell, 0.0F, 0.5F};
    return 1;
  }

 private:
  dsc::GridGeometry geometry_;
};

std::unique_ptr<dsc::SensorModel> make_alternating(const dsc::ParamValues& p) {
  return std::make_unique<Alternating>(p);
}

// The robot drives along y = 0.05 m in 0.5 m steps; one beam looks along +x
// and always ends at x = 2.0 m, so every reading hits the same cell.
class LineSource final : public dsc::ScanSource {
 public:
  explicit LineSource(int scans) : scans_(scans) {
    devices_.push_back(dsc::Device{"d", "laser", {dsc::Pose2{0, 0, 0}}, 10.0, 0.0});
  }
  const std::vector<dsc::Device>& devices() const override { return devices_; }
  bool next(dsc::Scan& out) override {
    if (i_ >= scans_) return false;
    const double x = 0.5 * i_;
    out.robot = dsc::Pose2{x, 0.05, 0.0};
    out.device = 0;
    out.ranges.assign(1, static_cast<float>(2.0 - x));
    ++i_;
    return true;
  }
  std::string description() const override { return "line"; }

 private:
  int scans_;
  int i_ = 0;
  std::vector<dsc::Device> devices_;
};

class ExperimentTest : public ::testing::Test {
 protected:
  void SetUp() override {
    info_.kind = dsc::PluginKind::kSensorModel;
    info_.name = "alternating";
    sensor_plugin_.info = &info_;
    sensor_plugin_.create_sensor = &make_alternating;

    config_.sensors.push_back(
        dsc::SensorConfig{dsc::PluginUse{"s", "alternating", {}, {}}, "d", {}});
    dsc::RunConfig run;
    run.name = "line";
    run.kind = dsc::RunConfig::Kind::kLog;
    config_.runs.push_back(run);
    config_.sampling = dsc::SamplingConfig{0.5, 0.5, 3};

    dsc::PluginRegistry& reg = dsc::PluginRegistry::instance();
    reg.scan({DSC_TEST_PLUGIN_DIR});
    const dsc::LoadedPlugin& total = reg.find(dsc::PluginKind::kIndicator, "total");
    dsc::PluginUse use;
    use.name = use.plugin = "total";
    plugins_.sensors.push_back(dsc::ResolvedPlugin{"s", &sensor_plugin_, {}, {}, {}});
    plugins_.indicators.push_back(dsc::resolve_plugin_use(use, total));

    inputs_.open_source = [](const dsc::RunConfig&, std::uint64_t seed) {
      return std::make_unique<LineSource>(4 + static_cast<int>(seed));
    };
    inputs_.truth = [](const dsc::RunConfig&, std::uint64_t,
                       const dsc::GridGeometry& g) -> std::optional<dsc::LabelMap> {
      dsc::LabelMap truth(g);
      truth.labels[*g.index_of(dsc::Point2{2.0, 0.05})] = dsc::CellLabel::occupied;
      return truth;
    };
  }

  dsc::PluginInfo info_;
  dsc::LoadedPlugin sensor_plugin_;
  dsc::Config config_;
  dsc::ResolvedPlugins plugins_;
  dsc::RunInputs inputs_;
};

TEST_F(ExperimentTest, SamplesHoldTheHandComputedState) {
  dsc::RunOptions opt;
  const dsc::RunResult r =
      dsc::run_job(config_, plugins_, inputs_, dsc::RunJob{0, "line-s", 0, {0}, {}}, opt);
  // Grid centred on the first pose (0, 0.05): 276 x 276 cells of 0.1016 m.
  EXPECT_EQ(r.geometry.width(), 276);
  EXPECT_EQ(r.scans, 4U);
  EXPECT_EQ(r.readings, 4U);
  EXPECT_EQ(r.cell_updates, 4U);
  EXPECT_DOUBLE_EQ(r.distance_m, 1.5);
  ASSERT_EQ(r.samples.size(), 3U);

  // Sample j is taken before integrating the scan at travel 0.5·(j+1), i.e.
  // after j+1 readings: {O .6}, then {E .5}, then {O .6}.
  //  1 update : m = {O .6, Θ .4}; Con 0.                          Error = 1 − .6 = .4
  //  2 updates: k = .6·.5 = .3, Con = ln(1/.7) = 0.35667494;
  //             O = .6·.5/.7 = .4285714, E = .4·.5/.7 = .2857143, Θ = .2857143.
  //             Error = max(|.4285714 − 1|, |.2857143 − 0|) = .5714286
  //  3 updates: k = .2857143·.6 = .1714286, 1 − k = .8285714;
  //             O = (3/7·.6 + 3/7·.4 + 2/7·.6)/(5.8/7) = 4.2/5.8 = .7241379
  //             E = .2857143·.4/.8285714 = .1379310;  Error = 1 − .7241379 = .2758621
  //             Con = ln(1/.8285714) = 0.18805223;  Σ Con = 0.54472717
  const double con2 = std::log(1.0 / 0.7);
  const double con3 = std::log(1.0 / (1.0 - (0.2 / 0.7) * 0.6));
  const double expected_error[] = {0.4, 1.0 - 0.3 / 0.7, 1.0 - 4.2 / 5.8};
  const double expected_total[] = {0.0, con2, con2 + con3};
  for (int j = 0; j < 3; ++j) {
    const dsc::Sample& s = r.samples[static_cast<std::size_t>(j)];
    EXPECT_EQ(s.index, j);
    EXPECT_DOUBLE_EQ(s.distance_m, 0.5 * (j + 1));
    EXPECT_EQ(s.readings, static_cast<std::uint64_t>(j + 1));
    EXPECT_EQ(s.observed_cells, 1U);
    EXPECT_EQ(s.truth_cells, 1U);
    ASSERT_TRUE(s.error.has_value());
    // Evidence is stored in float (0.6F = 0.6 + 2.4e-8): agreement to 1e-7.
    EXPECT_NEAR(*s.error, expected_error[j], 1e-7) << "sample " << j;
    ASSERT_EQ(s.indicators.size(), 1U);
    // total, threshold 0.25 (point 0): suspect iff Σ Con ≥ 0.25; the
    // mean_suspect score is then Σ Con of the one suspect cell.
    const bool suspect = expected_total[j] >= 0.25;
    EXPECT_EQ(s.indicators[0].suspect[0], suspect ? 1U : 0U) << "sample " << j;
    EXPECT_NEAR(s.indicators[0].score[0], suspect ? expected_total[j] : 0.0, 1e-6)
        << "sample " << j;
    // threshold 0.5 (point 1): only the 3-update state (0.5447) reaches it.
    EXPECT_EQ(s.indicators[0].suspect[1], j == 2 ? 1U : 0U) << "sample " << j;
  }
  EXPECT_EQ(r.final_suspect, std::vector<std::uint32_t>{1});  // default point 0.25
}

TEST_F(ExperimentTest, DataEndingEarlyGivesFewerSamples) {
  config_.sampling.count = 10;  // 0.5 .. 5.0 m, but the robot stops at 1.5 m
  dsc::RunOptions opt;
  const dsc::RunResult r =
      dsc::run_job(config_, plugins_, inputs_, dsc::RunJob{0, "x", 0, {0}, {}}, opt);
  EXPECT_EQ(r.samples.size(), 3U);
}

TEST_F(ExperimentTest, MaxDistanceStopsTheReplay) {
  config_.runs[0].max_distance_m = 0.75;
  dsc::RunOptions opt;
  const dsc::RunResult r =
      dsc::run_job(config_, plugins_, inputs_, dsc::RunJob{0, "x", 0, {0}, {}}, opt);
  EXPECT_EQ(r.scans, 2U);  // scans at travel 0 and 0.5; the one at 1.0 is past 0.75
  EXPECT_EQ(r.samples.size(), 1U);
}

TEST_F(ExperimentTest, ResultsDoNotDependOnTheThreadCount) {
  std::vector<dsc::RunJob> jobs;
  for (std::uint64_t seed = 0; seed < 6; ++seed) {
    jobs.push_back(dsc::RunJob{0, "s" + std::to_string(seed), seed, {0}, {}});
  }
  config_.sampling.count = 8;
  dsc::RunOptions one;
  one.jobs = 1;
  dsc::RunOptions two = one;
  two.jobs = 2;
  const auto a = dsc::run_all(config_, plugins_, inputs_, jobs, one);
  const auto b = dsc::run_all(config_, plugins_, inputs_, jobs, two);
  ASSERT_EQ(a.size(), jobs.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].job.name, jobs[i].name);  // results in job order
    EXPECT_EQ(a[i].scans, 4U + i);
    ASSERT_EQ(a[i].samples.size(), b[i].samples.size());
    for (std::size_t j = 0; j < a[i].samples.size(); ++j) {
      EXPECT_EQ(*a[i].samples[j].error, *b[i].samples[j].error);
      EXPECT_EQ(a[i].samples[j].indicators[0].score, b[i].samples[j].indicators[0].score);
    }
  }
}

TEST_F(ExperimentTest, PlanRunsOnePerSensorOrFused) {
  config_.sensors.push_back(dsc::SensorConfig{dsc::PluginUse{"t", "alternating", {}, {}}, "d", {}});
  const auto each = dsc::plan_runs(config_, inputs_);
  ASSERT_EQ(each.size(), 2U);
  EXPECT_EQ(each[0].name, "line-s");
  EXPECT_EQ(each[1].name, "line-t");
  config_.runs[0].fuse = true;
  const auto fused = dsc::plan_runs(config_, inputs_);
  ASSERT_EQ(fused.size(), 1U);
  EXPECT_EQ(fused[0].name, "line-s+t");
  EXPECT_EQ(fused[0].sensors, (std::vector<std::size_t>{0, 1}));
}

TEST_F(ExperimentTest, ListedSensorWithoutItsDeviceIsAnError) {
  config_.sensors[0].device = "sonar";
  config_.runs[0].sensors = {"s"};
  EXPECT_THROW((void)dsc::plan_runs(config_, inputs_), dsc::ConfigError);
}

}  // namespace
