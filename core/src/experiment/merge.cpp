// Merging shard folders into the result folder of the whole plan (shard.hpp,
// docs/cluster.md). The merged files are written by the same functions as a
// whole run's (write_samples_csv, write_analysis, write_run_best_maps) from
// the same table, so they are the same bytes.
#include <fmt/core.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <exception>
#include <fstream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>

#include "dsc/error.hpp"
#include "dsc/file_hash.hpp"
#include "dsc/final_cells.hpp"
#include "dsc/shard.hpp"

namespace fs = std::filesystem;

namespace dsc {

namespace {

// One part as the checks need it.
struct Part {
  fs::path dir;
  nlohmann::json manifest;  // without "runs" and "shard": what every part must share
  nlohmann::json runs;      // manifest "runs" of this part
  nlohmann::json plan;      // shard.plan
  std::size_t index = 0, count = 0;
  std::vector<std::size_t> held;  // shard.runs: plan indices
};

std::string quoted(const fs::path& p) { return "'" + p.string() + "'"; }

nlohmann::json read_manifest_json(const fs::path& dir) {
  const fs::path file = dir / "manifest.json";
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    throw DataError(Location{dir.string()}, "is not a folder (expected a shard's result folder)");
  }
  if (!fs::is_regular_file(file, ec)) {
    throw DataError(Location{file.string()}, "missing: not a result folder");
  }
  std::ifstream in(file);
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw DataError(Location{file.string()}, std::string("not valid JSON: ") + e.what());
  }
}

Part read_part(const fs::path& dir) {
  Part p;
  p.dir = dir;
  nlohmann::json m = read_manifest_json(dir);
  const std::string file = (dir / "manifest.json").string();
  if (!m.is_object() || !m.contains("dsconflict_version")) {
    throw DataError(Location{file}, "not a dsconflict manifest (no 'dsconflict_version')");
  }
  if (!m.contains("shard") || !m["shard"].is_object()) {
    throw DataError(Location{file},
                    "not a shard's folder (no 'shard' key; written by `dsconflict run` without "
                    "--shard?)");
  }
  try {
    const nlohmann::json& s = m["shard"];
    p.index = s.at("index").get<std::size_t>();
    p.count = s.at("count").get<std::size_t>();
    p.plan = s.at("plan");
    p.held = s.at("runs").get<std::vector<std::size_t>>();
    p.runs = m.at("runs");
    if (!p.plan.is_array() || !p.runs.is_array() || p.count == 0 || p.index >= p.count ||
        p.runs.size() != p.held.size()) {
      throw DataError(Location{file}, "'shard' or 'runs' is malformed");
    }
    for (const auto& j : p.plan) {
      (void)j.at("name").get<std::string>();
      (void)j.at("sensors").get<std::string>();
      (void)j.at("work").get<double>();
    }
    for (const auto& j : p.runs) (void)j.at("name").get<std::string>();
  } catch (const nlohmann::json::exception& e) {
    throw DataError(Location{file}, std::string("'shard' or 'runs' is malformed: ") + e.what());
  }
  m.erase("shard");
  m.erase("runs");
  p.manifest = std::move(m);
  return p;
}

// The first key in which two manifests differ ("" if none): the config's
// hash, version and build first (the likeliest causes), then in key order.
std::string first_difference(const nlohmann::json& a, const nlohmann::json& b) {
  for (const char* k : {"config_sha256", "dsconflict_version", "build"}) {
    if (a.contains(k) != b.contains(k) || (a.contains(k) && a[k] != b[k])) return k;
  }
  for (const auto& [k, v] : a.items()) {
    if (!b.contains(k) || b[k] != v) return k;
  }
  for (const auto& [k, v] : b.items()) {
    if (!a.contains(k)) return k;
  }
  return "";
}

void check_same_origin(const std::vector<Part>& parts) {
  const Part& a = parts.front();
  for (const Part& b : parts) {
    const std::string key = first_difference(a.manifest, b.manifest);
    if (!key.empty()) {
      std::string why;
      if (key == "config_sha256" || key == "config") {
        why = "they come from different configs";
      } else if (key == "dsconflict_version" || key == "build" || key == "sensors" ||
                 key == "indicators") {
        why = "they were written by different builds or plugins";
      } else {
        why = "they are not shards of one run";
      }
      throw DataError(Location{b.dir.string()},
                      fmt::format("cannot merge with {}: the manifests differ in '{}' ({})",
                                  quoted(a.dir), key, why));
    }
    if (b.count != a.count) {
      throw DataError(Location{b.dir.string()},
                      fmt::format("is shard {}/{} but {} is shard {}/{}: different shard counts",
                                  b.index, b.count, quoted(a.dir), a.index, a.count));
    }
    if (b.plan != a.plan) {
      throw DataError(Location{b.dir.string()},
                      fmt::format("cannot merge with {}: their run lists (plans) differ — the "
                                  "same config read other data (another --data-dir?)",
                                  quoted(a.dir)));
    }
  }
}

// Each shard 0..N−1 exactly once; each part holds the runs the assignment
// gives its shard. Returns, per plan index, (part, run index within the part).
std::vector<std::pair<std::size_t, std::size_t>> check_complete(const std::vector<Part>& parts) {
  const std::size_t n = parts.front().count;
  std::vector<const Part*> by_index(n, nullptr);
  for (const Part& p : parts) {
    if (by_index[p.index] != nullptr) {
      throw DataError(Location{p.dir.string()},
                      fmt::format("shard {}/{} is given twice: {} and {}", p.index, n,
                                  quoted(by_index[p.index]->dir), quoted(p.dir)));
    }
    by_index[p.index] = &p;
  }
  std::string missing;
  std::size_t missing_count = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (by_index[i] != nullptr) continue;
    if (++missing_count <= 20) missing += (missing.empty() ? "" : ", ") + std::to_string(i);
  }
  if (missing_count > 0) {
    if (missing_count > 20) missing += fmt::format(", … ({} in all)", missing_count);
    throw DataError(fmt::format(
        "merge: shard{} {} of {} {} missing (every shard 0..{} must be "
        "given once)",
        missing_count == 1 ? "" : "s", missing, n, missing_count == 1 ? "is" : "are", n - 1));
  }
  const nlohmann::json& plan = parts.front().plan;
  std::vector<double> work;
  std::vector<std::string> sensors;
  for (const auto& j : plan) {
    work.push_back(j.at("work").get<double>());
    sensors.push_back(j.at("sensors").get<std::string>());
  }
  const std::vector<std::size_t> assignment = assign_shards(work, sensors, n);
  std::vector<std::pair<std::size_t, std::size_t>> where(plan.size());
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const Part& p = parts[k];
    if (p.held != shard_jobs(assignment, p.index)) {
      throw DataError(
          Location{(p.dir / "manifest.json").string()},
          fmt::format("shard {}/{} does not hold the runs the assignment gives it", p.index, n));
    }
    for (std::size_t r = 0; r < p.held.size(); ++r) {
      const std::string name = p.runs[r].value("name", "");
      if (name != plan[p.held[r]].value("name", "")) {
        throw DataError(Location{(p.dir / "manifest.json").string()},
                        fmt::format("run '{}' is not run {} of the plan ('{}')", name, p.held[r],
                                    plan[p.held[r]].value("name", "")));
      }
      where[p.held[r]] = {k, r};
    }
  }
  return where;
}

// The whole table: the parts' runs in plan order.
SampleTable merged_table(const std::vector<SampleTable>& tables,
                         const std::vector<std::pair<std::size_t, std::size_t>>& where) {
  SampleTable t;
  t.name = tables.front().name;
  t.scores = tables.front().scores;
  t.indicators = tables.front().indicators;
  // Per part, each run's samples (first, count): contiguous, in run order.
  std::vector<std::vector<std::pair<std::size_t, std::size_t>>> range(tables.size());
  for (std::size_t k = 0; k < tables.size(); ++k) {
    range[k].assign(tables[k].runs.size(), {0, 0});
    const auto& samples = tables[k].samples;
    for (std::size_t s = 0; s < samples.size(); ++s) {
      auto& [first, count] = range[k][samples[s].run];
      if (count++ == 0) first = s;
    }
  }
  // (part, sample) of each merged sample.
  std::vector<std::pair<std::size_t, std::size_t>> from;
  for (const auto& [part, run] : where) {
    const SampleTable& p = tables[part];
    const std::size_t run_index = t.runs.size();
    t.runs.push_back(p.runs.at(run));
    const auto [first, count] = range[part].at(run);
    for (std::size_t s = first; s < first + count; ++s) {
      TableSample smp = p.samples[s];
      smp.run = run_index;
      t.samples.push_back(smp);
      from.emplace_back(part, s);
    }
  }
  t.allocate();
  const std::size_t points = t.point_count();
  const std::size_t k_scores = t.scores.size();
  for (std::size_t i = 0; i < from.size(); ++i) {
    const SampleTable& p = tables[from[i].first];
    const std::size_t s = from[i].second;
    for (std::size_t g = 0; g < points; ++g) {
      for (std::size_t k = 0; k < k_scores; ++k) t.score(i, g, k) = p.score(s, g, k);
      t.suspect(i, g) = p.suspect(s, g);
      t.delta2(i, g) = p.delta2(s, g);
    }
  }
  return t;
}

void copy_run_folder(const fs::path& from, const fs::path& to) {
  fs::create_directories(to);
  for (const auto& e : fs::directory_iterator(from)) {
    const std::string name = e.path().filename().string();
    if (name == kFinalCellsFile) continue;
    fs::copy(e.path(), to / name,
             fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  }
}

// The files under `dir`, relative, sorted; empty if it does not exist.
std::vector<fs::path> files_under(const fs::path& dir) {
  std::vector<fs::path> out;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file()) out.push_back(fs::relative(e.path(), dir));
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string file_bytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Copies the first part's reference/ folder (the reference maps of study
// entries, which every shard writes) to out/reference after checking that
// every part holds the same files with the same bytes.
void copy_reference_maps(const std::vector<Part>& parts, const fs::path& out) {
  const fs::path first = parts.front().dir / "reference";
  const std::vector<fs::path> files = files_under(first);
  for (const Part& p : parts) {
    const fs::path dir = p.dir / "reference";
    bool same = files_under(dir) == files;
    for (std::size_t i = 0; same && i < files.size(); ++i) {
      same = file_bytes(first / files[i]) == file_bytes(dir / files[i]);
    }
    if (!same) {
      throw DataError(Location{dir.string()},
                      fmt::format("the reference maps differ from those of {} (the shards of "
                                  "one config build the same ones)",
                                  quoted(parts.front().dir)));
    }
  }
  if (files.empty()) return;
  fs::copy(first, out / "reference", fs::copy_options::recursive);
}

// Checks that a shard's final cells fit the merged table's run.
void check_final_cells(const FinalCells& c, const SampleTable& t, const TableRun& run,
                       const fs::path& file) {
  bool ok = c.geometry.width() == run.width && c.geometry.height() == run.height &&
            c.suspect.size() == t.indicators.size();
  for (std::size_t i = 0; ok && i < c.suspect.size(); ++i) {
    ok = c.suspect[i].size() == t.indicators[i].point_count();
  }
  if (!ok) {
    throw DataError(Location{file.string()},
                    "does not match its run in manifest.json (grid size, indicators or points)");
  }
}

}  // namespace

WrittenResults merge_shards(const fs::path& out, const std::vector<fs::path>& part_dirs) {
  if (part_dirs.empty()) throw ConfigError("merge: no shard folders given");
  std::vector<Part> parts;
  parts.reserve(part_dirs.size());
  for (const fs::path& d : part_dirs) parts.push_back(read_part(d));
  check_same_origin(parts);
  const auto where = check_complete(parts);
  const std::string sha = parts.front().manifest.value("config_sha256", "");
  for (const Part& p : parts) {
    if (sha256_file(p.dir / "config.yaml") != sha) {
      throw DataError(Location{(p.dir / "config.yaml").string()},
                      "is not the config its manifest names (config_sha256 differs)");
    }
  }

  std::vector<SampleTable> tables;
  tables.reserve(parts.size());
  for (const Part& p : parts) tables.push_back(read_sample_table(p.dir));
  WrittenResults w{merged_table(tables, where), {}};

  // The manifest a whole run writes: every shared key, the runs in plan order.
  nlohmann::json m = parts.front().manifest;
  m["runs"] = nlohmann::json::array();
  for (const auto& [part, run] : where) m["runs"].push_back(parts[part].runs[run]);

  fs::create_directories(out);
  std::error_code ec;
  fs::copy_file(parts.front().dir / "config.yaml", out / "config.yaml",
                fs::copy_options::overwrite_existing, ec);
  if (ec)
    throw DataError(Location{(out / "config.yaml").string()}, "cannot write: " + ec.message());
  {
    std::ofstream mout(out / "manifest.json");
    mout << m.dump(2) << '\n';
    if (!mout) throw DataError(Location{(out / "manifest.json").string()}, "cannot write");
  }
  AnalysisOptions options;
  const auto& recorded = m["evaluation"]["error_threshold"];
  options.error_threshold =
      recorded.is_number() ? std::optional<double>(recorded.get<double>()) : std::nullopt;
  w.analysis = analyze(w.table, options);
  write_samples_csv(out / "samples.csv", w.table, w.analysis.degraded);
  write_analysis(out, w.table, w.analysis);

  // The reference maps (reference_map.hpp): every shard built the same ones.
  copy_reference_maps(parts, out);

  // Each run's folder, in parallel: every run writes only its own folder, so
  // the files do not depend on the number of threads (half of a merge's time
  // is drawing the best-point maps' PNGs).
  std::vector<std::exception_ptr> errors(where.size());
  tbb::parallel_for(std::size_t{0}, where.size(), [&](std::size_t r) {
    try {
      const Part& p = parts[where[r].first];
      const TableRun& run = w.table.runs[r];
      std::error_code dir_ec;
      const fs::path from = p.dir / "runs" / run.name;
      if (!fs::is_directory(from, dir_ec)) return;
      const fs::path to = out / "runs" / run.name;
      copy_run_folder(from, to);
      const fs::path cells_file = from / kFinalCellsFile;
      if (!fs::exists(cells_file, dir_ec)) return;
      const FinalCells cells = read_final_cells(cells_file);
      check_final_cells(cells, w.table, run, cells_file);
      const std::optional<LabelMap> truth = cells.truth_background();
      write_run_best_maps(to, cells.geometry, cells.suspect, truth ? &*truth : nullptr, w.table,
                          w.analysis);
    } catch (...) {
      errors[r] = std::current_exception();
    }
  });
  for (const auto& e : errors) {
    if (e) std::rethrow_exception(e);  // the first failing run, in plan order
  }
  return w;
}

}  // namespace dsc
