// The analysis of the main job's size (issue target: under 0.5 s): 30 runs ×
// 10 samples, 11 indicators with the paper's sweeps (355 points), two score
// aggregations — points, summaries and groups; writing its samples.csv; and
// the learning (leave one environment out, all three tests; target 1 s).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <random>

#include "dsc/analysis.hpp"
#include "dsc/learn.hpp"
#include "dsc/report/report.hpp"

namespace {

dsc::SampleTable main_job_table() {
  dsc::SampleTable t;
  t.name = "bench";
  t.scores = {dsc::ScoreAggregation::kMeanSuspect, dsc::ScoreAggregation::kMeanGrid};
  // Sweep sizes of Table 1: 8 × 20, frequency 19, increase_frequency 19 × 4, area 20 × 5.
  const struct {
    const char* name;
    std::vector<std::size_t> sizes;
    bool bounded;
  } kIndicators[] = {{"angular_resolution", {20}, false},
                     {"area", {20, 5}, false},
                     {"average", {20}, false},
                     {"average_sequence", {20}, false},
                     {"frequency", {19}, true},
                     {"gambino", {20}, false},
                     {"increase_frequency", {19, 4}, true},
                     {"maximum_increase", {20}, false},
                     {"range_resolution", {20}, false},
                     {"total", {20}, false},
                     {"update_rate", {20}, false}};
  for (const auto& k : kIndicators) {
    dsc::TableIndicator ind;
    ind.name = ind.plugin = k.name;
    ind.bounded = k.bounded;
    for (std::size_t j = 0; j < k.sizes.size(); ++j) {
      ind.swept.emplace_back(j == 0 ? "threshold" : "size");
      std::vector<double> v(k.sizes[j]);
      for (std::size_t i = 0; i < v.size(); ++i) v[i] = 0.25 * static_cast<double>(i + 1);
      ind.sweep.push_back(v);
    }
    t.indicators.push_back(ind);
  }
  const char* envs[] = {"narrow", "wide", "window"};
  std::mt19937_64 rng(1);
  std::normal_distribution<double> noise(0.0, 1.0);
  for (int r = 0; r < 30; ++r) {
    dsc::TableRun run;
    run.name = "run" + std::to_string(r);
    run.entry = envs[r % 3];
    run.sensors = r % 2 == 0 ? "sonar" : "laser";
    run.has_truth = true;
    t.runs.push_back(run);
    for (int s = 0; s < 10; ++s) {
      dsc::TableSample smp;
      smp.run = static_cast<std::size_t>(r);
      smp.index = s;
      smp.error = (r % 2 == 0 ? 350.0 : 80.0) + 10.0 * s + 20.0 * noise(rng);
      t.samples.push_back(smp);
    }
  }
  t.allocate();
  for (std::size_t s = 0; s < t.samples.size(); ++s) {
    for (std::size_t p = 0; p < t.point_count(); ++p) {
      for (std::size_t k = 0; k < 2; ++k) {
        t.score(s, p, k) =
            std::max(0.0, *t.samples[s].error / 100.0 + noise(rng) - 0.01 * static_cast<double>(p));
      }
      t.delta2(s, p) = 10.0 + noise(rng);
      t.suspect(s, p) = static_cast<std::uint32_t>(p);
    }
  }
  return t;
}

void BM_AnalyzeMainJob(benchmark::State& state) {
  const dsc::SampleTable t = main_job_table();
  dsc::AnalysisOptions o;
  o.error_threshold = state.range(0) == 0 ? std::optional<double>(300.0) : std::nullopt;
  for (auto _ : state) benchmark::DoNotOptimize(dsc::analyze(t, o));
}
BENCHMARK(BM_AnalyzeMainJob)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// `dsconflict learn` at the main job's size (issue target: under 1 s): leave
// one environment out (3 folds), all three tests, both aggregations; the
// argument is the number of threads.
void BM_LearnMainJob(benchmark::State& state) {
  const dsc::SampleTable t = main_job_table();
  dsc::LearnOptions o;
  o.jobs = static_cast<int>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(dsc::learn(t, o));
}
BENCHMARK(BM_LearnMainJob)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

void BM_FormatLearning(benchmark::State& state) {
  const dsc::SampleTable t = main_job_table();
  const dsc::Learning l = dsc::learn(t, dsc::LearnOptions{});
  for (auto _ : state) benchmark::DoNotOptimize(dsc::format_learning(t, l));
}
BENCHMARK(BM_FormatLearning)->Unit(benchmark::kMillisecond);

void BM_FormatTables(benchmark::State& state) {
  const dsc::SampleTable t = main_job_table();
  const dsc::Analysis a = dsc::analyze(t, dsc::AnalysisOptions{});
  for (auto _ : state) benchmark::DoNotOptimize(dsc::format_tables(t, a));
}
BENCHMARK(BM_FormatTables)->Unit(benchmark::kMillisecond);

void BM_WriteSamplesCsv(benchmark::State& state) {
  const dsc::SampleTable t = main_job_table();
  const dsc::Analysis a = dsc::analyze(t, dsc::AnalysisOptions{});
  const auto file = std::filesystem::temp_directory_path() / "dsc_bench_samples.csv";
  for (auto _ : state) dsc::write_samples_csv(file, t, a.degraded);
  std::filesystem::remove(file);
}
BENCHMARK(BM_WriteSamplesCsv)->Unit(benchmark::kMillisecond);

}  // namespace

namespace {

// report.html of the main job's table (pictures are listed from a folder
// that has none here; the main job's page adds ~30 × 26 links).
void BM_ReportHtml(benchmark::State& state) {
  const dsc::SampleTable t = main_job_table();
  const dsc::Analysis a = dsc::analyze(t, dsc::AnalysisOptions{});
  const nlohmann::json manifest = nlohmann::json::object();
  std::size_t bytes = 0;
  for (auto _ : state) {
    const std::string html =
        dsc::report::report_html(std::filesystem::temp_directory_path(), t, a, manifest, "");
    bytes = html.size();
    benchmark::DoNotOptimize(html.data());
  }
  state.counters["bytes"] = static_cast<double>(bytes);
}
BENCHMARK(BM_ReportHtml)->Unit(benchmark::kMillisecond);

}  // namespace
