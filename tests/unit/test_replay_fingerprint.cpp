// Fingerprints of fixed runs (issue 13: results stay bit-identical unless a
// documented change says why). Each test replays a fixed run and compares an
// FNV-1a hash of its results with the value recorded here:
//  * the simulated narrow hallway (seed 1, sonar and laser fused, all eleven
//    indicators at their default sweeps, the truth map): every sample's
//    counters, Error, and per indicator its scores, suspect counts and Δ²,
//    then the final suspect cells of every sweep point;
//  * the same for the first 600 scans of the real MIT CSAIL log, laser only;
//  * the final fusion grid of those 600 scans through FusionGrid and
//    laser_beam directly: every cell's Shafer state and update count in one
//    hash, its Smets m∅ in another. (Since the Smets state is kept as m∅
//    alone, docs/fusion-grid.md, the first hash is the one the build before
//    gave for its Shafer states and counts, 0x0b48fe1b54e7027b; m∅ moved in
//    its last bits, and the two run hashes above did not move.)
// A speed-up must leave every hash as it is. A change that alters results on
// purpose updates the value here and says why in docs/ and its commit; the
// message on failure prints the new value. The CSAIL tests skip without
// ../shared/data.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "dsc/beam_neighbours.hpp"
#include "dsc/carmen.hpp"
#include "dsc/fusion_grid.hpp"
#include "dsc/monitor.hpp"
#include "dsc/registry.hpp"
#include "dsc/sim/simulator.hpp"
#include "dsc/sim/world.hpp"

namespace fs = std::filesystem;

namespace {

const fs::path kNarrow = fs::path(DSC_SOURCE_DIR) / "configs/worlds/narrow.yaml";
const fs::path kCsail = fs::path(DSC_SHARED_DATA_DIR) / "mit-csail/mit-csail.clf";
constexpr long long kCsailScans = 600;

const char* const kIndicators[] = {
    "total",   "angular_resolution", "range_resolution", "update_rate",        "maximum_increase",
    "average", "average_sequence",   "frequency",        "increase_frequency", "gambino",
    "area"};

// FNV-1a, 64 bit, over values' bytes (doubles by their bits).
class Fnv {
 public:
  void add_bytes(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) h_ = (h_ ^ p[i]) * 1099511628211ULL;
  }
  template <class T>
  void add(const T& v) {
    add_bytes(&v, sizeof v);
  }
  template <class T>
  void add(const std::vector<T>& v) {
    add(v.size());
    for (const T& x : v) add(x);
  }
  [[nodiscard]] std::uint64_t value() const { return h_; }

 private:
  std::uint64_t h_ = 14695981039346656037ULL;
};

std::string hex(std::uint64_t v) {
  char b[32];
  std::snprintf(b, sizeof b, "0x%016llx", static_cast<unsigned long long>(v));
  return b;
}

void add_sample(Fnv& h, const dsc::Sample& s) {
  h.add(s.scans);
  h.add(s.readings);
  h.add(s.cell_updates);
  h.add(s.observed_cells);
  h.add(s.error.value_or(-1.0));
  h.add(s.truth_cells);
  for (const dsc::IndicatorSample& i : s.indicators) {
    h.add(i.score);
    h.add(i.suspect);
    h.add(i.delta2);
  }
}

// Feeds every scan of `source` (at most max_scans) to `monitor`, samples
// every `every` scans, then hashes the final suspect cells of every point.
std::uint64_t replay_hash(dsc::Monitor& monitor, dsc::ScanSource& source, long long max_scans,
                          long long every) {
  Fnv h;
  dsc::Scan scan;
  while (static_cast<long long>(monitor.scans()) < max_scans && source.next(scan)) {
    monitor.add_scan(scan);
    if (static_cast<long long>(monitor.scans()) % every == 0) add_sample(h, monitor.sample());
  }
  add_sample(h, monitor.sample());
  for (std::size_t i = 0; i < monitor.indicator_names().size(); ++i) {
    for (std::size_t p = 0; p < monitor.point_count(i); ++p) h.add(monitor.suspect_cells(i, p));
  }
  return h.value();
}

dsc::MonitorBuilder with_all_indicators(dsc::MonitorBuilder b) {
  for (const char* name : kIndicators) b.indicator(name);
  return b;
}

TEST(ReplayFingerprint, SimulatedHallwayAllIndicators) {
  const dsc::sim::World world = dsc::sim::load_world(kNarrow);
  dsc::sim::SimOptions options;
  options.laser.physics.max_range = 8.0;
  options.laser.quantum = 0.001;
  std::unique_ptr<dsc::ScanSource> source = dsc::sim::make_source(world, options, 1);
  dsc::Monitor monitor =
      with_all_indicators(dsc::MonitorBuilder()
                              .devices(source->devices())
                              .plugin_path(DSC_TEST_PLUGIN_DIR)
                              .sensor("sonar", "sonar_cone",
                                      {{"beta", 15.0},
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
                              .grid(28.0, 0.1016)
                              .truth([&world](const dsc::GridGeometry& g) {
                                return std::optional<dsc::LabelMap>(dsc::sim::truth_map(world, g));
                              }))
          .build();
  const std::uint64_t got = replay_hash(monitor, *source, 1'000'000, 25);
  EXPECT_GT(monitor.scans(), 100U);
  EXPECT_EQ(hex(got), "0x978517c2fb091523") << "the narrow hallway's results changed";
}

TEST(ReplayFingerprint, CsailLaserAllIndicators) {
  if (!fs::exists(kCsail)) GTEST_SKIP() << "needs ../shared/data (" << kCsail << "), absent";
  dsc::CarmenReader reader(kCsail);
  dsc::Monitor monitor =
      with_all_indicators(
          dsc::MonitorBuilder()
              .devices(reader.devices())
              .plugin_path(DSC_TEST_PLUGIN_DIR)
              .sensor("laser", "laser_beam",
                      {{"max_range", 32.0}, {"max_used_range", 8.0}, {"angular_resolution", 0.5}})
              .grid(40.0, 0.1016))
          .build();
  const std::uint64_t got = replay_hash(monitor, reader, kCsailScans, 100);
  EXPECT_EQ(monitor.scans(), static_cast<std::uint64_t>(kCsailScans));
  EXPECT_EQ(hex(got), "0x3d4a8baa0d8807fe") << "the CSAIL run's results changed";
}

TEST(ReplayFingerprint, CsailFinalGrid) {
  if (!fs::exists(kCsail)) GTEST_SKIP() << "needs ../shared/data (" << kCsail << "), absent";
  dsc::CarmenOptions options;
  options.pose = dsc::CarmenOptions::PoseSource::kOdometry;
  options.max_range_m = 32.0;
  dsc::CarmenReader reader(kCsail, options);
  const dsc::Device device = reader.devices().at(0);
  dsc::Scan scan;
  ASSERT_TRUE(reader.next(scan));
  const dsc::GridGeometry g =
      dsc::GridGeometry::centered(40.0, 0.1016, {scan.robot.x, scan.robot.y});
  auto& registry = dsc::PluginRegistry::instance();
  registry.scan({DSC_TEST_PLUGIN_DIR});
  const dsc::LoadedPlugin& laser = registry.find(dsc::PluginKind::kSensorModel, "laser_beam");
  dsc::ParamValues params = dsc::default_fixed_params(laser.info->schema);
  params.set("max_range", 32.0);
  params.set("max_used_range", 8.0);
  auto model = laser.create_sensor(params);
  model->bind(g);
  dsc::FusionGrid grid(g);
  dsc::BeamEnds ends;
  std::vector<dsc::CellEvidence> evidence(model->max_cells_per_reading());
  long long scans = 0;
  do {
    ends.compute(scan.robot, device, scan.ranges);
    for (std::size_t b = 0; b < scan.ranges.size(); ++b) {
      const double range = scan.ranges[b];
      if (!std::isfinite(range) || range < device.min_range_m) continue;
      const dsc::Reading r = ends.reading(b, range, device);
      const std::size_t n = model->rasterize(r, evidence);
      grid.apply(std::span<const dsc::CellEvidence>(evidence).first(n));
    }
  } while (++scans < kCsailScans && reader.next(scan));
  // The Shafer states (as Mass, m∅ = 0) and update counts; the Smets m∅ apart.
  Fnv h;
  Fnv smets;
  for (const dsc::CellState& c : grid.cells()) {
    const dsc::Mass m = c.shafer();
    h.add_bytes(&m, sizeof m);
    smets.add_bytes(&c.conflict, sizeof c.conflict);
  }
  for (const std::uint32_t n : grid.update_counts()) h.add(n);
  EXPECT_EQ(grid.total_updates() > 0, true);
  EXPECT_EQ(hex(h.value()), "0x0b48fe1b54e7027b") << "the CSAIL run's final Shafer grid changed";
  EXPECT_EQ(hex(smets.value()), "0x862847beabc9dc2b") << "the CSAIL run's final Smets m∅ changed";
}

}  // namespace
