// The sample table: everything a run measured at its sample points, and the
// one type that the run, the analysis, the report and compare share
// (docs/evaluation.md). It holds what `samples.csv` and `manifest.json` of a
// result folder hold — no plugin, no config — so a result folder can be
// analysed again without the plugins that produced it.
//
// Layout: one TableSample per run × sample point (runs in order, samples in
// order within a run); per sample, one value per *global point* (the points of
// every indicator laid end to end, indicator by indicator, each indicator's
// points in sweep order, its last swept parameter varying fastest) and, for
// the score, per aggregation.
#pragma once

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "dsc/score.hpp"

namespace dsc {

// An indicator as the results know it.
struct TableIndicator {
  std::string name;                        // label in outputs (config name)
  std::string plugin;                      // plugin name
  std::string version;                     // plugin version
  bool bounded = false;                    // conflict score bounded: best correlation = largest |r|
  std::vector<std::string> swept;          // swept parameter names, schema order
  std::vector<std::vector<double>> sweep;  // the values of each swept parameter
  std::size_t default_point = 0;

  [[nodiscard]] std::size_t point_count() const;
  // The values of point i (last parameter fastest).
  [[nodiscard]] std::vector<double> point(std::size_t i) const;
  // "threshold=0.25;size=50" (format_point()).
  [[nodiscard]] std::string point_label(std::size_t i) const;
};

// "a=v1;b=v2" with each value as an ostream prints a double (6 significant
// digits), the label of a point in every output file.
[[nodiscard]] std::string format_point(const std::vector<std::string>& names,
                                       const std::vector<double>& values);

struct TableRun {
  std::string name;     // e.g. "narrow-s3-laser"
  std::string entry;    // run entry of the config, the *environment* (e.g. "narrow")
  std::string sensors;  // "laser", or "sonar+laser" when fused
  std::uint64_t seed = 0;
  bool has_truth = false;
  double distance_m = 0.0;  // travel replayed
  std::uint64_t scans = 0;
  std::uint64_t readings = 0;
  std::uint64_t cell_updates = 0;
  std::uint64_t clamped_updates = 0;
  std::uint64_t skipped_readings = 0;
  int width = 0, height = 0;  // grid cells
  // Suspect cells of each indicator at its default point, final state.
  std::vector<std::uint32_t> final_suspect;
};

// The attribution columns of one sample (docs/attribution.md), one value per
// SampleTable::attribution_sensors entry; NaN where the sensor is not in the
// run or the run has no attribution (one sensor), written as empty fields.
struct TableAttribution {
  std::vector<double> self;         // self-conflict Σ S_s
  std::vector<double> score;        // attribution score (Σ over the run's sensors = 1)
  std::vector<double> blamed;       // cells of regions that blame the sensor
  double cross = std::nan("");      // cross-conflict Σ X
  double undecided = std::nan("");  // cells of undecided regions
  std::string advice;               // "laser", "sonar+laser": the sensors to map with; empty: none
  double advice_error = std::nan("");  // Error of the advised map
};

struct TableSample {
  std::size_t run = 0;  // index into SampleTable::runs
  int index = 0;        // sample index within the run
  double distance_m = 0.0;
  std::uint64_t scans = 0;
  std::uint64_t readings = 0;
  std::uint64_t cell_updates = 0;
  std::uint64_t observed_cells = 0;
  std::uint64_t truth_cells = 0;
  std::optional<double> error;   // Eq. 2; none without a truth map
  TableAttribution attribution;  // when SampleTable::attribution_sensors is not empty
};

class SampleTable {
 public:
  std::string name;                      // the experiment's name
  std::vector<ScoreAggregation> scores;  // aggregations, primary first
  std::vector<TableRun> runs;
  std::vector<TableIndicator> indicators;
  std::vector<TableSample> samples;
  // Attribution on (config `attribution`): the config's sensors, in order,
  // each with its columns in samples.csv; empty: attribution off, no columns.
  std::vector<std::string> attribution_sensors;

  // Sizes the value arrays for the current samples, indicators and scores
  // (scores 0, suspect 0, Δ² none). Call after filling those three.
  void allocate();

  [[nodiscard]] std::size_t point_count() const noexcept { return points_; }
  [[nodiscard]] std::size_t offset(std::size_t indicator) const { return offsets_[indicator]; }
  // The indicator of a global point.
  [[nodiscard]] std::size_t indicator_of(std::size_t point) const;

  [[nodiscard]] double& score(std::size_t sample, std::size_t point, std::size_t k) {
    return score_[(sample * points_ + point) * scores.size() + k];
  }
  [[nodiscard]] double score(std::size_t sample, std::size_t point, std::size_t k) const {
    return score_[(sample * points_ + point) * scores.size() + k];
  }
  [[nodiscard]] std::uint32_t& suspect(std::size_t sample, std::size_t point) {
    return suspect_[sample * points_ + point];
  }
  [[nodiscard]] std::uint32_t suspect(std::size_t sample, std::size_t point) const {
    return suspect_[sample * points_ + point];
  }
  // Baddeley Δ² of the point's conflict map against the binarized error
  // image; NaN when the sample has no truth map.
  [[nodiscard]] double& delta2(std::size_t sample, std::size_t point) {
    return delta2_[sample * points_ + point];
  }
  [[nodiscard]] double delta2(std::size_t sample, std::size_t point) const {
    return delta2_[sample * points_ + point];
  }

  // The first sample of each run, plus samples.size() at the end.
  [[nodiscard]] std::vector<std::size_t> run_starts() const;

 private:
  std::size_t points_ = 0;
  std::vector<std::size_t> offsets_;
  std::vector<double> score_;
  std::vector<std::uint32_t> suspect_;
  std::vector<double> delta2_;
};

// The table restricted to the samples `keep` (indices into table.samples,
// ascending, no repeats): their values, and the runs they belong to (runs
// without a kept sample are dropped; run indices renumbered). Used to analyse
// a subset (one environment, the samples two folders share).
[[nodiscard]] SampleTable select_samples(const SampleTable& table,
                                         const std::vector<std::size_t>& keep);

// CSV text shared by every file of a result folder: a field quoted (RFC
// 4180) when it holds a comma, quote or line break; a value as the shortest
// text that reads back to the same double, empty when undefined.
[[nodiscard]] std::string csv_field(const std::string& s);
[[nodiscard]] std::string csv_value(const std::optional<double>& v);

// samples.csv: one row per run × sample × indicator × point × aggregation,
// in table order, with the `degraded` flag of each sample (1/0, empty without
// Error) and, when attribution is on, the sample's attribution columns after
// it (self_conflict_<s>, attribution_<s>, blamed_cells_<s> per sensor, then
// cross_conflict, undecided_cells, advice, advice_error). Doubles are written as the shortest text
// that reads back to the same value, so a table read back is identical. Throws DataError naming the
// file.
void write_samples_csv(const std::filesystem::path& file, const SampleTable& table,
                       const std::vector<std::optional<bool>>& degraded);

// Reads a result folder's manifest.json and samples.csv back into a table
// (with the attribution columns when manifest.json has `attribution`).
// Throws DataError naming the file (and line) when the folder is not a
// dsconflict result folder or its files do not match.
[[nodiscard]] SampleTable read_sample_table(const std::filesystem::path& dir);

}  // namespace dsc
