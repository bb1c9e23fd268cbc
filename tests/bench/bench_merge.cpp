// `dsconflict merge` of 100 shards (issue 16 target: under 5 s), end to end
// through the CLI as a user runs it (process start, checks, reading the
// shards, analysis, samples.csv, runs' folders, best-point maps, report):
//
//   MainJobIn100Shards  configs/examples/hallways.yaml as --shard i/100: its
//                       30 runs (355 points, 10 samples, 2 scores; 32.6 MB of
//                       samples.csv) in 30 shards, 70 shards empty
//   OneMainJobRunPerShard  the same study with seeds 1–17 (102 runs) in 100
//                       shards: 98 shards of one main-job run, 2 of two
//
// Wall time (Time) depends on the machine's load; merge_cpu_s is the merge
// process's own CPU time (user + system) per merge. The shard folders are
// made once by running the shards (about 20 s and 70 s of CPU) under
// $TMPDIR/dsc_bench_merge/ and kept (each shard is run with --resume, so an
// interrupted preparation continues); delete that folder to make them again,
// e.g. after changing the run.
#include <benchmark/benchmark.h>
#include <fmt/core.h>
#include <sys/resource.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace fs = std::filesystem;

namespace {

constexpr int kShards = 100;

int sh(const std::string& cmd) { return std::system(cmd.c_str()); }

// The hallways config with absolute world paths and the given seeds.
fs::path write_config(const fs::path& dir, const std::string& seeds) {
  std::ifstream in(fs::path(DSC_SOURCE_DIR) / "configs/examples/hallways.yaml");
  std::stringstream s;
  s << in.rdbuf();
  std::string text = s.str();
  const std::string worlds = fmt::format("{}/configs/worlds/", DSC_SOURCE_DIR);
  for (std::size_t at = 0; (at = text.find("../worlds/", at)) != std::string::npos;) {
    text.replace(at, 10, worlds);
    at += worlds.size();
  }
  for (std::size_t at = 0; (at = text.find("seeds: [1, 2, 3, 4, 5]", at)) != std::string::npos;) {
    text.replace(at, 22, fmt::format("seeds: [{}]", seeds));
    at += seeds.size();
  }
  fs::create_directories(dir);
  fs::path file = dir / "config.yaml";
  std::ofstream(file) << text;
  return file;
}

// The shard folders of `config` under dir/shard-NNNN, run two at a time.
std::string prepare(const std::string& name, const std::string& seeds) {
  const fs::path dir = fs::temp_directory_path() / "dsc_bench_merge" / name;
  const fs::path config = write_config(dir, seeds);
  const std::string run = fmt::format(
      "seq 0 {} | xargs -P 2 -I@ sh -c '\"{}\" run \"{}\" --shard @/{} --resume --quiet --jobs 1 "
      "--out \"{}\"/shard-$(printf %04d @)'",
      kShards - 1, DSC_CLI, config.string(), kShards, dir.string());
  if (sh(run) != 0) return "";
  std::string parts;
  for (int i = 0; i < kShards; ++i) parts += fmt::format(" \"{}/shard-{:04d}\"", dir.string(), i);
  return fmt::format(R"("{}" merge --quiet "{}/merged"{})", DSC_CLI, dir.string(), parts);
}

void merge(benchmark::State& state, const std::string& name, const std::string& seeds) {
  const std::string cmd = prepare(name, seeds);
  if (cmd.empty()) {
    state.SkipWithError("preparing the shards failed");
    return;
  }
  // The merge's own CPU time (user + system of the child processes), which a
  // busy machine does not inflate as it does the wall time.
  const auto children_cpu = [] {
    rusage u{};
    getrusage(RUSAGE_CHILDREN, &u);
    return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
           1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
  };
  const double cpu0 = children_cpu();
  for (auto _ : state) {
    if (sh(cmd) != 0) {
      state.SkipWithError("merge failed");
      return;
    }
  }
  state.counters["merge_cpu_s"] =
      benchmark::Counter(children_cpu() - cpu0, benchmark::Counter::kAvgIterations);
}

void BM_MergeMainJobIn100Shards(benchmark::State& state) {
  merge(state, "main_job", "1, 2, 3, 4, 5");
}
BENCHMARK(BM_MergeMainJobIn100Shards)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);

void BM_MergeOneMainJobRunPerShard(benchmark::State& state) {
  merge(state, "one_run_per_shard", "1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17");
}
BENCHMARK(BM_MergeOneMainJobRunPerShard)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(5);

}  // namespace
