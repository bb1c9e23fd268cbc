// Sharded runs (docs/cluster.md): one config's run list split into N
// disjoint shards that run anywhere (e.g. a Slurm job array), each writing a
// partial result folder, and merged into exactly the folder one `run` writes.
//
// The assignment is a pure function of the plan (the job list in plan order)
// and each job's expected work, so every shard computes the same assignment
// on its own, and the merge can check it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "dsc/config.hpp"
#include "dsc/experiment.hpp"

namespace dsc {

// Shard `index` of `count` (0 ≤ index < count), written "I/N" (0-based, as
// Slurm's SLURM_ARRAY_TASK_ID of `--array=0-(N−1)`).
struct ShardSpec {
  std::size_t index = 0;
  std::size_t count = 1;
};

// The largest N of --shard I/N.
inline constexpr std::size_t kMaxShards = 100000;

// Parses "I/N". Throws ConfigError naming `what` (e.g. "--shard") and the text
// unless both are decimal integers with 0 ≤ I < N ≤ kMaxShards.
[[nodiscard]] ShardSpec parse_shard(const std::string& text, const std::string& what);

// "I/N".
[[nodiscard]] std::string to_string(const ShardSpec& shard);

// The expected work of each job, in expected scans × sensors: the scans the
// job's source is expected to deliver (a study run's piece of its log,
// RunVariant [first_scan, end_scan), exactly; else RunInputs::expected_scans;
// capped by the entry's max_scans; 1 when the inputs give no estimate) times
// the number of sensors the job replays (1, or all of a fused run).
// Parallel to `jobs`.
[[nodiscard]] std::vector<double> expected_work(const Config& config, const RunInputs& inputs,
                                                const std::vector<RunJob>& jobs);

// The shard of each job. Jobs are taken group by group (`group` labels jobs
// alike in cost per scan: the sensors they replay, which the estimate does
// not weigh; groups in order of first appearance), within a group longest
// expected work first (ties: plan order), each to the shard with the least
// work assigned so far (ties: the lowest shard index). Deterministic; each
// shard gets a like share of every group, and every shard's total is within
// the largest job's work of the least loaded one. In one group with equal
// work this is job j → shard j mod N.
[[nodiscard]] std::vector<std::size_t> assign_shards(const std::vector<double>& work,
                                                     const std::vector<std::string>& group,
                                                     std::size_t count);
// The same with every job in one group.
[[nodiscard]] std::vector<std::size_t> assign_shards(const std::vector<double>& work,
                                                     std::size_t count);

// The plan indices of the jobs assigned to `shard`, ascending.
[[nodiscard]] std::vector<std::size_t> shard_jobs(const std::vector<std::size_t>& assignment,
                                                  std::size_t shard);

// What a shard's manifest records besides what every manifest holds
// (manifest.json key "shard"): which shard, the whole plan (every job's name,
// source, sensors and expected work, in plan order) and the plan indices it
// holds.
struct ShardInfo {
  ShardSpec spec;
  std::vector<std::string> plan_names;
  std::vector<std::string> plan_sources;
  std::vector<std::string> plan_sensors;  // "laser", "sonar+laser": the assignment's groups
  std::vector<double> plan_work;
  std::vector<std::size_t> runs;  // plan indices held, ascending
};

// The shard info of `shard` for these jobs (plan order) and their work.
[[nodiscard]] ShardInfo make_shard_info(const Config& config, const std::vector<RunJob>& jobs,
                                        const std::vector<double>& work, ShardSpec shard);

// Writes a shard's partial result folder: config.yaml, manifest.json (every
// key of a run's manifest, with `runs` holding only this shard's runs, plus
// "shard"), samples.csv of its runs (the `degraded` column empty: that needs
// the whole table) and, per run that wrote images, the final suspect cells
// (final_cells.hpp) that the merge draws the best-point maps from. The runs'
// images are already in dir/runs. No analysis is written.
void write_shard_results(const std::filesystem::path& dir, const Config& config,
                         const ResolvedPlugins& plugins, const RunInputs& inputs,
                         const std::vector<RunResult>& results, const ShardInfo& shard);

// Merges shard folders into `out` (an empty or new folder): checks that the
// parts come from the same config (config_sha256, plan), build and version,
// that each shard 0..N−1 is given exactly once and that together they hold
// each run of the plan exactly once as the assignment says; throws DataError
// naming the parts, shards or runs otherwise. Then writes what write_results
// writes for the whole plan (config.yaml, manifest.json, samples.csv and the
// analysis), copies each run's folder (without the final-cells file) and
// draws the best-point maps. Returns the table and its analysis (the CLI
// writes report.html from them). The parts are not changed.
[[nodiscard]] WrittenResults merge_shards(const std::filesystem::path& out,
                                          const std::vector<std::filesystem::path>& parts);

}  // namespace dsc
