// Experiments (docs/design.md §6): runs, the sampling schedule, sweeps and results.
//
// A *run* (RunJob) is one scan source (a log, or a world + seed) replayed
// with one sensor — or with several fused into one grid — into a fresh fusion
// grid, observed by every configured indicator. Every `every_m` metres of
// travel after the first `first_m` the state is *sampled*: the map Error
// against the truth map (if any) and, for every indicator and every point of
// its sweep, the conflict score and the number of suspect cells. The sweep is
// evaluated on the accumulated state; no data is replayed.
//
// Runs are independent and run in parallel; each run's result depends only on
// its inputs, so results are identical for any number of threads.
#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dsc/analysis.hpp"
#include "dsc/attribution.hpp"
#include "dsc/config.hpp"
#include "dsc/error.hpp"
#include "dsc/map_io.hpp"
#include "dsc/sample_table.hpp"
#include "dsc/scan.hpp"

namespace dsc {

struct ResolvedPlugins;  // dsc/resolved_plugins.hpp

// How runs get their scans and truth maps. The CLI wires in the log readers
// and the simulator; tests may pass their own.
struct RunInputs {
  // Opens the scans of a run entry (seed: the world seed; 0 for logs).
  std::function<std::unique_ptr<ScanSource>(const RunConfig&, std::uint64_t seed)> open_source;
  // The truth map of a run entry on the run's grid, if it has one.
  std::function<std::optional<LabelMap>(const RunConfig&, std::uint64_t seed, const GridGeometry&)>
      truth;
  // The geometry of an entry's truth map as given (before resampling), for
  // the check that it covers every run's grid (plan_runs). Empty, or nothing
  // for an entry: not checked (a world's own truth map is drawn on the grid).
  std::function<std::optional<GridGeometry>(const RunConfig&)> truth_geometry;
  // The number of scans a run entry's source is expected to deliver, cheap
  // to compute (no replay): what balances shards by work (shard.hpp). Empty,
  // or ≤ 0 for an entry: unknown, every such run counts alike.
  std::function<double(const RunConfig&, std::uint64_t seed)> expected_scans;
};

// What a run of a real-data study takes from its entry's log
// (docs/real-data.md, pose_variants.hpp): a piece of it, with which poses.
struct RunVariant {
  bool active = false;         // false: the source as it is (every entry that is not a study)
  int segment = -1;            // segment index in the log, -1 = the whole log
  std::size_t first_scan = 0;  // the scans [first_scan, end_scan) of the source
  std::size_t end_scan = 0;
  PoseMode poses = PoseMode::kLog;
  std::optional<double> severity;  // odometry noise (α = severity × alpha); none = no noise key
  std::uint64_t noise_seed = 0;    // seed of the noise (Rng), from the config seed and the name
};

struct RunJob {
  std::size_t entry = 0;  // index into Config::runs
  std::string name;       // e.g. "narrow-s3-sonar", "csail-seg03-odometry-laser"
  std::uint64_t seed = 0;
  std::vector<std::size_t> sensors;  // indices into Config::sensors
  RunVariant variant;
};

// Expands the run entries into jobs: seeds × (each sensor, or all fused);
// a real-data study entry (RunConfig::is_study) expands into segments × pose
// modes × severities × sensors (docs/real-data.md). Opens each source once
// to learn its devices (a study entry's whole log). Throws ConfigError if a
// listed sensor's device is missing from the source, if the expansion has
// more than kMaxRuns runs, or if an entry's truth map (truth_geometry) does
// not cover a run's grid — all before any replay.
[[nodiscard]] std::vector<RunJob> plan_runs(const Config& config, const RunInputs& inputs);

// The grid of a run whose first mapping pose is `start`: config.grid, centred
// on grid.centre or on `start`. For a real-data study entry
// (RunConfig::is_study) the origin is moved to the nearest multiple of the
// resolution, so that the runs' cells and the reference map's coincide
// (resample() is then exact).
[[nodiscard]] GridGeometry run_geometry(const Config& config, const RunConfig& entry, Point2 start);

// One indicator at one sample, every point of its sweep.
struct IndicatorSample {
  // Conflict score of point p under aggregation k (EvaluationConfig::scores)
  // at score[p · scores + k].
  std::vector<double> score;
  std::vector<std::uint32_t> suspect;  // suspect cells, one per sweep point
  // Baddeley Δ² of each point's conflict map against the binarized error
  // image (paper Eq. 6); empty when the run has no truth map.
  std::vector<double> delta2;
};

// What attribution (docs/attribution.md) says of one sample of a run with
// at least two sensors: per sensor of the run (RunJob::sensors order).
struct SampleAttribution {
  std::vector<double> self;            // Σ_c S_s(c), self-conflict
  std::vector<double> score;           // attribution score, Σ = 1 (0s: no conflict)
  std::vector<std::uint64_t> blamed;   // cells of regions blaming s
  double cross = 0.0;                  // Σ_c X(c), cross-conflict
  std::uint64_t undecided = 0;         // cells of undecided regions
  std::vector<std::size_t> advice;     // the sensors to map with from here on
  std::optional<double> advice_error;  // Error of that map (Eq. 2), with a truth map
};

struct Sample {
  int index = 0;
  double distance_m = 0.0;  // travel when the sample was taken
  std::uint64_t scans = 0;
  std::uint64_t readings = 0;
  std::uint64_t cell_updates = 0;
  std::uint64_t observed_cells = 0;              // cells updated at least once
  std::optional<double> error;                   // Eq. 2, if the run has a truth map
  std::uint64_t truth_cells = 0;                 // cells counted by Error
  std::vector<IndicatorSample> indicators;       // parallel to ResolvedPlugins::indicators
  std::optional<SampleAttribution> attribution;  // config.attribution on, ≥ 2 sensors
};

struct RunResult {
  RunJob job;
  GridGeometry geometry;
  std::vector<Sample> samples;
  double distance_m = 0.0;  // total travel replayed
  std::uint64_t scans = 0;
  std::uint64_t readings = 0;
  std::uint64_t cell_updates = 0;
  std::uint64_t clamped_updates = 0;
  std::uint64_t skipped_readings = 0;  // invalid ranges (below min range, not finite)
  bool has_truth = false;
  // Suspect cells of each indicator at its default point, final state.
  std::vector<std::uint32_t> final_suspect;
  // The suspect cells (indices) of every point of every indicator, final
  // state; kept only when the run writes images (RunOptions), for the maps at
  // the analysis' best points (write_best_maps).
  std::vector<std::vector<std::vector<std::uint32_t>>> final_maps;
  double seconds = 0.0;  // wall time of the run (informational, not in results)
  // Attribution's final state against the truth (attribution on, ≥ 2
  // sensors, a truth map): attribution.csv and attribution.md.
  std::optional<AttributionOutcome> attribution;
};

// Where a run is, for progress displays.
struct RunProgress {
  const RunJob* job = nullptr;
  double distance_m = 0.0;
  std::uint64_t scans = 0;
  int samples = 0;        // samples taken so far
  bool finished = false;  // the run has ended (failed: with an error)
  bool failed = false;
  double seconds = 0.0;  // wall time since the run started
};

struct RunOptions {
  int jobs = 0;  // worker threads; 0 = all cores
  // Called about once a second during each run and once when it ends (with
  // finished = true), from the worker threads, possibly several at once: it
  // must be thread-safe. Empty: no progress reports. Core prints nothing.
  std::function<void(const RunProgress&)> progress;
  // Where each run writes its pictures and maps (a folder per run), or empty.
  std::filesystem::path image_dir;
  bool images = true;
  bool maps = true;
  // If set and it becomes true, runs stop at their next scan by throwing
  // dsc::Interrupted (the CLI sets it from SIGINT/SIGTERM).
  const std::atomic<bool>* cancel = nullptr;
};

// Thrown by a run that was cancelled through RunOptions::cancel.
class Interrupted : public Error {
 public:
  Interrupted();
  ~Interrupted() override;
};

// Replays one job. Writes images/maps of the final state into
// options.image_dir / job.name if set.
[[nodiscard]] RunResult run_job(const Config& config, const ResolvedPlugins& plugins,
                                const RunInputs& inputs, const RunJob& job,
                                const RunOptions& options);

// Runs all jobs in parallel (results in job order).
[[nodiscard]] std::vector<RunResult> run_all(const Config& config, const ResolvedPlugins& plugins,
                                             const RunInputs& inputs,
                                             const std::vector<RunJob>& jobs,
                                             const RunOptions& options);

// "conflict_<indicator>_<point>.png", the point's ';' as '_' (e.g.
// conflict_area_threshold=0.25_size=50.png).
[[nodiscard]] std::string conflict_map_file(const std::string& indicator,
                                            const std::string& point_label);

// After the analysis: each run's conflict map of each indicator at its best
// isolation point (smallest mean Δ², primary score), final state, as
// image_dir/<run>/conflict_<indicator>_best.png. Needs RunResult::final_maps.
void write_best_maps(const std::filesystem::path& image_dir, const Config& config,
                     const RunInputs& inputs, const std::vector<RunResult>& results,
                     const SampleTable& table, const Analysis& analysis);

// The same for one run folder `dir` from the run's final suspect cells
// (final_maps[indicator][point], ascending cell indices) and truth map (or
// null): what write_best_maps and the merge of sharded runs draw with.
void write_run_best_maps(const std::filesystem::path& dir, const GridGeometry& geometry,
                         const std::vector<std::vector<std::vector<std::uint32_t>>>& final_maps,
                         const LabelMap* truth, const SampleTable& table, const Analysis& analysis);

// The sample table of a finished experiment (sample_table.hpp).
[[nodiscard]] SampleTable make_sample_table(const Config& config, const ResolvedPlugins& plugins,
                                            const std::vector<RunResult>& results);

// Attribution on: attribution.csv (one row per run with a truth map and per
// region of its final state: own-map Errors, which sensor the truth blames,
// the rule, the baselines; per-cell counts) and attribution.md (how often the
// rule and the baselines are right, per environment and overall; per-cell
// precision and recall). docs/attribution.md.
void write_attribution_files(const std::filesystem::path& dir, const Config& config,
                             const std::vector<RunResult>& results);
// attribution.md's text.
[[nodiscard]] std::string format_attribution_accuracy(const Config& config,
                                                      const std::vector<RunResult>& results);

// Writes the result folder: config.yaml (copy), manifest.json, samples.csv,
// and the analysis (points.csv, summary.csv, summary.md: write_analysis());
// the per-run image folders are already in `dir`/runs. Used by the CLI on a
// temporary folder that it renames at the end (no half-written result folder
// is ever left under the final name). Returns the table and its analysis
// (the CLI prints the tables and writes the report from them).
struct WrittenResults {
  SampleTable table;
  Analysis analysis;
};
WrittenResults write_results(const std::filesystem::path& dir, const Config& config,
                             const ResolvedPlugins& plugins, const std::vector<RunResult>& results);

}  // namespace dsc
