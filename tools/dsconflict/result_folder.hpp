// Writing a result folder safely (README: "a failed or interrupted run leaves
// no result folder"): everything goes into a hidden temporary folder beside
// the final path, which is renamed into place only when complete. An existing
// folder at the final path is replaced only if it holds earlier results.
// Used by `run` and `merge`.
#pragma once

#include <filesystem>
#include <string>

namespace dsc::cli {

// Why `dir` (an existing path) must not be replaced, or "" if it is an
// earlier dsconflict result folder: a folder holding a manifest.json that is
// a JSON object with "dsconflict_version", and nothing but what `run`,
// `analyze` and `learn` write.
[[nodiscard]] std::string not_a_result_folder(const std::filesystem::path& dir);

class PendingResultFolder {
 public:
  // Checks `final_dir` (not the root folder; if it exists, a result folder:
  // DataError otherwise) and creates the empty temporary folder
  // ".<name>.partial-<pid>" beside it.
  explicit PendingResultFolder(const std::filesystem::path& final_dir);
  PendingResultFolder(const PendingResultFolder&) = delete;
  PendingResultFolder& operator=(const PendingResultFolder&) = delete;
  // Removes the temporary folder unless committed.
  ~PendingResultFolder();

  [[nodiscard]] const std::filesystem::path& tmp() const { return tmp_; }
  [[nodiscard]] const std::filesystem::path& final_dir() const { return final_; }

  // Swaps the temporary folder into place; the old results (if any) are
  // removed only after the new ones are there. Throws DataError (the old
  // results are then put back).
  void commit();

 private:
  std::filesystem::path final_, tmp_;
  bool committed_ = false;
};

}  // namespace dsc::cli
