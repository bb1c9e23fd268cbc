// `dsconflict compare A B [C ...]`: the three tests of several result folders
// (or configs, which are run first into a temporary folder) side by side
// (docs/report.md). Markdown on stdout; compare.html (and compare.md) in
// --out DIR.
#include <fmt/core.h>
#include <unistd.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "dsc/error.hpp"
#include "dsc/report/report.hpp"

namespace fs = std::filesystem;

namespace dsc::cli {

namespace {

struct CompareArgs {
  std::vector<std::string> inputs;
  std::string out;
  std::string data_dir;
  int jobs = 0;
};

// Removes a folder unless released.
class Scratch {
 public:
  explicit Scratch(fs::path p) : path_(std::move(p)) {}
  Scratch(const Scratch&) = delete;
  Scratch& operator=(const Scratch&) = delete;
  ~Scratch() {
    std::error_code ec;
    if (!path_.empty()) fs::remove_all(path_, ec);
  }
  [[nodiscard]] const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// A folder labelled by its experiment's name (the config's `name`).
report::Folder load_folder(const fs::path& dir) {
  report::Folder f;
  f.dir = dir;
  f.table = read_sample_table(dir);
  f.label = f.table.name;
  nlohmann::json m;
  {
    std::ifstream in(dir / "manifest.json");
    m = nlohmann::json::parse(in);
  }
  AnalysisOptions o;
  const auto& rule = m["evaluation"]["error_threshold"];
  o.error_threshold = rule.is_number() ? std::optional<double>(rule.get<double>()) : std::nullopt;
  f.analysis = analyze(f.table, o);
  return f;
}

void compare_inputs(const CompareArgs& args) {
  if (args.inputs.size() < 2)
    throw ConfigError("compare: give at least two result folders or configs");
  const Scratch scratch(fs::temp_directory_path() /
                        ("dsconflict-compare-" + std::to_string(::getpid())));
  std::vector<report::Folder> folders;
  for (std::size_t i = 0; i < args.inputs.size(); ++i) {
    const fs::path p = args.inputs[i];
    std::error_code ec;
    if (fs::is_directory(p, ec)) {
      folders.push_back(load_folder(p));
    } else if (fs::is_regular_file(p, ec) &&
               (p.extension() == ".yaml" || p.extension() == ".yml")) {
      RunArgs run;
      run.config = p.string();
      run.data_dir = args.data_dir;
      run.out = (scratch.path() / std::to_string(i)).string();
      run.jobs = args.jobs;
      run.quiet = true;
      fmt::print(stderr, "compare: running {}\n", p.string());
      run_experiment(run);
      folders.push_back(load_folder(run.out));
    } else {
      throw DataError(Location{p.string()},
                      "neither a result folder nor a config (.yaml) file: compare needs folders "
                      "written by `dsconflict run`, or configs to run");
    }
  }
  // Labels must tell the folders apart.
  for (std::size_t i = 0; i < folders.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (folders[j].label == folders[i].label) folders[i].label += "#" + std::to_string(i + 1);
    }
  }
  const report::Comparison c = report::compare(folders);
  fmt::print("{}", c.markdown);
  if (!args.out.empty()) {
    std::error_code ec;
    fs::create_directories(args.out, ec);
    if (ec) throw DataError(Location{args.out}, "cannot create folder: " + ec.message());
    for (const auto& [name, text] :
         {std::pair<const char*, const std::string&>{"compare.md", c.markdown},
          {"compare.html", c.html}}) {
      const fs::path file = fs::path(args.out) / name;
      const fs::path tmp = fs::path(args.out) / (std::string(".") + name + ".tmp");
      {
        std::ofstream out(tmp, std::ios::binary);
        out << text;
        if (!out) throw DataError(Location{tmp.string()}, "cannot write");
      }
      fs::rename(tmp, file, ec);
      if (ec) throw DataError(Location{file.string()}, "cannot write: " + ec.message());
    }
    fmt::print("\nWritten: {}/compare.html\n", args.out);
  }
}

}  // namespace

void add_compare_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "compare", "Compare the three tests of result folders (or configs) side by side");
  auto args = std::make_shared<CompareArgs>();
  cmd->add_option("inputs", args->inputs, "Result folders or configs (at least two)")->required();
  cmd->add_option("--out", args->out, "Also write compare.html and compare.md into this folder");
  cmd->add_option("--data-dir", args->data_dir, "Folder that ${data_dir} stands for (configs)");
  cmd->add_option("-j,--jobs", args->jobs, "Worker threads for configs (default: all cores)")
      ->check(CLI::NonNegativeNumber);
  cmd->callback([args]() { compare_inputs(*args); });
}

}  // namespace dsc::cli
