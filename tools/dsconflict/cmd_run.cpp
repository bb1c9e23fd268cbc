// `dsconflict run CONFIG`: the main job (DESIGN §6, §8).
#include "commands.hpp"
#include "dsc/config.hpp"

namespace dsc::cli {

void add_run_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("run", "Run an experiment config");
  auto file = std::make_shared<std::string>();
  cmd->add_option("config", *file, "Experiment config (YAML)")->required();
  cmd->callback([file]() {
    const Config config = load_config(*file);
    (void)resolve_plugins(config, PluginRegistry::instance());
  });
}

}  // namespace dsc::cli
