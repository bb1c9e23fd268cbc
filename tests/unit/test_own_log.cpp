// dsclog version 1: writer/reader round trip and file:line errors for every
// kind of malformed input (issue 3 item 4).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "dsc/error.hpp"
#include "dsc/own_log.hpp"

namespace {

namespace fs = std::filesystem;

fs::path temp_file(const std::string& name, const std::string& text) {
  const fs::path dir =
      fs::temp_directory_path() / ("dsc_test_own_log_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  fs::path p = dir / name;
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

std::vector<dsc::Device> two_devices() {
  dsc::Device sonar{"sonar", "sonar", {}, 6.5, 0.15};
  sonar.beams = {{0.24, 0.0, 0.0}, {0.0, 0.24, 1.570796}, {-0.24, 0.0, 3.141593}};
  dsc::Device laser{"laser", "laser", {}, 80.0, 0.0};
  for (int i = 0; i < 5; ++i) laser.beams.push_back({0.1, 0.0, -1.5 + 0.75 * i});
  return {sonar, laser};
}

TEST(OwnLog, RoundTripKeepsDevicesPosesAndRanges) {
  std::ostringstream out;
  dsc::OwnLogWriter w(out, two_devices(), {{"world", "narrow hallway"}, {"seed", "7"}});
  dsc::Scan a;
  a.time = 0.32;
  a.device = 0;
  a.robot = {1.5, -0.25, 0.125};
  a.robot_true = dsc::Pose2{1.5001, -0.2499, 0.124999};
  a.ranges = {0.66F, 6.5F, 1.234F};
  dsc::Scan b;
  b.time = 0.4;
  b.device = 1;
  b.robot = {1.6, -0.25, 0.0};
  b.ranges = {0.9F, 1.25F, 5.5F, 80.0F, 0.901F};
  w.write(a);
  w.write(b);
  // The laser's beams share a position and step evenly: one `fan` line.
  const std::string text = out.str();
  EXPECT_NE(text.find("\nfan laser 0.1000 0.0000 -1.500000000 0.750000000\n"), std::string::npos)
      << text;
  EXPECT_NE(text.find("\nscan 0.400000 laser 1.6000 -0.2500 0.000000 - - - 0.900 1.250 5.500 "
                      "80.000 0.901\n"),
            std::string::npos)
      << text;

  dsc::OwnLogReader r(temp_file("rt.dsclog", text));
  ASSERT_EQ(r.devices().size(), 2U);
  EXPECT_EQ(r.devices()[0].name, "sonar");
  EXPECT_EQ(r.devices()[0].kind, "sonar");
  EXPECT_DOUBLE_EQ(r.devices()[0].max_range_m, 6.5);
  EXPECT_DOUBLE_EQ(r.devices()[0].min_range_m, 0.15);
  ASSERT_EQ(r.devices()[0].beams.size(), 3U);
  EXPECT_DOUBLE_EQ(r.devices()[0].beams[1].y, 0.24);
  EXPECT_DOUBLE_EQ(r.devices()[0].beams[1].theta, 1.570796);
  ASSERT_EQ(r.devices()[1].beams.size(), 5U);
  EXPECT_DOUBLE_EQ(r.devices()[1].beams[4].theta, -1.5 + 4 * 0.75);
  ASSERT_EQ(r.meta().size(), 2U);
  EXPECT_EQ(r.meta()[0].first, "world");
  EXPECT_EQ(r.meta()[0].second, "narrow hallway");

  dsc::Scan s;
  ASSERT_TRUE(r.next(s));
  EXPECT_EQ(s.device, 0);
  EXPECT_DOUBLE_EQ(s.time, 0.32);
  EXPECT_DOUBLE_EQ(s.robot.x, 1.5);
  EXPECT_DOUBLE_EQ(s.robot.theta, 0.125);
  ASSERT_TRUE(s.robot_true.has_value());
  EXPECT_DOUBLE_EQ(s.robot_true->x, 1.5001);
  EXPECT_DOUBLE_EQ(s.robot_true->theta, 0.124999);
  ASSERT_EQ(s.ranges.size(), 3U);
  EXPECT_EQ(s.ranges[2], 1.234F);
  EXPECT_GT(s.source_line, 0);
  ASSERT_TRUE(r.next(s));
  EXPECT_EQ(s.device, 1);
  EXPECT_FALSE(s.robot_true.has_value());
  EXPECT_EQ(s.ranges[4], 0.901F);
  EXPECT_FALSE(r.next(s));
}

const std::string kHeader =
    "dsclog 1\n"                   // 1
    "# a comment\n"                // 2
    "device s sonar 2 0.15 6.5\n"  // 3
    "beam s 0.24 0 0\n"            // 4
    "beam s -0.24 0 3.14159\n";    // 5

// Expects `text` to fail with a DataError whose message starts with
// "<file>:<line>" and contains `what`.
void expect_error(const std::string& text, int line, const std::string& what) {
  fs::path p = temp_file("bad.dsclog", text);
  try {
    dsc::OwnLogReader r(p);
    dsc::Scan s;
    while (r.next(s)) {
    }
    FAIL() << "no error for: " << text;
  } catch (const dsc::DataError& e) {
    const std::string msg = e.what();
    const std::string loc = p.string() + ":" + std::to_string(line);
    EXPECT_EQ(msg.rfind(loc, 0), 0U) << msg;
    EXPECT_NE(msg.find(what), std::string::npos) << msg;
    EXPECT_EQ(e.where().line, line);
  }
}

TEST(OwnLog, MalformedInputNamesFileAndLine) {
  expect_error(kHeader + "scan 0.0 s 0 0 0 - - - 1.0\n", 6, "wrong beam count");
  expect_error(kHeader + "scan 0.0 s 0 0\n", 6, "truncated scan line");
  expect_error(kHeader + "scan 0.0 s 0 0 0 - - -\n", 6, "wrong beam count");
  expect_error(kHeader + "scan 0.0 s 0 0 0 - - - 1.0 abc\n", 6, "not a number");
  expect_error(kHeader + "scan 0.0 s 0 0 0 - - - 1.0 nan\n", 6, "must be finite");
  expect_error(kHeader + "scan 0.0 s 0 0 0 - - - 1.0 -0.5\n", 6, "negative range");
  expect_error(kHeader + "scan 0.0 s 0 0 0 1 - - 1.0 1.0\n", 6, "true pose");
  expect_error(kHeader + "scan 0.0 q 0 0 0 - - - 1.0 1.0\n", 6, "unknown device 'q'");
  expect_error(kHeader + "scan 0.0 s 0 0 0 - - - 1 1\nbeam s 0 0 0\n", 7, "expected a scan line");
  expect_error("dsclog 2\n", 1, "unsupported dsclog version 2");
  expect_error("hello\n", 1, "not a dsclog file");
  expect_error("dsclog 1\ndevice s sonar 2 0.15 6.5\nbeam s 0 0 0\nscan 0 s 0 0 0 - - - 1 1\n", 4,
               "declared 2 beams but has 1");
  expect_error("dsclog 1\ndevice s sonar x 0.15 6.5\n", 2, "BEAMS must be an integer");
  expect_error("dsclog 1\nfrobnicate\n", 2, "unknown line type 'frobnicate'");
  // Bounded numbers (docs/data.md, Limits): a pose at 1e300 m gave travel inf.
  expect_error(kHeader + "scan 0.0 s 1e300 0 0 - - - 1 1\n", 6, "X = 1e300 is outside ±1e7 m");
  expect_error(kHeader + "scan 0.0 s 0 0 0 0 -1.5e7 0 1 1\n", 6, "TY = -1.5e7 is outside");
  expect_error(kHeader + "scan 0.0 s 0 0 2e6 - - - 1 1\n", 6, "THETA = 2e6 is outside ±1e6 rad");
  expect_error(kHeader + "scan 0.0 s 0 0 0 - - - 1 1e30\n", 6, "range = 1e30 is outside ±1e6 m");
  expect_error("dsclog 1\ndevice s sonar 1 0.15 1e9\n", 2, "MAX_RANGE = 1e9 is outside");
  expect_error("dsclog 1\ndevice s sonar 1 0.15 6.5\nbeam s 1e8 0 0\n", 3, "X = 1e8 is outside");
  dsc::OwnLogReader at_limit(
      temp_file("limit.dsclog", kHeader + "scan 0.0 s 1e7 -1e7 1e6 - - - 1e6 0\n"));
  dsc::Scan s;
  ASSERT_TRUE(at_limit.next(s));
  EXPECT_EQ(s.robot.x, 1e7);
  EXPECT_EQ(s.robot.theta, 1e6);
  EXPECT_EQ(s.ranges[0], 1e6F);
}

// The stream constructor (in-memory logs, fuzz_dsclog) reads the same as a file.
TEST(OwnLog, StreamConstructorNamesItsSource) {
  dsc::OwnLogReader r(
      std::make_unique<std::istringstream>(kHeader + "scan 0.5 s 1 2 0.5 - - - 1 2\n"),
      "mem.dsclog");
  EXPECT_EQ(r.description(), "mem.dsclog");
  ASSERT_EQ(r.devices().size(), 1U);
  dsc::Scan s;
  ASSERT_TRUE(r.next(s));
  EXPECT_EQ(s.robot.y, 2.0);
  EXPECT_EQ(s.ranges[1], 2.0F);
  EXPECT_EQ(s.source_line, 6);
  EXPECT_FALSE(r.next(s));
  try {
    dsc::OwnLogReader bad(std::make_unique<std::istringstream>("dsclog 1\nbeam\n"), "mem.dsclog");
    FAIL() << "no error";
  } catch (const dsc::DataError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("mem.dsclog:2:", 0), 0U) << e.what();
  }
}

TEST(OwnLog, EmptyAndMissingFilesAreErrors) {
  EXPECT_THROW(dsc::OwnLogReader(temp_file("empty.dsclog", "")), dsc::DataError);
  EXPECT_THROW(dsc::OwnLogReader(temp_file("comments.dsclog", "# only\n\n")), dsc::DataError);
  EXPECT_THROW(dsc::OwnLogReader("/nonexistent/x.dsclog"), dsc::DataError);
  EXPECT_THROW(dsc::OwnLogReader(temp_file("nodev.dsclog", "dsclog 1\n")), dsc::DataError);
}

TEST(OwnLog, CrlfAndCommentsBetweenScansAreAccepted) {
  dsc::OwnLogReader r(
      temp_file("crlf.dsclog",
                "dsclog 1\r\ndevice s sonar 1 0.15 6.5\r\nbeam s 0 0 0\r\n# c\r\n\r\n"
                "scan 1.5 s 1 2 3 - - - 2.5\r\n# between\r\nscan 2 s 0 0 0 4 5 6 6.5\r\n"));
  dsc::Scan s;
  ASSERT_TRUE(r.next(s));
  EXPECT_EQ(s.ranges[0], 2.5F);
  EXPECT_EQ(s.source_line, 6);
  ASSERT_TRUE(r.next(s));
  EXPECT_EQ(s.source_line, 8);
  EXPECT_DOUBLE_EQ(s.robot_true->theta, 6.0);
  EXPECT_FALSE(r.next(s));
}

}  // namespace
