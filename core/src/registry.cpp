#include "dsc/registry.hpp"

#include <elf.h>

#include <algorithm>
#include <boost/dll/runtime_symbol_info.hpp>
#include <boost/dll/shared_library.hpp>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <system_error>

#include "dsc/error.hpp"

#ifndef DSC_BUILD_PLUGIN_DIR
#define DSC_BUILD_PLUGIN_DIR ""
#endif
#ifndef DSC_BUILD_TREE_DIR
#define DSC_BUILD_TREE_DIR ""
#endif
#ifndef DSC_INSTALL_PLUGIN_DIR
#define DSC_INSTALL_PLUGIN_DIR ""
#endif
#ifndef DSC_INSTALL_PLUGIN_SUBDIR
#define DSC_INSTALL_PLUGIN_SUBDIR "lib/dsconflict/plugins"
#endif

namespace fs = std::filesystem;

namespace dsc {

struct PluginRegistry::Impl {
  // Libraries are kept here for the life of the process (the registry is
  // never destroyed), so plugin code outlives every object it made.
  std::vector<boost::dll::shared_library> libraries;
  std::map<std::string, LoadedPlugin> by_path;  // canonical path -> plugin
};

PluginRegistry::PluginRegistry() : impl_(new Impl) {}

PluginRegistry& PluginRegistry::instance() {
  // Deliberately leaked: see the lifetime note in registry.hpp.
  static PluginRegistry* registry = new PluginRegistry;
  return *registry;
}

namespace {

std::string canonical_string(const fs::path& p) {
  std::error_code ec;
  fs::path c = fs::weakly_canonical(p, ec);
  return ec ? p.string() : c.string();
}

// Refuses a file that dlopen would map past its end (a truncated or
// corrupt library: touching such a mapping is SIGBUS, not an error): the ELF
// header, every program header and each loadable segment's file bytes must
// lie inside the file.
void check_elf_file(const fs::path& path) {
  const Location where{path.string()};
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw PluginError(where, "not a regular file");
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) throw PluginError(where, "cannot read plugin file: " + ec.message());
  std::ifstream in(path, std::ios::binary);
  Elf64_Ehdr eh{};
  if (!in.read(reinterpret_cast<char*>(&eh), sizeof eh) ||
      std::memcmp(eh.e_ident, ELFMAG, SELFMAG) != 0) {
    throw PluginError(where, "not a shared library (no ELF header)");
  }
  if (eh.e_ident[EI_CLASS] != ELFCLASS64 || eh.e_phentsize != sizeof(Elf64_Phdr)) {
    throw PluginError(where, "not a 64-bit ELF shared library");
  }
  const auto truncated = [&](const std::string& what) {
    throw PluginError(where, "truncated or corrupt library (" + what + " past the end of the " +
                                 std::to_string(size) + "-byte file)");
  };
  if (eh.e_phoff > size || eh.e_phnum * sizeof(Elf64_Phdr) > size - eh.e_phoff) {
    truncated("program headers");
  }
  if (eh.e_shnum != 0 &&
      (eh.e_shoff > size || eh.e_shnum * std::uintmax_t{eh.e_shentsize} > size - eh.e_shoff)) {
    truncated("section headers");
  }
  in.seekg(static_cast<std::streamoff>(eh.e_phoff));
  for (int i = 0; i < eh.e_phnum; ++i) {
    Elf64_Phdr ph{};
    if (!in.read(reinterpret_cast<char*>(&ph), sizeof ph)) truncated("program header");
    if (ph.p_type != PT_LOAD && ph.p_type != PT_DYNAMIC) continue;
    if (ph.p_offset > size || ph.p_filesz > size - ph.p_offset) truncated("a loadable segment");
  }
}

bool is_plugin_file_name(const fs::path& p) {
  const std::string name = p.filename().string();
  return name.rfind("dsc_", 0) == 0 && p.extension() == ".so";
}

}  // namespace

const LoadedPlugin& PluginRegistry::load_file(const fs::path& path) {
  const std::string key = canonical_string(path);
  if (auto it = impl_->by_path.find(key); it != impl_->by_path.end()) return it->second;

  if (!fs::exists(path)) throw PluginError(Location{path.string()}, "plugin file does not exist");
  check_elf_file(path);
  boost::dll::shared_library lib;
  std::error_code ec;
  lib.load(fs::path(key), ec, boost::dll::load_mode::rtld_now | boost::dll::load_mode::rtld_local);
  if (ec) {
    throw PluginError(Location{path.string()}, "cannot load plugin library: " + ec.message());
  }
  if (!lib.has(DSC_SYMBOL_ABI) || !lib.has(DSC_SYMBOL_INFO)) {
    throw PluginError(Location{path.string()},
                      "not a dsconflict plugin: it does not export the symbols " DSC_SYMBOL_ABI
                      " and " DSC_SYMBOL_INFO
                      " (use DSC_EXPORT_INDICATOR or "
                      "DSC_EXPORT_SENSOR_MODEL)");
  }
  const int abi = lib.get_alias<int()>(DSC_SYMBOL_ABI)();
  if (abi != DSC_PLUGIN_ABI_VERSION) {
    throw PluginError(Location{path.string()},
                      "plugin ABI version " + std::to_string(abi) + " does not match this " +
                          "dsconflict's ABI version " + std::to_string(DSC_PLUGIN_ABI_VERSION) +
                          "; rebuild the plugin against this dsconflict");
  }
  LoadedPlugin p;
  p.path = fs::path(key);
  p.info = lib.get_alias<const PluginInfo*()>(DSC_SYMBOL_INFO)();
  if (p.info == nullptr) throw PluginError(Location{path.string()}, "plugin info is null");
  if (p.info->kind == PluginKind::kIndicator) {
    if (!lib.has(DSC_SYMBOL_CREATE_INDICATOR)) {
      throw PluginError(Location{path.string()},
                        "indicator plugin lacks the symbol " DSC_SYMBOL_CREATE_INDICATOR);
    }
    p.create_indicator =
        &lib.get_alias<std::unique_ptr<Indicator>(const ParamValues&)>(DSC_SYMBOL_CREATE_INDICATOR);
  } else {
    if (!lib.has(DSC_SYMBOL_CREATE_SENSOR)) {
      throw PluginError(Location{path.string()},
                        "sensor-model plugin lacks the symbol " DSC_SYMBOL_CREATE_SENSOR);
    }
    p.create_sensor =
        &lib.get_alias<std::unique_ptr<SensorModel>(const ParamValues&)>(DSC_SYMBOL_CREATE_SENSOR);
  }
  impl_->libraries.push_back(std::move(lib));
  return impl_->by_path.emplace(key, std::move(p)).first->second;
}

void PluginRegistry::scan(const std::vector<fs::path>& folders) {
  for (const fs::path& folder : folders) {
    const std::string key = canonical_string(folder);
    bool seen = false;
    for (const auto& s : searched_) seen = seen || s.string() == key;
    if (seen) continue;
    searched_.emplace_back(key);
    std::error_code ec;
    if (!fs::is_directory(folder, ec)) {
      problems_.push_back({folder, fs::exists(folder, ec) ? "not a folder, skipped"
                                                          : "folder does not exist, skipped"});
      continue;
    }
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(folder, ec)) {
      if (entry.is_regular_file(ec) && is_plugin_file_name(entry.path())) {
        files.push_back(entry.path());
      }
    }
    std::sort(files.begin(), files.end());  // deterministic order
    for (const fs::path& f : files) {
      if (impl_->by_path.count(canonical_string(f)) != 0) continue;
      try {
        // Every file is loaded; try_find() prefers the earliest searched folder,
        // so a later file with an already-known name is reported as shadowed.
        const LoadedPlugin& p = load_file(f);
        for (const auto& [path, other] : impl_->by_path) {
          if (&other != &p && other.info->kind == p.info->kind &&
              other.info->name == p.info->name && other.path != p.path) {
            problems_.push_back(
                {f, "shadowed by " + other.path.string() + " (same name '" + p.info->name + "')"});
          }
        }
      } catch (const PluginError& e) {
        problems_.push_back({f, e.what()});
      }
    }
  }
}

const LoadedPlugin* PluginRegistry::try_find(PluginKind kind, std::string_view name) const {
  // First loaded wins: search order is the order folders were scanned.
  const LoadedPlugin* best = nullptr;
  std::size_t best_rank = ~std::size_t{0};
  for (const auto& [path, p] : impl_->by_path) {
    if (p.info->kind != kind || p.info->name != name) continue;
    std::size_t rank = searched_.size();
    for (std::size_t i = 0; i < searched_.size(); ++i) {
      if (p.path.parent_path() == searched_[i]) rank = i;
    }
    if (best == nullptr || rank < best_rank) {
      best = &p;
      best_rank = rank;
    }
  }
  return best;
}

const LoadedPlugin& PluginRegistry::find(PluginKind kind, std::string_view name) const {
  if (const LoadedPlugin* p = try_find(kind, name)) return *p;
  std::ostringstream msg;
  msg << "no " << to_string(kind) << " plugin named '" << name << "'.";
  std::vector<std::string> found;
  for (const LoadedPlugin* p : plugins()) {
    if (p->info->kind == kind) found.push_back(p->info->name + " (" + p->path.string() + ")");
  }
  msg << " Found " << found.size() << " " << to_string(kind) << " plugin(s)";
  if (!found.empty()) {
    msg << ":";
    for (std::size_t i = 0; i < found.size(); ++i) msg << (i ? ", " : " ") << found[i];
  }
  msg << ". Searched:";
  if (searched_.empty()) msg << " (no folders)";
  for (std::size_t i = 0; i < searched_.size(); ++i)
    msg << (i ? ", " : " ") << searched_[i].string();
  msg << ".";
  if (!problems_.empty()) {
    msg << " Problems:";
    for (const auto& pr : problems_) msg << " " << pr.reason << ";";
  }
  msg << " Add a folder with plugin_paths in the config or DSC_PLUGIN_PATH.";
  throw PluginError(msg.str());
}

std::vector<const LoadedPlugin*> PluginRegistry::plugins() const {
  std::vector<const LoadedPlugin*> out;
  for (const auto& [path, p] : impl_->by_path) out.push_back(&p);
  std::sort(out.begin(), out.end(), [](const LoadedPlugin* a, const LoadedPlugin* b) {
    if (a->info->kind != b->info->kind) return a->info->kind < b->info->kind;
    if (a->info->name != b->info->name) return a->info->name < b->info->name;
    return a->path < b->path;
  });
  return out;
}

std::unique_ptr<Indicator> PluginRegistry::create_indicator(std::string_view name,
                                                            const ParamValues& fixed) const {
  return find(PluginKind::kIndicator, name).create_indicator(fixed);
}

std::unique_ptr<SensorModel> PluginRegistry::create_sensor_model(std::string_view name,
                                                                 const ParamValues& fixed) const {
  return find(PluginKind::kSensorModel, name).create_sensor(fixed);
}

std::vector<fs::path> plugin_search_path(const std::vector<fs::path>& extra) {
  std::vector<fs::path> out(extra.begin(), extra.end());
  if (const char* env = std::getenv("DSC_PLUGIN_PATH"); env != nullptr) {
    std::string s(env);
    std::size_t start = 0;
    while (start <= s.size()) {
      const std::size_t end = s.find(':', start);
      const std::string part = s.substr(start, end == std::string::npos ? end : end - start);
      if (!part.empty()) out.emplace_back(part);
      if (end == std::string::npos) break;
      start = end + 1;
    }
  }
  // Then exactly one tree: the install tree the program belongs to
  // (<exe>/../lib/dsconflict/plugins) if it exists, else — for a program
  // run from the build tree — the build tree's plugins, else the install
  // tree this library belongs to (<libdir>/dsconflict/plugins beside
  // libdsconflict: a program of the user's own, elsewhere, that links the
  // installed library). Never two: an installed program would otherwise
  // find every plugin twice.
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  const fs::path own =
      ec ? fs::path() : exe.parent_path().parent_path() / DSC_INSTALL_PLUGIN_SUBDIR;
  const std::string build_tree = DSC_BUILD_TREE_DIR;
  std::error_code ec2;
  const bool own_exists = !own.empty() && fs::is_directory(own, ec2);
  const bool in_build_tree = !ec && !build_tree.empty() &&
                             exe.string().rfind(build_tree + "/", 0) == 0 &&
                             std::string(DSC_BUILD_PLUGIN_DIR).size() > 0;
  std::error_code ec3;
  const fs::path library = boost::dll::this_line_location(ec3);
  const fs::path beside_library =
      ec3 ? fs::path() : library.parent_path() / "dsconflict" / "plugins";
  std::error_code ec4;
  if (in_build_tree && !own_exists) {
    out.emplace_back(DSC_BUILD_PLUGIN_DIR);
  } else if (!own_exists && !beside_library.empty() && fs::is_directory(beside_library, ec4)) {
    out.push_back(beside_library);
  } else if (!own.empty()) {
    out.push_back(own);  // when missing, reported as such by scan()
  } else if (std::string(DSC_INSTALL_PLUGIN_DIR).size() > 0) {
    out.emplace_back(DSC_INSTALL_PLUGIN_DIR);
  }
  return out;
}

ParamValues default_fixed_params(const PluginSchema& schema) {
  ParamValues v;
  for (const ParamSpec& p : schema.params) {
    if (!p.swept) v.set(p.name, p.default_value);
  }
  return v;
}

}  // namespace dsc
