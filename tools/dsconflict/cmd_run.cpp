// `dsconflict run CONFIG`: the main job (docs/design.md §6, §8). Results are written to
// a hidden temporary folder beside the output folder and renamed into place
// only when everything succeeded, so no half-written result folder is left.
#include <fmt/core.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <charconv>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <vector>

#include "commands.hpp"
#include "dsc/config.hpp"
#include "dsc/error.hpp"
#include "dsc/experiment.hpp"
#include "dsc/file_hash.hpp"
#include "dsc/learn.hpp"
#include "dsc/reference_map.hpp"
#include "dsc/report/report.hpp"
#include "dsc/resolved_plugins.hpp"
#include "dsc/shard.hpp"
#include "result_folder.hpp"
#include "sources.hpp"

namespace fs = std::filesystem;

namespace dsc::cli {

namespace {

// Set by SIGINT, SIGTERM, SIGHUP or SIGQUIT; runs poll it and stop, so the
// temporary result folder is removed before the program exits.
std::atomic<bool> g_cancel{false};
extern "C" void on_signal(int /*sig*/) { g_cancel.store(true); }

// "" if config.output.dir already holds the complete results of this config
// (or of this shard of it), else why not (--resume). Complete: a manifest of
// this dsconflict version naming the config's SHA-256 and the same plan (and
// shard), with the files written last. Folders are renamed into place only
// when complete, so a folder that exists is never half-written.
std::string complete_result_folder(const Config& config, const std::vector<RunJob>& plan,
                                   const std::optional<ShardInfo>& shard) {
  const fs::path dir = config.output.dir;
  std::error_code ec;
  if (!fs::is_regular_file(dir / "manifest.json", ec)) return "no results there yet";
  nlohmann::json m;
  try {
    std::ifstream in(dir / "manifest.json");
    m = nlohmann::json::parse(in);
  } catch (const std::exception&) {
    return "its manifest.json is not valid JSON";
  }
  if (!m.is_object() || m.value("dsconflict_version", "") != DSC_VERSION) {
    return "written by another dsconflict version";
  }
  if (m.value("config_sha256", "") != sha256_file(config.file)) return "results of another config";
  if (!fs::is_regular_file(dir / "samples.csv", ec)) return "no samples.csv";
  if (shard) {
    if (!m.contains("shard")) return "the results of a whole run, not of a shard";
    const nlohmann::json& s = m["shard"];
    if (s.value("index", std::size_t{0}) != shard->spec.index ||
        s.value("count", std::size_t{0}) != shard->spec.count) {
      return fmt::format("the results of shard {}/{}", s.value("index", std::size_t{0}),
                         s.value("count", std::size_t{0}));
    }
    nlohmann::json plan_json = nlohmann::json::array();
    for (std::size_t j = 0; j < shard->plan_names.size(); ++j) {
      plan_json.push_back({{"name", shard->plan_names[j]},
                           {"source", shard->plan_sources[j]},
                           {"sensors", shard->plan_sensors[j]},
                           {"work", shard->plan_work[j]}});
    }
    if (s.value("plan", nlohmann::json()) != plan_json) return "planned from other data";
    return "";
  }
  if (m.contains("shard")) return "the results of a shard, not of a whole run";
  if (!fs::is_regular_file(dir / "report.html", ec)) return "no report.html";
  const nlohmann::json runs = m.value("runs", nlohmann::json::array());
  bool same = runs.is_array() && runs.size() == plan.size();
  for (std::size_t j = 0; same && j < plan.size(); ++j) {
    same = runs[j].value("name", "") == plan[j].name &&
           runs[j].value("source", "") == config.runs[plan[j].entry].path.string();
  }
  return same ? "" : "planned from other data";
}

// --resume: true if config.output.dir already holds these complete results
// (saying so on stderr unless --quiet), so nothing is run; else false, with
// a note of why it runs.
bool resume_finds_complete(const RunArgs& args, const Config& config,
                           const std::vector<RunJob>& plan, const std::optional<ShardInfo>& shard) {
  const std::string why = complete_result_folder(config, plan, shard);
  if (why.empty()) {
    if (!args.quiet) {
      fmt::print(stderr,
                 "dsconflict: {} is already complete for this {}; not run again (--resume)\n",
                 config.output.dir.string(),
                 shard ? fmt::format("shard {}", to_string(shard->spec)) : std::string("config"));
    }
    return true;
  }
  if (!args.quiet) {
    fmt::print(stderr, "dsconflict: running ({}: {})\n", config.output.dir.string(), why);
  }
  return false;
}

// The jobs this process runs: the whole plan, or with --shard I/N its slice
// (docs/cluster.md), which `shard` then describes.
std::vector<RunJob> select_jobs(const RunArgs& args, const Config& config, const RunInputs& inputs,
                                const std::vector<RunJob>& plan, std::optional<ShardInfo>& shard) {
  if (args.shard.empty()) return plan;
  shard = make_shard_info(config, plan, expected_work(config, inputs, plan),
                          parse_shard(args.shard, "--shard"));
  std::vector<RunJob> jobs;
  for (const std::size_t j : shard->runs) jobs.push_back(plan[j]);
  return jobs;
}

// The line on stderr that says what will run: runs, indicators, parameter
// points, samples per run.
void print_run_plan(const Config& config, const ResolvedPlugins& plugins, std::size_t runs) {
  std::size_t points = 0;
  for (const auto& i : plugins.indicators) points += i.point_count();
  fmt::print(stderr,
             "dsconflict: {} run{}, {} indicator{} ({} parameter points), {} sample{} each\n", runs,
             runs == 1 ? "" : "s", plugins.indicators.size(),
             plugins.indicators.size() == 1 ? "" : "s", points, config.sampling.count,
             config.sampling.count == 1 ? "" : "s");
}

// The progress line on a terminal (stdout): runs done, samples taken,
// elapsed time and an ETA from the samples taken, redrawn in place at most
// every 200 ms and when the last run ends. update() is thread-safe.
class ProgressLine {
 public:
  ProgressLine(const std::vector<RunJob>& jobs, int samples_per_run)
      : jobs_(jobs),
        samples_per_run_(samples_per_run),
        total_samples_(jobs.size() * static_cast<std::size_t>(samples_per_run)),
        samples_of_(jobs.size(), 0),
        started_(std::chrono::steady_clock::now()),
        last_line_(started_ - std::chrono::seconds(1)) {}

  void update(const RunProgress& p) {
    std::lock_guard lock(mutex_);
    const auto index = static_cast<std::size_t>(p.job - jobs_.data());
    if (index < samples_of_.size()) samples_of_[index] = p.samples;
    if (p.finished) {
      ++done_;
      if (index < samples_of_.size()) samples_of_[index] = samples_per_run_;
    }
    const auto now = std::chrono::steady_clock::now();
    if (now - last_line_ < std::chrono::milliseconds(200) && done_ < jobs_.size()) return;
    last_line_ = now;
    std::size_t taken = 0;
    for (const int n : samples_of_) taken += static_cast<std::size_t>(n);
    const double elapsed = std::chrono::duration<double>(now - started_).count();
    const double frac = total_samples_ == 0
                            ? 0.0
                            : static_cast<double>(taken) / static_cast<double>(total_samples_);
    const std::string eta =
        frac > 0.02 ? fmt::format("ETA {:.0f} s", elapsed * (1.0 - frac) / frac) : "ETA —";
    fmt::print("\r\x1b[K[{}/{} runs] {}/{} samples  {:.1f} s  {}", done_, jobs_.size(), taken,
               total_samples_, elapsed, eta);
    std::fflush(stdout);
  }

 private:
  const std::vector<RunJob>& jobs_;
  int samples_per_run_;
  std::size_t total_samples_;
  std::mutex mutex_;
  std::size_t done_ = 0;
  std::vector<int> samples_of_;
  std::chrono::steady_clock::time_point started_;
  std::chrono::steady_clock::time_point last_line_;
};

// SIGINT, SIGTERM, SIGHUP and SIGQUIT set g_cancel from now on.
void install_cancel_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  for (const int sig : {SIGINT, SIGTERM, SIGHUP, SIGQUIT}) ::sigaction(sig, &sa, nullptr);
}

// A shard's folder: its partial results and the reference maps (every shard
// builds the same ones, its runs' truth; the merge takes them from the
// shards), committed; then a note on stdout (`runs` of `plan_size`) unless
// --quiet.
void write_shard_folder(PendingResultFolder& folder, const RunArgs& args, const Config& config,
                        const ResolvedPlugins& plugins, const RunInputs& inputs,
                        const std::vector<RunResult>& results, const ShardInfo& shard,
                        const std::vector<ReferenceMap>& references, std::size_t runs,
                        std::size_t plan_size) {
  write_shard_results(folder.tmp(), config, plugins, inputs, results, shard);
  write_reference_maps(folder.tmp() / "reference", references);
  folder.commit();
  if (!args.quiet) {
    fmt::print(
        "Shard {}: {} of {} runs in {} (merge the shards with `dsconflict merge OUT "
        "SHARD...`)\n",
        to_string(shard.spec), runs, plan_size, folder.final_dir().string());
  }
}

// The whole run's folder: results, reference maps, best-point maps (with
// output.images) and report.html, committed; then the paper's tables on
// stdout unless --quiet.
void write_whole_folder(PendingResultFolder& folder, const RunArgs& args, const Config& config,
                        const ResolvedPlugins& plugins, const RunInputs& inputs,
                        const std::vector<RunResult>& results,
                        const std::vector<ReferenceMap>& references) {
  const fs::path& tmp = folder.tmp();
  const WrittenResults written = write_results(tmp, config, plugins, results);
  write_reference_maps(tmp / "reference", references);
  if (config.output.images) {
    write_best_maps(tmp / "runs", config, inputs, results, written.table, written.analysis);
  }
  report::write_report(tmp, written.table, written.analysis);
  folder.commit();
  if (!args.quiet) {
    fmt::print("{}{}\nResults: {} (report.html, summary.md, points.csv, samples.csv)\n",
               format_tables(written.table, written.analysis),
               format_held_out_section(written.table, written.analysis),
               folder.final_dir().string());
  }
}

}  // namespace

std::string jobs_error(const std::string& s) {
  long long v = -1;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || p != s.data() + s.size() || v < 0 || v > kMaxJobs) {
    return "expected a number of worker threads from 0 (all cores) to " + std::to_string(kMaxJobs) +
           ", got '" + (s.size() > 40 ? s.substr(0, 40) + "…" : s) + "'";
  }
  return "";
}

void run_experiment(const RunArgs& args) {
  LoadOptions opts;
  if (!args.data_dir.empty()) opts.data_dir = args.data_dir;
  Config config = load_config(args.config, opts);
  if (!args.out.empty()) config.output.dir = args.out;
  const ResolvedPlugins plugins = resolve_plugins(config, PluginRegistry::instance());
  print_plugin_warnings();
  RunInputs inputs = make_run_inputs(config);
  const auto references = use_reference_maps(config, plugins, inputs);
  const std::vector<RunJob> plan = plan_runs(config, inputs);
  std::optional<ShardInfo> shard;
  const std::vector<RunJob> jobs = select_jobs(args, config, inputs, plan, shard);
  if (args.resume && resume_finds_complete(args, config, plan, shard)) return;

  // The result folder: written under a temporary name, renamed at the end.
  PendingResultFolder folder(config.output.dir);
  if (!args.quiet) print_run_plan(config, plugins, jobs.size());
  RunOptions ro;
  ro.jobs = args.jobs;
  // Progress: on a terminal only, not when stdout is not one or with --quiet.
  ProgressLine progress(jobs, config.sampling.count);
  const bool terminal = !args.quiet && ::isatty(STDOUT_FILENO) == 1;
  if (terminal) ro.progress = [&progress](const RunProgress& p) { progress.update(p); };
  ro.image_dir = folder.tmp() / "runs";
  ro.images = config.output.images;
  ro.maps = config.output.maps;
  ro.cancel = &g_cancel;
  install_cancel_handlers();
  const std::vector<RunResult> results = run_all(config, plugins, inputs, jobs, ro);
  if (terminal) fmt::print("\r\x1b[K");
  if (shard) {
    write_shard_folder(folder, args, config, plugins, inputs, results, *shard, *references,
                       jobs.size(), plan.size());
  } else {
    write_whole_folder(folder, args, config, plugins, inputs, results, *references);
  }
}

void add_run_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("run", "Run an experiment config and write its result folder");
  auto args = std::make_shared<RunArgs>();
  cmd->add_option("config", args->config, "Experiment config (YAML)")->required();
  cmd->add_option("--data-dir", args->data_dir, "Folder that ${data_dir} stands for");
  cmd->add_option("--out", args->out, "Result folder (default: output.dir of the config)");
  cmd->add_option("-j,--jobs", args->jobs, "Worker threads, 1..65536 (default 0: all cores)")
      ->check(CLI::Validator([](std::string& s) -> std::string { return jobs_error(s); },
                             "0..65536", "JOBS"));
  cmd->add_option("--shard", args->shard,
                  "Run only shard I of N (0-based, I/N) and write its partial folder "
                  "(docs/cluster.md)");
  cmd->add_flag("--resume", args->resume,
                "Do nothing if the output folder already holds this config's (or shard's) "
                "complete results");
  cmd->add_flag("-q,--quiet", args->quiet, "No progress or summary output");
  cmd->callback([args]() { run_experiment(*args); });
}

}  // namespace dsc::cli
