// Working state of one run shared by its steps (replay.cpp, sampler.cpp,
// run_images.cpp). Internal to core.
#pragma once

#include <memory>
#include <optional>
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
  Sampler(const EvaluationConfig& evaluation, const GridGeometry& geometry,
          const LabelMap* truth);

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
// the updates of the scan in `updates` (cleared first); counts readings,
// skipped readings and cell updates in `result`. The neighbouring returns of
// each beam (Reading::prev_end/next_end) come from `ends`, computed once per
// scan. With `shadows`, each reading's evidence also goes into its sensor's
// shadow state (attribution, docs/attribution.md): one branch per reading.
// Used by the replay and by the reference maps.
void integrate_scan(const Scan& scan, const Device& device, int sensor, const SensorModel& model,
                    std::uint32_t& reading_index, std::vector<CellEvidence>& evidence,
                    BeamEnds& ends, FusionGrid& grid, std::vector<CellUpdate>& updates,
                    RunResult& result, ShadowStates* shadows = nullptr);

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
