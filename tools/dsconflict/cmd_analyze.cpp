// `dsconflict analyze DIR`: the paper's three tests again on an existing
// result folder (docs/evaluation.md), e.g. with another classification rule
// or conflict score, without replaying anything. Rewrites samples.csv (its
// `degraded` column), points.csv, summary.csv and summary.md, and records the
// rule in manifest.json's "analysis"; each file is written to a temporary
// name and renamed, so an error leaves the folder as it was.
#include <fmt/core.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "dsc/analysis.hpp"
#include "dsc/error.hpp"
#include "dsc/report/report.hpp"
#include "dsc/sample_table.hpp"

namespace fs = std::filesystem;

namespace dsc::cli {

namespace {

struct AnalyzeArgs {
  std::string dir;
  std::string error_threshold;  // "kmeans", a number, or empty (the run's rule)
  std::string score;            // an aggregation, or empty (all of the folder)
  bool quiet = false;
};

std::optional<double> parse_threshold(const std::string& text, const std::string& what) {
  if (text == "kmeans") return std::nullopt;
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || !std::isfinite(v) || v < 0.0) {
    throw ConfigError(what + ": expected 'kmeans' or a non-negative number, got '" + text + "'");
  }
  return v;
}

void analyze_folder(const AnalyzeArgs& args) {
  const fs::path dir = args.dir;
  const SampleTable table = read_sample_table(dir);
  nlohmann::json manifest;
  {
    std::ifstream in(dir / "manifest.json");
    manifest = nlohmann::json::parse(in);
  }
  AnalysisOptions options;
  const auto& recorded = manifest["evaluation"]["error_threshold"];
  options.error_threshold =
      recorded.is_number() ? std::optional<double>(recorded.get<double>()) : std::nullopt;
  if (!args.error_threshold.empty()) {
    options.error_threshold = parse_threshold(args.error_threshold, "--error-threshold");
  }
  if (!args.score.empty()) {
    const auto how = try_parse_score_aggregation(args.score);
    if (!how || std::find(table.scores.begin(), table.scores.end(), *how) == table.scores.end()) {
      std::string have;
      for (ScoreAggregation s : table.scores)
        have += (have.empty() ? "" : ", ") + std::string(to_string(s));
      throw ConfigError("--score: '" + args.score +
                        "' is not a conflict score of this folder (it has: " + have + ")");
    }
    options.score = how;
  }
  const Analysis analysis = analyze(table, options);

  // Write into a temporary folder beside, then rename file by file.
  const fs::path tmp = dir / (".analyze-" + std::to_string(::getpid()));
  std::error_code ec;
  fs::remove_all(tmp, ec);
  fs::create_directories(tmp, ec);
  if (ec) throw DataError(Location{tmp.string()}, "cannot create folder: " + ec.message());
  try {
    write_samples_csv(tmp / "samples.csv", table, analysis.degraded);
    write_analysis(tmp, table, analysis);
    nlohmann::json a = {{"error_threshold", options.error_threshold
                                                ? nlohmann::json(*options.error_threshold)
                                                : nlohmann::json("kmeans")}};
    if (options.score) a["score"] = std::string(to_string(*options.score));
    manifest["analysis"] = a;
    std::ofstream(tmp / "manifest.json") << manifest.dump(2) << '\n';
    // The report links the folder's pictures: written for `dir`.
    report::write_report(dir, table, analysis, tmp / "report.html");
    for (const char* f : {"samples.csv", "points.csv", "summary.csv", "summary.md", "manifest.json",
                          "report.html"}) {
      fs::rename(tmp / f, dir / f, ec);
      if (ec) throw DataError(Location{(dir / f).string()}, "cannot replace: " + ec.message());
    }
  } catch (...) {
    fs::remove_all(tmp, ec);
    throw;
  }
  fs::remove_all(tmp, ec);
  if (!args.quiet) fmt::print("{}\nResults: {}\n", format_tables(table, analysis), dir.string());
}

}  // namespace

void add_analyze_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "analyze", "Recompute the paper's three tests (points.csv, summary.*) of a result folder");
  auto args = std::make_shared<AnalyzeArgs>();
  cmd->add_option("dir", args->dir, "A result folder written by `dsconflict run`")->required();
  cmd->add_option("--error-threshold", args->error_threshold,
                  "Degraded when Error >= VALUE, or 'kmeans' (default: the run's rule)");
  cmd->add_option("--score", args->score,
                  "Analyse only this conflict score (default: every score of the folder)");
  cmd->add_flag("-q,--quiet", args->quiet, "Print nothing");
  cmd->callback([args]() { analyze_folder(*args); });
}

}  // namespace dsc::cli
