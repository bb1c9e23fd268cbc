// Memory at scale (issue 13): a synthetic 200 m × 200 m building mapped at
// 0.1 m (2,000 × 2,000 = 4 M cells) with the sonar ring and the laser fused
// and all 11 indicators observing stays within 2 GiB peak resident memory.
// Bytes per cell (docs/performance.md): the fusion grid 68, the indicators
// 4–20 each (112 for the eleven), so the state is ~0.72 GB; the rest is the
// per-point maps, the truth map and the images.
//
// The building: outer walls, a corridor 2 m wide along x through the middle,
// rooms of 10 m on both sides; the robot drives 6 m down the corridor. The
// indicators are fixed at one point each (a parameter sweep changes the work
// per sample, not the per-cell state). Peak memory is the largest resident
// set of the child processes (getrusage RUSAGE_CHILDREN), so this test runs
// one program only.
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "cli_util.hpp"

namespace fs = std::filesystem;
using dsc::test::run_cli;
using dsc::test::TempFolder;

namespace {

std::string building_world() {
  std::string w =
      "world: 1\n"
      "name: building200\n"
      "materials:\n"
      "  wall:\n"
      "    sonar: {surface: rough}\n"
      "    laser: {type: opaque}\n"
      "walls:\n"
      "  - {from: [-100, -100], to: [100, -100], material: wall}\n"
      "  - {from: [100, -100], to: [100, 100], material: wall}\n"
      "  - {from: [100, 100], to: [-100, 100], material: wall}\n"
      "  - {from: [-100, 100], to: [-100, -100], material: wall}\n"
      "  - {from: [-100, -1], to: [100, -1], material: wall}\n"
      "  - {from: [-100, 1], to: [100, 1], material: wall}\n";
  // Room walls every 10 m, on both sides of the corridor.
  for (int x = -90; x < 100; x += 10) {
    w += "  - {from: [" + std::to_string(x) + ", 1], to: [" + std::to_string(x) +
         ", 100], material: wall}\n";
    w += "  - {from: [" + std::to_string(x) + ", -100], to: [" + std::to_string(x) +
         ", -1], material: wall}\n";
  }
  w += "free:\n"
       "  - [[-100, -1], [100, -1], [100, 1], [-100, 1]]\n"
       "trajectory:\n"
       "  start: [-3.0, 0.0]\n"
       "  heading_deg: 0\n"
       "  distance_m: 6.0\n"
       "  speed_mps: 0.3\n";
  return w;
}

std::string config_text(const fs::path& world) {
  return "name: scale\n"
         "grid: {size_m: 200.0, resolution_m: 0.1, centre: [0.0, 0.0]}\n"
         "sensors:\n"
         "  - {name: sonar, device: sonar, plugin: sonar_cone}\n"
         "  - {name: laser, device: laser, plugin: laser_beam, params: {max_range: 8.0, "
         "max_used_range: 8.0}}\n"
         "indicators:\n"
         "  - {plugin: total, params: {threshold: 0.25}}\n"
         "  - {plugin: angular_resolution, params: {threshold: 0.025}}\n"
         "  - {plugin: range_resolution, params: {threshold: 0.25}}\n"
         "  - {plugin: update_rate, params: {threshold: 0.025}}\n"
         "  - {plugin: maximum_increase, params: {threshold: 0.1}}\n"
         "  - {plugin: average, params: {threshold: 0.025}}\n"
         "  - {plugin: average_sequence, params: {threshold: 0.05}}\n"
         "  - {plugin: frequency, params: {threshold: 0.05}}\n"
         "  - {plugin: increase_frequency, params: {threshold: 0.05, magnitude: 0.5}}\n"
         "  - {plugin: gambino, params: {threshold: 2.0}}\n"
         "  - {plugin: area, params: {threshold: 0.25, size: 50}}\n"
         "runs:\n"
         "  - {name: building, world: '" +
         world.string() +
         "', seeds: [1], fuse: true}\n"
         "sampling: {first_m: 1.0, every_m: 2.0, count: 3}\n"
         "output: {dir: out, maps: false}\n";
}

TEST(Scale, FourMillionCellsAllIndicatorsWithinTwoGiB) {
  TempFolder t("scale");
  const fs::path world = t.write("building.yaml", building_world());
  const fs::path cfg = t.write("scale.yaml", config_text(world));
  const auto r = run_cli("run '" + cfg.string() + "' --out '" + (t.path() / "out").string() +
                         "' --jobs 1 --quiet");
  ASSERT_EQ(r.status, 0) << r.output;
  rusage usage{};
  ASSERT_EQ(::getrusage(RUSAGE_CHILDREN, &usage), 0);
  const double peak_mib = static_cast<double>(usage.ru_maxrss) / 1024.0;  // ru_maxrss: KiB
  RecordProperty("peak_mib", std::to_string(peak_mib));
  // The state alone is 4 M × 132 B ≈ 504 MiB (the fusion grid's 36 bytes per
  // cell and the eleven indicators' 96, docs/performance.md): a peak below
  // that would mean the grid was not the size asked for.
  EXPECT_GT(peak_mib, 480.0);
  EXPECT_LT(peak_mib, 2048.0) << "peak resident memory " << peak_mib << " MiB";
  // The grid really is 2,000 × 2,000 cells (the run's geometry in the
  // manifest: "grid": {"height": 2000, …, "width": 2000}).
  std::ifstream in(t.path() / "out" / "manifest.json");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("\"height\": 2000"), std::string::npos);
  EXPECT_NE(text.find("\"width\": 2000"), std::string::npos);
}

}  // namespace
