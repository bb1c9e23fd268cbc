// `dsconflict check-plugin PATH.so [PATH.so...]`: holds each indicator plugin
// library to the indicator contract (dsc/plugin_contract.hpp — the checker the
// built-in eleven pass in test_conformance) and prints each check's outcome.
// Exit 0 when every plugin passes every check, 1 when a check fails, 2 when a
// file cannot be loaded as a dsconflict plugin (the registry's reason) or is
// not an indicator.
#include <fmt/core.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "dsc/error.hpp"
#include "dsc/plugin_contract.hpp"
#include "dsc/registry.hpp"

namespace dsc::cli {

void add_check_plugin_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("check-plugin",
                                 "Check indicator plugin libraries against the indicator contract");
  auto files = std::make_shared<std::vector<std::string>>();
  cmd->add_option("plugin", *files, "Plugin library (.so) to check (one or more)")->required();
  cmd->callback([files]() {
    PluginRegistry& reg = PluginRegistry::instance();
    std::vector<const LoadedPlugin*> plugins;
    for (const std::string& f : *files) {
      const LoadedPlugin& p = reg.load_file(f);  // throws (exit 2) when it is no plugin
      if (p.info->kind != PluginKind::kIndicator) {
        throw PluginError(fmt::format("{}: '{}' is a {} plugin; check-plugin checks indicators", f,
                                      p.info->name, to_string(p.info->kind)));
      }
      plugins.push_back(&p);
    }
    bool all = true;
    for (std::size_t i = 0; i < plugins.size(); ++i) {
      const ContractReport report = check_indicator_contract(*plugins[i]);
      fmt::print("{} ({})\n{}", report.plugin, (*files)[i], report.text());
      fmt::print("{}: {}\n", report.plugin,
                 report.passed() ? "keeps the contract" : "BREAKS the contract");
      all = all && report.passed();
    }
    if (!all) exit_status() = 1;
  });
}

}  // namespace dsc::cli
