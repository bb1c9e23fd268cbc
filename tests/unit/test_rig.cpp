// Sensor rigs: ring/fan/beams geometry by hand, the shipped rig files, and
// strict errors with file:line:col.
#include <gtest/gtest.h>

#include <cmath>
#include <dsc/error.hpp>
#include <dsc/rig.hpp>
#include <filesystem>
#include <numbers>
#include <string>

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(Rig, SonarRingGeometry) {
  // 16 transducers, radius 0.25, 22.5° steps: transducer 4 at 90° sits at
  // (0, 0.25) facing +y; transducer 2 at 45° at (0.1768, 0.1768).
  const dsc::Device d = dsc::sonar_ring("sonar", 16, 0.25, 0.0, 22.5 * kDeg, 6.5, 0.15);
  ASSERT_EQ(d.beams.size(), 16U);
  EXPECT_NEAR(d.beams[4].x, 0.0, 1e-12);
  EXPECT_NEAR(d.beams[4].y, 0.25, 1e-12);
  EXPECT_NEAR(d.beams[4].theta, 90 * kDeg, 1e-12);
  EXPECT_NEAR(d.beams[2].x, 0.25 * std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(d.beams[15].theta, 337.5 * kDeg, 1e-12);
  EXPECT_EQ(d.kind, "sonar");
  // A mount rotates and shifts the whole ring: mount (1, 2, 90°) puts
  // transducer 0 (local (0.25, 0)) at (1, 2.25) facing 90°.
  const dsc::Device m =
      dsc::sonar_ring("s", 16, 0.25, 0.0, 22.5 * kDeg, 6.5, 0.0, dsc::Pose2{1.0, 2.0, 90 * kDeg});
  EXPECT_NEAR(m.beams[0].x, 1.0, 1e-12);
  EXPECT_NEAR(m.beams[0].y, 2.25, 1e-12);
  EXPECT_NEAR(m.beams[0].theta, 90 * kDeg, 1e-12);
}

TEST(Rig, LaserFanGeometry) {
  const dsc::Device d = dsc::laser_fan("laser", 180 * kDeg, 0.5 * kDeg, -90 * kDeg, 8.0);
  ASSERT_EQ(d.beams.size(), 361U);
  EXPECT_NEAR(d.beams[0].theta, -90 * kDeg, 1e-12);
  EXPECT_NEAR(d.beams[180].theta, 0.0, 1e-12);
  EXPECT_NEAR(d.beams[360].theta, 90 * kDeg, 1e-12);
  EXPECT_EQ(dsc::laser_fan("l", 180 * kDeg, 1 * kDeg, -90 * kDeg, 8.0).beams.size(), 181U);
}

TEST(Rig, ShippedRigFiles) {
  const std::filesystem::path dir = std::filesystem::path(DSC_SOURCE_DIR) / "configs/rigs";
  const auto nomad = dsc::load_rig(dir / "nomad200.yaml");
  ASSERT_EQ(nomad.size(), 2U);
  EXPECT_EQ(nomad[0].name, "sonar");
  EXPECT_EQ(nomad[0].beams.size(), 16U);
  EXPECT_NEAR(nomad[0].beams[1].theta, 22.5 * kDeg, 1e-12);
  EXPECT_DOUBLE_EQ(nomad[0].max_range_m, 6.5);
  EXPECT_DOUBLE_EQ(nomad[0].min_range_m, 0.15);
  EXPECT_EQ(nomad[1].beams.size(), 361U);
  const auto sick = dsc::load_rig(dir / "sick_lms.yaml");
  ASSERT_EQ(sick.size(), 1U);
  EXPECT_EQ(sick[0].beams.size(), 361U);
  EXPECT_NEAR(sick[0].beams[0].theta, -90 * kDeg, 1e-12);
  const auto uda = dsc::load_rig(dir / "udacity_sonar.yaml");
  ASSERT_EQ(uda[0].beams.size(), 8U);
  EXPECT_NEAR(uda[0].beams[1].theta, -37.5 * kDeg, 1e-12);
  EXPECT_DOUBLE_EQ(uda[0].max_range_m, 5.11);
}

void expect_config_error(const std::string& yaml, const std::string& where,
                         const std::string& fragment) {
  try {
    (void)dsc::parse_rig(yaml, "rig.yaml");
    FAIL() << "no error for:\n" << yaml;
  } catch (const dsc::ConfigError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(where, 0), 0U) << what;
    EXPECT_NE(what.find(fragment), std::string::npos) << what;
  }
}

TEST(Rig, StrictErrors) {
  expect_config_error(
      "devices:\n  - name: s\n    max_range: 5\n    ring: {count: 4}\n    colour: red\n",
      "rig.yaml:", "colour");
  expect_config_error("devices:\n  - name: s\n    max_range: 5\n", "rig.yaml:2", "exactly one");
  expect_config_error(
      "devices:\n  - name: l\n    max_range: 8\n    fan: {fov: 180, resolution: 0.7}\n",
      "rig.yaml:4", "whole multiple");
  expect_config_error("devices:\n  - name: b\n    max_range: 8\n    beams: [[0, 0]]\n",
                      "rig.yaml:4", "x, y, theta");
  expect_config_error(
      "devices:\n  - {name: a, max_range: 1, ring: {count: 2}}\n  - {name: a, max_range: 1, ring: "
      "{count: 2}}\n",
      "rig.yaml:3", "duplicate");
  expect_config_error("devices:\n  - name: s\n    max_range: far\n    ring: {count: 4}\n",
                      "rig.yaml:3", "max_range");
}

}  // namespace
