#include "dsc/config.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <set>
#include <sstream>

#include "dsc/resolved_plugins.hpp"

namespace fs = std::filesystem;

namespace dsc {

namespace {

constexpr long long kMaxSamples = 100000;

// A name (experiment, run, sensor, indicator) becomes one path component of
// the result folder: it must match kNamePattern (docs/config.md, Names).
bool is_valid_name(const std::string& n) {
  if (n.empty() || n.size() > static_cast<std::size_t>(kMaxNameLength)) return false;
  const auto ok_first = [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
  };
  if (!ok_first(n.front())) return false;
  for (char c : n) {
    if (!ok_first(c) && c != '_' && c != '-' && c != '.') return false;
  }
  return true;
}

std::string check_name(const std::string& n, const yaml::Value* given, const yaml::MapReader& m,
                       const std::string& what) {
  if (is_valid_name(n)) return n;
  const std::string msg = "invalid " + what + " name '" + n + "': a name is one path component " +
                          "matching " + kNamePattern + " (at most " +
                          std::to_string(kMaxNameLength) + " characters)";
  if (given != nullptr) given->fail(msg);
  m.fail(msg + "; set 'name'");
}

// Expands ${data_dir} and ${config_dir}, then makes the path absolute relative
// to the config's folder.
fs::path resolve_path(const yaml::Value& v, const fs::path& config_dir,
                      const std::optional<fs::path>& data_dir) {
  std::string s = v.as_string();
  if (s.empty()) v.fail("expected a path, got an empty string");
  const auto replace = [&](const std::string& var, const std::optional<fs::path>& value) {
    for (std::size_t pos = s.find(var); pos != std::string::npos; pos = s.find(var)) {
      if (!value) {
        v.fail(var +
               " is used but not set: give data_dir in the config, --data-dir, or "
               "the DSC_DATA_DIR environment variable");
      }
      s.replace(pos, var.size(), value->string());
    }
  };
  replace("${config_dir}", config_dir);
  replace("${data_dir}", data_dir);
  if (s.find("${") != std::string::npos) {
    v.fail("unknown variable in '" + s + "' (known: ${data_dir}, ${config_dir})");
  }
  fs::path p(s);
  if (p.is_relative()) p = config_dir / p;
  return p.lexically_normal();
}

// Names must be unique: the second use is reported at its own place.
struct NameUse {
  std::string name;
  Location where;
  std::string path;  // key path, e.g. "runs[3].name" or "runs[3]"
};

// `name` receives the name with where it was given (the entry if defaulted).
PluginUse parse_plugin_use(yaml::MapReader& m, const std::string& default_name_key,
                           const std::string& kind, NameUse& name) {
  PluginUse use;
  use.where = m.where();
  use.plugin = m.required("plugin").as_string();
  const std::optional<yaml::Value> given = m.optional(default_name_key);
  use.name =
      check_name(given ? given->as_string() : use.plugin, given ? &*given : nullptr, m, kind);
  name =
      NameUse{use.name, given ? given->where() : use.where, given ? given->path : m.value().path};
  if (auto params = m.optional("params")) {
    if (!params->is_null()) {
      yaml::MapReader pm(*params);
      for (const std::string& key : pm.keys()) {
        use.params.emplace_back(key, pm.required(key));
      }
    }
  }
  return use;
}

void check_unique(const std::vector<NameUse>& names, const std::string& what) {
  std::map<std::string, const NameUse*> seen;
  for (const NameUse& n : names) {
    const auto [it, fresh] = seen.emplace(n.name, &n);
    if (!fresh) {
      throw ConfigError(n.where, n.path + ": two " + what + " are named '" + n.name +
                                     "' (the first is " + it->second->path + " at line " +
                                     std::to_string(it->second->where.line) + ")");
    }
  }
}

// Fails at `v` unless the run `r` is a log entry of a CARMEN (or auto) log:
// the real-data study keys apply to those only.
void check_log_only(const yaml::Value& v, const std::string& key, const RunConfig& r) {
  if (r.kind != RunConfig::Kind::kLog) v.fail(key + " applies to log entries only");
  if (r.format != "auto" && r.format != "carmen") {
    v.fail(fmt::format("{} needs a CARMEN log (format: {})", key, r.format));
  }
}

// Fails at `v` unless the run `r` has corrected poses (`corrected` or
// `log_poses: corrected`); `what` names the key that needs them.
void check_has_corrected(const yaml::Value& v, const std::string& what, const RunConfig& r) {
  if (!r.has_corrected_poses()) {
    v.fail(what +
           " needs corrected poses: give 'corrected: LOG' (a SLAM-corrected log of "
           "the same run) or 'log_poses: corrected'");
  }
}

// The keys `corrected` (a SLAM-corrected log, resolved like `log`) and
// `log_poses` (raw | corrected) of a run entry, into r.corrected and
// r.log_poses_corrected.
void read_corrected_keys(yaml::MapReader& rm, RunConfig& r, const fs::path& dir, const Config& c) {
  if (auto v = rm.optional("corrected")) {
    check_log_only(*v, "corrected", r);
    r.corrected = resolve_path(*v, dir, c.data_dir);
    r.corrected_where = v->where();
  }
  if (auto v = rm.optional("log_poses")) {
    check_log_only(*v, "log_poses", r);
    r.log_poses_corrected = v->as_choice({"raw", "corrected"}) == "corrected";
    if (r.log_poses_corrected && r.corrected) {
      v->fail(
          "log_poses: corrected and 'corrected' exclude each other (which poses are the "
          "corrected ones?)");
    }
  }
}

// The value of a run's `poses` key (one of log, corrected, odometry, or a
// list of them, each at most once) into r.poses.
void read_pose_modes(const yaml::Value& v, RunConfig& r) {
  check_log_only(v, "poses", r);
  const std::vector<yaml::Value> items =
      v.is_sequence() ? v.as_sequence() : std::vector<yaml::Value>{v};
  if (items.empty()) v.fail("expected at least one of log, corrected, odometry");
  r.poses.clear();
  for (const yaml::Value& item : items) {
    const std::string name = item.as_choice({"log", "corrected", "odometry"});
    const PoseMode m = name == "log"         ? PoseMode::kLog
                       : name == "corrected" ? PoseMode::kCorrected
                                             : PoseMode::kOdometry;
    if (m != PoseMode::kLog) check_has_corrected(item, "poses: " + name, r);
    if (std::find(r.poses.begin(), r.poses.end(), m) != r.poses.end()) {
      item.fail("pose mode '" + name + "' is listed twice");
    }
    r.poses.push_back(m);
  }
}

// The value of a run's `segments` key (length_m, count) into r.segments.
void read_segments(const yaml::Value& v, RunConfig& r) {
  check_log_only(v, "segments", r);
  check_has_corrected(v, "segments", r);
  yaml::MapReader sm(v);
  SegmentsConfig seg;
  seg.where = v.where();
  seg.length_m = sm.get_double("length_m", seg.length_m, 0.01, 1e6);
  seg.count = static_cast<int>(sm.get_int("count", 0, 0, kMaxRuns));
  sm.finish();
  r.segments = seg;
}

// The four α of the odometry model (`odometry_noise.alpha`), each in
// [0, kMaxOdometryAlpha], into noise.alpha.
void read_odometry_alpha(const yaml::Value& a, OdometryNoiseConfig& noise) {
  const std::vector<yaml::Value> av = a.as_sequence();
  if (av.size() != 4) {
    a.fail(
        fmt::format("expected the four α of the odometry model, [α1, α2, α3, α4], got {} "
                    "values",
                    av.size()));
  }
  for (std::size_t i = 0; i < 4; ++i) {
    noise.alpha[i] = av[i].as_double();
    if (noise.alpha[i] < 0.0 || noise.alpha[i] > kMaxOdometryAlpha) {
      av[i].fail(fmt::format("α{} = {} is out of the range [0, {}]", i + 1, noise.alpha[i],
                             kMaxOdometryAlpha));
    }
  }
}

// The value of a run's `odometry_noise` key (alpha, severities: distinct,
// in [0, kMaxOdometrySeverity], at least one) into r.odometry_noise.
void read_odometry_noise(const yaml::Value& v, RunConfig& r) {
  check_log_only(v, "odometry_noise", r);
  yaml::MapReader nm(v);
  OdometryNoiseConfig noise;
  noise.where = v.where();
  read_odometry_alpha(nm.required("alpha"), noise);
  const yaml::Value sv = nm.required("severities");
  for (const yaml::Value& item : sv.as_sequence()) {
    const double k = item.as_double();
    if (k < 0.0 || k > kMaxOdometrySeverity) {
      item.fail(fmt::format("severity {} is out of the range [0, {}] (α = severity × alpha)", k,
                            kMaxOdometrySeverity));
    }
    if (std::find(noise.severities.begin(), noise.severities.end(), k) != noise.severities.end()) {
      item.fail(fmt::format("severity {} is listed twice", k));
    }
    noise.severities.push_back(k);
  }
  if (noise.severities.empty()) sv.fail("expected at least one severity (0 = no noise)");
  nm.finish();
  r.odometry_noise = noise;
}

// The keys of the real-data studies (docs/real-data.md): corrected,
// log_poses, poses, segments, odometry_noise; and the checks that tie them to
// `truth: reference` and the sampling schedule.
void read_study_keys(yaml::MapReader& rm, RunConfig& r, const fs::path& dir, const Config& c) {
  read_corrected_keys(rm, r, dir, c);
  if (auto v = rm.optional("poses")) read_pose_modes(*v, r);
  if (auto v = rm.optional("segments")) read_segments(*v, r);
  if (auto v = rm.optional("odometry_noise")) read_odometry_noise(*v, r);
  if (r.truth_reference && !r.has_corrected_poses()) {
    throw ConfigError(r.truth_where,
                      "truth: reference is built from corrected poses: give 'corrected: LOG' or "
                      "'log_poses: corrected'");
  }
}

// A segment must hold the whole sampling schedule.
void check_segments(const Config& c) {
  const double last = c.sampling.first_m + (c.sampling.count - 1) * c.sampling.every_m;
  for (const RunConfig& r : c.runs) {
    if (r.segments && r.segments->length_m < last) {
      throw ConfigError(r.segments->where,
                        fmt::format("segments.length_m {} m is shorter than the last sample at "
                                    "{} m of travel (sampling: first_m + (count - 1)·every_m)",
                                    r.segments->length_m, last));
    }
  }
}

// The top-level keys `version` (1), `name` (default: the file's stem) and
// `seed` into c.name and c.seed.
void read_name_and_seed(yaml::MapReader& top, Config& c) {
  (void)top.get_int("version", 1, 1, 1);
  const std::optional<yaml::Value> given = top.optional("name");
  c.name = check_name(given ? given->as_string() : c.file.stem().string(),
                      given ? &*given : nullptr, top, "experiment");
  c.seed = static_cast<std::uint64_t>(top.get_int("seed", 0, 0, (1LL << 62)));
}

// The data folder, absolute: --data-dir (the top-level `data_dir` key is then
// accepted and ignored), else `data_dir`, else DSC_DATA_DIR, else none.
std::optional<fs::path> read_data_dir(yaml::MapReader& top, const fs::path& dir,
                                      const LoadOptions& options) {
  if (options.data_dir) {
    fs::path given = fs::absolute(*options.data_dir).lexically_normal();
    (void)top.optional("data_dir");
    return given;
  }
  if (auto d = top.optional("data_dir")) return resolve_path(*d, dir, std::nullopt);
  if (const char* env = std::getenv("DSC_DATA_DIR"); env != nullptr && *env != '\0') {
    return fs::absolute(env).lexically_normal();
  }
  return std::nullopt;
}

// The list of `plugin_paths`, each resolved and checked to be an existing
// folder.
std::vector<fs::path> read_plugin_paths(const yaml::Value& pp, const fs::path& dir,
                                        const std::optional<fs::path>& data_dir) {
  std::vector<fs::path> out;
  for (const yaml::Value& v : pp.as_sequence()) {
    const fs::path p = resolve_path(v, dir, data_dir);
    std::error_code ec;
    if (!fs::exists(p, ec)) v.fail("plugin folder '" + p.string() + "' does not exist");
    if (!fs::is_directory(p, ec)) {
      v.fail("'" + p.string() + "' is not a folder (plugin_paths lists folders)");
    }
    out.push_back(p);
  }
  return out;
}

// The `grid` map (size_m, resolution_m, centre: start | [x, y]) over the
// defaults in `grid`; at most 10^8 cells.
void read_grid_keys(const yaml::Value& g, GridConfig& grid) {
  yaml::MapReader gm(g);
  grid.size_m = gm.get_double("size_m", grid.size_m, kGridSizeMin, kGridSizeMax);
  grid.resolution_m =
      gm.get_double("resolution_m", grid.resolution_m, kGridResolutionMin, kGridResolutionMax);
  if (auto ce = gm.optional("centre")) {
    if (ce->is_scalar()) {
      (void)ce->as_choice({"start"});
    } else {
      const std::vector<double> xy = ce->as_double_list();
      if (xy.size() != 2) ce->fail("expected 'start' or a list [x, y] in metres");
      grid.centre = Point2{xy[0], xy[1]};
    }
  }
  const double cells = std::ceil(grid.size_m / grid.resolution_m);
  if (cells * cells > kMaxGridCells)
    gm.fail("grid has more than 10^8 cells; use a coarser resolution");
  gm.finish();
}

// The `sensors` list: each entry's plugin, name, params, device and
// update_rate_hz; 1 to kMaxSensors entries with distinct names.
std::vector<SensorConfig> read_sensor_entries(const yaml::Value& sv) {
  std::vector<SensorConfig> sensors;
  std::vector<NameUse> names;
  for (const yaml::Value& v : sv.as_sequence()) {
    yaml::MapReader sm(v);
    SensorConfig s;
    NameUse name;
    s.model = parse_plugin_use(sm, "name", "sensor", name);
    s.device = sm.get_string("device", s.model.name);
    if (auto r = sm.optional("update_rate_hz")) s.update_rate_hz = r->as_double_in(1e-6, 1e6);
    sm.finish();
    names.push_back(std::move(name));
    sensors.push_back(std::move(s));
  }
  if (sensors.empty()) sv.fail("at least one sensor is required");
  if (sensors.size() > static_cast<std::size_t>(kMaxSensors)) {
    sv.fail("more than " + std::to_string(kMaxSensors) + " sensors (docs/config.md, Limits)");
  }
  check_unique(names, "sensors");
  return sensors;
}

// The `indicators` value: `all` (sets c.all_indicators) or a list of plugin
// uses (plugin, name, params) into c.indicators, at most kMaxIndicators with
// distinct names.
void read_indicator_entries(const yaml::Value& iv, Config& c) {
  if (iv.is_scalar()) {
    (void)iv.as_choice({"all"});
    c.all_indicators = true;
    return;
  }
  std::vector<NameUse> names;
  for (const yaml::Value& v : iv.as_sequence()) {
    yaml::MapReader im(v);
    NameUse name;
    c.indicators.push_back(parse_plugin_use(im, "name", "indicator", name));
    im.finish();
    names.push_back(std::move(name));
  }
  if (c.indicators.size() > static_cast<std::size_t>(kMaxIndicators)) {
    iv.fail("more than " + std::to_string(kMaxIndicators) + " indicators (docs/config.md, Limits)");
  }
  check_unique(names, "indicators");
}

// A run's source: exactly one of `log` (with format, rig) or `world` (with
// seeds, default [1], and sim), into r.kind, r.path and the keys that go
// with it.
void read_run_source(yaml::MapReader& rm, RunConfig& r, const fs::path& dir, const Config& c) {
  const bool has_log = rm.has("log");
  const bool has_world = rm.has("world");
  if (has_log == has_world) rm.fail("a run needs exactly one of 'log' or 'world'");
  if (has_log) {
    r.kind = RunConfig::Kind::kLog;
    r.path = resolve_path(rm.required("log"), dir, c.data_dir);
    r.format = rm.get_choice("format", "auto", {"auto", "carmen", "dsclog", "udacity"});
    if (auto rig = rm.optional("rig")) r.rig = resolve_path(*rig, dir, c.data_dir);
    return;
  }
  r.kind = RunConfig::Kind::kWorld;
  r.path = resolve_path(rm.required("world"), dir, c.data_dir);
  if (auto seeds = rm.optional("seeds")) {
    if (seeds->is_sequence() && seeds->node.size() > static_cast<std::size_t>(kMaxRuns)) {
      seeds->fail("more than " + std::to_string(kMaxRuns) + " seeds (docs/config.md, Limits)");
    }
    for (const yaml::Value& s : seeds->as_sequence()) {
      r.seeds.push_back(static_cast<std::uint64_t>(s.as_int_in(0, (1LL << 62))));
    }
    if (r.seeds.empty()) seeds->fail("expected at least one seed");
  } else {
    r.seeds.push_back(1);
  }
  r.sim = rm.optional("sim");
}

// A run's `sensors` list: names of configured sensors, into r.sensors.
void read_run_sensors(const yaml::Value& s, RunConfig& r, const Config& c) {
  for (const yaml::Value& n : s.as_sequence()) {
    const std::string name = n.as_string();
    bool known = false;
    for (const auto& sc : c.sensors) known = known || sc.model.name == name;
    if (!known) n.fail("no sensor named '" + name + "' in 'sensors'");
    r.sensors.push_back(name);
  }
}

// One entry of `runs`, the `index`-th of the list at `list_path`: its source,
// name (default: the source's stem), truth, study keys, sensors, fuse,
// max_distance_m and max_scans. `name` receives the name with where it was
// given (the entry if defaulted).
RunConfig read_run_entry(const yaml::Value& v, const std::string& list_path, std::size_t index,
                         const fs::path& dir, const Config& c, NameUse& name) {
  yaml::MapReader rm(v);
  RunConfig r;
  r.where = rm.where();
  read_run_source(rm, r, dir, c);
  {
    const std::optional<yaml::Value> given = rm.optional("name");
    r.name = check_name(given ? given->as_string() : r.path.stem().string(),
                        given ? &*given : nullptr, rm, "run");
    name = NameUse{r.name, given ? given->where() : r.where,
                   given ? given->path : list_path + "[" + std::to_string(index) + "]"};
  }
  if (auto t = rm.optional("truth")) {
    r.truth_where = t->where();
    if (t->is_scalar() && t->node.Scalar() == "reference") {
      r.truth_reference = true;
    } else {
      r.truth = resolve_path(*t, dir, c.data_dir);
    }
  }
  read_study_keys(rm, r, dir, c);
  if (auto s = rm.optional("sensors")) read_run_sensors(*s, r, c);
  r.fuse = rm.get_bool("fuse", false);
  if (auto d = rm.optional("max_distance_m")) r.max_distance_m = d->as_double_in(0.0, 1e7);
  if (auto n = rm.optional("max_scans")) r.max_scans = n->as_int_in(1, (1LL << 62));
  rm.finish();
  return r;
}

// The `runs` list into c.runs (needs c.sensors): at least one entry, distinct
// names, and at most kMaxRuns entries and runs after expanding seeds × sensors.
void read_run_entries(const yaml::Value& rv, const fs::path& dir, Config& c) {
  std::vector<NameUse> names;
  std::size_t jobs = 0;
  const std::vector<yaml::Value> run_items = rv.as_sequence();
  if (run_items.size() > static_cast<std::size_t>(kMaxRuns)) {
    rv.fail("more than " + std::to_string(kMaxRuns) + " runs (docs/config.md, Limits)");
  }
  for (const yaml::Value& v : run_items) {
    NameUse name;
    RunConfig r = read_run_entry(v, rv.path, c.runs.size(), dir, c, name);
    names.push_back(std::move(name));
    const std::size_t per_seed =
        r.fuse ? std::size_t{1} : (r.sensors.empty() ? c.sensors.size() : r.sensors.size());
    jobs += (r.kind == RunConfig::Kind::kWorld ? r.seeds.size() : 1) * per_seed;
    if (jobs > static_cast<std::size_t>(kMaxRuns)) {
      v.fail("the config expands to more than " + std::to_string(kMaxRuns) +
             " runs (entries x seeds x sensors; docs/config.md, Limits)");
    }
    c.runs.push_back(std::move(r));
  }
  if (c.runs.empty()) rv.fail("at least one run is required");
  check_unique(names, "runs");
}

// The `sampling` map (first_m, every_m, count) over the defaults in `s`.
void read_sampling_keys(const yaml::Value& v, SamplingConfig& s) {
  yaml::MapReader sm(v);
  s.first_m = sm.get_double("first_m", s.first_m, 0.0, 1e7);
  s.every_m = sm.get_double("every_m", s.every_m, 1e-6, 1e7);
  s.count = static_cast<int>(sm.get_int("count", s.count, 1, kMaxSamples));
  sm.finish();
}

// The value of `evaluation.score`: one conflict-score aggregation or a list
// of distinct ones, replacing `scores`.
void read_score_aggregations(const yaml::Value& sc, std::vector<ScoreAggregation>& scores) {
  const std::vector<yaml::Value> items =
      sc.is_sequence() ? sc.as_sequence() : std::vector<yaml::Value>{sc};
  if (items.empty()) sc.fail("expected at least one conflict-score aggregation");
  std::vector<std::string> names;
  for (std::string_view n : score_aggregation_names()) names.emplace_back(n);
  scores.clear();
  for (const yaml::Value& item : items) {
    const ScoreAggregation how = parse_score_aggregation(item.as_choice(names), item.where());
    if (std::find(scores.begin(), scores.end(), how) != scores.end()) {
      item.fail("conflict score '" + std::string(to_string(how)) + "' is listed twice");
    }
    scores.push_back(how);
  }
}

// The `evaluation` map (score, error_threshold: kmeans | VALUE, binarize:
// otsu | {level}, baddeley_c, baddeley_x: union | all) over the defaults in `e`.
void read_evaluation_keys(const yaml::Value& v, EvaluationConfig& e) {
  yaml::MapReader em(v);
  if (auto sc = em.optional("score")) read_score_aggregations(*sc, e.scores);
  if (auto t = em.optional("error_threshold")) {
    if (t->is_scalar() && t->node.Scalar() == "kmeans") {
      e.error_threshold.reset();
    } else {
      e.error_threshold = t->as_double_in(0.0, 1e12);
    }
  }
  if (auto b = em.optional("binarize")) {
    if (b->is_scalar()) {
      (void)b->as_choice({"otsu"});
      e.binarize = EvaluationConfig::Binarize::kOtsu;
    } else {
      yaml::MapReader bm(*b);
      e.binarize = EvaluationConfig::Binarize::kLevel;
      e.binarize_level = bm.required("level").as_double_in(0.0, 1.0);
      bm.finish();
    }
  }
  e.baddeley_c = em.get_double("baddeley_c", e.baddeley_c, 1e-9, 1e9);
  e.baddeley_x = em.get_choice("baddeley_x", "union", {"union", "all"}) == "union"
                     ? eval::BaddeleyX::kUnion
                     : eval::BaddeleyX::kAll;
  em.finish();
}

// The `attribution` value: a bool, or a map (enabled, threshold, ratio,
// min_region_cells, connectivity: 4 | 8) over the defaults in `a`.
void read_attribution_keys(const yaml::Value& v, AttributionConfig& a) {
  if (v.is_scalar()) {
    a.enabled = v.as_bool();
    return;
  }
  yaml::MapReader am(v);
  AttributionRule& rule = a.rule;
  a.enabled = am.get_bool("enabled", true);
  rule.threshold = am.get_double("threshold", rule.threshold, kAttributionThresholdMin,
                                 kAttributionThresholdMax);
  rule.ratio = am.get_double("ratio", rule.ratio, kAttributionRatioMin, kAttributionRatioMax);
  rule.min_region_cells = static_cast<std::size_t>(
      am.get_int("min_region_cells", static_cast<long long>(rule.min_region_cells), 1, 1LL << 30));
  if (auto k = am.optional("connectivity")) {
    rule.connectivity = static_cast<int>(k->as_int_in(4, 8));
    if (rule.connectivity != 4 && rule.connectivity != 8) k->fail("expected 4 or 8");
  }
  am.finish();
}

// The `output.maps_at` map: per indicator name, a map of swept parameter
// values (at least one); the names are checked against the indicators later.
std::vector<MapAt> read_maps_at(const yaml::Value& m) {
  std::vector<MapAt> out;
  yaml::MapReader mm(m);
  for (const std::string& name : mm.keys()) {
    yaml::MapReader pm = mm.map(name);
    MapAt at;
    at.indicator = name;
    at.where = pm.where();
    for (const std::string& param : pm.keys()) {
      at.values.emplace_back(param, pm.required(param).as_double());
    }
    if (at.values.empty()) pm.fail("expected at least one parameter value, e.g. {threshold: 2.0}");
    out.push_back(std::move(at));
  }
  mm.finish();
  return out;
}

// The `output` map (dir, images, maps, maps_at) over the defaults in `o`.
void read_output_keys(const yaml::Value& v, OutputConfig& o) {
  yaml::MapReader om(v);
  if (auto d = om.optional("dir")) o.dir = fs::path(d->as_string());
  o.images = om.get_bool("images", o.images);
  o.maps = om.get_bool("maps", o.maps);
  if (auto m = om.optional("maps_at")) o.maps_at = read_maps_at(*m);
  om.finish();
}

}  // namespace

const char* to_string(PoseMode mode) noexcept {
  switch (mode) {
    case PoseMode::kLog:
      return "log";
    case PoseMode::kCorrected:
      return "corrected";
    case PoseMode::kOdometry:
      return "odometry";
  }
  return "log";
}

Config load_config(const fs::path& file, const LoadOptions& options) {
  return parse_config(yaml::read_regular_file(file, yaml::kMaxYamlFileBytes, "YAML"), file,
                      options);
}

Config parse_config(const std::string& text, const fs::path& file, const LoadOptions& options) {
  Config c;
  c.file = fs::absolute(file).lexically_normal();
  const fs::path dir = c.file.parent_path();
  const std::string fname = file.string();
  const YAML::Node root = yaml::load_string(text, fname);
  if (!root.IsDefined() || root.IsNull()) throw ConfigError(Location{fname}, "the config is empty");
  yaml::MapReader top(root, fname);

  read_name_and_seed(top, c);
  c.data_dir = read_data_dir(top, dir, options);
  if (auto pp = top.optional("plugin_paths"))
    c.plugin_paths = read_plugin_paths(*pp, dir, c.data_dir);
  if (auto g = top.optional("grid")) read_grid_keys(*g, c.grid);
  c.sensors = read_sensor_entries(top.required("sensors"));
  if (auto iv = top.optional("indicators")) read_indicator_entries(*iv, c);
  read_run_entries(top.required("runs"), dir, c);
  if (auto s = top.optional("sampling")) read_sampling_keys(*s, c.sampling);
  if (auto e = top.optional("evaluation")) read_evaluation_keys(*e, c.evaluation);
  if (auto a = top.optional("attribution")) read_attribution_keys(*a, c.attribution);
  c.output.dir = fs::path("results") / c.name;
  if (auto o = top.optional("output")) read_output_keys(*o, c.output);

  top.finish();
  check_segments(c);
  return c;
}

namespace {

double check_value(const yaml::Value& v, const ParamSpec& spec) {
  double x = 0.0;
  switch (spec.type) {
    case ParamType::kBool:
      return v.as_bool() ? 1.0 : 0.0;
    case ParamType::kChoice: {
      const std::string s = v.as_choice(spec.choices);
      for (std::size_t i = 0; i < spec.choices.size(); ++i) {
        if (spec.choices[i] == s) return static_cast<double>(i);
      }
      return 0.0;
    }
    case ParamType::kInteger:
      x = static_cast<double>(v.as_int());
      break;
    case ParamType::kReal:
      x = v.as_double();
      break;
  }
  if (x < spec.min || x > spec.max) {
    std::ostringstream m;
    m << "value " << x << " is out of the range [" << spec.min << ", " << spec.max
      << "] of parameter '" << spec.name << "'";
    if (!spec.unit.empty()) m << " (" << spec.unit << ")";
    v.fail(m.str());
  }
  return x;
}

std::vector<double> check_sweep(const yaml::Value& v, const ParamSpec& spec) {
  if (v.is_scalar()) return {check_value(v, spec)};
  if (v.is_sequence()) {
    std::vector<double> out;
    for (const yaml::Value& e : v.as_sequence()) out.push_back(check_value(e, spec));
    if (out.empty()) v.fail("expected at least one value");
    return out;
  }
  yaml::MapReader m(v);
  const double lo = check_value(m.required("min"), spec);
  const double hi = check_value(m.required("max"), spec);
  const yaml::Value step_v = m.required("step");
  const double step = step_v.as_double();
  m.finish();
  if (hi < lo) v.fail("max is below min");
  if (!(step > 0.0)) step_v.fail("step must be positive");
  if ((hi - lo) / step > 1e6) step_v.fail("more than a million sweep values");
  return sweep_values(lo, hi, step);
}

}  // namespace

ResolvedPlugin resolve_plugin_use(const PluginUse& use, const LoadedPlugin& plugin) {
  ResolvedPlugin r;
  r.name = use.name;
  r.plugin = &plugin;
  const PluginSchema& schema = plugin.info->schema;
  for (const auto& [key, value] : use.params) {
    bool known = false;
    for (const ParamSpec& p : schema.params) known = known || p.name == key;
    if (!known) {
      std::string allowed;
      for (const ParamSpec& p : schema.params) allowed += (allowed.empty() ? "" : ", ") + p.name;
      throw ConfigError(
          yaml::location_of(value.node, value.file),
          value.path + ": plugin '" + plugin.info->name + "' has no parameter '" + key +
              "' (its parameters: " + (allowed.empty() ? std::string("none") : allowed) + ")");
    }
  }
  for (const ParamSpec& p : schema.params) {
    const yaml::Value* given = nullptr;
    for (const auto& [key, value] : use.params) {
      if (key == p.name) given = &value;
    }
    if (p.swept) {
      r.swept_names.push_back(p.name);
      r.sweep.push_back(given != nullptr ? check_sweep(*given, p) : default_sweep(p));
    } else {
      r.fixed.set(p.name, given != nullptr ? check_value(*given, p) : p.default_value);
    }
  }
  return r;
}

namespace {

// Constructs the plugin once with its fixed values, so that checks a plugin
// makes in its constructor (beyond its schema) are reported by validate and
// at the config's location, not in the middle of a run.
void try_construct(const ResolvedPlugin& r, const Location& where) {
  try {
    if (r.plugin->create_indicator != nullptr) (void)r.plugin->create_indicator(r.fixed);
    if (r.plugin->create_sensor != nullptr) (void)r.plugin->create_sensor(r.fixed);
  } catch (const std::exception& e) {
    throw ConfigError(where,
                      "plugin '" + r.plugin->info->name + "' refuses its parameters: " + e.what());
  }
}

}  // namespace

ResolvedPlugins resolve_plugins(const Config& config, PluginRegistry& registry) {
  registry.scan(plugin_search_path(config.plugin_paths));
  ResolvedPlugins out;
  const auto find = [&](const PluginUse& use, PluginKind kind) -> const LoadedPlugin& {
    try {
      return registry.find(kind, use.plugin);
    } catch (const PluginError& e) {
      throw PluginError(use.where, e.what());
    }
  };
  for (const SensorConfig& s : config.sensors) {
    out.sensors.push_back(resolve_plugin_use(s.model, find(s.model, PluginKind::kSensorModel)));
    try_construct(out.sensors.back(), s.model.where);
  }
  if (config.all_indicators) {
    for (const LoadedPlugin* p : registry.plugins()) {
      if (p->info->kind != PluginKind::kIndicator) continue;
      // `all` is every indicator name once: a shadowed copy found later on
      // the search path is not another indicator.
      if (registry.try_find(PluginKind::kIndicator, p->info->name) != p) continue;
      PluginUse use;
      use.name = use.plugin = p->info->name;
      out.indicators.push_back(resolve_plugin_use(use, *p));
    }
  }
  for (const PluginUse& use : config.indicators) {
    out.indicators.push_back(resolve_plugin_use(use, find(use, PluginKind::kIndicator)));
    try_construct(out.indicators.back(), use.where);
  }
  for (const MapAt& at : config.output.maps_at) {
    const auto it = std::find_if(out.indicators.begin(), out.indicators.end(),
                                 [&](const ResolvedPlugin& p) { return p.name == at.indicator; });
    if (it == out.indicators.end()) {
      std::string names;
      for (const ResolvedPlugin& p : out.indicators) names += (names.empty() ? "" : ", ") + p.name;
      throw ConfigError(at.where,
                        "output.maps_at." + at.indicator +
                            ": no indicator of that name in this config (it has: " + names + ")");
    }
    (void)map_at_point(at, *it);
  }
  return out;
}

std::vector<double> map_at_point(const MapAt& use, const ResolvedPlugin& plugin) {
  std::vector<double> values;
  plugin.point(plugin.default_point(), values);
  for (const auto& [name, value] : use.values) {
    const auto it = std::find(plugin.swept_names.begin(), plugin.swept_names.end(), name);
    if (it == plugin.swept_names.end()) {
      std::string swept;
      for (const std::string& n : plugin.swept_names) swept += (swept.empty() ? "" : ", ") + n;
      throw ConfigError(use.where, "output.maps_at." + use.indicator + "." + name +
                                       ": not a swept parameter of '" + plugin.name +
                                       "' (swept: " + (swept.empty() ? "none" : swept) + ")");
    }
    values[static_cast<std::size_t>(it - plugin.swept_names.begin())] = value;
  }
  return values;
}

std::size_t ResolvedPlugin::point_count() const {
  std::size_t n = 1;
  for (const auto& s : sweep) n *= s.size();
  return n;
}

void ResolvedPlugin::point(std::size_t i, std::vector<double>& values) const {
  values.resize(sweep.size());
  for (std::size_t k = sweep.size(); k-- > 0;) {
    values[k] = sweep[k][i % sweep[k].size()];
    i /= sweep[k].size();
  }
}

std::size_t ResolvedPlugin::default_point() const {
  // Nearest sweep value to each swept parameter's schema default.
  std::size_t index = 0;
  std::size_t k = 0;
  for (const ParamSpec& p : plugin->info->schema.params) {
    if (!p.swept) continue;
    const auto& values = sweep[k];
    std::size_t best = 0;
    for (std::size_t j = 1; j < values.size(); ++j) {
      if (std::abs(values[j] - p.default_value) < std::abs(values[best] - p.default_value)) {
        best = j;
      }
    }
    index = index * values.size() + best;
    ++k;
  }
  return index;
}

std::string format_point(const ResolvedPlugin& plugin, const std::vector<double>& values) {
  std::ostringstream s;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i > 0) s << ';';
    s << plugin.swept_names[i] << '=' << values[i];
  }
  return s.str();
}

}  // namespace dsc
