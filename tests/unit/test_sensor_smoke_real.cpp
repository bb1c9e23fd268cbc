// Smoke path on real data through the core API (the same replay as
// `dsconflict run configs/real/*.yaml`): the first 30 m of the MIT CSAIL
// corrected log with laser_beam, and the udacity sonar set with sonar_cone.
// Each writes the grid as map_server files and PNG pictures (3× enlarged
// copies for people) into <build>/smoke/; docs/data.md says what they show.
// Skipped if ../shared/data is absent.
#include <gtest/gtest.h>

#include <cmath>
#include <dsc/carmen.hpp>
#include <dsc/fusion_grid.hpp>
#include <dsc/image.hpp>
#include <dsc/map_io.hpp>
#include <dsc/registry.hpp>
#include <dsc/udacity.hpp>
#include <filesystem>
#include <limits>
#include <memory>
#include <vector>

#include "test_sensor_support.hpp"

namespace fs = std::filesystem;

namespace {

const fs::path kData = DSC_SHARED_DATA_DIR;
const fs::path kOut = fs::path(DSC_TEST_PLUGIN_DIR).parent_path() / "smoke";

using dsc::test::make_sensor;

struct Replay {
  std::size_t scans = 0;
  std::size_t readings = 0;
  double distance = 0.0;
};

// The experiment's replay loop, reduced: every beam of every scan becomes a
// Reading at robot ∘ mounting pose; ranges ≥ the device's max range are
// no-echo readings; stop once travel exceeds max_distance.
Replay replay(dsc::ScanSource& source, const dsc::SensorModel& model, dsc::FusionGrid& grid,
              double max_distance) {
  Replay r;
  dsc::Scan scan;
  std::vector<dsc::CellEvidence> ev;
  ev.reserve(model.max_cells_per_reading());
  bool first = true;
  dsc::Point2 last;
  while (source.next(scan)) {
    if (!first) r.distance += std::hypot(scan.robot.x - last.x, scan.robot.y - last.y);
    first = false;
    last = {scan.robot.x, scan.robot.y};
    if (r.distance > max_distance) break;
    const dsc::Device& d = source.devices()[scan.device];
    for (std::size_t b = 0; b < scan.ranges.size(); ++b) {
      const double range = scan.ranges[b];
      if (!std::isfinite(range) || range < d.min_range_m) continue;
      dsc::Reading rd;
      rd.pose = dsc::compose(scan.robot, d.beams[b]);
      rd.no_echo = range >= d.max_range_m;
      rd.range = rd.no_echo ? d.max_range_m : range;
      ev.clear();
      model.rasterize_append(rd, ev);
      grid.apply(ev);
      ++r.readings;
    }
    ++r.scans;
  }
  return r;
}

dsc::RgbImage enlarge(const dsc::RgbImage& in, int k) {
  dsc::RgbImage out(in.width * k, in.height * k);
  for (int y = 0; y < out.height; ++y) {
    for (int x = 0; x < out.width; ++x) out.set(x, y, in.pixel(x / k, y / k));
  }
  return out;
}

struct Counts {
  std::size_t observed = 0;
  std::size_t occupied = 0;  // BetP(O) > 0.5
  std::size_t free = 0;      // BetP(O) < 0.5
};

// Writes <stem>.png (RGB masses), <stem>_gray.png, 3× copies, and the
// map_server pair <stem>.yaml/.pgm of BetP(O) = mO + mΘ/2 (unobserved: unknown).
Counts write_outputs(const dsc::FusionGrid& grid, const std::string& stem) {
  fs::create_directories(kOut);
  const dsc::RgbImage rgb = dsc::render_grid(grid, dsc::MassColour::rgb);
  const dsc::RgbImage gray = dsc::render_grid(grid, dsc::MassColour::gray);
  dsc::write_png(kOut / (stem + ".png"), rgb);
  dsc::write_png(kOut / (stem + "_gray.png"), gray);
  dsc::write_png(kOut / (stem + "_x3.png"), enlarge(rgb, 3));
  dsc::write_png(kOut / (stem + "_gray_x3.png"), enlarge(gray, 3));
  Counts c;
  std::vector<float> p(grid.geometry().cell_count(), std::numeric_limits<float>::quiet_NaN());
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (grid.update_counts()[i] == 0) continue;
    const dsc::Mass m = grid.cells()[i].shafer();
    const double betp = m.o + 0.5 * m.theta;
    p[i] = static_cast<float>(betp);
    ++c.observed;
    if (betp > 0.5) ++c.occupied;
    if (betp < 0.5) ++c.free;
  }
  dsc::write_map_server_probability(grid.geometry(), p, kOut / (stem + ".yaml"));
  return c;
}

TEST(SmokeReal, CsailCorrectedFirst30mLaser) {
  const fs::path log = kData / "mit-csail/csail-corrected.log.gz";
  if (!fs::exists(log)) GTEST_SKIP() << "no " << log;
  dsc::CarmenReader source(log);
  auto model = make_sensor("dsc_laser_beam.so", {{"max_range", 32.0},
                                                 {"max_used_range", 15.0},
                                                 {"no_echo", 1.0},  // ignore
                                                 {"angular_resolution", 0.5}});
  const dsc::GridGeometry g = dsc::GridGeometry::centered(40.0, 0.1016, {-3.0, -3.5});
  model->bind(g);
  dsc::FusionGrid grid(g);
  const Replay r = replay(source, *model, grid, 30.0);
  // 46 scans lie within the first 30 m (awk over the FLASER poses); of their
  // 46·361 = 16,606 beams, 1,375 are 81.91 "no return" readings, which
  // `no_echo: ignore` drops from the evidence but not from the readings.
  EXPECT_EQ(r.scans, 46U);
  EXPECT_EQ(r.readings, 46U * 361U);
  const Counts c = write_outputs(grid, "csail_laser");
  // Walls are thin: occupied cells are a small share of what was seen.
  EXPECT_GT(c.free, 5000U);  // > 50 m² of free space (9,618 cells when written)
  EXPECT_GT(c.occupied, 300U);
  EXPECT_LT(static_cast<double>(c.occupied), 0.2 * static_cast<double>(c.observed));
  // The map_server files read back with the grid's geometry.
  const dsc::MapServerMap back = dsc::read_map_server(kOut / "csail_laser.yaml");
  EXPECT_EQ(back.map.geometry.width(), g.width());
  EXPECT_NEAR(back.map.geometry.resolution(), 0.1016, 1e-9);
}

TEST(SmokeReal, UdacitySonarCone) {
  const fs::path dir = kData / "udacity-sonar";
  if (!fs::exists(dir)) GTEST_SKIP() << "no " << dir;
  dsc::UdacitySonarReader source(dir);
  auto model =
      make_sensor("dsc_sonar_cone.so", {{"beta", 10.0}, {"tolerance", 0.1}, {"max_range", 5.11}});
  const dsc::GridGeometry g = dsc::GridGeometry::centered(28.0, 0.1016, {8.5, -4.6});
  model->bind(g);
  dsc::FusionGrid grid(g);
  const Replay r = replay(source, *model, grid, 1e9);
  EXPECT_EQ(r.scans, 413U);
  EXPECT_NEAR(r.distance, 25.0, 1.0);  // "about 25 m of path" (README)
  const Counts c = write_outputs(grid, "udacity_sonar");
  EXPECT_GT(c.free, c.occupied);
  EXPECT_GT(c.occupied, 100U);
}

}  // namespace
