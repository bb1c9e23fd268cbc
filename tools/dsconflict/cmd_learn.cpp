// `dsconflict learn DIR`: honest thresholds on an existing result folder
// (docs/learning.md). For each fold (default: leave one environment out)
// every indicator's point — and for classification a score threshold — is
// chosen on the training samples and tested on the held-out ones. Writes
// learned.csv and learned.md into DIR (each through a temporary name and a
// rename) and prints learned.md unless --quiet. Nothing else in DIR changes.
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "dsc/error.hpp"
#include "dsc/learn.hpp"
#include "dsc/sample_table.hpp"

namespace fs = std::filesystem;

namespace dsc::cli {

namespace {

struct LearnArgs {
  std::string dir;
  std::string by = "environment";
  std::vector<std::string> tests;  // empty: all three
  std::string rule = "best";
  std::string score;
  int jobs = 0;
  bool quiet = false;
};

// --rule: "best" = the folder's recorded rule (manifest.json
// evaluation.error_threshold), "kmeans", or "fixed:VALUE" (Error >= VALUE).
std::optional<double> parse_rule(const std::string& text, const nlohmann::json& manifest,
                                 const fs::path& dir) {
  if (text == "best") {
    const nlohmann::json* ev = manifest.contains("evaluation") ? &manifest["evaluation"] : nullptr;
    if (ev == nullptr || !ev->contains("error_threshold")) {
      throw DataError(Location{(dir / "manifest.json").string()},
                      "evaluation.error_threshold: missing (needed by --rule best)");
    }
    const auto& rec = (*ev)["error_threshold"];
    if (rec.is_number()) return rec.get<double>();
    if (rec.is_string() && rec.get<std::string>() == "kmeans") return std::nullopt;
    throw DataError(Location{(dir / "manifest.json").string()},
                    "evaluation.error_threshold: expected a number or 'kmeans'");
  }
  if (text == "kmeans") return std::nullopt;
  const std::string prefix = "fixed:";
  if (text.rfind(prefix, 0) == 0) {
    const std::string num = text.substr(prefix.size());
    std::size_t used = 0;
    double v = 0.0;
    try {
      v = std::stod(num, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (!num.empty() && used == num.size() && std::isfinite(v) && v >= 0.0) return v;
  }
  throw ConfigError("--rule: expected 'best', 'kmeans' or 'fixed:VALUE' (VALUE >= 0), got '" +
                    text + "'");
}

void learn_folder(const LearnArgs& args) {
  const fs::path dir = args.dir;
  LearnOptions options;
  const auto by = try_parse_fold_by(args.by);
  if (!by) throw ConfigError("--by: expected environment, run or sensor, got '" + args.by + "'");
  options.by = *by;
  if (!args.tests.empty()) {
    options.tests.clear();
    for (const std::string& name : args.tests) {
      std::optional<EvalTest> test;
      for (const EvalTest t :
           {EvalTest::kEstimation, EvalTest::kIsolation, EvalTest::kClassification}) {
        if (name == to_string(t)) test = t;
      }
      if (!test) {
        throw ConfigError("--test: expected estimation, classification or isolation, got '" + name +
                          "'");
      }
      if (std::find(options.tests.begin(), options.tests.end(), *test) == options.tests.end()) {
        options.tests.push_back(*test);
      }
    }
  }
  const SampleTable table = read_sample_table(dir);  // checks the folder first
  nlohmann::json manifest;
  {
    std::ifstream in(dir / "manifest.json");
    manifest = nlohmann::json::parse(in, nullptr, false);
    if (manifest.is_discarded()) {
      throw DataError(Location{(dir / "manifest.json").string()}, "not valid JSON");
    }
  }
  options.error_threshold = parse_rule(args.rule, manifest, dir);
  if (!args.score.empty()) {
    const auto how = try_parse_score_aggregation(args.score);
    if (!how || std::find(table.scores.begin(), table.scores.end(), *how) == table.scores.end()) {
      std::string have;
      for (ScoreAggregation s : table.scores) {
        have += (have.empty() ? "" : ", ") + std::string(to_string(s));
      }
      throw ConfigError("--score: '" + args.score +
                        "' is not a conflict score of this folder (it has: " + have + ")");
    }
    options.score = how;
  }
  options.jobs = args.jobs;
  const Learning learning = learn(table, options);
  write_learning(dir, table, learning);
  if (!args.quiet) {
    fmt::print("{}\nResults: {} (learned.md, learned.csv)\n", format_learning(table, learning),
               dir.string());
  }
}

}  // namespace

void add_learn_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "learn",
      "Choose each indicator's point on some environments and test it on another (learned.*)");
  auto args = std::make_shared<LearnArgs>();
  cmd->add_option("dir", args->dir, "A result folder written by `dsconflict run`")->required();
  cmd->add_option(
      "--by", args->by,
      "Fold column: leave one environment, run or sensor set out (default: environment)");
  cmd->add_option("--test", args->tests,
                  "Test(s) to learn for: estimation, classification, isolation (default: all)");
  cmd->add_option("--rule", args->rule,
                  "Degraded rule: best (the folder's recorded rule), kmeans, or fixed:VALUE "
                  "(default: best)");
  cmd->add_option("--score", args->score,
                  "Learn only this conflict score (default: every score of the folder)");
  cmd->add_option("-j,--jobs", args->jobs, "Worker threads (default: all cores)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("-q,--quiet", args->quiet, "Print nothing");
  cmd->callback([args]() { learn_folder(*args); });
}

}  // namespace dsc::cli
