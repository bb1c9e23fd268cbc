// udacity sonar reader: the documented mapping on a hand-written pair of
// files, malformed input naming file:line, and the real set (skipped if absent).
#include <gtest/gtest.h>

#include <cmath>
#include <dsc/error.hpp>
#include <dsc/udacity.hpp>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

namespace fs = std::filesystem;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

class UdacityTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("dsc_udacity_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  void write(const std::string& m, const std::string& p) {
    std::ofstream(dir_ / "measurement.txt") << m;
    std::ofstream(dir_ / "poses.txt") << p;
  }
  void expect_error(const std::string& file, int line, const std::string& fragment) {
    try {
      dsc::UdacitySonarReader r(dir_);
      FAIL() << "no error";
    } catch (const dsc::DataError& e) {
      const std::string what = e.what();
      const std::string where =
          (dir_ / file).string() + (line > 0 ? ":" + std::to_string(line) : std::string(": "));
      EXPECT_EQ(what.rfind(where, 0), 0U) << what;
      EXPECT_NE(what.find(fragment), std::string::npos) << what;
    }
  }
  fs::path dir_;
};

TEST_F(UdacityTest, Mapping) {
  write("1000 5110 400 2320 2360 5110 5110 2160 1190\n2000 1 2 3 4 5 6 7 8\n",
        "1000 1500 -250 900\n2000 0 0 3000\n");
  dsc::UdacitySonarReader r(dir_);
  ASSERT_EQ(r.devices().size(), 1U);
  const dsc::Device& d = r.devices()[0];
  EXPECT_EQ(d.kind, "sonar");
  ASSERT_EQ(d.beams.size(), 8U);
  EXPECT_NEAR(d.beams[0].theta, -90 * kDeg, 1e-12);
  EXPECT_NEAR(d.beams[1].theta, -37.5 * kDeg, 1e-12);
  EXPECT_NEAR(d.beams[4].theta, 7.5 * kDeg, 1e-12);
  EXPECT_NEAR(d.beams[7].theta, 90 * kDeg, 1e-12);
  EXPECT_DOUBLE_EQ(d.max_range_m, 5.11);
  dsc::Scan s;
  ASSERT_TRUE(r.next(s));
  // 1500 mm, −250 mm, 900 tenths of a degree = 90°; time 1000 ms = 1 s.
  EXPECT_DOUBLE_EQ(s.robot.x, 1.5);
  EXPECT_DOUBLE_EQ(s.robot.y, -0.25);
  EXPECT_NEAR(s.robot.theta, kDeg * 90.0, 1e-12);
  EXPECT_DOUBLE_EQ(s.time, 1.0);
  EXPECT_FLOAT_EQ(s.ranges[0], 5.11F);  // no echo: ≥ max_range
  EXPECT_GE(s.ranges[0], d.max_range_m);
  EXPECT_FLOAT_EQ(s.ranges[1], 0.4F);
  ASSERT_TRUE(r.next(s));
  // 3000 tenths = 300° → wrapped to −60°.
  EXPECT_NEAR(s.robot.theta, -60.0 * kDeg, 1e-12);
  EXPECT_FALSE(r.next(s));
}

TEST_F(UdacityTest, Malformed) {
  write("1000 1 2 3 4 5 6 7\n", "1000 0 0 0\n");
  expect_error("measurement.txt", 1, "truncated");
  write("1000 1 2 3 4 5 6 7 8 9\n", "1000 0 0 0\n");
  expect_error("measurement.txt", 1, "wrong beam count");
  write("1000 1 2 x 4 5 6 7 8\n", "1000 0 0 0\n");
  expect_error("measurement.txt", 1, "not a number");
  write("1000 1 2 3 4 5 6 7 8\n1001 1 2 nan 4 5 6 7 8\n", "1000 0 0 0\n1001 0 0 0\n");
  expect_error("measurement.txt", 2, "NaN");
  write("1000 1 2 3 -4 5 6 7 8\n", "1000 0 0 0\n");
  expect_error("measurement.txt", 1, "negative");
  write("1000 1 2 3 4 5 6 7 8\n", "1001 0 0 0\n");
  expect_error("poses.txt", 1, "timestamp differs");
  write("1000 1 2 3 4 5 6 7 8\n1001 1 2 3 4 5 6 7 8\n", "1000 0 0 0\n");
  expect_error("poses.txt", 2, "ends before");
  write("", "");
  expect_error("measurement.txt", 1, "empty file");
  fs::remove(dir_ / "poses.txt");
  expect_error("poses.txt", 0, "cannot open");
}

TEST(UdacityReal, Loads) {
  const fs::path data = fs::path(DSC_SHARED_DATA_DIR) / "udacity-sonar";
  if (!fs::exists(data)) GTEST_SKIP() << "no shared data at " << data;
  dsc::UdacitySonarReader r(data);
  // 413 rows (README); the last pose is (16842, −9437) mm, 263.1°.
  ASSERT_EQ(r.scans().size(), 413U);
  const dsc::Scan& last = r.scans().back();
  EXPECT_DOUBLE_EQ(last.robot.x, 16.842);
  EXPECT_DOUBLE_EQ(last.robot.y, -9.437);
  EXPECT_NEAR(last.robot.theta, (263.1 - 360.0) * kDeg, 1e-12);
}

}  // namespace
