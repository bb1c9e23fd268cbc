// `dsconflict merge OUT PART...`: the shard folders of `run --shard I/N`
// merged into the result folder a whole `run` of the config writes
// (docs/cluster.md). OUT is written under a temporary name and renamed into
// place when complete; the parts are not changed.
#include <fmt/core.h>

#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "dsc/analysis.hpp"
#include "dsc/error.hpp"
#include "dsc/learn.hpp"
#include "dsc/report/report.hpp"
#include "dsc/shard.hpp"
#include "result_folder.hpp"

namespace fs = std::filesystem;

namespace dsc::cli {

namespace {

struct MergeArgs {
  std::string out;
  std::vector<std::string> parts;
  bool quiet = false;
};

void merge_folders(const MergeArgs& args) {
  std::vector<fs::path> parts;
  const fs::path out = fs::absolute(args.out).lexically_normal();
  for (const std::string& p : args.parts) {
    parts.emplace_back(p);
    std::error_code ec;
    if (fs::equivalent(out, p, ec)) {
      throw ConfigError(
          fmt::format("merge: the output folder '{}' is one of the shards", args.out));
    }
  }
  PendingResultFolder folder(out);
  const WrittenResults written = merge_shards(folder.tmp(), parts);
  report::write_report(folder.tmp(), written.table, written.analysis);
  folder.commit();
  if (!args.quiet) {
    fmt::print(
        "{}{}\nResults: {} (merged from {} shard{}: report.html, summary.md, points.csv, "
        "samples.csv)\n",
        format_tables(written.table, written.analysis),
        format_held_out_section(written.table, written.analysis), folder.final_dir().string(),
        parts.size(), parts.size() == 1 ? "" : "s");
  }
}

}  // namespace

void add_merge_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "merge", "Merge the shard folders of `run --shard I/N` into one result folder");
  auto args = std::make_shared<MergeArgs>();
  cmd->add_option("out", args->out, "The result folder to write")->required();
  cmd->add_option("parts", args->parts, "The shard folders, every shard 0..N-1 once, any order")
      ->required()
      ->expected(1, -1);
  cmd->add_flag("-q,--quiet", args->quiet, "Print nothing");
  cmd->callback([args]() { merge_folders(*args); });
}

}  // namespace dsc::cli
