// `dsconflict plugins [--json] [--path DIR]...`: every plugin found on the
// search path, with kind, version, file, and parameter schema.
#include <fmt/core.h>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "dsc/registry.hpp"

namespace dsc::cli {

namespace {

const char* type_name(ParamType t) {
  switch (t) {
    case ParamType::kReal:
      return "real";
    case ParamType::kInteger:
      return "integer";
    case ParamType::kBool:
      return "bool";
    case ParamType::kChoice:
      return "choice";
  }
  return "?";
}

std::string value_text(const ParamSpec& p, double v) {
  if (p.type == ParamType::kBool) return v != 0.0 ? "true" : "false";
  if (p.type == ParamType::kChoice) {
    const auto i = static_cast<std::size_t>(v);
    return i < p.choices.size() ? p.choices[i] : "?";
  }
  return fmt::format("{:g}", v);
}

nlohmann::json to_json(const LoadedPlugin& lp) {
  const PluginInfo& info = *lp.info;
  nlohmann::json params = nlohmann::json::array();
  for (const ParamSpec& p : info.schema.params) {
    nlohmann::json j{{"name", p.name},
                     {"type", type_name(p.type)},
                     {"default", p.default_value},
                     {"min", p.min},
                     {"max", p.max},
                     {"unit", p.unit},
                     {"description", p.description},
                     {"swept", p.swept}};
    if (!p.choices.empty()) j["choices"] = p.choices;
    if (p.swept) {
      j["sweep"] = {{"min", p.sweep_min},
                    {"max", p.sweep_max},
                    {"step", p.sweep_step},
                    {"count", default_sweep(p).size()}};
    }
    params.push_back(j);
  }
  return {{"name", info.name},
          {"kind", to_string(info.kind)},
          {"version", info.schema.version},
          {"abi", info.abi_version},
          {"description", info.schema.description},
          {"bounded", info.schema.bounded},
          {"path", lp.path.string()},
          {"params", params}};
}

void print_text(const LoadedPlugin& lp) {
  const PluginInfo& info = *lp.info;
  std::size_t points = 1;
  for (const ParamSpec& p : info.schema.params) {
    if (p.swept) points *= default_sweep(p).size();
  }
  fmt::print("{} {} {}{}\n", to_string(info.kind), info.name, info.schema.version,
             info.schema.bounded ? " (bounded score)" : "");
  fmt::print("    {}\n", info.schema.description);
  fmt::print("    file: {}\n", lp.path.string());
  if (info.kind == PluginKind::kIndicator) {
    fmt::print("    default sweep: {} parameter point{}\n", points, points == 1 ? "" : "s");
  }
  for (const ParamSpec& p : info.schema.params) {
    std::string unit = p.unit.empty() ? "" : " " + p.unit;
    if (p.swept) {
      fmt::print(
          "    {:<20} {:<8} sweep {:g}..{:g} step {:g} ({} values), allowed [{:g}, {:g}]{}\n",
          p.name, type_name(p.type), p.sweep_min, p.sweep_max, p.sweep_step,
          default_sweep(p).size(), p.min, p.max, unit);
    } else if (p.type == ParamType::kChoice) {
      std::string choices;
      for (const auto& c : p.choices) choices += (choices.empty() ? "" : "|") + c;
      fmt::print("    {:<20} {:<8} default {} ({})\n", p.name, type_name(p.type),
                 value_text(p, p.default_value), choices);
    } else {
      fmt::print("    {:<20} {:<8} default {}, allowed [{:g}, {:g}]{}\n", p.name, type_name(p.type),
                 value_text(p, p.default_value), p.min, p.max, unit);
    }
    if (!p.description.empty()) fmt::print("    {:<20} {}\n", "", p.description);
  }
}

}  // namespace

void print_plugin_warnings() {
  for (const auto& pr : PluginRegistry::instance().problems()) {
    fmt::print(stderr, "warning: {}: {}\n", pr.path.string(), pr.reason);
  }
}

void add_plugins_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("plugins", "List the plugins found, with their parameters");
  auto json = std::make_shared<bool>(false);
  auto paths = std::make_shared<std::vector<std::string>>();
  cmd->add_flag("--json", *json, "Print JSON instead of text");
  cmd->add_option("--path", *paths, "Extra plugin folder to search first (repeatable)");
  cmd->callback([json, paths]() {
    PluginRegistry& reg = PluginRegistry::instance();
    std::vector<std::filesystem::path> extra(paths->begin(), paths->end());
    reg.scan(plugin_search_path(extra));
    const auto plugins = reg.plugins();
    if (*json) {
      nlohmann::json out{{"plugins", nlohmann::json::array()},
                         {"searched", nlohmann::json::array()},
                         {"problems", nlohmann::json::array()}};
      for (const LoadedPlugin* p : plugins) out["plugins"].push_back(to_json(*p));
      for (const auto& s : reg.searched()) out["searched"].push_back(s.string());
      for (const auto& pr : reg.problems()) {
        out["problems"].push_back({{"path", pr.path.string()}, {"reason", pr.reason}});
      }
      fmt::print("{}\n", out.dump(2));
      return;
    }
    for (const LoadedPlugin* p : plugins) print_text(*p);
    fmt::print("{} plugin{} found in:", plugins.size(), plugins.size() == 1 ? "" : "s");
    for (const auto& s : reg.searched()) fmt::print(" {}", s.string());
    fmt::print("\n");
    print_plugin_warnings();
  });
}

}  // namespace dsc::cli
