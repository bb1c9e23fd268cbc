// Replaying one run (docs/design.md §6): set up the grid, sensor models and
// indicators, feed every scan through the models into the fusion grid and
// the indicators, and sample the state at the sampling schedule's distances.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <span>

#include "dsc/beam_neighbours.hpp"
#include "dsc/error.hpp"
#include "dsc/pose_variants.hpp"
#include "dsc/resolved_plugins.hpp"
#include "run_state.hpp"

namespace dsc {

Interrupted::Interrupted() : Error("interrupted") {}
Interrupted::~Interrupted() = default;

namespace {

using Clock = std::chrono::steady_clock;

}  // namespace

// run_state.hpp has the contract.
detail::RunReplay::RunReplay(const Config& config, const ResolvedPlugins& plugins,
                             const RunJob& job, const std::vector<Device>& devices, Point2 start,
                             const TruthFn& truth)
    : config_(config),
      devices_(devices),
      geometry_(run_geometry(config, config.runs[job.entry], start)),
      truth_(truth ? truth(geometry_) : std::nullopt),
      grid_(geometry_),
      attributing_(config.attribution.enabled && job.sensors.size() >= 2),
      shadows_(attributing_ ? ShadowStates(job.sensors.size(), geometry_.cell_count())
                            : ShadowStates()),
      sampler_(config.evaluation, geometry_, truth_ ? &*truth_ : nullptr) {
  IndicatorContext context;
  context.geometry = geometry_;
  context.update_counts = grid_.update_counts();
  device_sensor_.assign(devices.size(), -1);
  for (std::size_t k = 0; k < job.sensors.size(); ++k) {
    const SensorConfig& sc = config.sensors[job.sensors[k]];
    const ResolvedPlugin& rp = plugins.sensors[job.sensors[k]];
    std::unique_ptr<SensorModel> model = rp.plugin->create_sensor(rp.fixed);
    model->bind(geometry_);
    SensorTraits traits = model->traits();
    if (sc.update_rate_hz) traits.update_rate_hz = *sc.update_rate_hz;
    context.sensors.push_back(traits);
    max_cells_ = std::max(max_cells_, model->max_cells_per_reading());
    for (std::size_t d = 0; d < devices.size(); ++d) {
      if (devices[d].name == sc.device) device_sensor_[d] = static_cast<int>(k);
    }
    models_.push_back(std::move(model));
  }
  // Beams × the cells one reading of its model can touch, over the devices
  // this run reads.
  for (std::size_t d = 0; d < devices.size(); ++d) {
    if (device_sensor_[d] < 0) continue;
    const SensorModel& m = *models_[static_cast<std::size_t>(device_sensor_[d])];
    max_scan_updates_ =
        std::max(max_scan_updates_, devices[d].beams.size() * m.max_cells_per_reading());
  }

  indicators_.resize(plugins.indicators.size());
  for (std::size_t i = 0; i < indicators_.size(); ++i) {
    const ResolvedPlugin& rp = plugins.indicators[i];
    indicators_[i].plugin = &rp;
    indicators_[i].indicator = rp.plugin->create_indicator(rp.fixed);
    IndicatorContext ctx = context;
    ctx.sweep = rp.sweep;
    indicators_[i].indicator->reset(ctx);
  }
  // Only the eventful records when every indicator needs only those and the
  // attribution (which reads every record: ShadowStates::apply) is off.
  eventful_only_ =
      !attributing_ && !indicators_.empty() &&
      std::all_of(indicators_.begin(), indicators_.end(), [](const IndicatorState& st) {
        return st.indicator->observed() == Observed::kEventfulUpdates;
      });
  evidence_.resize(max_cells_);
  updates_.resize(max_scan_updates_);
}

void detail::RunReplay::add_scan(const Scan& scan, RunResult& result, std::string_view source) {
  if (scan.device >= devices_.size()) {
    throw DataError(Location{std::string(source), static_cast<int>(scan.source_line)},
                    "scan of unknown device " + std::to_string(scan.device));
  }
  const int sensor = device_sensor_[scan.device];
  ++result.scans;
  if (sensor < 0) return;
  const Device& device = devices_[scan.device];
  if (scan.ranges.size() != device.beams.size()) {
    throw DataError(Location{std::string(source), static_cast<int>(scan.source_line)},
                    "scan has " + std::to_string(scan.ranges.size()) + " ranges, device '" +
                        device.name + "' has " + std::to_string(device.beams.size()) + " beams");
  }
  // Records only when something reads them (an indicator, the attribution);
  // the grid is the same bits either way.
  const bool records = !indicators_.empty() || attributing_;
  const std::size_t n = integrate_scan(
      scan, device, sensor, *models_[static_cast<std::size_t>(sensor)], reading_index_, evidence_,
      beam_ends_, grid_, records ? std::span<CellUpdate>(updates_) : std::span<CellUpdate>(),
      result, attributing_ ? &shadows_ : nullptr, eventful_only_);
  const auto made = std::span<const CellUpdate>(updates_).first(n);
  for (IndicatorState& st : indicators_) st.indicator->observe(made);
}

Sample detail::RunReplay::take_sample(int index, const RunResult& result) {
  Sample s = sampler_.take(index, grid_, indicators_);
  s.distance_m = result.distance_m;
  s.scans = result.scans;
  s.readings = result.readings;
  s.cell_updates = result.cell_updates;
  if (attributing_) {
    s.attribution = sample_attribution(attribute(shadows_, geometry_, config_.attribution.rule),
                                       shadows_, truth_ ? &*truth_ : nullptr, s.error);
  }
  return s;
}

// run_state.hpp has the contract.
std::size_t detail::integrate_scan(const Scan& scan, const Device& device, int sensor,
                                   const SensorModel& model, std::uint32_t& reading_index,
                                   std::vector<CellEvidence>& evidence, BeamEnds& ends,
                                   FusionGrid& grid, std::span<CellUpdate> records,
                                   RunResult& result, ShadowStates* shadows, bool eventful_only) {
  const bool recording = records.data() != nullptr;
  std::size_t cell_updates = 0;
  std::size_t written = 0;  // records in records[0, written)
  ends.compute(scan.robot, device, scan.ranges);
  for (std::size_t b = 0; b < scan.ranges.size(); ++b) {
    const double range = scan.ranges[b];
    if (!std::isfinite(range) || range < device.min_range_m) {
      ++result.skipped_readings;
      continue;
    }
    Reading r = ends.reading(b, range, device);
    r.time = scan.time;
    r.sensor = static_cast<std::uint16_t>(sensor);
    r.index = reading_index++;
    const std::size_t n = model.rasterize(r, std::span<CellEvidence>(evidence));
    const std::span<const CellEvidence> cells = std::span<const CellEvidence>(evidence).first(n);
    if (!recording) {
      grid.apply(cells);
    } else if (eventful_only) {
      written += grid.apply_eventful_into(r.sensor, r.index, cells, records.subspan(written));
    } else {
      const std::span<CellUpdate> slots = records.subspan(written);
      const std::size_t made = grid.apply_into(r.sensor, r.index, cells, slots);
      if (shadows != nullptr) shadows->apply(r.sensor, cells, slots.first(made));
      written += made;
    }
    cell_updates += n;
    ++result.readings;
  }
  result.cell_updates += cell_updates;
  return written;
}

namespace {

// The end of a run, after its last scan: the clamped-update count, each
// indicator's suspect count at its default point, the final pictures and
// maps (options.images / maps), and attribution's final verdicts, its
// accuracy against the truth and its pictures.
void finish_run(const Config& config, const RunJob& job, const RunOptions& options,
                detail::RunReplay& replay, RunResult& result) {
  result.clamped_updates = replay.grid().clamped_updates();
  std::vector<detail::IndicatorState>& indicators = replay.indicators();
  for (detail::IndicatorState& st : indicators) {
    st.evaluate(st.plugin->default_point());
    result.final_suspect.push_back(static_cast<std::uint32_t>(
        std::count(st.map.suspect.begin(), st.map.suspect.end(), std::uint8_t{1})));
  }
  if (!options.image_dir.empty() && (options.images || options.maps)) {
    detail::write_final_images(options.image_dir / job.name, options, config.output, replay.grid(),
                               replay.truth(), indicators);
    if (options.images) result.final_maps = detail::final_maps(indicators);
  }
  if (replay.attributing()) {
    const AttributionResult final_state =
        attribute(replay.shadows(), replay.geometry(), config.attribution.rule);
    if (replay.truth()) {
      result.attribution = attribution_outcome(replay.shadows(), final_state, *replay.truth());
    }
    if (!options.image_dir.empty() && options.images) {
      std::vector<std::string> names;
      for (const std::size_t k : job.sensors) names.push_back(config.sensors[k].model.name);
      detail::write_attribution_images(options.image_dir / job.name, replay.geometry(), final_state,
                                       names, replay.truth());
    }
  }
}

}  // namespace

RunResult run_job(const Config& config, const ResolvedPlugins& plugins, const RunInputs& inputs,
                  const RunJob& job, const RunOptions& options) {
  const auto t0 = Clock::now();
  const RunConfig& entry = config.runs[job.entry];
  RunResult result;
  result.job = job;

  std::unique_ptr<ScanSource> source =
      make_variant_source(inputs.open_source(entry, job.seed), entry, job.variant);
  const std::vector<Device>& devices = source->devices();
  Scan scan;
  if (!source->next(scan)) {
    throw DataError(Location{source->description()}, "the source has no scans");
  }
  detail::RunReplay replay(config, plugins, job, devices, Point2{scan.robot.x, scan.robot.y},
                           [&](const GridGeometry& g) -> std::optional<LabelMap> {
                             if (!inputs.truth) return std::nullopt;
                             return inputs.truth(entry, job.seed, g);
                           });
  result.geometry = replay.geometry();
  result.has_truth = replay.truth().has_value();
  const std::string description = source->description();

  const SamplingConfig& sampling = config.sampling;
  const auto sample_distance = [&](int j) { return sampling.first_m + j * sampling.every_m; };
  const auto take_sample = [&](int index) {
    result.samples.push_back(replay.take_sample(index, result));
  };
  const auto report = [&](bool finished) {
    if (!options.progress) return;
    RunProgress p;
    p.job = &job;
    p.distance_m = result.distance_m;
    p.scans = result.scans;
    p.samples = static_cast<int>(result.samples.size());
    p.finished = finished;
    p.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    options.progress(p);
  };

  // Travel: the path length of the mapping pose; in a real-data study, of
  // the corrected path where the scan has one, so that sample j of every
  // pose variant of a segment holds the same scans (docs/real-data.md).
  const bool true_travel = entry.is_study();
  const auto travel_pose = [&](const Scan& s) -> const Pose2& {
    return true_travel && s.robot_true ? *s.robot_true : s.robot;
  };
  int next_sample = 0;
  Point2 last{travel_pose(scan).x, travel_pose(scan).y};
  auto last_report = Clock::now();
  do {
    if (options.cancel != nullptr && options.cancel->load(std::memory_order_relaxed)) {
      throw Interrupted();
    }
    const Pose2& at = travel_pose(scan);
    const double dx = at.x - last.x;
    const double dy = at.y - last.y;
    result.distance_m += std::sqrt(dx * dx + dy * dy);
    last = Point2{at.x, at.y};
    // Sample before integrating the first scan taken at or past the sample's
    // travel distance: the grid then holds every reading up to that point.
    if (entry.max_distance_m && result.distance_m > *entry.max_distance_m) break;
    if (entry.max_scans && static_cast<long long>(result.scans) >= *entry.max_scans) break;
    while (next_sample < sampling.count && result.distance_m >= sample_distance(next_sample)) {
      take_sample(next_sample++);
    }
    replay.add_scan(scan, result, description);
    if (options.progress && Clock::now() - last_report > std::chrono::seconds(1)) {
      last_report = Clock::now();
      report(false);
    }
  } while (source->next(scan));

  finish_run(config, job, options, replay, result);
  result.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return result;
}

}  // namespace dsc
