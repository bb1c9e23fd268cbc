// report.html of a result folder and compare.html of several (docs/report.md):
// self-contained pages — inline SVG and CSS, no script, no font or anything
// else from the network; pictures are the folder's own PNG files, linked.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "dsc/analysis.hpp"
#include "dsc/sample_table.hpp"

namespace dsc::report {

// The page of one result folder. `dir` is the folder the page will be written
// to (pictures are linked relative to it, and listed only if they exist);
// `manifest` is its manifest.json, `config_text` its config.yaml.
[[nodiscard]] std::string report_html(const std::filesystem::path& dir, const SampleTable& table,
                                      const Analysis& analysis, const nlohmann::json& manifest,
                                      const std::string& config_text);

// Reads manifest.json and config.yaml of `dir` and writes the page of `dir`
// to `file` (default dir/report.html). Throws DataError naming a file that
// cannot be read or written.
void write_report(const std::filesystem::path& dir, const SampleTable& table,
                  const Analysis& analysis, const std::filesystem::path& file = {});

// One result folder as compare sees it.
struct Folder {
  std::string label;  // as given on the command line
  std::filesystem::path dir;
  SampleTable table;
  Analysis analysis;
};

// The comparison of two or more folders (docs/report.md): per indicator and
// test the values of each folder, the difference to the first, and the
// winner; indicators present in only some folders listed as such; the same
// per environment × sensor shared by all folders; a verdict per test. When
// the folders' samples differ, only what they share is compared, and the text
// says so. Markdown, and the HTML page with the same figures' style.
struct Comparison {
  std::string markdown;
  std::string html;
};
[[nodiscard]] Comparison compare(const std::vector<Folder>& folders);

}  // namespace dsc::report
