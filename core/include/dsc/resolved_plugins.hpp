// Plugin uses of a config resolved against the loaded plugins: the checked
// fixed values, the sweeps and their points (docs/config.md). Separate from
// dsc/config.hpp, which is data only: a header that needs the config or the
// results does not pull in the registry and Boost.DLL.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "dsc/config.hpp"
#include "dsc/registry.hpp"

namespace dsc {

// A plugin use checked against its plugin's schema.
struct ResolvedPlugin {
  std::string name;
  const LoadedPlugin* plugin = nullptr;
  ParamValues fixed;                       // every non-swept parameter
  std::vector<std::string> swept_names;    // swept parameters, schema order
  std::vector<std::vector<double>> sweep;  // values of each swept parameter
  // Number of sweep points (product of the sweep sizes; 1 if none).
  [[nodiscard]] std::size_t point_count() const;
  // The i-th point (last parameter varies fastest) into `values`.
  void point(std::size_t i, std::vector<double>& values) const;
  // Index of the default point: every swept parameter at its schema default.
  [[nodiscard]] std::size_t default_point() const;
};

struct ResolvedPlugins {
  std::vector<ResolvedPlugin> sensors;     // parallel to Config::sensors
  std::vector<ResolvedPlugin> indicators;  // all found ones if all_indicators
};

// Scans the plugin search path (config plugin_paths first) and checks every
// plugin use. Throws PluginError (unknown plugin) or ConfigError (bad param).
[[nodiscard]] ResolvedPlugins resolve_plugins(const Config& config, PluginRegistry& registry);

// Checks params (as YAML) against a schema; used by resolve_plugins and by
// tools that build plugin uses themselves.
[[nodiscard]] ResolvedPlugin resolve_plugin_use(const PluginUse& use, const LoadedPlugin& plugin);

// The point of `use` (an entry of OutputConfig::maps_at) of `plugin`: the
// default point with the listed parameters replaced. Throws ConfigError at
// use.where naming a parameter that is not swept by the plugin.
[[nodiscard]] std::vector<double> map_at_point(const MapAt& use, const ResolvedPlugin& plugin);

// "threshold=0.25;size=50" for point `values` of `plugin`.
[[nodiscard]] std::string format_point(const ResolvedPlugin& plugin,
                                       const std::vector<double>& values);

}  // namespace dsc
