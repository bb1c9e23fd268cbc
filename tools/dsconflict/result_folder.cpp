// Writing a result folder under a temporary name (result_folder.hpp).
#include "result_folder.hpp"

#include <fmt/core.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <fstream>
#include <nlohmann/json.hpp>

#include "dsc/error.hpp"

namespace fs = std::filesystem;

namespace dsc::cli {

namespace {

// What a run (and `analyze`, `learn`) writes into a result folder: nothing
// else may be in a folder that is replaced.
constexpr std::array<const char*, 13> kResultEntries = {
    "config.yaml", "manifest.json",   "samples.csv",   "points.csv", "summary.csv",
    "summary.md",  "report.html",     "runs",          "reference",  "learned.csv",
    "learned.md",  "attribution.csv", "attribution.md"};

}  // namespace

std::string not_a_result_folder(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return "exists and is not a folder";
  if (fs::is_empty(dir, ec)) return "";
  const fs::path manifest = dir / "manifest.json";
  if (!fs::is_regular_file(manifest, ec)) return "holds no manifest.json file";
  try {
    std::ifstream in(manifest);
    const nlohmann::json m = nlohmann::json::parse(in);
    if (!m.is_object() || !m.contains("dsconflict_version")) {
      return "its manifest.json is not a dsconflict manifest (no dsconflict_version)";
    }
  } catch (const std::exception&) {
    return "its manifest.json is not valid JSON";
  }
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (std::find(kResultEntries.begin(), kResultEntries.end(), name) == kResultEntries.end()) {
      return fmt::format("holds '{}', which a run does not write", name);
    }
  }
  if (ec) return fmt::format("cannot be listed: {}", ec.message());
  return "";
}

PendingResultFolder::PendingResultFolder(const fs::path& final_dir) {
  final_ = fs::absolute(final_dir).lexically_normal();
  if (final_.filename().empty()) final_ = final_.parent_path();  // "dir/"
  const Location where{final_.string()};
  std::error_code ec;
  if (final_ == final_.root_path()) {
    throw DataError(where, "the output folder cannot be the root folder");
  }
  if (fs::exists(fs::symlink_status(final_, ec))) {
    if (const std::string why = not_a_result_folder(final_); !why.empty()) {
      throw DataError(where, fmt::format("is not a dsconflict result folder ({}); refusing to "
                                         "replace it — choose another output folder",
                                         why));
    }
  }
  const fs::path parent = final_.parent_path();
  tmp_ = parent / fmt::format(".{}.partial-{}", final_.filename().string(), ::getpid());
  fs::create_directories(parent, ec);
  if (ec)
    throw DataError(Location{parent.string()},
                    fmt::format("cannot create folder: {}", ec.message()));
  fs::remove_all(tmp_, ec);
  fs::create_directories(tmp_, ec);
  if (ec)
    throw DataError(Location{tmp_.string()}, fmt::format("cannot create folder: {}", ec.message()));
}

PendingResultFolder::~PendingResultFolder() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(tmp_, ec);
}

void PendingResultFolder::commit() {
  const Location where{final_.string()};
  const fs::path old =
      final_.parent_path() / fmt::format(".{}.old-{}", final_.filename().string(), ::getpid());
  std::error_code ec;
  const bool had_old = fs::exists(final_, ec);
  if (had_old) {
    fs::rename(final_, old, ec);
    if (ec)
      throw DataError(where, fmt::format("cannot move the old results aside: {}", ec.message()));
  }
  fs::rename(tmp_, final_, ec);
  if (ec) {
    std::error_code back;
    if (had_old) fs::rename(old, final_, back);  // put the old results back
    throw DataError(where, fmt::format("cannot move the results into place: {}", ec.message()));
  }
  committed_ = true;
  if (had_old) fs::remove_all(old, ec);
}

}  // namespace dsc::cli
