// The subcommands of the dsconflict CLI. Each lives in cmd_<name>.cpp and adds
// itself to the app; errors are thrown as dsc::Error and turned into one line
// on stderr and exit status 2 by main().
#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace dsc::cli {

void add_plugins_command(CLI::App& app);
void add_validate_command(CLI::App& app);
void add_run_command(CLI::App& app);
void add_new_indicator_command(CLI::App& app);  // cmd_new_indicator.cpp
void add_simulate_command(CLI::App& app);       // cmd_simulate.cpp
void add_analyze_command(CLI::App& app);        // cmd_analyze.cpp
void add_learn_command(CLI::App& app);          // cmd_learn.cpp

void add_compare_command(CLI::App& app);       // cmd_compare.cpp
void add_check_plugin_command(CLI::App& app);  // cmd_check_plugin.cpp
void add_merge_command(CLI::App& app);         // cmd_merge.cpp

// `run` as a function (compare runs configs with it).
struct RunArgs {
  std::string config;
  std::string data_dir;
  std::string out;  // empty: the config's output.dir
  int jobs = 0;
  bool quiet = false;
  std::string shard;    // "I/N": run only that shard (docs/cluster.md); empty: all
  bool resume = false;  // skip when the output folder is already complete
};
void run_experiment(const RunArgs& args);

// The largest --jobs (TBB refuses more threads than this).
inline constexpr int kMaxJobs = 65536;
// "" if `s` is a valid --jobs value, else why not.
std::string jobs_error(const std::string& s);

// Prints the registry's problems (libraries refused, shadowed, missing
// DSC_PLUGIN_PATH folders) as "warning: PATH: REASON" lines on stderr.
void print_plugin_warnings();

// Exit status for bad input (config, data, plugin): docs/design.md §8.
inline constexpr int kExitBadInput = 2;

// The status main() returns when a command finishes without an error: 0
// unless the command sets it (check-plugin: 1 when a check fails).
inline int& exit_status() {
  static int status = 0;
  return status;
}

}  // namespace dsc::cli
