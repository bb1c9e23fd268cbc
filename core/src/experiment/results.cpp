// The result folder of an experiment (DESIGN §6, §7).
#include <fmt/core.h>
#include <fmt/os.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "dsc/error.hpp"
#include "dsc/experiment.hpp"

namespace fs = std::filesystem;

namespace dsc {

namespace {

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string sensors_label(const Config& config, const RunJob& job) {
  std::string s;
  for (std::size_t i : job.sensors) s += (s.empty() ? "" : "+") + config.sensors[i].model.name;
  return s;
}

void copy_file_to(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  fs::copy_file(from, to, fs::copy_options::overwrite_existing, ec);
  if (ec) throw DataError(Location{to.string()}, "cannot write: " + ec.message());
}

}  // namespace

void write_results(const fs::path& dir, const Config& config, const ResolvedPlugins& plugins,
                   const std::vector<RunResult>& results) {
  fs::create_directories(dir);
  copy_file_to(config.file, dir / "config.yaml");

  // samples.csv: one row per run × sample × indicator × parameter point.
  {
    auto out = fmt::output_file((dir / "samples.csv").string());
    out.print("run,entry,sensors,seed,sample,distance_m,scans,readings,cell_updates,"
              "observed_cells,truth_cells,error,indicator,point,score,suspect_cells\n");
    std::vector<double> values;
    for (const RunResult& r : results) {
      const std::string head =
          fmt::format("{},{},{},{}", csv_field(r.job.name), csv_field(config.runs[r.job.entry].name),
                      csv_field(sensors_label(config, r.job)), r.job.seed);
      for (const Sample& s : r.samples) {
        const std::string error = s.error ? fmt::format("{:.9g}", *s.error) : std::string();
        const std::string mid = fmt::format("{},{},{:.6f},{},{},{},{},{},{}", head, s.index,
                                            s.distance_m, s.scans, s.readings, s.cell_updates,
                                            s.observed_cells, s.truth_cells, error);
        for (std::size_t i = 0; i < s.indicators.size(); ++i) {
          const ResolvedPlugin& ind = plugins.indicators[i];
          for (std::size_t p = 0; p < s.indicators[i].score.size(); ++p) {
            ind.point(p, values);
            out.print("{},{},{},{:.9g},{}\n", mid, csv_field(ind.name),
                      csv_field(format_point(ind, values)), s.indicators[i].score[p],
                      s.indicators[i].suspect[p]);
          }
        }
      }
    }
  }

  // summary.csv and summary.md: per run, the final state at each indicator's
  // default point.
  {
    auto csv = fmt::output_file((dir / "summary.csv").string());
    auto md = fmt::output_file((dir / "summary.md").string());
    csv.print("run,sensors,seed,distance_m,scans,readings,cell_updates,clamped_updates,samples,"
              "final_error,indicator,default_point,suspect_cells\n");
    md.print("# {}\n\nSuspect cells per indicator at its default parameter point, final grid "
             "state of each run.\n\n",
             config.name);
    md.print("| run | m | scans | samples | Error (last sample) |");
    for (const ResolvedPlugin& ind : plugins.indicators) md.print(" {} |", ind.name);
    md.print("\n|---|---|---|---|---|");
    for (std::size_t i = 0; i < plugins.indicators.size(); ++i) md.print("---|");
    md.print("\n");
    std::vector<double> values;
    for (const RunResult& r : results) {
      const std::string error = (!r.samples.empty() && r.samples.back().error)
                                    ? fmt::format("{:.1f}", *r.samples.back().error)
                                    : std::string("—");
      md.print("| {} | {:.2f} | {} | {}/{} | {} |", r.job.name, r.distance_m, r.scans,
               r.samples.size(), config.sampling.count, error);
      for (std::size_t i = 0; i < plugins.indicators.size(); ++i) {
        const ResolvedPlugin& ind = plugins.indicators[i];
        ind.point(ind.default_point(), values);
        const std::uint32_t suspect = i < r.final_suspect.size() ? r.final_suspect[i] : 0;
        md.print(" {} |", suspect);
        csv.print("{},{},{},{:.6f},{},{},{},{},{},{},{},{},{}\n", csv_field(r.job.name),
                  csv_field(sensors_label(config, r.job)), r.job.seed, r.distance_m, r.scans,
                  r.readings, r.cell_updates, r.clamped_updates, r.samples.size(),
                  error == "—" ? std::string() : error, csv_field(ind.name),
                  csv_field(format_point(ind, values)), suspect);
      }
      md.print("\n");
    }
    md.print("\nDefault points:");
    for (const ResolvedPlugin& ind : plugins.indicators) {
      ind.point(ind.default_point(), values);
      md.print(" {} ({}){}", ind.name, format_point(ind, values),
               &ind == &plugins.indicators.back() ? "." : ";");
    }
    md.print("\n");
  }

  // manifest.json: what produced these results.
  {
    nlohmann::json m;
    m["name"] = config.name;
    m["config"] = config.file.string();
    m["seed"] = config.seed;
    m["dsconflict_version"] = DSC_VERSION;
    m["build"] = {{"compiler", __VERSION__},
#ifdef NDEBUG
                  {"type", "release"}
#else
                  {"type", "debug"}
#endif
    };
    m["evaluation"] = {{"score", config.evaluation.score},
                       {"error_threshold", config.evaluation.error_threshold
                                               ? nlohmann::json(*config.evaluation.error_threshold)
                                               : nlohmann::json("kmeans")},
                       {"binarize", config.evaluation.binarize},
                       {"binarize_level", config.evaluation.binarize_level},
                       {"baddeley_c", config.evaluation.baddeley_c},
                       {"baddeley_x", config.evaluation.baddeley_x}};
    m["sampling"] = {{"first_m", config.sampling.first_m},
                     {"every_m", config.sampling.every_m},
                     {"count", config.sampling.count}};
    m["grid"] = {{"size_m", config.grid.size_m}, {"resolution_m", config.grid.resolution_m}};
    const auto plugin_json = [](const ResolvedPlugin& p) {
      nlohmann::json fixed = nlohmann::json::object();
      for (const auto& [k, v] : p.fixed.items()) fixed[k] = v;
      nlohmann::json sweep = nlohmann::json::object();
      for (std::size_t i = 0; i < p.swept_names.size(); ++i) sweep[p.swept_names[i]] = p.sweep[i];
      return nlohmann::json{{"name", p.name},
                            {"plugin", p.plugin->info->name},
                            {"version", p.plugin->info->schema.version},
                            {"path", p.plugin->path.string()},
                            {"fixed", fixed},
                            {"sweep", sweep},
                            {"points", p.point_count()}};
    };
    for (const auto& p : plugins.sensors) m["sensors"].push_back(plugin_json(p));
    m["indicators"] = nlohmann::json::array();
    for (const auto& p : plugins.indicators) m["indicators"].push_back(plugin_json(p));
    for (const RunResult& r : results) {
      const RunConfig& e = config.runs[r.job.entry];
      m["runs"].push_back({{"name", r.job.name},
                           {"entry", e.name},
                           {"source", e.path.string()},
                           {"seed", r.job.seed},
                           {"sensors", sensors_label(config, r.job)},
                           {"distance_m", r.distance_m},
                           {"scans", r.scans},
                           {"readings", r.readings},
                           {"cell_updates", r.cell_updates},
                           {"clamped_updates", r.clamped_updates},
                           {"skipped_readings", r.skipped_readings},
                           {"samples", r.samples.size()},
                           {"has_truth", r.has_truth},
                           {"grid", {{"width", r.geometry.width()},
                                     {"height", r.geometry.height()},
                                     {"resolution", r.geometry.resolution()},
                                     {"origin", {r.geometry.origin().x, r.geometry.origin().y}}}}});
    }
    std::ofstream(dir / "manifest.json") << m.dump(2) << '\n';
  }
}

}  // namespace dsc
