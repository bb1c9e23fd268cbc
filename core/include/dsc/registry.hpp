// The plugin registry (docs/design.md §9): finds plugin libraries on the search path,
// checks their ABI, and creates plugin objects.
//
// Lifetime: the registry is a process-wide object that is never destroyed, so
// every library it loaded stays loaded until the process ends; objects made by
// plugins can therefore be destroyed at any time, including during static
// destruction at exit.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "dsc/plugin.hpp"

namespace dsc {

struct LoadedPlugin {
  std::filesystem::path path;
  const PluginInfo* info = nullptr;
  IndicatorFactory create_indicator = nullptr;  // set for indicators
  SensorModelFactory create_sensor = nullptr;   // set for sensor models
};

// A library in a searched folder that could not be used, and why.
struct PluginProblem {
  std::filesystem::path path;
  std::string reason;
};

class PluginRegistry {
 public:
  // The process-wide registry.
  static PluginRegistry& instance();

  // Loads one library. Throws PluginError naming the file if it cannot be
  // opened, lacks the dsconflict symbols, or was built for another ABI.
  // Loading the same file twice returns the same entry.
  const LoadedPlugin& load_file(const std::filesystem::path& path);

  // Loads every dsc_*.so in the folders (missing folders are skipped). Files
  // that fail are recorded in problems(); a name already loaded from an
  // earlier folder shadows later ones (recorded as a problem too).
  void scan(const std::vector<std::filesystem::path>& folders);

  // The plugin of this kind and name. Throws PluginError listing the plugins
  // found, the folders searched and the problems met if there is none.
  [[nodiscard]] const LoadedPlugin& find(PluginKind kind, std::string_view name) const;
  [[nodiscard]] const LoadedPlugin* try_find(PluginKind kind, std::string_view name) const;

  [[nodiscard]] std::vector<const LoadedPlugin*> plugins() const;
  [[nodiscard]] const std::vector<PluginProblem>& problems() const noexcept { return problems_; }
  [[nodiscard]] const std::vector<std::filesystem::path>& searched() const noexcept {
    return searched_;
  }

  // Creates a plugin object from fully validated fixed values (see
  // resolve_plugin_use in dsc/resolved_plugins.hpp).
  [[nodiscard]] std::unique_ptr<Indicator> create_indicator(std::string_view name,
                                                            const ParamValues& fixed) const;
  [[nodiscard]] std::unique_ptr<SensorModel> create_sensor_model(std::string_view name,
                                                                 const ParamValues& fixed) const;

 private:
  PluginRegistry();
  struct Impl;
  Impl* impl_;  // never freed: libraries stay loaded for the life of the process
  std::vector<PluginProblem> problems_;
  std::vector<std::filesystem::path> searched_;
};

// The default search path, in order: `extra` (e.g. the config's plugin_paths),
// each folder of $DSC_PLUGIN_PATH (':'-separated), then exactly one tree:
// the install tree of the running program (<exe>/../lib/dsconflict/plugins)
// if it exists, else the build tree's plugin folder for a program inside the
// build tree. An installed program never searches the build tree.
[[nodiscard]] std::vector<std::filesystem::path> plugin_search_path(
    const std::vector<std::filesystem::path>& extra = {});

// The defaults of every non-swept parameter of a schema.
[[nodiscard]] ParamValues default_fixed_params(const PluginSchema& schema);

}  // namespace dsc
