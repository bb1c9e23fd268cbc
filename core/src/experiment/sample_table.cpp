// The sample table, samples.csv and reading a result folder back
// (sample_table.hpp, docs/evaluation.md).
#include "dsc/sample_table.hpp"

#include <fmt/core.h>
#include <fmt/os.h>

#include <charconv>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string_view>

#include "dsc/error.hpp"

namespace fs = std::filesystem;

namespace dsc {

std::size_t TableIndicator::point_count() const {
  std::size_t n = 1;
  for (const auto& s : sweep) n *= s.size();
  return n;
}

std::vector<double> TableIndicator::point(std::size_t i) const {
  std::vector<double> values(sweep.size());
  for (std::size_t k = sweep.size(); k-- > 0;) {
    values[k] = sweep[k][i % sweep[k].size()];
    i /= sweep[k].size();
  }
  return values;
}

std::string TableIndicator::point_label(std::size_t i) const {
  return format_point(swept, point(i));
}

std::string format_point(const std::vector<std::string>& names, const std::vector<double>& values) {
  std::ostringstream s;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i > 0) s << ';';
    s << names[i] << '=' << values[i];
  }
  return s.str();
}

void SampleTable::allocate() {
  offsets_.clear();
  points_ = 0;
  for (const TableIndicator& ind : indicators) {
    offsets_.push_back(points_);
    points_ += ind.point_count();
  }
  score_.assign(samples.size() * points_ * scores.size(), 0.0);
  suspect_.assign(samples.size() * points_, 0);
  delta2_.assign(samples.size() * points_, std::nan(""));
}

std::size_t SampleTable::indicator_of(std::size_t point) const {
  std::size_t i = 0;
  while (i + 1 < offsets_.size() && offsets_[i + 1] <= point) ++i;
  return i;
}

std::vector<std::size_t> SampleTable::run_starts() const {
  std::vector<std::size_t> starts;
  for (std::size_t s = 0; s < samples.size(); ++s) {
    if (s == 0 || samples[s].run != samples[s - 1].run) starts.push_back(s);
  }
  starts.push_back(samples.size());
  return starts;
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string csv_value(const std::optional<double>& v) { return v ? fmt::format("{}", *v) : ""; }

SampleTable select_samples(const SampleTable& t, const std::vector<std::size_t>& keep) {
  SampleTable out;
  out.name = t.name;
  out.scores = t.scores;
  out.indicators = t.indicators;
  out.attribution_sensors = t.attribution_sensors;
  std::vector<std::size_t> run_map(t.runs.size(), static_cast<std::size_t>(-1));
  for (const std::size_t s : keep) {
    TableSample smp = t.samples.at(s);
    if (run_map[smp.run] == static_cast<std::size_t>(-1)) {
      run_map[smp.run] = out.runs.size();
      out.runs.push_back(t.runs[smp.run]);
    }
    smp.run = run_map[smp.run];
    out.samples.push_back(smp);
  }
  out.allocate();
  const std::size_t points = t.point_count();
  for (std::size_t i = 0; i < keep.size(); ++i) {
    for (std::size_t p = 0; p < points; ++p) {
      for (std::size_t k = 0; k < t.scores.size(); ++k) out.score(i, p, k) = t.score(keep[i], p, k);
      out.suspect(i, p) = t.suspect(keep[i], p);
      out.delta2(i, p) = t.delta2(keep[i], p);
    }
  }
  return out;
}

namespace {

constexpr std::string_view kHeader =
    "run,entry,sensors,seed,sample,distance_m,scans,readings,cell_updates,observed_cells,"
    "truth_cells,error,indicator,point,score,conflict_score,suspect_cells,delta2,degraded";

// The header: kHeader, then the attribution columns of `sensors`.
std::string header(const std::vector<std::string>& sensors) {
  std::string h(kHeader);
  if (sensors.empty()) return h;
  for (const std::string& s : sensors) {
    h += fmt::format(",{},{},{}", csv_field(fmt::format("self_conflict_{}", s)),
                     csv_field(fmt::format("attribution_{}", s)),
                     csv_field(fmt::format("blamed_cells_{}", s)));
  }
  h += ",cross_conflict,undecided_cells,advice,advice_error";
  return h;
}

std::string nan_empty(double v) { return std::isnan(v) ? std::string() : fmt::format("{}", v); }

// The attribution fields of a sample, each preceded by a comma.
std::string attribution_fields(const TableAttribution& a, std::size_t sensors) {
  std::string out;
  for (std::size_t s = 0; s < sensors; ++s) {
    const auto at = [&](const std::vector<double>& v) {
      return s < v.size() ? nan_empty(v[s]) : std::string();
    };
    out += fmt::format(",{},{},{}", at(a.self), at(a.score), at(a.blamed));
  }
  out += fmt::format(",{},{},{},{}", nan_empty(a.cross), nan_empty(a.undecided),
                     csv_field(a.advice), nan_empty(a.advice_error));
  return out;
}

// Splits one CSV line into fields (RFC 4180 quotes, no embedded newlines).
// Returns false on an unterminated quote.
bool split_csv(std::string_view line, std::vector<std::string>& fields) {
  fields.clear();
  std::string cur;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"') {
        if (i + 1 < line.size() && line[i + 1] == '"') {
          cur += '"';
          ++i;
        } else {
          quoted = false;
        }
      } else {
        cur += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.push_back(std::move(cur));
      cur.clear();
    } else {
      cur += c;
    }
  }
  fields.push_back(std::move(cur));
  return !quoted;
}

}  // namespace

void write_samples_csv(const fs::path& file, const SampleTable& table,
                       const std::vector<std::optional<bool>>& degraded) {
  try {
    auto out = fmt::output_file(file.string());
    out.print("{}\n", header(table.attribution_sensors));
    const std::size_t n_attr = table.attribution_sensors.size();
    std::vector<std::string> labels;
    for (std::size_t s = 0; s < table.samples.size(); ++s) {
      const TableSample& smp = table.samples[s];
      const TableRun& run = table.runs[smp.run];
      const std::string error = smp.error ? fmt::format("{}", *smp.error) : std::string();
      std::string flag = (s < degraded.size() && degraded[s]) ? (*degraded[s] ? "1" : "0") : "";
      if (n_attr > 0) flag += attribution_fields(smp.attribution, n_attr);
      const std::string head = fmt::format(
          "{},{},{},{},{},{:.6f},{},{},{},{},{},{}", csv_field(run.name), csv_field(run.entry),
          csv_field(run.sensors), run.seed, smp.index, smp.distance_m, smp.scans, smp.readings,
          smp.cell_updates, smp.observed_cells, smp.truth_cells, error);
      for (std::size_t i = 0; i < table.indicators.size(); ++i) {
        const TableIndicator& ind = table.indicators[i];
        const std::string name = csv_field(ind.name);
        for (std::size_t p = 0; p < ind.point_count(); ++p) {
          const std::size_t g = table.offset(i) + p;
          const std::string label = csv_field(ind.point_label(p));
          const double d2 = table.delta2(s, g);
          const std::string delta2 = std::isnan(d2) ? std::string() : fmt::format("{}", d2);
          for (std::size_t k = 0; k < table.scores.size(); ++k) {
            out.print("{},{},{},{},{},{},{},{}\n", head, name, label, to_string(table.scores[k]),
                      table.score(s, g, k), table.suspect(s, g), delta2, flag);
          }
        }
      }
    }
  } catch (const std::system_error& e) {
    throw DataError(Location{file.string()}, std::string("cannot write: ") + e.what());
  }
}

namespace {

nlohmann::json read_json(const fs::path& file) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) {
    throw DataError(Location{file.string()},
                    "not a dsconflict result folder: this file is missing or not a regular file");
  }
  std::ifstream in(file);
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw DataError(Location{file.string()}, std::string("not valid JSON: ") + e.what());
  }
}

template <typename T>
T json_get(const nlohmann::json& j, const char* key, const fs::path& file,
           const std::string& path) {
  if (!j.is_object() || !j.contains(key)) {
    throw DataError(Location{file.string()}, "missing key '" + path + key + "'");
  }
  try {
    return j.at(key).get<T>();
  } catch (const nlohmann::json::exception&) {
    throw DataError(Location{file.string()}, "key '" + path + key + "' has the wrong type");
  }
}

template <typename T>
bool parse_number(const std::string& s, T& out) {
  const char* end = s.data() + s.size();
  auto [p, ec] = std::from_chars(s.data(), end, out);
  return ec == std::errc() && p == end;
}

void read_manifest(const fs::path& file, SampleTable& t) {
  const nlohmann::json m = read_json(file);
  if (!m.is_object() || !m.contains("dsconflict_version")) {
    throw DataError(Location{file.string()}, "not a dsconflict manifest (no 'dsconflict_version')");
  }
  t.name = json_get<std::string>(m, "name", file, "");
  const auto eval = json_get<nlohmann::json>(m, "evaluation", file, "");
  for (const auto& s : json_get<std::vector<std::string>>(eval, "scores", file, "evaluation.")) {
    const auto how = try_parse_score_aggregation(s);
    if (!how) throw DataError(Location{file.string()}, "unknown conflict score '" + s + "'");
    t.scores.push_back(*how);
  }
  for (const auto& j : json_get<nlohmann::json>(m, "indicators", file, "")) {
    TableIndicator ind;
    ind.name = json_get<std::string>(j, "name", file, "indicators[].");
    ind.plugin = json_get<std::string>(j, "plugin", file, "indicators[].");
    ind.version = json_get<std::string>(j, "version", file, "indicators[].");
    ind.bounded = json_get<bool>(j, "bounded", file, "indicators[].");
    ind.swept = json_get<std::vector<std::string>>(j, "swept", file, "indicators[].");
    const auto sweep = json_get<nlohmann::json>(j, "sweep", file, "indicators[].");
    for (const std::string& p : ind.swept) {
      ind.sweep.push_back(
          json_get<std::vector<double>>(sweep, p.c_str(), file, "indicators[].sweep."));
      if (ind.sweep.back().empty()) {
        throw DataError(Location{file.string()}, "indicator '" + ind.name + "': empty sweep");
      }
    }
    ind.default_point = json_get<std::size_t>(j, "default_point", file, "indicators[].");
    t.indicators.push_back(std::move(ind));
  }
  for (const auto& j : json_get<nlohmann::json>(m, "runs", file, "")) {
    TableRun r;
    r.name = json_get<std::string>(j, "name", file, "runs[].");
    r.entry = json_get<std::string>(j, "entry", file, "runs[].");
    r.sensors = json_get<std::string>(j, "sensors", file, "runs[].");
    r.seed = json_get<std::uint64_t>(j, "seed", file, "runs[].");
    r.has_truth = json_get<bool>(j, "has_truth", file, "runs[].");
    r.distance_m = json_get<double>(j, "distance_m", file, "runs[].");
    r.scans = json_get<std::uint64_t>(j, "scans", file, "runs[].");
    r.readings = json_get<std::uint64_t>(j, "readings", file, "runs[].");
    r.cell_updates = json_get<std::uint64_t>(j, "cell_updates", file, "runs[].");
    r.clamped_updates = json_get<std::uint64_t>(j, "clamped_updates", file, "runs[].");
    r.skipped_readings = json_get<std::uint64_t>(j, "skipped_readings", file, "runs[].");
    const auto grid = json_get<nlohmann::json>(j, "grid", file, "runs[].");
    r.width = json_get<int>(grid, "width", file, "runs[].grid.");
    r.height = json_get<int>(grid, "height", file, "runs[].grid.");
    r.final_suspect = json_get<std::vector<std::uint32_t>>(j, "final_suspect", file, "runs[].");
    if (r.final_suspect.size() != t.indicators.size()) {
      throw DataError(Location{file.string()},
                      "run '" + r.name + "': final_suspect does not list every indicator");
    }
    const auto samples = json_get<std::size_t>(j, "samples", file, "runs[].");
    for (std::size_t k = 0; k < samples; ++k) {
      TableSample s;
      s.run = t.runs.size();
      s.index = static_cast<int>(k);
      t.samples.push_back(s);
    }
    t.runs.push_back(std::move(r));
  }
  if (m.contains("attribution")) {
    const auto a = json_get<nlohmann::json>(m, "attribution", file, "");
    t.attribution_sensors = json_get<std::vector<std::string>>(a, "sensors", file, "attribution.");
  }
}

// A number field that may be empty (NaN).
bool parse_or_nan(const std::string& s, double& out) {
  if (s.empty()) {
    out = std::nan("");
    return true;
  }
  return parse_number(s, out);
}

// samples.csv being read row by row; line_no is the line of `line`, for
// messages.
struct SamplesCsv {
  std::string file;
  std::ifstream in;
  std::string line;
  int line_no = 1;

  [[noreturn]] void fail(const std::string& what) const {
    throw DataError(Location{file, line_no}, what);
  }
};

// Opens `file` and checks that its first line is `expected` (the header of
// this version and these attribution sensors).
SamplesCsv open_samples_csv(const fs::path& file, const std::string& expected) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) {
    throw DataError(Location{file.string()}, "missing or not a regular file");
  }
  SamplesCsv csv{file.string(), std::ifstream(file), {}, 1};
  if (!std::getline(csv.in, csv.line) || csv.line != expected) {
    throw DataError(
        Location{file.string(), 1},
        "not the samples.csv header of this dsconflict version: expected '" + expected + "'");
  }
  return csv;
}

// The next row of `csv` split into `f`; fails unless it exists and has
// `n_fields` fields.
void read_row(SamplesCsv& csv, std::size_t n_fields, std::vector<std::string>& f) {
  ++csv.line_no;
  if (!std::getline(csv.in, csv.line)) {
    csv.fail("the file ends early (manifest.json lists more samples)");
  }
  if (!split_csv(csv.line, f) || f.size() != n_fields) {
    csv.fail(fmt::format("expected {} fields", n_fields));
  }
}

// Fails unless row `f` is the one of `run`, sample `index`, indicator `ind`
// at point `label` and score `how` (the order write_samples_csv writes).
void check_row_key(const SamplesCsv& csv, const std::vector<std::string>& f, const TableRun& run,
                   int index, const TableIndicator& ind, const std::string& label,
                   ScoreAggregation how) {
  if (f[0] != run.name || f[12] != ind.name || f[13] != label || f[14] != to_string(how) ||
      f[4] != std::to_string(index)) {
    csv.fail("expected the row of run '" + run.name + "', sample " + std::to_string(index) + ", " +
             ind.name + " " + label + ", " + std::string(to_string(how)) +
             " (rows are in the order dsconflict writes them)");
  }
}

// The attribution columns of row `f` (self, score, blamed per sensor, then
// cross, undecided, advice, advice_error) into `a`; false if one is not a
// number.
bool parse_attribution_fields(const std::vector<std::string>& f, std::size_t n_attr,
                              TableAttribution& a) {
  bool ok = true;
  a.self.assign(n_attr, 0.0);
  a.score.assign(n_attr, 0.0);
  a.blamed.assign(n_attr, 0.0);
  for (std::size_t q = 0; q < n_attr; ++q) {
    ok = ok && parse_or_nan(f[19 + 3 * q], a.self[q]) && parse_or_nan(f[20 + 3 * q], a.score[q]) &&
         parse_or_nan(f[21 + 3 * q], a.blamed[q]);
  }
  const std::size_t b = 19 + 3 * n_attr;
  ok = ok && parse_or_nan(f[b], a.cross) && parse_or_nan(f[b + 1], a.undecided) &&
       parse_or_nan(f[b + 3], a.advice_error);
  a.advice = f[b + 2];
  return ok;
}

// The per-sample columns of row `f` (distance_m to error, and the
// attribution columns when n_attr > 0) into `smp`; false if one is not a
// number.
bool parse_sample_fields(const std::vector<std::string>& f, std::size_t n_attr, TableSample& smp) {
  bool ok = parse_number(f[5], smp.distance_m) && parse_number(f[6], smp.scans) &&
            parse_number(f[7], smp.readings) && parse_number(f[8], smp.cell_updates) &&
            parse_number(f[9], smp.observed_cells) && parse_number(f[10], smp.truth_cells);
  if (!f[11].empty()) {
    double e = 0.0;
    ok = ok && parse_number(f[11], e);
    smp.error = e;
  }
  if (n_attr > 0) {
    const bool attribution_ok = parse_attribution_fields(f, n_attr, smp.attribution);
    ok = ok && attribution_ok;
  }
  return ok;
}

// The per-point columns of row `f` into table `t` at sample `s`, point `g`,
// score `k`: conflict_score, and for the first score suspect_cells, delta2.
void parse_point_fields(const SamplesCsv& csv, const std::vector<std::string>& f, SampleTable& t,
                        std::size_t s, std::size_t g, std::size_t k) {
  double score = 0.0;
  if (!parse_number(f[15], score)) csv.fail("conflict_score is not a number");
  t.score(s, g, k) = score;
  if (k == 0) {
    if (!parse_number(f[16], t.suspect(s, g))) csv.fail("suspect_cells is not a count");
    if (!f[17].empty() && !parse_number(f[17], t.delta2(s, g))) {
      csv.fail("delta2 is not a number");
    }
  }
}

// The rows of sample `s` of `t` (every indicator × point × score, in the
// order written); its first row also gives the sample's own columns.
void read_sample_rows(SamplesCsv& csv, SampleTable& t, std::size_t s, std::size_t n_fields,
                      std::vector<std::string>& f) {
  TableSample& smp = t.samples[s];
  const TableRun& run = t.runs[smp.run];
  const std::size_t n_attr = t.attribution_sensors.size();
  bool first = true;
  for (std::size_t i = 0; i < t.indicators.size(); ++i) {
    const TableIndicator& ind = t.indicators[i];
    for (std::size_t p = 0; p < ind.point_count(); ++p) {
      const std::size_t g = t.offset(i) + p;
      const std::string label = ind.point_label(p);
      for (std::size_t k = 0; k < t.scores.size(); ++k) {
        read_row(csv, n_fields, f);
        check_row_key(csv, f, run, smp.index, ind, label, t.scores[k]);
        if (first) {
          first = false;
          if (!parse_sample_fields(f, n_attr, smp)) csv.fail("a sample field is not a number");
        }
        parse_point_fields(csv, f, t, s, g, k);
      }
    }
  }
}

}  // namespace

SampleTable read_sample_table(const fs::path& dir) {
  SampleTable t;
  read_manifest(dir / "manifest.json", t);
  t.allocate();
  SamplesCsv csv = open_samples_csv(dir / "samples.csv", header(t.attribution_sensors));
  const std::size_t n_attr = t.attribution_sensors.size();
  const std::size_t n_fields = 19 + (n_attr > 0 ? 3 * n_attr + 4 : 0);
  std::vector<std::string> f;
  for (std::size_t s = 0; s < t.samples.size(); ++s) read_sample_rows(csv, t, s, n_fields, f);
  if (std::getline(csv.in, csv.line) && !csv.line.empty()) {
    ++csv.line_no;
    csv.fail("more rows than manifest.json lists samples");
  }
  return t;
}

}  // namespace dsc
