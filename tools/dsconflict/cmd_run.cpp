// `dsconflict run CONFIG`: the main job (DESIGN §6, §8). Results are written to
// a hidden temporary folder beside the output folder and renamed into place
// only when everything succeeded, so no half-written result folder is left.
#include <fmt/core.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <atomic>
#include <charconv>
#include <fstream>
#include <csignal>

#include <chrono>
#include <cstdio>
#include <mutex>
#include <vector>

#include "commands.hpp"
#include "dsc/resolved_plugins.hpp"
#include "dsc/config.hpp"
#include "dsc/error.hpp"
#include "dsc/experiment.hpp"
#include "dsc/learn.hpp"
#include "dsc/reference_map.hpp"
#include "dsc/report/report.hpp"
#include "sources.hpp"

namespace fs = std::filesystem;

namespace dsc::cli {

namespace {

// Removes a temporary folder unless released.
class TempDir {
 public:
  explicit TempDir(fs::path p) : path_(std::move(p)) {}
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  ~TempDir() {
    if (!path_.empty()) {
      std::error_code ec;
      fs::remove_all(path_, ec);
    }
  }
  void release() { path_.clear(); }

 private:
  fs::path path_;
};

// Set by SIGINT, SIGTERM, SIGHUP or SIGQUIT; runs poll it and stop, so the
// temporary result folder is removed before the program exits.
std::atomic<bool> g_cancel{false};
extern "C" void on_signal(int /*sig*/) { g_cancel.store(true); }

// What a run (and `analyze`, `learn`) writes into a result folder: nothing
// else may be in a folder that is replaced.
constexpr std::array<const char*, 11> kResultEntries = {
    "config.yaml", "manifest.json", "samples.csv", "points.csv",  "summary.csv", "summary.md",
    "report.html", "runs",          "reference",   "learned.csv", "learned.md"};

// Why `dir` (an existing path) must not be replaced, or "" if it is an
// earlier dsconflict result folder: a folder holding a manifest.json that is
// a JSON object with "dsconflict_version", and nothing but kResultEntries.
std::string not_a_result_folder(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return "exists and is not a folder";
  if (fs::is_empty(dir, ec)) return "";
  const fs::path manifest = dir / "manifest.json";
  if (!fs::is_regular_file(manifest, ec)) return "holds no manifest.json file";
  try {
    std::ifstream in(manifest);
    const nlohmann::json m = nlohmann::json::parse(in);
    if (!m.is_object() || !m.contains("dsconflict_version")) {
      return "its manifest.json is not a dsconflict manifest (no dsconflict_version)";
    }
  } catch (const std::exception&) {
    return "its manifest.json is not valid JSON";
  }
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (std::find(kResultEntries.begin(), kResultEntries.end(), name) == kResultEntries.end()) {
      return "holds '" + name + "', which a run does not write";
    }
  }
  if (ec) return "cannot be listed: " + ec.message();
  return "";
}

}  // namespace

std::string jobs_error(const std::string& s) {
  long long v = -1;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || p != s.data() + s.size() || v < 0 || v > kMaxJobs) {
    return "expected a number of worker threads from 0 (all cores) to " +
           std::to_string(kMaxJobs) + ", got '" + (s.size() > 40 ? s.substr(0, 40) + "…" : s) +
           "'";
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
  const std::vector<RunJob> jobs = plan_runs(config, inputs);

  // The result folder. An existing one is replaced only if it holds earlier
  // results (a manifest.json): anything else at that path is the user's.
  fs::path final_dir = fs::absolute(config.output.dir).lexically_normal();
  if (final_dir.filename().empty()) final_dir = final_dir.parent_path();  // "dir/"
  const Location out_where{final_dir.string()};
  std::error_code ec;
  if (final_dir == final_dir.root_path()) {
    throw DataError(out_where, "the output folder cannot be the root folder");
  }
  if (fs::exists(fs::symlink_status(final_dir, ec))) {
    if (const std::string why = not_a_result_folder(final_dir); !why.empty()) {
      throw DataError(out_where, "is not a dsconflict result folder (" + why +
                                     "); refusing to replace it — choose another output folder");
    }
  }
  const fs::path parent = final_dir.parent_path();
  const std::string stem = final_dir.filename().string();
  const fs::path tmp = parent / ("." + stem + ".partial-" + std::to_string(::getpid()));
  fs::create_directories(parent, ec);
  if (ec) throw DataError(Location{parent.string()}, "cannot create folder: " + ec.message());
  fs::remove_all(tmp, ec);
  fs::create_directories(tmp, ec);
  if (ec) throw DataError(Location{tmp.string()}, "cannot create folder: " + ec.message());
  TempDir guard(tmp);

  std::size_t points = 0;
  for (const auto& i : plugins.indicators) points += i.point_count();
  if (!args.quiet) {
    fmt::print(stderr, "dsconflict: {} run{}, {} indicator{} ({} parameter points), {} sample{} each\n",
               jobs.size(), jobs.size() == 1 ? "" : "s", plugins.indicators.size(),
               plugins.indicators.size() == 1 ? "" : "s", points, config.sampling.count,
               config.sampling.count == 1 ? "" : "s");
  }
  RunOptions ro;
  ro.jobs = args.jobs;
  // Progress: on a terminal, one line updated in place (runs done, samples,
  // elapsed time, ETA from the samples taken); nothing when stdout is not a
  // terminal or with --quiet.
  std::mutex print;
  std::size_t done = 0;
  std::vector<int> samples_of(jobs.size(), 0);
  const auto started = std::chrono::steady_clock::now();
  auto last_line = started - std::chrono::seconds(1);
  const bool terminal = !args.quiet && ::isatty(STDOUT_FILENO) == 1;
  const std::size_t total_samples = jobs.size() * static_cast<std::size_t>(config.sampling.count);
  if (terminal) {
    ro.progress = [&](const RunProgress& p) {
      std::lock_guard lock(print);
      const auto index = static_cast<std::size_t>(p.job - jobs.data());
      if (index < samples_of.size()) samples_of[index] = p.samples;
      if (p.finished) {
        ++done;
        if (index < samples_of.size()) samples_of[index] = config.sampling.count;
      }
      const auto now = std::chrono::steady_clock::now();
      if (now - last_line < std::chrono::milliseconds(200) && done < jobs.size()) return;
      last_line = now;
      std::size_t taken = 0;
      for (const int n : samples_of) taken += static_cast<std::size_t>(n);
      const double elapsed = std::chrono::duration<double>(now - started).count();
      const double frac = total_samples == 0 ? 0.0 : static_cast<double>(taken) / total_samples;
      const std::string eta =
          frac > 0.02 ? fmt::format("ETA {:.0f} s", elapsed * (1.0 - frac) / frac) : "ETA —";
      fmt::print("\r\x1b[K[{}/{} runs] {}/{} samples  {:.1f} s  {}", done, jobs.size(), taken,
                 total_samples, elapsed, eta);
      std::fflush(stdout);
    };
  }
  ro.image_dir = tmp / "runs";
  ro.images = config.output.images;
  ro.maps = config.output.maps;
  ro.cancel = &g_cancel;
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  for (const int sig : {SIGINT, SIGTERM, SIGHUP, SIGQUIT}) ::sigaction(sig, &sa, nullptr);
  const std::vector<RunResult> results = run_all(config, plugins, inputs, jobs, ro);
  if (terminal) fmt::print("\r\x1b[K");
  const WrittenResults written = write_results(tmp, config, plugins, results);
  write_reference_maps(tmp / "reference", *references);
  if (config.output.images) {
    write_best_maps(tmp / "runs", config, inputs, results, written.table, written.analysis);
  }
  report::write_report(tmp, written.table, written.analysis);

  // Swap into place: the old results (if any) are removed only after the new
  // ones are complete.
  const fs::path old = parent / ("." + stem + ".old-" + std::to_string(::getpid()));
  const bool had_old = fs::exists(final_dir);
  if (had_old) {
    fs::rename(final_dir, old, ec);
    if (ec) throw DataError(out_where, "cannot move the old results aside: " + ec.message());
  }
  fs::rename(tmp, final_dir, ec);
  if (ec) {
    if (had_old) fs::rename(old, final_dir);  // put the old results back
    throw DataError(out_where, "cannot move the results into place: " + ec.message());
  }
  guard.release();
  if (had_old) fs::remove_all(old, ec);

  if (!args.quiet) {
    fmt::print("{}{}\nResults: {} (report.html, summary.md, points.csv, samples.csv)\n",
               format_tables(written.table, written.analysis),
               format_held_out_section(written.table, written.analysis), final_dir.string());
  }
}

void add_run_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("run", "Run an experiment config and write its result folder");
  auto args = std::make_shared<RunArgs>();
  cmd->add_option("config", args->config, "Experiment config (YAML)")->required();
  cmd->add_option("--data-dir", args->data_dir, "Folder that ${data_dir} stands for");
  cmd->add_option("--out", args->out, "Result folder (default: output.dir of the config)");
  cmd->add_option("-j,--jobs", args->jobs, "Worker threads, 1..65536 (default 0: all cores)")
      ->check(CLI::Validator(
          [](std::string& s) -> std::string {
            return jobs_error(s);
          },
          "0..65536", "JOBS"));
  cmd->add_flag("-q,--quiet", args->quiet, "No progress or summary output");
  cmd->callback([args]() { run_experiment(*args); });
}

}  // namespace dsc::cli
