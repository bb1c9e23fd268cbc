// Working state of one run shared by its steps (replay.cpp, sampler.cpp,
// run_images.cpp). Internal to core.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "dsc/attribution.hpp"
#include "dsc/beam_neighbours.hpp"
#include "dsc/config.hpp"
#include "dsc/eval/baddeley.hpp"
#include "dsc/experiment.hpp"
#include "dsc/fusion_grid.hpp"
#include "dsc/indicator.hpp"
#include "dsc/map_io.hpp"
#include "dsc/resolved_plugins.hpp"
#include "dsc/sensor_model.hpp"

namespace dsc::detail {

// One indicator of a run: the plugin's object, its resolved use, and the map
// and point buffers reused by every evaluate().
struct IndicatorState {
  std::unique_ptr<Indicator> indicator;
  const ResolvedPlugin* plugin = nullptr;
  IndicatorMap map;
  std::vector<double> point;

  // Evaluates point p into `map`.
  void evaluate(std::size_t p) {
    plugin->point(p, point);
    indicator->evaluate(ParamPoint{point}, map);
  }
};

// Takes the samples of one run: Error, and for every indicator and point the
// conflict scores, suspect cells and Δ² against the binarized error image.
// Buffers are sized once; a sample allocates only its result vectors.
class Sampler {
 public:
  Sampler(const EvaluationConfig& evaluation, const GridGeometry& geometry, const LabelMap* truth);

  // The sample of the grid's current state; counters (travel, scans, ...) are
  // filled by the caller.
  [[nodiscard]] Sample take(int index, const FusionGrid& grid,
                            std::vector<IndicatorState>& indicators);

 private:
  const EvaluationConfig& evaluation_;
  GridGeometry geometry_;
  const LabelMap* truth_;
  std::vector<float> error_;
  std::vector<std::uint8_t> counted_;
  std::vector<std::uint8_t> error_mask_;  // the binarized error image
  eval::Baddeley baddeley_;
};

// Rasterizes every valid beam of a scan (posed by scan.robot) into the grid;
// the records of the scan's updates in records[0, n), n returned, or none
// when `records` is null (nothing reads them: no indicator, no attribution;
// the grid's states are the same bits either way). With `eventful_only`,
// only the eventful updates' records (FusionGrid::apply_eventful_into: the
// same records with the quiet ones left out); not with `shadows`, which
// read every record. `records` has room for
// every update of the scan: device.beams.size() × model.max_cells_per_reading()
// (sized once, so nothing is zeroed per reading). Counts readings,
// skipped readings and cell updates in `result`. The neighbouring returns of
// each beam (Reading::prev_end/next_end) come from `ends`, computed once per
// scan. With `shadows`, each reading's evidence also goes into its sensor's
// shadow state (attribution, docs/attribution.md): one branch per reading.
// Used by the replay and by the reference maps.
std::size_t integrate_scan(const Scan& scan, const Device& device, int sensor,
                           const SensorModel& model, std::uint32_t& reading_index,
                           std::vector<CellEvidence>& evidence, BeamEnds& ends, FusionGrid& grid,
                           std::span<CellUpdate> records, RunResult& result,
                           ShadowStates* shadows = nullptr, bool eventful_only = false);

// The state of one run between two scans (DESIGN §6): the grid, the sensor
// models bound to it, the indicators, the shadow states (attribution on and
// ≥ 2 sensors), the truth map, the sampler and the per-scan buffers, all
// sized once. What a scan does to the state and what a sample reads from it
// are here once, for the batch replay (run_job, replay.cpp) and the online
// monitor (dsc::Monitor, monitor.cpp). `config`, `plugins` and `devices`
// must outlive it. Not movable: the sampler points into it.
class RunReplay {
 public:
  // The truth map of the run on its grid, or nothing.
  using TruthFn = std::function<std::optional<LabelMap>(const GridGeometry&)>;

  // The run `job` of `config` whose first mapping pose is `start` (the grid:
  // run_geometry()); `devices` are the scan source's. Creates the sensor
  // models and indicators from `plugins` (resolved from `config`).
  RunReplay(const Config& config, const ResolvedPlugins& plugins, const RunJob& job,
            const std::vector<Device>& devices, Point2 start, const TruthFn& truth);
  RunReplay(const RunReplay&) = delete;
  RunReplay& operator=(const RunReplay&) = delete;

  // Counts one scan in result.scans and, if its device feeds a sensor of the
  // run, integrates it (integrate_scan) and lets every indicator observe its
  // updates (one virtual call per indicator): only the eventful ones when
  // eventful_only(). Throws DataError at
  // {source, scan.source_line} for a device index out of range or a scan
  // whose range count is not the device's beam count. Allocates nothing.
  void add_scan(const Scan& scan, RunResult& result, std::string_view source);

  // The sample of the current state (Sampler::take, attribution), with the
  // counters of `result` (distance, scans, readings, cell updates).
  [[nodiscard]] Sample take_sample(int index, const RunResult& result);

  [[nodiscard]] const GridGeometry& geometry() const noexcept { return geometry_; }
  [[nodiscard]] const FusionGrid& grid() const noexcept { return grid_; }
  [[nodiscard]] const std::optional<LabelMap>& truth() const noexcept { return truth_; }
  [[nodiscard]] std::vector<IndicatorState>& indicators() noexcept { return indicators_; }
  [[nodiscard]] bool attributing() const noexcept { return attributing_; }
  // The indicators observe only the eventful updates: every indicator's
  // observed() is Observed::kEventfulUpdates, there is at least one, and the
  // attribution is off.
  [[nodiscard]] bool eventful_only() const noexcept { return eventful_only_; }
  [[nodiscard]] const ShadowStates& shadows() const noexcept { return shadows_; }
  // Per device: the index of the sensor (in RunJob::sensors) it feeds, or -1.
  [[nodiscard]] const std::vector<int>& device_sensor() const noexcept { return device_sensor_; }

 private:
  const Config& config_;
  const std::vector<Device>& devices_;
  GridGeometry geometry_;
  std::vector<std::unique_ptr<SensorModel>> models_;  // one per sensor of the job
  std::vector<int> device_sensor_;
  std::vector<IndicatorState> indicators_;
  std::optional<LabelMap> truth_;
  std::size_t max_cells_ = 0;         // largest rasterize() buffer of the models
  std::size_t max_scan_updates_ = 0;  // most cell updates one scan can make
  FusionGrid grid_;
  bool attributing_ = false;
  bool eventful_only_ = false;
  ShadowStates shadows_;
  Sampler sampler_;
  std::vector<CellEvidence> evidence_;  // every model's rasterize() buffer
  std::vector<CellUpdate> updates_;     // one scan's records: max_scan_updates_ slots
  BeamEnds beam_ends_;
  std::uint32_t reading_index_ = 0;
};

// The attribution of a sample (Sample::attribution): the rule on the shadow
// states, the advice, and the Error of the advised map (`fused_error`, the
// fused map's, when the advice is every sensor).
[[nodiscard]] SampleAttribution sample_attribution(const AttributionResult& result,
                                                   const ShadowStates& shadows,
                                                   const LabelMap* truth,
                                                   std::optional<double> fused_error);

// blame_<sensor>.png per sensor and cross_conflict.png (docs/maps.md).
void write_attribution_images(const std::filesystem::path& dir, const GridGeometry& geometry,
                              const AttributionResult& result,
                              const std::vector<std::string>& sensor_names,
                              const std::optional<LabelMap>& truth);

// Writes the pictures and maps of a run's final state into `dir`: the grid,
// truth, error image, each indicator's conflict map at its default point and
// at the points of output.maps_at.
void write_final_images(const std::filesystem::path& dir, const RunOptions& options,
                        const OutputConfig& output, const FusionGrid& grid,
                        const std::optional<LabelMap>& truth,
                        std::vector<IndicatorState>& indicators);

// The suspect cells of every point of every indicator, final state
// (RunResult::final_maps).
[[nodiscard]] std::vector<std::vector<std::vector<std::uint32_t>>> final_maps(
    std::vector<IndicatorState>& indicators);

}  // namespace dsc::detail
