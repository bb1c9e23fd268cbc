// The result folder of an experiment (docs/design.md §6, §7).
#include <fmt/core.h>
#include <fmt/os.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "dsc/error.hpp"
#include "dsc/experiment.hpp"
#include "dsc/file_hash.hpp"
#include "dsc/final_cells.hpp"
#include "dsc/resolved_plugins.hpp"
#include "dsc/shard.hpp"

namespace fs = std::filesystem;

namespace dsc {

namespace {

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

nlohmann::json threshold_json(const std::optional<double>& t) {
  return t ? nlohmann::json(*t) : nlohmann::json("kmeans");
}

// A plugin's declared parameters (so analyze and compare never need the plugin).
nlohmann::json schema_json(const PluginSchema& schema) {
  static constexpr const char* kTypes[] = {"real", "integer", "bool", "choice"};
  nlohmann::json params = nlohmann::json::array();
  for (const ParamSpec& p : schema.params) {
    nlohmann::json j = {{"name", p.name},
                        {"type", kTypes[static_cast<int>(p.type)]},
                        {"default", p.default_value},
                        {"min", p.min},
                        {"max", p.max},
                        {"unit", p.unit},
                        {"description", p.description}};
    if (p.type == ParamType::kChoice) j["choices"] = p.choices;
    if (p.swept) j["sweep"] = {{"min", p.sweep_min}, {"max", p.sweep_max}, {"step", p.sweep_step}};
    params.push_back(std::move(j));
  }
  return {{"version", schema.version},
          {"description", schema.description},
          {"bounded", schema.bounded},
          {"params", params}};
}

// The build of this program: {compiler, type: release | debug}.
nlohmann::json build_json() {
  return {{"compiler", __VERSION__},
#ifdef NDEBUG
          {"type", "release"}
#else
          {"type", "debug"}
#endif
  };
}

// The config's evaluation rule: scores, error_threshold (a value or
// "kmeans"), binarize, binarize_level, baddeley_c, baddeley_x.
nlohmann::json evaluation_json(const EvaluationConfig& ev) {
  nlohmann::json scores = nlohmann::json::array();
  for (ScoreAggregation how : ev.scores) scores.push_back(std::string(to_string(how)));
  return {{"scores", scores},
          {"error_threshold", threshold_json(ev.error_threshold)},
          {"binarize", ev.binarize == EvaluationConfig::Binarize::kOtsu ? "otsu" : "level"},
          {"binarize_level", ev.binarize_level},
          {"baddeley_c", ev.baddeley_c},
          {"baddeley_x", ev.baddeley_x == eval::BaddeleyX::kUnion ? "union" : "all"}};
}

// One resolved sensor or indicator: name, plugin, version, path, bounded,
// schema, fixed values, swept names, sweep, points, default_point.
nlohmann::json plugin_json(const ResolvedPlugin& p) {
  nlohmann::json fixed = nlohmann::json::object();
  for (const auto& [k, v] : p.fixed.items()) fixed[k] = v;
  nlohmann::json sweep = nlohmann::json::object();
  for (std::size_t i = 0; i < p.swept_names.size(); ++i) sweep[p.swept_names[i]] = p.sweep[i];
  return nlohmann::json{{"name", p.name},
                        {"plugin", p.plugin->info->name},
                        {"version", p.plugin->info->schema.version},
                        {"path", p.plugin->path.string()},
                        {"bounded", p.plugin->info->schema.bounded},
                        {"schema", schema_json(p.plugin->info->schema)},
                        {"fixed", fixed},
                        {"swept", p.swept_names},
                        {"sweep", sweep},
                        {"points", p.point_count()},
                        {"default_point", p.default_point()}};
}

// One run's record: its job, counts, samples, final suspect cells per
// indicator, wall time (seconds) and grid geometry.
nlohmann::json run_json(const Config& config, const RunResult& r) {
  const RunConfig& e = config.runs[r.job.entry];
  return {{"name", r.job.name},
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
          {"final_suspect", r.final_suspect},
          {"seconds", r.seconds},
          {"grid",
           {{"width", r.geometry.width()},
            {"height", r.geometry.height()},
            {"resolution", r.geometry.resolution()},
            {"origin", {r.geometry.origin().x, r.geometry.origin().y}}}}};
}

// A shard's key "shard": its index and count, the whole plan (name, source,
// sensors, work per run) and the plan indices of its runs (docs/cluster.md).
nlohmann::json shard_json(const ShardInfo& shard) {
  nlohmann::json plan = nlohmann::json::array();
  for (std::size_t j = 0; j < shard.plan_names.size(); ++j) {
    plan.push_back({{"name", shard.plan_names[j]},
                    {"source", shard.plan_sources[j]},
                    {"sensors", shard.plan_sensors[j]},
                    {"work", shard.plan_work[j]}});
  }
  return {{"index", shard.spec.index},
          {"count", shard.spec.count},
          {"plan", plan},
          {"runs", shard.runs}};
}

// The attribution rule of `config` with its sensors' names, in config order.
nlohmann::json attribution_json(const Config& config) {
  const AttributionRule& rule = config.attribution.rule;
  std::vector<std::string> names;
  for (const SensorConfig& sc : config.sensors) names.push_back(sc.model.name);
  return {{"sensors", names},
          {"threshold", rule.threshold},
          {"ratio", rule.ratio},
          {"min_region_cells", rule.min_region_cells},
          {"connectivity", rule.connectivity}};
}

// The manifest of `results`; with `shard`, a shard's (key "shard": the spec,
// the whole plan and the plan indices of `results`, docs/cluster.md).
void write_manifest(const fs::path& dir, const Config& config, const ResolvedPlugins& plugins,
                    const std::vector<RunResult>& results, const ShardInfo* shard = nullptr) {
  nlohmann::json m;
  m["name"] = config.name;
  m["config"] = config.file.string();
  m["config_sha256"] = sha256_file(config.file);
  m["seed"] = config.seed;
  m["dsconflict_version"] = DSC_VERSION;
  m["build"] = build_json();
  m["evaluation"] = evaluation_json(config.evaluation);
  m["sampling"] = {{"first_m", config.sampling.first_m},
                   {"every_m", config.sampling.every_m},
                   {"count", config.sampling.count}};
  m["grid"] = {{"size_m", config.grid.size_m}, {"resolution_m", config.grid.resolution_m}};
  for (const auto& p : plugins.sensors) m["sensors"].push_back(plugin_json(p));
  m["indicators"] = nlohmann::json::array();
  for (const auto& p : plugins.indicators) m["indicators"].push_back(plugin_json(p));
  for (const RunResult& r : results) m["runs"].push_back(run_json(config, r));
  if (shard != nullptr) {
    if (results.empty()) m["runs"] = nlohmann::json::array();
    m["shard"] = shard_json(*shard);
  }
  if (config.attribution.enabled) m["attribution"] = attribution_json(config);
  m["analysis"] = {{"error_threshold", threshold_json(config.evaluation.error_threshold)}};
  std::ofstream out(dir / "manifest.json");
  out << m.dump(2) << '\n';
  if (!out) throw DataError(Location{(dir / "manifest.json").string()}, "cannot write");
}

// A sample's attribution as table columns: the run's sensors put in the
// config's sensor order; NaN for the others (and for runs without one).
void fill_attribution(const Config& config, const RunJob& job, const Sample& s,
                      TableAttribution& out) {
  const std::size_t n = config.sensors.size();
  out.self.assign(n, std::nan(""));
  out.score.assign(n, std::nan(""));
  out.blamed.assign(n, std::nan(""));
  if (!s.attribution) return;
  const SampleAttribution& a = *s.attribution;
  for (std::size_t k = 0; k < job.sensors.size(); ++k) {
    const std::size_t c = job.sensors[k];
    out.self[c] = a.self[k];
    out.score[c] = a.score[k];
    out.blamed[c] = static_cast<double>(a.blamed[k]);
  }
  out.cross = a.cross;
  out.undecided = static_cast<double>(a.undecided);
  for (const std::size_t k : a.advice) {
    if (!out.advice.empty()) out.advice += '+';
    out.advice += config.sensors[job.sensors[k]].model.name;
  }
  out.advice_error = a.advice_error ? *a.advice_error : std::nan("");
}

}  // namespace

SampleTable make_sample_table(const Config& config, const ResolvedPlugins& plugins,
                              const std::vector<RunResult>& results) {
  SampleTable t;
  t.name = config.name;
  t.scores = config.evaluation.scores;
  if (config.attribution.enabled) {
    for (const SensorConfig& sc : config.sensors) t.attribution_sensors.push_back(sc.model.name);
  }
  for (const ResolvedPlugin& p : plugins.indicators) {
    TableIndicator ind;
    ind.name = p.name;
    ind.plugin = p.plugin->info->name;
    ind.version = p.plugin->info->schema.version;
    ind.bounded = p.plugin->info->schema.bounded;
    ind.swept = p.swept_names;
    ind.sweep = p.sweep;
    ind.default_point = p.default_point();
    t.indicators.push_back(std::move(ind));
  }
  for (const RunResult& r : results) {
    TableRun run;
    run.name = r.job.name;
    run.entry = config.runs[r.job.entry].name;
    run.sensors = sensors_label(config, r.job);
    run.seed = r.job.seed;
    run.has_truth = r.has_truth;
    run.distance_m = r.distance_m;
    run.scans = r.scans;
    run.readings = r.readings;
    run.cell_updates = r.cell_updates;
    run.clamped_updates = r.clamped_updates;
    run.skipped_readings = r.skipped_readings;
    run.width = r.geometry.width();
    run.height = r.geometry.height();
    run.final_suspect = r.final_suspect;
    for (const Sample& s : r.samples) {
      TableSample ts;
      ts.run = t.runs.size();
      ts.index = s.index;
      ts.distance_m = s.distance_m;
      ts.scans = s.scans;
      ts.readings = s.readings;
      ts.cell_updates = s.cell_updates;
      ts.observed_cells = s.observed_cells;
      ts.truth_cells = s.truth_cells;
      ts.error = s.error;
      if (config.attribution.enabled) fill_attribution(config, r.job, s, ts.attribution);
      t.samples.push_back(ts);
    }
    t.runs.push_back(std::move(run));
  }
  t.allocate();
  // The table holds what samples.csv holds: distances as printed (%.6f), so
  // a table read back from the folder is identical to this one.
  for (TableSample& ts : t.samples) ts.distance_m = std::stod(fmt::format("{:.6f}", ts.distance_m));
  std::size_t row = 0;
  const std::size_t k_scores = t.scores.size();
  for (const RunResult& r : results) {
    for (const Sample& s : r.samples) {
      for (std::size_t i = 0; i < s.indicators.size(); ++i) {
        const IndicatorSample& is = s.indicators[i];
        for (std::size_t p = 0; p < is.suspect.size(); ++p) {
          const std::size_t g = t.offset(i) + p;
          for (std::size_t k = 0; k < k_scores; ++k)
            t.score(row, g, k) = is.score[p * k_scores + k];
          t.suspect(row, g) = is.suspect[p];
          if (!is.delta2.empty()) t.delta2(row, g) = is.delta2[p];
        }
      }
      ++row;
    }
  }
  return t;
}

WrittenResults write_results(const fs::path& dir, const Config& config,
                             const ResolvedPlugins& plugins,
                             const std::vector<RunResult>& results) {
  fs::create_directories(dir);
  copy_file_to(config.file, dir / "config.yaml");
  write_manifest(dir, config, plugins, results);
  WrittenResults w{make_sample_table(config, plugins, results), {}};
  AnalysisOptions options;
  options.error_threshold = config.evaluation.error_threshold;
  w.analysis = analyze(w.table, options);
  write_samples_csv(dir / "samples.csv", w.table, w.analysis.degraded);
  write_analysis(dir, w.table, w.analysis);
  if (config.attribution.enabled) write_attribution_files(dir, config, results);
  return w;
}

void write_shard_results(const fs::path& dir, const Config& config, const ResolvedPlugins& plugins,
                         const RunInputs& inputs, const std::vector<RunResult>& results,
                         const ShardInfo& shard) {
  if (shard.runs.size() != results.size()) {
    throw Error("write_shard_results: the shard info does not list the results' runs");
  }
  fs::create_directories(dir);
  copy_file_to(config.file, dir / "config.yaml");
  write_manifest(dir, config, plugins, results, &shard);
  // No analysis: the degraded flags need the whole table (the merge writes them).
  write_samples_csv(dir / "samples.csv", make_sample_table(config, plugins, results), {});
  for (const RunResult& r : results) {
    if (r.final_maps.empty()) continue;
    const fs::path run_dir = dir / "runs" / r.job.name;
    std::error_code ec;
    if (!fs::is_directory(run_dir, ec)) continue;
    FinalCells cells;
    cells.geometry = r.geometry;
    if (inputs.truth) {
      if (const auto truth = inputs.truth(config.runs[r.job.entry], r.job.seed, r.geometry)) {
        cells.has_truth = true;
        for (std::size_t c = 0; c < truth->labels.size(); ++c) {
          if (truth->labels[c] == CellLabel::occupied) {
            cells.truth_occupied.push_back(static_cast<std::uint32_t>(c));
          }
        }
      }
    }
    cells.suspect = r.final_maps;
    write_final_cells(run_dir / kFinalCellsFile, cells);
  }
}

}  // namespace dsc
