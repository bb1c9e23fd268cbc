// `dsconflict new-indicator NAME [--dir D] [--force]`: writes the skeleton of
// an out-of-tree indicator plugin — D/NAME.cpp (one final class and
// DSC_EXPORT_INDICATOR) and D/CMakeLists.txt (find_package(dsconflict) +
// dsc_add_plugin) — that builds as is against an installed dsconflict and is
// found by `dsconflict plugins` through DSC_PLUGIN_PATH.
// docs/writing-an-indicator.md walks through it.
#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <array>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <system_error>

#include "dsc/error.hpp"

namespace dsc::cli {

namespace fs = std::filesystem;

namespace {

// C++ keywords (and alternative tokens): a name must not be one, so that it
// is safe as an identifier wherever the scaffold or a user's code uses it.
constexpr std::array<const char*, 97> kKeywords = {
    "alignas",       "alignof",     "and",
    "and_eq",        "asm",         "auto",
    "bitand",        "bitor",       "bool",
    "break",         "case",        "catch",
    "char",          "char8_t",     "char16_t",
    "char32_t",      "class",       "compl",
    "concept",       "const",       "consteval",
    "constexpr",     "constinit",   "const_cast",
    "continue",      "co_await",    "co_return",
    "co_yield",      "decltype",    "default",
    "delete",        "do",          "double",
    "dynamic_cast",  "else",        "enum",
    "explicit",      "export",      "extern",
    "false",         "float",       "for",
    "friend",        "goto",        "if",
    "inline",        "int",         "long",
    "mutable",       "namespace",   "new",
    "noexcept",      "not",         "not_eq",
    "nullptr",       "operator",    "or",
    "or_eq",         "private",     "protected",
    "public",        "register",    "reinterpret_cast",
    "requires",      "return",      "short",
    "signed",        "sizeof",      "static",
    "static_assert", "static_cast", "struct",
    "switch",        "template",    "this",
    "thread_local",  "throw",       "true",
    "try",           "typedef",     "typeid",
    "typename",      "union",       "unsigned",
    "using",         "virtual",     "void",
    "volatile",      "wchar_t",     "while",
    "xor",           "xor_eq",      "final",
    "override",      "import",      "module",
    "main"};

std::string pascal_case(const std::string& name);

// Plugin names become file names (dsc_NAME.so) and C++ identifiers: the
// class is pascal_case(NAME), which must not collide with the scaffold's own
// names (CellSums) nor be a keyword.
bool valid_name(const std::string& name) {
  if (name.empty() || name.size() > 64) return false;
  for (const char* k : kKeywords) {
    if (name == k) return false;
  }
  if (pascal_case(name) == "CellSums" || name.find("__") != std::string::npos ||
      name.back() == '_') {
    return false;
  }
  if (std::islower(static_cast<unsigned char>(name[0])) == 0) return false;
  for (char c : name) {
    const auto u = static_cast<unsigned char>(c);
    if (std::islower(u) == 0 && std::isdigit(u) == 0 && c != '_') return false;
  }
  return true;
}

std::string pascal_case(const std::string& name) {
  std::string out;
  bool up = true;
  for (char c : name) {
    if (c == '_') {
      up = true;
      continue;
    }
    out += up ? static_cast<char>(std::toupper(static_cast<unsigned char>(c))) : c;
    up = false;
  }
  return out;
}

// Replaces every @KEY@ of `text`.
std::string fill_in(std::string text, const std::string& key, const std::string& value) {
  const std::string marker = "@" + key + "@";
  for (std::size_t at = text.find(marker); at != std::string::npos;
       at = text.find(marker, at + value.size())) {
    text.replace(at, marker.size(), value);
  }
  return text;
}

constexpr const char* kSourceTemplate =
    R"(// @NAME@ — a dsconflict indicator plugin (skeleton written by
// `dsconflict new-indicator @NAME@`; see docs/writing-an-indicator.md).
//
// Per-cell function (replace it with yours): the mean Con of the cell's
// conflicting updates, Σ Con / #(updates with Con > min_con), 0 if none.
// Con = ln(1/(1−k)) of each update (paper Eq. 1). A cell is suspect when the
// value is > 0 and reaches `threshold` (dsc::reaches, the project's rule).
//
// Contract (dsc/indicator.hpp): observe() is the hot path — per-cell state in
// flat arrays sized at reset_state(), no allocation; evaluate_into() is const
// and must not change the state, so any number of sweep points can be
// evaluated. dsconflict checks each point's size and sizes `out` first.
// observed() says whether observe() may be given only the eventful updates
// (Con > 0 or Smets m_empty changed; much faster on real logs): then it must
// give the same results for any superset of them, and it reads what it needs
// of the quiet ones from the context (update_counts) or CellUpdate::ordinal.
#include <dsc/accumulators.hpp>
#include <dsc/plugin.hpp>

#include <cstdint>
#include <vector>

namespace my_plugins {

class @CLASS@ final : public dsc::Indicator {
 public:
  // `fixed` holds every non-swept parameter of schema(), defaults filled in
  // and range-checked by dsconflict before the plugin is created.
  explicit @CLASS@(const dsc::ParamValues& fixed) : min_con_(fixed.get("min_con")) {}

  static dsc::PluginSchema schema() {
    dsc::PluginSchema s;
    s.version = "0.1";
    s.description = "Mean Con of a cell's conflicting updates";
    s.params = {
        // Swept: one value per evaluate() call; default sweep 0.1, 0.2, ..., 1.0.
        dsc::swept_param({.name = "threshold",
                          .from = 0.1,
                          .to = 1.0,
                          .step = 0.1,
                          .min = 0.0,
                          .max = 1e9,
                          .unit = "",
                          .description = "suspect when the mean conflicting Con reaches this"}),
        // Fixed for a run: set in the config's params, or this default.
        dsc::real_param({.name = "min_con",
                         .value = 0.0,
                         .min = 0.0,
                         .max = 100.0,
                         .unit = "",
                         .description = "an update is conflicting when its Con is above this"}),
    };
    return s;
  }

  void observe(std::span<const dsc::CellUpdate> updates) override {
    CellSums* cells = cells_.data();
    for (const dsc::CellUpdate& u : updates) {
      if (u.con > min_con_) {
        cells[u.cell].sum += u.con;
        ++cells[u.cell].count;
        live_.add(u.cell);  // the value can be > 0 here only
      }
    }
  }

  // A quiet update has Con = 0, which never passes `u.con > min_con`
  // (min_con >= 0), so observe() ignores quiet updates and may be given only
  // the eventful ones. Return kAllUpdates (the default) if yours reads quiet
  // updates, e.g. counts every update (read context.update_counts instead).
  [[nodiscard]] dsc::Observed observed() const override {
    return dsc::Observed::kEventfulUpdates;
  }

 protected:
  void reset_state(const dsc::IndicatorContext& context) override {
    cells_.assign(context.geometry.cell_count(), CellSums{});
    live_.reset();
  }

  // Evaluates the cells of live_ only; every other cell's value is 0.
  void evaluate_into(dsc::ParamPoint point, dsc::IndicatorMap& out) const override {
    dsc::threshold_map(
        cells_.size(), live_.range(), point[0],
        [this](std::size_t i) {
          const CellSums& c = cells_[i];
          return c.count == 0 ? 0.0 : c.sum / static_cast<double>(c.count);
        },
        out);
  }

 private:
  struct CellSums {
    double sum = 0.0;
    std::uint32_t count = 0;
  };
  double min_con_;
  std::vector<CellSums> cells_;
  dsc::acc::LiveRange live_;  // the cells that had a conflicting update
};

}  // namespace my_plugins

DSC_EXPORT_INDICATOR(my_plugins::@CLASS@, "@NAME@")
)";

constexpr const char* kCMakeTemplate =
    R"(# The dsconflict indicator plugin @NAME@ (written by `dsconflict new-indicator`).
#
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<dsconflict install prefix>
#   cmake --build build
#   DSC_PLUGIN_PATH=$PWD/build dsconflict plugins
#
# `cmake --install build --prefix <dsconflict install prefix>` puts dsc_@NAME@.so
# into <prefix>/lib/dsconflict/plugins, where dsconflict looks by default.
cmake_minimum_required(VERSION 3.25)
project(dsc_@NAME@ LANGUAGES CXX)

find_package(dsconflict REQUIRED)
dsc_add_plugin(NAME @NAME@ SOURCES @NAME@.cpp)
)";

void write_file(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  if (!out) throw Error(Location{path.string()}, "cannot write file");
}

// The install prefix this dsconflict runs from (<prefix>/bin/dsconflict), as
// a hint for CMAKE_PREFIX_PATH; empty if unknown.
std::string own_prefix() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec || exe.parent_path().filename() != "bin") return {};
  return exe.parent_path().parent_path().string();
}

void run_new_indicator(const std::string& name, const std::string& dir_option, bool force) {
  if (!valid_name(name)) {
    throw Error("invalid plugin name '" + name +
                "': use lower-case letters, digits and single '_' (not at the end), starting "
                "with a letter, not a C++ keyword nor 'cell_sums' (it becomes dsc_<name>.so, "
                "the class name and the name configs use)");
  }
  const fs::path dir = dir_option.empty() ? fs::path(name) : fs::path(dir_option);
  const fs::path source = dir / (name + ".cpp");
  const fs::path cmake = dir / "CMakeLists.txt";
  if (!force) {
    for (const fs::path& p : {source, cmake}) {
      if (fs::exists(p)) {
        throw Error(Location{p.string()}, "already exists; not overwriting it (use --force)");
      }
    }
  }
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw Error(Location{dir.string()}, "cannot create folder: " + ec.message());

  const std::string cls = pascal_case(name);
  write_file(source, fill_in(fill_in(kSourceTemplate, "NAME", name), "CLASS", cls));
  write_file(cmake, fill_in(kCMakeTemplate, "NAME", name));

  const std::string prefix = own_prefix();
  fmt::print("wrote {} and {}\n", source.string(), cmake.string());
  fmt::print("next:\n");
  fmt::print("  cmake -S {0} -B {0}/build -DCMAKE_PREFIX_PATH={1}\n", dir.string(),
             prefix.empty() ? "<dsconflict install prefix>" : prefix);
  fmt::print("  cmake --build {}/build\n", dir.string());
  fmt::print("  DSC_PLUGIN_PATH={}/build dsconflict plugins\n", dir.string());
}

}  // namespace

void add_new_indicator_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "new-indicator", "Write the skeleton of an out-of-tree indicator plugin (one .cpp + CMake)");
  auto name = std::make_shared<std::string>();
  auto dir = std::make_shared<std::string>();
  auto force = std::make_shared<bool>(false);
  cmd->add_option("NAME", *name, "Plugin name: lower-case letters, digits, '_'")->required();
  cmd->add_option("--dir", *dir, "Folder to write into (default: ./NAME)");
  cmd->add_flag("--force", *force, "Overwrite existing files");
  cmd->callback([name, dir, force]() { run_new_indicator(*name, *dir, *force); });
}

}  // namespace dsc::cli
