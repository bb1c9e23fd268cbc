// CARMEN reader: small hand-written logs (every message family, poses,
// beam layout, PARAM offsets, gzip), malformed input naming file:line, and
// the real logs of ../shared/data (skipped if absent).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <dsc/carmen.hpp>
#include <dsc/error.hpp>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <string>

namespace fs = std::filesystem;

namespace {

constexpr double kPi = std::numbers::pi;

class CarmenTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("dsc_carmen_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
            "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write(const std::string& name, const std::string& text) {
    fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p;
  }
  // A gzip file (RFC 1952) holding `text` in one stored deflate block
  // (RFC 1951, BTYPE 00), written by hand so that the test needs no zlib.
  fs::path write_gz(const std::string& name, const std::string& text) {
    std::uint32_t crc = 0xFFFFFFFFU;
    for (unsigned char c : text) {
      crc ^= c;
      for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320U & (0U - (crc & 1U)));
    }
    crc ^= 0xFFFFFFFFU;
    const auto len = static_cast<std::uint16_t>(text.size());
    std::string out = {'\x1f', '\x8b', '\x08', 0, 0, 0, 0, 0, 0, '\x03'};
    const auto put16 = [&](std::uint16_t v) {
      out.push_back(static_cast<char>(v & 0xFF));
      out.push_back(static_cast<char>(v >> 8));
    };
    const auto put32 = [&](std::uint32_t v) {
      for (int k = 0; k < 4; ++k) out.push_back(static_cast<char>((v >> (8 * k)) & 0xFF));
    };
    out.push_back('\x01');  // BFINAL = 1, BTYPE = 00 (stored)
    put16(len);
    put16(static_cast<std::uint16_t>(~len));
    out += text;
    put32(crc);
    put32(static_cast<std::uint32_t>(text.size()));
    fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << out;
    return p;
  }
  // Expects a DataError whose message starts with "file:line".
  void expect_error(const fs::path& p, int line, const std::string& fragment) {
    try {
      dsc::CarmenReader r(p);
      FAIL() << "no error for " << p;
    } catch (const dsc::DataError& e) {
      const std::string what = e.what();
      const std::string where = p.string() + ":" + std::to_string(line);
      EXPECT_EQ(what.rfind(where, 0), 0U) << what;
      EXPECT_NE(what.find(fragment), std::string::npos) << what;
      EXPECT_EQ(e.where().line, line);
    }
  }
  fs::path dir_;
};

const std::string kTwoFlaser =
    "# comment\n"
    "PARAM robot_frontlaser_offset 0.25 1 host 1\n"
    "FLASER 3 1.00 2.50 81.91 1.0 2.0 0.5 0.9 1.9 0.4 100.5 host 0.1\n"
    "NEFF 30\n"
    "FLASER 3 1.10 2.60 3.00 1.5 2.0 7.0 1.4 1.9 6.9 100.6 host 0.2\n";

TEST_F(CarmenTest, FlaserOldFormat) {
  dsc::CarmenReader r(write("a.log", kTwoFlaser));
  ASSERT_EQ(r.devices().size(), 1U);
  const dsc::Device& d = r.devices()[0];
  EXPECT_EQ(d.name, "laser");
  ASSERT_EQ(d.beams.size(), 3U);
  // 3 beams: not a SICK count, so 180°/(3 − 1) = 90° steps from −90°.
  EXPECT_NEAR(d.beams[0].theta, -kPi / 2, 1e-12);
  EXPECT_NEAR(d.beams[1].theta, 0.0, 1e-12);
  EXPECT_NEAR(d.beams[2].theta, kPi / 2, 1e-12);
  EXPECT_EQ(d.beams[0].x, 0.0);  // laser pose used: mounted at the origin
  EXPECT_DOUBLE_EQ(d.max_range_m, dsc::kCarmenFlaserMaxRange);
  EXPECT_EQ(r.params().at("robot_frontlaser_offset"), "0.25");
  dsc::Scan s;
  ASSERT_TRUE(r.next(s));
  EXPECT_EQ(s.source_line, 3);
  EXPECT_DOUBLE_EQ(s.robot.x, 1.0);
  EXPECT_DOUBLE_EQ(s.robot.y, 2.0);
  EXPECT_DOUBLE_EQ(s.robot.theta, 0.5);
  EXPECT_FLOAT_EQ(s.ranges[2], 81.91F);
  EXPECT_FALSE(s.robot_true.has_value());
  ASSERT_TRUE(r.next(s));
  // θ = 7.0 is wrapped: 7 − 2π = 0.71681.
  EXPECT_NEAR(s.robot.theta, 7.0 - 2 * kPi, 1e-12);
  EXPECT_EQ(s.source_line, 5);
  EXPECT_FALSE(r.next(s));
  EXPECT_EQ(r.skipped_messages(), 1);  // NEFF
}

TEST_F(CarmenTest, OdometryPoseUsesParamOffsetAndGzip) {
  dsc::CarmenOptions o;
  o.pose = dsc::CarmenOptions::PoseSource::kOdometry;
  o.poses_corrected = true;
  dsc::CarmenReader r(write_gz("a.log.gz", kTwoFlaser), o);
  const dsc::Device& d = r.devices()[0];
  EXPECT_DOUBLE_EQ(d.beams[1].x, 0.25);
  dsc::Scan s;
  ASSERT_TRUE(r.next(s));
  EXPECT_DOUBLE_EQ(s.robot.x, 0.9);
  EXPECT_DOUBLE_EQ(s.robot.theta, 0.4);
  ASSERT_TRUE(s.robot_true.has_value());
  EXPECT_DOUBLE_EQ(s.robot_true->x, 0.9);
}

TEST_F(CarmenTest, SickBeamCountsAndRearLaser) {
  std::string line = "FLASER 361";
  for (int i = 0; i < 361; ++i) line += " 1.0";
  line += " 0 0 0 0 0 0 1 h 1\n";
  std::string rear = "RLASER 180";
  for (int i = 0; i < 180; ++i) rear += " 2.0";
  rear += " 0 0 3.14 0 0 0 1 h 1\n";
  dsc::CarmenReader r(write("s.log", line + rear));
  ASSERT_EQ(r.devices().size(), 2U);
  // 361 beams: 0.5° steps; beam 360 at +90°.
  EXPECT_NEAR(r.devices()[0].beams[360].theta, kPi / 2, 1e-12);
  EXPECT_NEAR(r.devices()[0].beams[1].theta - r.devices()[0].beams[0].theta, kPi / 360, 1e-15);
  // 180 beams: 1° steps (CARMEN: 179° field of view).
  EXPECT_EQ(r.devices()[1].name, "rearlaser");
  EXPECT_NEAR(r.devices()[1].beams[179].theta, -kPi / 2 + 179 * kPi / 180, 1e-12);
  dsc::Scan s;
  ASSERT_TRUE(r.next(s));
  EXPECT_EQ(s.device, 0);
  ASSERT_TRUE(r.next(s));
  EXPECT_EQ(s.device, 1);
}

TEST_F(CarmenTest, RobotLaserPreferredRawLaserPosedByOdometry) {
  // ROBOTLASER1: type start fov res maxr acc rem n r.. m rem.. lx ly lθ rx ry rθ tv rv fsd ssd ta
  // ts h ts
  const std::string robot =
      "ROBOTLASER1 0 -1.0 2.0 1.0 50.0 0.01 0 3 1.0 2.0 3.0 0 "
      "5 6 0.1 4.9 6 0.1 0 0 0 0 0 7 h 7\n";
  const std::string raw1 = "RAWLASER1 0 -1.0 2.0 1.0 50.0 0.01 0 3 1.0 2.0 3.0 0 7 h 7\n";
  // A RAWLASER3 before any ODOM is skipped; the second one takes the ODOM pose.
  const std::string raw3 = "RAWLASER3 0 -0.5 1.0 0.5 8.0 0.01 0 3 1.5 2.5 3.5 0 7 h 7\n";
  const std::string odom = "ODOM 10 20 0.5 0 0 0 7 h 7\n";
  dsc::CarmenReader r(write("r.log", raw3 + robot + raw1 + odom + raw3 + robot));
  ASSERT_EQ(r.devices().size(), 2U);
  EXPECT_EQ(r.devices()[0].name, "laser");
  EXPECT_DOUBLE_EQ(r.devices()[0].max_range_m, 50.0);
  EXPECT_NEAR(r.devices()[0].beams[0].theta, -1.0, 1e-12);
  EXPECT_NEAR(r.devices()[0].beams[2].theta, 1.0, 1e-12);
  EXPECT_EQ(r.devices()[1].name, "laser3");
  EXPECT_DOUBLE_EQ(r.devices()[1].max_range_m, 8.0);
  ASSERT_EQ(r.scans().size(), 3U);              // ROBOTLASER1, RAWLASER3 (posed), ROBOTLASER1
  EXPECT_DOUBLE_EQ(r.scans()[0].robot.x, 5.0);  // laser pose
  EXPECT_EQ(r.scans()[1].device, 1);
  EXPECT_DOUBLE_EQ(r.scans()[1].robot.x, 10.0);
  EXPECT_DOUBLE_EQ(r.scans()[1].robot.theta, 0.5);
  EXPECT_EQ(r.skipped_messages(), 2);  // RAWLASER1 (ROBOTLASER1 preferred), early RAWLASER3
}

// Issue 14 row 3: a log longer than the look-ahead is streamed — memory does
// not grow with the log, and a run that stops early stops reading. Proof
// that the reader does not read ahead: a malformed last line is not seen by
// a reader that stops after 10 scans, and is reported (file:line) by one
// that reads on.
TEST_F(CarmenTest, LongLogsAreStreamed) {
  std::string line = "FLASER 181";
  for (int i = 0; i < 181; ++i) line += " 2.5";
  std::string text;
  const std::size_t n = dsc::kCarmenLookaheadScans + 1000;
  for (std::size_t i = 0; i < n; ++i) {
    text += line + " " + std::to_string(0.01 * static_cast<double>(i)) + " 0 0 0 0 0 1 h 1\n";
  }
  text += "FLASER 181 1 2 3\n";  // truncated: line n + 1
  fs::path p = write("long.log", text);
  {
    dsc::CarmenReader r(p);
    EXPECT_TRUE(r.streamed());
    ASSERT_EQ(r.devices().size(), 1U);
    dsc::Scan s;
    for (int i = 0; i < 10; ++i) {
      ASSERT_TRUE(r.next(s));
      EXPECT_EQ(s.source_line, i + 1);
      EXPECT_NEAR(s.robot.x, 0.01 * i, 1e-12);
    }
  }  // stopping early: no error, the rest is never read
  dsc::CarmenReader r(p);
  dsc::Scan s;
  std::size_t got = 0;
  try {
    while (r.next(s)) ++got;
    FAIL() << "the truncated last line was not reported";
  } catch (const dsc::DataError& e) {
    EXPECT_EQ(e.where().line, static_cast<int>(n + 1)) << e.what();
  }
  EXPECT_EQ(got, n);
  // A short log is still read whole when opened (errors at open).
  dsc::CarmenReader small(write("short.log", kTwoFlaser));
  EXPECT_FALSE(small.streamed());
}

TEST_F(CarmenTest, AbsurdPosesAndRangesAreErrors) {
  // Issue 14 row 15: a pose of 1e300 m made the travel infinite.
  expect_error(write("far.log", "FLASER 3 1.0 2.0 3.0 1e300 0 0 0 0 0 1 h 1\n"), 1, "1e7");
  expect_error(write("maxr.log",
                     "ROBOTLASER1 0 -1.0 2.0 1.0 -5 0.01 0 3 1.0 2.0 3.0 0 "
                     "5 6 0.1 4.9 6 0.1 0 0 0 0 0 7 h 7\n"),
               1, "maximum_range");
}

TEST_F(CarmenTest, MalformedInputNamesFileAndLine) {
  const std::string ok = "FLASER 3 1.0 2.0 3.0 0 0 0 0 0 0 1 h 1\n";
  expect_error(write("trunc.log", ok + "FLASER 3 1.0 2.0\n"), 2, "truncated");
  expect_error(write("nonnum.log", "FLASER 3 1.0 abc 3.0 0 0 0 0 0 0 1 h 1\n"), 1, "not a number");
  expect_error(write("count.log", "FLASER 3 1.0 2.0 3.0 4.0 0 0 0 0 0 0 1 h 1\n"), 1,
               "wrong beam count");
  expect_error(write("count2.log", ok + ok + "FLASER 2 1.0 2.0 0 0 0 0 0 0 1 h 1\n"), 3,
               "wrong beam count");
  expect_error(write("nan.log", ok + "FLASER 3 1.0 nan 3.0 0 0 0 0 0 0 1 h 1\n"), 2, "NaN");
  expect_error(write("neg.log", "FLASER 3 1.0 -2.0 3.0 0 0 0 0 0 0 1 h 1\n"), 1, "negative");
  expect_error(write("pose.log", "FLASER 3 1.0 2.0 3.0 0 x 0 0 0 0 1 h 1\n"), 1, "not a number");
  expect_error(write("odom.log", "ODOM 1 2\n"), 1, "truncated");
  expect_error(write("beams.log", "FLASER -3 1 2 3\n"), 1, "beam count");
  expect_error(write("empty.log", ""), 1, "empty file");
  expect_error(write("noscan.log", "# nothing\nODOM 0 0 0 0 0 0 1 h 1\n"), 2, "no laser scans");
  try {
    dsc::CarmenReader r(dir_ / "missing.log");
    FAIL();
  } catch (const dsc::DataError& e) {
    EXPECT_NE(std::string(e.what()).find("missing.log"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos);
  }
  // The column of a bad field is reported: "abc" starts at column 14.
  try {
    dsc::CarmenReader r(write("col.log", "FLASER 3 1.0 abc 3.0 0 0 0 0 0 0 1 h 1\n"));
  } catch (const dsc::DataError& e) {
    EXPECT_EQ(e.where().column, 14);
  }
}

struct RealLog {
  const char* path;
  std::size_t scans;
  std::size_t beams;
};

TEST(CarmenRealLogs, AllLoad) {
  const fs::path data = DSC_SHARED_DATA_DIR;
  if (!fs::exists(data / "mit-csail")) GTEST_SKIP() << "no shared data at " << data;
  // Scan and beam counts from the data README and `zcat | awk '$1=="FLASER"'`.
  const RealLog logs[] = {
      {"mit-csail/mit-csail.clf", 1988, 361},
      {"mit-csail/csail-corrected.log.gz", 406, 361},
      {"radish-corrected/acapulco-corrected.log.gz", 861, 181},
      {"radish-corrected/belgioioso-corrected.log.gz", 395, 361},
      {"radish-corrected/edmonton-corrected.log.gz", 340, 180},
      {"radish-corrected/fhw-corrected.log.gz", 488, 180},
      {"radish-corrected/freiburg-101-corrected.log.gz", 292, 360},
      {"radish-corrected/freiburg-campus-corrected.log.gz", 2008, 360},
      {"radish-corrected/infinite-corridor-corrected.log.gz", 1941, 180},
      {"radish-corrected/orebro-corrected.log.gz", 237, 181},
      {"radish-corrected/seattle-corrected.log.gz", 241, 361},
  };
  for (const RealLog& l : logs) {
    dsc::CarmenReader r(data / l.path);
    ASSERT_EQ(r.devices().size(), 1U) << l.path;
    EXPECT_EQ(r.devices()[0].beams.size(), l.beams) << l.path;
    EXPECT_EQ(r.scans().size(), l.scans) << l.path;
    for (const dsc::Scan& s : r.scans()) {
      ASSERT_EQ(s.ranges.size(), l.beams);
      ASSERT_TRUE(std::isfinite(s.robot.x) && std::isfinite(s.robot.theta));
      ASSERT_LE(std::fabs(s.robot.theta), kPi);
    }
  }
}

TEST(CarmenRealLogs, CorrectedScansAppearInRawLog) {
  const fs::path data = DSC_SHARED_DATA_DIR;
  if (!fs::exists(data / "mit-csail")) GTEST_SKIP() << "no shared data at " << data;
  dsc::CarmenReader raw(data / "mit-csail/mit-csail.clf");
  dsc::CarmenReader cor(data / "mit-csail/csail-corrected.log.gz");
  // The README: every corrected scan also appears in the raw log, same ranges
  // to 0.01 m. Check the first corrected scan.
  const auto& c = cor.scans().front().ranges;
  bool found = false;
  for (const dsc::Scan& s : raw.scans()) {
    bool same = true;
    for (std::size_t i = 0; i < c.size() && same; ++i)
      same = std::fabs(s.ranges[i] - c[i]) <= 0.011F;
    if (same) {
      found = true;
      break;
    }
  }
  EXPECT_TRUE(found);
}

}  // namespace

namespace {

TEST_F(CarmenTest, MutatedInputOnlyEverThrowsDataError) {
  // 400 mutations (fixed seed) of a valid log with every message family —
  // truncation, deleted or duplicated words, replaced characters — must
  // either load or throw dsc::DataError, nothing else (and never crash).
  const std::string base =
      "PARAM robot_frontlaser_offset 0.25 1 h 1\n"
      "ODOM 10 20 0.5 0 0 0 7 h 7\n"
      "FLASER 3 1.00 2.50 81.91 1.0 2.0 0.5 0.9 1.9 0.4 100.5 host 0.1\n"
      "ROBOTLASER1 0 -1.0 2.0 1.0 50.0 0.01 0 3 1.0 2.0 3.0 0 5 6 0.1 4.9 6 0.1 0 0 0 0 0 7 h 7\n"
      "RAWLASER3 0 -0.5 1.0 0.5 8.0 0.01 0 3 1.5 2.5 3.5 1 9 7 h 7\n"
      "RLASER 2 1.0 2.0 0 0 3.14 0 0 0 1 h 1\n";
  std::mt19937 rng(2024);
  const std::string junk = " \t\n-+.eE0123456789naif#xX";
  int loaded = 0;
  int rejected = 0;
  for (int i = 0; i < 400; ++i) {
    std::string t = base;
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int e = 0; e < edits && !t.empty(); ++e) {
      const std::size_t at = rng() % t.size();
      switch (rng() % 4) {
        case 0:
          t.resize(at);
          break;
        case 1:
          t[at] = junk[rng() % junk.size()];
          break;
        case 2:
          t.erase(at, 1 + rng() % 6);
          break;
        default: {
          // Built with append(): GCC 12's -Wrestrict misfires on insert().
          std::string u;
          u.append(t, 0, at + 1).append(t, at, 1 + rng() % 6).append(t, at + 1);
          t.swap(u);
        }
      }
    }
    fs::path p = write(std::string("m").append(std::to_string(i)).append(".log"), t);
    try {
      dsc::CarmenReader r(p);
      ++loaded;
    } catch (const dsc::DataError& e) {
      ++rejected;
      EXPECT_EQ(std::string(e.what()).rfind(p.string(), 0), 0U) << e.what();
    }
  }
  EXPECT_GT(loaded, 0);
  EXPECT_GT(rejected, 0);
}

TEST_F(CarmenTest, PairedSourceAlignsCorrectedPoses) {
  // Raw log: three scans posed by odometry; corrected log: scans 1 and 3
  // (ranges printed with 2 decimals), in another frame rotated by 90° and
  // shifted. The first match (raw scan 1) defines T = raw₀ ∘ corrected₀⁻¹:
  // raw₀ = (10, 0, 0), corrected₀ = (0, 0, π/2) → T maps corrected
  // (0, 1, π/2) to (10 + 1, 0, 0): corrected moves +y, raw frame +x.
  const std::string raw =
      "FLASER 3 1.004 2.0 3.0 10 0 0 10 0 0 1 h 1\n"
      "FLASER 3 5.0 5.0 5.0 10.5 0 0 10.5 0 0 2 h 2\n"
      "FLASER 3 1.5 2.5 3.5 10.9 0.2 0 10.9 0.2 0 3 h 3\n";
  const std::string cor =
      "FLASER 3 1.00 2.00 3.00 0 0 1.5707963267948966 0 0 1.5707963267948966 1 h 1\n"
      "FLASER 3 1.50 2.50 3.50 0 1 1.5707963267948966 0 1 1.5707963267948966 3 h 3\n";
  dsc::CarmenPairedSource p(write("raw.log", raw), write("cor.log", cor));
  EXPECT_EQ(p.matched(), 2U);
  EXPECT_EQ(p.unmatched(), 0U);
  ASSERT_EQ(p.scans().size(), 3U);
  ASSERT_TRUE(p.scans()[0].robot_true.has_value());
  EXPECT_NEAR(p.scans()[0].robot_true->x, 10.0, 1e-12);
  EXPECT_FALSE(p.scans()[1].robot_true.has_value());
  ASSERT_TRUE(p.scans()[2].robot_true.has_value());
  EXPECT_NEAR(p.scans()[2].robot_true->x, 11.0, 1e-12);
  EXPECT_NEAR(p.scans()[2].robot_true->y, 0.0, 1e-12);
  EXPECT_NEAR(p.scans()[2].robot_true->theta, 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(p.scans()[2].robot.x, 10.9);  // mapping still uses raw odometry
  // drift: |(11, 0) − (10.9, 0.2)| = √(0.01 + 0.04) = 0.2236
  EXPECT_NEAR(p.max_drift_m(), std::sqrt(0.05), 1e-9);
}

TEST(CarmenRealLogs, CsailRawPairedWithCorrected) {
  const fs::path data = DSC_SHARED_DATA_DIR;
  if (!fs::exists(data / "mit-csail")) GTEST_SKIP() << "no shared data at " << data;
  dsc::CarmenPairedSource p(data / "mit-csail/mit-csail.clf",
                            data / "mit-csail/csail-corrected.log.gz");
  // README: all 406 corrected scans appear in the raw log; after aligning
  // the first pose the raw odometry drifts up to about 23 m (27.6 m with this
  // alignment, which also rotates by the first heading difference).
  EXPECT_EQ(p.matched(), 406U);
  EXPECT_EQ(p.unmatched(), 0U);
  EXPECT_EQ(p.scans().size(), 1988U);
  EXPECT_GT(p.max_drift_m(), 18.0);
  EXPECT_LT(p.max_drift_m(), 32.0);
}

}  // namespace
