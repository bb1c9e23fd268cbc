// CARMEN log parsing throughput (issue 13 target: ≥ 200 MB/s of CARMEN
// text): dsc::CarmenReader over the whole MIT CSAIL raw log (mit-csail.clf,
// 3.8 MB, 1,988 FLASER scans of 361 ranges plus ODOM lines), every scan
// taken with next(). The counter `bytes_per_second` is file bytes per second.
// The log: $DSC_CSAIL_LOG, else <shared data>/mit-csail/mit-csail.clf;
// skipped with a message when it is missing.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <dsc/carmen.hpp>
#include <filesystem>

namespace {

std::filesystem::path log_path() {
  if (const char* p = std::getenv("DSC_CSAIL_LOG")) return p;
  return std::filesystem::path(DSC_SHARED_DATA_DIR) / "mit-csail" / "mit-csail.clf";
}

void BM_CarmenParse(benchmark::State& state) {
  const std::filesystem::path path = log_path();
  if (!std::filesystem::exists(path)) {
    state.SkipWithError(("no log at " + path.string() + " (set DSC_CSAIL_LOG)").c_str());
    return;
  }
  const auto bytes = static_cast<std::int64_t>(std::filesystem::file_size(path));
  std::int64_t scans = 0;
  for (auto _ : state) {
    dsc::CarmenReader reader(path);
    dsc::Scan scan;
    while (reader.next(scan)) ++scans;
    benchmark::DoNotOptimize(scan.ranges.data());
  }
  state.SetBytesProcessed(state.iterations() * bytes);
  state.counters["scans"] = static_cast<double>(scans) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_CarmenParse)->Unit(benchmark::kMillisecond);

}  // namespace
