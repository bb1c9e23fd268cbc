// `dsconflict run CONFIG`: the main job (DESIGN §6, §8). Results are written to
// a hidden temporary folder beside the output folder and renamed into place
// only when everything succeeded, so no half-written result folder is left.
#include <fmt/core.h>
#include <unistd.h>

#include <atomic>
#include <csignal>

#include <chrono>
#include <cstdio>
#include <mutex>
#include <vector>

#include "commands.hpp"
#include "dsc/config.hpp"
#include "dsc/error.hpp"
#include "dsc/experiment.hpp"
#include "dsc/learn.hpp"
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

// Set by SIGINT/SIGTERM; runs poll it and stop, so the temporary result
// folder is removed before the program exits.
std::atomic<bool> g_cancel{false};
extern "C" void on_signal(int /*sig*/) { g_cancel.store(true); }

}  // namespace

void run_experiment(const RunArgs& args) {
  LoadOptions opts;
  if (!args.data_dir.empty()) opts.data_dir = args.data_dir;
  Config config = load_config(args.config, opts);
  if (!args.out.empty()) config.output.dir = args.out;
  const ResolvedPlugins plugins = resolve_plugins(config, PluginRegistry::instance());
  const RunInputs inputs = make_run_inputs(config);
  const std::vector<RunJob> jobs = plan_runs(config, inputs);

  // The result folder. An existing one is replaced only if it holds earlier
  // results (a manifest.json): anything else at that path is the user's.
  fs::path final_dir = fs::absolute(config.output.dir).lexically_normal();
  if (final_dir.filename().empty()) final_dir = final_dir.parent_path();  // "dir/"
  const Location out_where{final_dir.string()};
  std::error_code ec;
  const bool exists = fs::exists(final_dir, ec);
  const bool is_dir = exists && fs::is_directory(final_dir, ec);
  if (exists && (!is_dir || (!fs::exists(final_dir / "manifest.json", ec) &&
                             !fs::is_empty(final_dir, ec)))) {
    throw DataError(out_where, "exists and is not a dsconflict result folder (no manifest.json); "
                               "refusing to replace it — choose another output folder");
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
  ::sigaction(SIGINT, &sa, nullptr);
  ::sigaction(SIGTERM, &sa, nullptr);
  const std::vector<RunResult> results = run_all(config, plugins, inputs, jobs, ro);
  if (terminal) fmt::print("\r\x1b[K");
  const WrittenResults written = write_results(tmp, config, plugins, results);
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
  cmd->add_option("-j,--jobs", args->jobs, "Worker threads (default: all cores)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("-q,--quiet", args->quiet, "No progress or summary output");
  cmd->callback([args]() { run_experiment(*args); });
}

}  // namespace dsc::cli
