// `dsconflict validate CONFIG`: checks a config completely (structure, plugin
// parameters against their schemas, input files exist) without running it.
#include <fmt/core.h>

#include "commands.hpp"
#include "dsc/config.hpp"
#include "dsc/error.hpp"
#include "dsc/experiment.hpp"
#include "dsc/reference_map.hpp"
#include "dsc/resolved_plugins.hpp"
#include "sources.hpp"

namespace dsc::cli {

namespace {

void check_exists(const std::filesystem::path& p, const Location& where, const char* what) {
  std::error_code ec;
  if (!std::filesystem::exists(p, ec)) {
    throw ConfigError(where, fmt::format("{} '{}' does not exist", what, p.string()));
  }
}

}  // namespace

void add_validate_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("validate", "Check a config without running it");
  auto file = std::make_shared<std::string>();
  auto data_dir = std::make_shared<std::string>();
  cmd->add_option("config", *file, "Experiment config (YAML)")->required();
  cmd->add_option("--data-dir", *data_dir, "Folder that ${data_dir} stands for");
  cmd->callback([file, data_dir]() {
    LoadOptions opts;
    if (!data_dir->empty()) opts.data_dir = *data_dir;
    const Config config = load_config(*file, opts);
    const ResolvedPlugins plugins = resolve_plugins(config, PluginRegistry::instance());
    print_plugin_warnings();
    for (const RunConfig& r : config.runs) {
      check_exists(r.path, r.where, r.kind == RunConfig::Kind::kLog ? "log" : "world");
      if (r.truth) check_exists(*r.truth, r.truth_where, "truth map");
      if (r.corrected) check_exists(*r.corrected, r.corrected_where, "corrected log");
      if (r.rig) check_exists(*r.rig, r.where, "rig");
    }
    // Open every source once, as a run would: this reads the logs and world
    // files (and simulator options) and checks each sensor has its device.
    RunInputs inputs = make_run_inputs(config);
    (void)use_reference_maps(config, plugins, inputs);
    const std::vector<RunJob> jobs = plan_runs(config, inputs);
    std::size_t points = 0;
    for (const auto& i : plugins.indicators) points += i.point_count();
    fmt::print("{}: ok — {} sensor{}, {} indicator{} ({} parameter points), {} run{}\n", *file,
               config.sensors.size(), config.sensors.size() == 1 ? "" : "s",
               plugins.indicators.size(), plugins.indicators.size() == 1 ? "" : "s", points,
               jobs.size(), jobs.size() == 1 ? "" : "s");
  });
}

}  // namespace dsc::cli
