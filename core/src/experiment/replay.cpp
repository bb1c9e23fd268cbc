// Replaying one run (docs/design.md §6): set up the grid, sensor models and
// indicators, feed every scan through the models into the fusion grid and
// the indicators, and sample the state at the sampling schedule's distances.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <span>

#include "dsc/resolved_plugins.hpp"
#include "dsc/beam_neighbours.hpp"
#include "dsc/error.hpp"
#include "dsc/pose_variants.hpp"
#include "run_state.hpp"

namespace dsc {

Interrupted::Interrupted() : Error("interrupted") {}
Interrupted::~Interrupted() = default;

namespace {

using Clock = std::chrono::steady_clock;

// Everything a run needs before its first scan.
struct RunSetup {
  GridGeometry geometry;
  std::vector<std::unique_ptr<SensorModel>> models;  // one per sensor of the job
  std::vector<int> device_sensor;  // per device: index into models, or -1
  std::vector<detail::IndicatorState> indicators;
  std::optional<LabelMap> truth;
  std::size_t max_cells = 0;         // largest rasterize() buffer of the models
  std::size_t max_scan_updates = 0;  // most cell updates one scan can make
};

RunSetup set_up(const Config& config, const ResolvedPlugins& plugins, const RunInputs& inputs,
                const RunJob& job, const std::vector<Device>& devices, Point2 start) {
  const RunConfig& entry = config.runs[job.entry];
  RunSetup s;
  s.geometry = run_geometry(config, entry, start);

  IndicatorContext context;
  context.geometry = s.geometry;
  s.device_sensor.assign(devices.size(), -1);
  for (std::size_t k = 0; k < job.sensors.size(); ++k) {
    const SensorConfig& sc = config.sensors[job.sensors[k]];
    const ResolvedPlugin& rp = plugins.sensors[job.sensors[k]];
    std::unique_ptr<SensorModel> model = rp.plugin->create_sensor(rp.fixed);
    model->bind(s.geometry);
    SensorTraits traits = model->traits();
    if (sc.update_rate_hz) traits.update_rate_hz = *sc.update_rate_hz;
    context.sensors.push_back(traits);
    s.max_cells = std::max(s.max_cells, model->max_cells_per_reading());
    for (std::size_t d = 0; d < devices.size(); ++d) {
      if (devices[d].name == sc.device) s.device_sensor[d] = static_cast<int>(k);
    }
    s.models.push_back(std::move(model));
  }
  // Beams × the cells one reading of its model can touch, over the devices
  // this run reads.
  for (std::size_t d = 0; d < devices.size(); ++d) {
    if (s.device_sensor[d] < 0) continue;
    const SensorModel& m = *s.models[static_cast<std::size_t>(s.device_sensor[d])];
    s.max_scan_updates =
        std::max(s.max_scan_updates, devices[d].beams.size() * m.max_cells_per_reading());
  }

  s.indicators.resize(plugins.indicators.size());
  for (std::size_t i = 0; i < s.indicators.size(); ++i) {
    const ResolvedPlugin& rp = plugins.indicators[i];
    s.indicators[i].plugin = &rp;
    s.indicators[i].indicator = rp.plugin->create_indicator(rp.fixed);
    IndicatorContext ctx = context;
    ctx.sweep = rp.sweep;
    s.indicators[i].indicator->reset(ctx);
  }
  if (inputs.truth) s.truth = inputs.truth(entry, job.seed, s.geometry);
  return s;
}

}  // namespace

// run_state.hpp has the contract.
void detail::integrate_scan(const Scan& scan, const Device& device, int sensor,
                            const SensorModel& model, std::uint32_t& reading_index,
                            std::vector<CellEvidence>& evidence, BeamEnds& ends, FusionGrid& grid,
                            std::vector<CellUpdate>& updates, RunResult& result,
                            ShadowStates* shadows) {
  updates.clear();
  ends.compute(scan.robot, device, scan.ranges);
  for (std::size_t b = 0; b < scan.ranges.size(); ++b) {
    const double range = scan.ranges[b];
    if (!std::isfinite(range) || range < device.min_range_m) {
      ++result.skipped_readings;
      continue;
    }
    Reading r;
    r.pose = compose(scan.robot, device.beams[b]);
    r.no_echo = range >= device.max_range_m;
    r.range = r.no_echo ? device.max_range_m : range;
    r.time = scan.time;
    r.sensor = static_cast<std::uint16_t>(sensor);
    r.index = reading_index++;
    ends.fill(b, r);
    const std::size_t n = model.rasterize(r, std::span<CellEvidence>(evidence));
    const std::span<const CellEvidence> cells = std::span<const CellEvidence>(evidence).first(n);
    const std::size_t made = grid.apply(r.sensor, r.index, cells, updates);
    if (shadows != nullptr) {
      shadows->apply(r.sensor, cells, std::span<const CellUpdate>(updates).last(made));
    }
    ++result.readings;
  }
  result.cell_updates += updates.size();
}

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
  RunSetup setup =
      set_up(config, plugins, inputs, job, devices, Point2{scan.robot.x, scan.robot.y});
  result.geometry = setup.geometry;
  result.has_truth = setup.truth.has_value();
  FusionGrid grid(setup.geometry);
  // Attribution: one shadow state per sensor, only when asked for and fused.
  const bool attributing = config.attribution.enabled && job.sensors.size() >= 2;
  ShadowStates shadows =
      attributing ? ShadowStates(job.sensors.size(), setup.geometry.cell_count()) : ShadowStates();
  ShadowStates* const shadow_ptr = attributing ? &shadows : nullptr;
  detail::Sampler sampler(config.evaluation, setup.geometry,
                          setup.truth ? &*setup.truth : nullptr);

  std::vector<CellEvidence> evidence(setup.max_cells);  // every model's rasterize() buffer
  std::vector<CellUpdate> updates;
  updates.reserve(setup.max_scan_updates);
  BeamEnds beam_ends;

  const SamplingConfig& sampling = config.sampling;
  const auto sample_distance = [&](int j) { return sampling.first_m + j * sampling.every_m; };
  const auto take_sample = [&](int index) {
    Sample s = sampler.take(index, grid, setup.indicators);
    s.distance_m = result.distance_m;
    s.scans = result.scans;
    s.readings = result.readings;
    s.cell_updates = result.cell_updates;
    if (attributing) {
      s.attribution =
          detail::sample_attribution(attribute(shadows, setup.geometry, config.attribution.rule),
                                     shadows, setup.truth ? &*setup.truth : nullptr, s.error);
    }
    result.samples.push_back(std::move(s));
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
  std::uint32_t reading_index = 0;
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
    if (scan.device >= devices.size()) {
      throw DataError(Location{source->description(), static_cast<int>(scan.source_line)},
                      "scan of unknown device " + std::to_string(scan.device));
    }
    const int sensor = setup.device_sensor[scan.device];
    ++result.scans;
    if (sensor >= 0) {
      const Device& device = devices[scan.device];
      if (scan.ranges.size() != device.beams.size()) {
        throw DataError(Location{source->description(), static_cast<int>(scan.source_line)},
                        "scan has " + std::to_string(scan.ranges.size()) + " ranges, device '" +
                            device.name + "' has " + std::to_string(device.beams.size()) +
                            " beams");
      }
      detail::integrate_scan(scan, device, sensor, *setup.models[static_cast<std::size_t>(sensor)],
                             reading_index, evidence, beam_ends, grid, updates, result, shadow_ptr);
      for (detail::IndicatorState& st : setup.indicators) st.indicator->observe(updates);
    }
    if (options.progress && Clock::now() - last_report > std::chrono::seconds(1)) {
      last_report = Clock::now();
      report(false);
    }
  } while (source->next(scan));

  result.clamped_updates = grid.clamped_updates();
  for (detail::IndicatorState& st : setup.indicators) {
    st.evaluate(st.plugin->default_point());
    result.final_suspect.push_back(static_cast<std::uint32_t>(
        std::count(st.map.suspect.begin(), st.map.suspect.end(), std::uint8_t{1})));
  }
  if (!options.image_dir.empty() && (options.images || options.maps)) {
    detail::write_final_images(options.image_dir / job.name, options, config.output, grid,
                               setup.truth, setup.indicators);
    if (options.images) result.final_maps = detail::final_maps(setup.indicators);
  }
  if (attributing) {
    const AttributionResult final_state =
        attribute(shadows, setup.geometry, config.attribution.rule);
    if (setup.truth) result.attribution = attribution_outcome(shadows, final_state, *setup.truth);
    if (!options.image_dir.empty() && options.images) {
      std::vector<std::string> names;
      for (const std::size_t k : job.sensors) names.push_back(config.sensors[k].model.name);
      detail::write_attribution_images(options.image_dir / job.name, setup.geometry, final_state,
                                       names, setup.truth);
    }
  }
  result.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return result;
}

}  // namespace dsc
