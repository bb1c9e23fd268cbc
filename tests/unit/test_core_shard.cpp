// Sharding (shard.hpp): the I/N syntax, the assignment by expected work
// (worked out by hand), the work estimate, and the final-cells file the merge
// draws best-point maps from (final_cells.hpp).
#include <gtest/gtest.h>
#include <zlib.h>

#include <filesystem>
#include <fstream>

#include "dsc/error.hpp"
#include "dsc/final_cells.hpp"
#include "dsc/shard.hpp"

namespace fs = std::filesystem;

namespace {

TEST(Shard, ParsesIOverN) {
  const dsc::ShardSpec s = dsc::parse_shard("2/5", "--shard");
  EXPECT_EQ(s.index, 2U);
  EXPECT_EQ(s.count, 5U);
  EXPECT_EQ(dsc::to_string(s), "2/5");
  EXPECT_EQ(dsc::parse_shard("0/1", "--shard").count, 1U);
  for (const char* bad :
       {"5/5", "1/0", "0/0", "a/b", "1", "/3", "1/", "-1/3", "1/3x", " 1/3", "0/100001"}) {
    try {
      (void)dsc::parse_shard(bad, "--shard");
      ADD_FAILURE() << bad << " was accepted";
    } catch (const dsc::ConfigError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("--shard: expected I/N"), std::string::npos) << what;
      EXPECT_NE(what.find(std::string("'") + bad + "'"), std::string::npos) << what;
    }
  }
}

// Longest first, each to the least loaded shard (lowest index on ties):
// work 5 3 3 2 2 1 into 2 shards: 5→A(5), 3→B(3), 3→B(6), 2→A(7), 2→B(8),
// 1→A(8).
TEST(Shard, AssignsLongestFirstToTheLeastLoaded) {
  const std::vector<std::size_t> a = dsc::assign_shards({5, 3, 3, 2, 2, 1}, 2);
  EXPECT_EQ(a, (std::vector<std::size_t>{0, 1, 1, 0, 1, 0}));
  EXPECT_EQ(dsc::shard_jobs(a, 0), (std::vector<std::size_t>{0, 3, 5}));
  EXPECT_EQ(dsc::shard_jobs(a, 1), (std::vector<std::size_t>{1, 2, 4}));
  // Plan order among equals: 1 4 4 1 into 2: 4(job1)→A, 4(job2)→B, 1(job0)→A, 1(job3)→B.
  EXPECT_EQ(dsc::assign_shards({1, 4, 4, 1}, 2), (std::vector<std::size_t>{0, 0, 1, 1}));
}

// Groups one after another (a sonar and a laser run of each source,
// alternating in plan order) into 2 shards: group a first, a0→A, a2→B,
// a4→A (2, 1), then b1→B, b3→A, b5→B — each shard gets runs of both groups,
// where round robin in plan order would give A every a and B every b.
TEST(Shard, EqualWorkIsSharedOutGroupByGroup) {
  const std::vector<std::size_t> a =
      dsc::assign_shards({1, 1, 1, 1, 1, 1}, {"a", "b", "a", "b", "a", "b"}, 2);
  EXPECT_EQ(a, (std::vector<std::size_t>{0, 1, 1, 0, 0, 1}));
  // Within a group longest first: a: 0 (2)→A, 3 (2)→B; b: 1 (3)→A (5),
  // 2 (2)→B (4).
  EXPECT_EQ(dsc::assign_shards({2, 3, 2, 2}, {"a", "b", "b", "a"}, 2),
            (std::vector<std::size_t>{0, 0, 1, 1}));
  EXPECT_THROW((void)dsc::assign_shards({1, 1}, {"a"}, 2), dsc::Error);
}

TEST(Shard, EqualWorkIsRoundRobinAndMoreShardsThanJobsLeavesSomeEmpty) {
  EXPECT_EQ(dsc::assign_shards({2, 2, 2, 2, 2, 2, 2}, 3),
            (std::vector<std::size_t>{0, 1, 2, 0, 1, 2, 0}));
  const std::vector<std::size_t> a = dsc::assign_shards({1, 1}, 4);
  EXPECT_EQ(a, (std::vector<std::size_t>{0, 1}));
  EXPECT_TRUE(dsc::shard_jobs(a, 3).empty());
  EXPECT_THROW((void)dsc::assign_shards({1}, 0), dsc::Error);
}

// Balanced by work, not count: one long run (9) and six short ones (1 each)
// into 2 shards: the long one alone, the six together (9 vs 6), where a count
// split would give 4 runs (12) and 3 runs (3).
TEST(Shard, BalancesByWorkNotCount) {
  const std::vector<std::size_t> a = dsc::assign_shards({1, 1, 1, 9, 1, 1, 1}, 2);
  EXPECT_EQ(dsc::shard_jobs(a, 0), (std::vector<std::size_t>{3}));
  EXPECT_EQ(dsc::shard_jobs(a, 1), (std::vector<std::size_t>{0, 1, 2, 4, 5, 6}));
}

// Work = expected scans (a study run's piece of its log exactly; capped by
// max_scans; 1 if unknown) × sensors.
TEST(Shard, ExpectedWorkIsScansTimesSensors) {
  dsc::Config config;
  config.runs.resize(3);
  config.runs[0].name = "a";
  config.runs[1].name = "b";
  config.runs[1].max_scans = 40;
  config.runs[2].name = "unknown";
  dsc::RunInputs inputs;
  int calls = 0;
  inputs.expected_scans = [&](const dsc::RunConfig& e, std::uint64_t seed) {
    ++calls;
    if (e.name == "unknown") return 0.0;
    return 100.0 + static_cast<double>(seed);
  };
  const auto job = [](std::size_t entry, std::uint64_t seed, std::vector<std::size_t> sensors) {
    dsc::RunJob j;
    j.entry = entry;
    j.seed = seed;
    j.sensors = std::move(sensors);
    return j;
  };
  std::vector<dsc::RunJob> jobs = {job(0, 1, {0}), job(0, 1, {1}), job(0, 2, {0, 1}),
                                   job(1, 0, {0}), job(2, 0, {0}), job(0, 0, {0, 1})};
  // The last: a study run of scans [10, 35) of entry a's log, two sensors.
  jobs.back().variant.active = true;
  jobs.back().variant.first_scan = 10;
  jobs.back().variant.end_scan = 35;
  const std::vector<double> w = dsc::expected_work(config, inputs, jobs);
  EXPECT_EQ(w, (std::vector<double>{101, 101, 2 * 102, 40, 1, 2 * 25}));
  EXPECT_EQ(calls, 5);  // a seed 1 once for both sensors
  inputs.expected_scans = nullptr;
  EXPECT_EQ(dsc::expected_work(config, inputs, jobs), (std::vector<double>{1, 1, 2, 1, 1, 50}));
}

fs::path temp_file(const std::string& name) {
  return fs::temp_directory_path() / (name + "_" + std::to_string(::getpid()));
}

TEST(FinalCells, RoundTrips) {
  dsc::FinalCells c;
  c.geometry = dsc::GridGeometry(300, 200, 0.1016, dsc::Point2{-3.25, 1.5});
  c.has_truth = true;
  c.truth_occupied = {0, 1, 299, 59999};
  c.suspect = {{{}, {7}, {5, 6, 200, 40000}}, {{128, 129}}};
  const fs::path f = temp_file("final_cells");
  dsc::write_final_cells(f, c);
  const dsc::FinalCells r = dsc::read_final_cells(f);
  EXPECT_TRUE(r.geometry == c.geometry);
  EXPECT_TRUE(r.has_truth);
  EXPECT_EQ(r.truth_occupied, c.truth_occupied);
  EXPECT_EQ(r.suspect, c.suspect);
  const auto bg = r.truth_background();
  ASSERT_TRUE(bg.has_value());
  EXPECT_EQ(bg->labels[299], dsc::CellLabel::occupied);
  EXPECT_EQ(bg->labels[298], dsc::CellLabel::unknown);
  c.has_truth = false;
  dsc::write_final_cells(f, c);
  EXPECT_FALSE(dsc::read_final_cells(f).truth_background().has_value());
  fs::remove(f);
}

// Writes `bytes` gzip-compressed, as the file is stored.
void write_gz(const fs::path& f, const std::string& bytes) {
  gzFile g = gzopen(f.c_str(), "wb");
  gzwrite(g, bytes.data(), static_cast<unsigned>(bytes.size()));
  gzclose(g);
}

TEST(FinalCells, RejectsBadFilesNamingThem) {
  const fs::path f = temp_file("final_cells_bad");
  const auto expect_error = [&](const std::string& bytes, const std::string& why) {
    write_gz(f, bytes);
    try {
      (void)dsc::read_final_cells(f);
      ADD_FAILURE() << why << ": accepted";
    } catch (const dsc::DataError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(f.string()), std::string::npos) << what;
      EXPECT_NE(what.find(why), std::string::npos) << what;
    }
  };
  expect_error("not a final cells file", "does not start with 'dscfcel1'");
  // 2 × 2 grid (varints 2, 2), resolution 1.0 and origin (0, 0) as
  // little-endian doubles, no truth, 1 indicator, 1 point.
  std::string grid = "dscfcel1";
  grid += '\x02';
  grid += '\x02';
  expect_error(grid + std::string(24, '\0'), "implausible grid resolution");  // resolution 0
  std::string head = grid;
  head += std::string(6, '\0');
  head += "\xF0\x3F";
  head += std::string(16, '\0');
  head += '\x00';
  head += '\x01';
  head += '\x01';
  expect_error(head + '\x01' + '\x04', "outside the grid");         // cell 4 of 4
  expect_error(head + '\x02' + '\x01' + '\x00', "not ascending");   // 1, then 1 again
  expect_error(head + '\x02' + '\x01', "ends early");               // one of two cells
  expect_error(head + '\x01' + '\x01' + '\x00', "trailing bytes");  // one cell, one byte more
  fs::remove(f);
  EXPECT_THROW((void)dsc::read_final_cells(f), dsc::DataError);  // missing
}

}  // namespace
