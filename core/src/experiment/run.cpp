// Replaying one run and sampling it (DESIGN §6).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <span>

#include "dsc/beam_neighbours.hpp"
#include "dsc/combine.hpp"
#include "dsc/error.hpp"
#include "dsc/experiment.hpp"
#include "dsc/fusion_grid.hpp"
#include "dsc/image.hpp"
#include "dsc/map_error.hpp"
#include "dsc/score.hpp"

namespace fs = std::filesystem;

namespace dsc {

namespace {

std::string job_name(const RunConfig& entry, std::uint64_t seed, const std::string& sensors) {
  std::string name = entry.name;
  if (entry.kind == RunConfig::Kind::kWorld) name += "-s" + std::to_string(seed);
  return name + "-" + sensors;
}

// The configured sensors of an entry that its source can feed.
std::vector<std::size_t> entry_sensors(const Config& config, const RunConfig& entry,
                                       const std::vector<Device>& devices) {
  const auto has_device = [&](const std::string& name) {
    return std::any_of(devices.begin(), devices.end(),
                       [&](const Device& d) { return d.name == name; });
  };
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < config.sensors.size(); ++i) {
    const SensorConfig& s = config.sensors[i];
    const bool listed =
        std::find(entry.sensors.begin(), entry.sensors.end(), s.model.name) != entry.sensors.end();
    if (!entry.sensors.empty() && !listed) continue;
    if (!has_device(s.device)) {
      if (!listed) continue;
      std::string have;
      for (const Device& d : devices) have += (have.empty() ? "" : ", ") + d.name;
      throw ConfigError(entry.where, "run '" + entry.name + "': sensor '" + s.model.name +
                                         "' reads device '" + s.device +
                                         "', which the source does not have (it has: " +
                                         (have.empty() ? std::string("none") : have) + ")");
    }
    out.push_back(i);
  }
  if (out.empty()) {
    throw ConfigError(entry.where, "run '" + entry.name +
                                       "': none of the configured sensors has a device in "
                                       "this source");
  }
  return out;
}

}  // namespace

std::vector<RunJob> plan_runs(const Config& config, const RunInputs& inputs) {
  std::vector<RunJob> jobs;
  for (std::size_t e = 0; e < config.runs.size(); ++e) {
    const RunConfig& entry = config.runs[e];
    const std::vector<std::uint64_t> seeds =
        entry.kind == RunConfig::Kind::kWorld ? entry.seeds : std::vector<std::uint64_t>{0};
    std::vector<std::size_t> sensors;
    {
      const std::unique_ptr<ScanSource> source = inputs.open_source(entry, seeds.front());
      sensors = entry_sensors(config, entry, source->devices());
    }
    for (const std::uint64_t seed : seeds) {
      if (entry.fuse) {
        std::string label;
        for (std::size_t s : sensors)
          label += (label.empty() ? "" : "+") + config.sensors[s].model.name;
        jobs.push_back(RunJob{e, job_name(entry, seed, label), seed, sensors});
      } else {
        for (std::size_t s : sensors) {
          jobs.push_back(RunJob{e, job_name(entry, seed, config.sensors[s].model.name), seed, {s}});
        }
      }
    }
  }
  return jobs;
}

namespace {

// Per-run working state of one indicator.
struct IndicatorState {
  std::unique_ptr<Indicator> indicator;
  const ResolvedPlugin* plugin = nullptr;
  IndicatorMap map;
  std::vector<double> point;
};

void write_final_images(const fs::path& dir, const RunOptions& options, const FusionGrid& grid,
                        const std::optional<LabelMap>& truth,
                        std::vector<IndicatorState>& indicators) {
  fs::create_directories(dir);
  if (options.images) {
    write_png(dir / "grid.png", render_grid(grid, MassColour::rgb));
    write_png(dir / "grid_gray.png", render_grid(grid, MassColour::gray));
    if (truth) write_png(dir / "truth.png", render_truth(*truth));
    for (IndicatorState& s : indicators) {
      s.plugin->point(s.plugin->default_point(), s.point);
      s.indicator->evaluate(ParamPoint{s.point}, s.map);
      write_png(dir / ("conflict_" + s.plugin->name + ".png"),
                render_mask(grid.geometry(), s.map.suspect, {255, 0, 0}, {255, 255, 255},
                            truth ? &*truth : nullptr));
    }
    if (truth) {
      std::vector<float> err;
      std::vector<std::uint8_t> counted;
      error_image(grid, *truth, err, counted);
      RgbImage img(grid.geometry().width(), grid.geometry().height(), {160, 160, 160});
      const int h = grid.geometry().height();
      for (std::size_t i = 0; i < err.size(); ++i) {
        if (counted[i] == 0) continue;
        const CellCoord c = grid.geometry().coord(static_cast<std::uint32_t>(i));
        const auto v = static_cast<std::uint8_t>(std::lround(255.0 * (1.0 - err[i])));
        img.set(c.x, h - 1 - c.y, {v, v, v});
      }
      write_png(dir / "error.png", img);
    }
  }
  if (options.maps) {
    // Pignistic probability BetP(O) = mO + mΘ/2; never-updated cells unknown.
    std::vector<float> p(grid.cells().size());
    const auto counts = grid.update_counts();
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Mass& m = grid.cells()[i].shafer;
      p[i] = counts[i] == 0 ? std::numeric_limits<float>::quiet_NaN()
                            : static_cast<float>(m.o + 0.5 * m.theta);
    }
    write_map_server_probability(grid.geometry(), p, dir / "grid.yaml");
  }
}

}  // namespace

Interrupted::Interrupted() : Error("interrupted") {}
Interrupted::~Interrupted() = default;

RunResult run_job(const Config& config, const ResolvedPlugins& plugins, const RunInputs& inputs,
                  const RunJob& job, const RunOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  const RunConfig& entry = config.runs[job.entry];
  RunResult result;
  result.job = job;

  std::unique_ptr<ScanSource> source = inputs.open_source(entry, job.seed);
  const std::vector<Device>& devices = source->devices();

  Scan scan;
  if (!source->next(scan)) {
    throw DataError(Location{source->description()}, "the source has no scans");
  }
  const Point2 centre = config.grid.centre.value_or(Point2{scan.robot.x, scan.robot.y});
  const GridGeometry geometry =
      GridGeometry::centred(config.grid.size_m, config.grid.resolution_m, centre);
  result.geometry = geometry;
  FusionGrid grid(geometry);

  // Sensor models, by device. device_sensor[d] = index of the run's sensor fed
  // by device d, or -1.
  std::vector<std::unique_ptr<SensorModel>> models;
  std::vector<int> device_sensor(devices.size(), -1);
  IndicatorContext context;
  context.geometry = geometry;
  std::size_t max_cells = 0;
  for (std::size_t k = 0; k < job.sensors.size(); ++k) {
    const SensorConfig& sc = config.sensors[job.sensors[k]];
    const ResolvedPlugin& rp = plugins.sensors[job.sensors[k]];
    std::unique_ptr<SensorModel> model = rp.plugin->create_sensor(rp.fixed);
    model->bind(geometry);
    SensorTraits traits = model->traits();
    if (sc.update_rate_hz) traits.update_rate_hz = *sc.update_rate_hz;
    context.sensors.push_back(traits);
    max_cells = std::max(max_cells, model->max_cells_per_reading());
    for (std::size_t d = 0; d < devices.size(); ++d) {
      if (devices[d].name == sc.device) device_sensor[d] = static_cast<int>(k);
    }
    models.push_back(std::move(model));
  }
  // The most updates one scan can make: beams × the cells one reading of its
  // model can touch, over the devices this run reads.
  std::size_t max_scan_updates = 0;
  for (std::size_t d = 0; d < devices.size(); ++d) {
    if (device_sensor[d] < 0) continue;
    const SensorModel& m = *models[static_cast<std::size_t>(device_sensor[d])];
    max_scan_updates =
        std::max(max_scan_updates, devices[d].beams.size() * m.max_cells_per_reading());
  }

  std::vector<IndicatorState> indicators(plugins.indicators.size());
  for (std::size_t i = 0; i < indicators.size(); ++i) {
    const ResolvedPlugin& rp = plugins.indicators[i];
    indicators[i].plugin = &rp;
    indicators[i].indicator = rp.plugin->create_indicator(rp.fixed);
    IndicatorContext ctx = context;
    ctx.sweep = rp.sweep;
    indicators[i].indicator->reset(ctx);
  }
  const ScoreAggregation aggregation = parse_score_aggregation(config.evaluation.score);

  std::optional<LabelMap> truth;
  if (inputs.truth) truth = inputs.truth(entry, job.seed, geometry);
  result.has_truth = truth.has_value();

  std::vector<CellEvidence> evidence(max_cells);  // every model's rasterize() buffer
  std::vector<CellUpdate> updates;
  updates.reserve(max_scan_updates);
  BeamEnds beam_ends;  // the end points of the current scan's beams

  const SamplingConfig& sampling = config.sampling;
  const auto sample_distance = [&](int j) { return sampling.first_m + j * sampling.every_m; };

  const auto take_sample = [&](int index) {
    Sample s;
    s.index = index;
    s.distance_m = result.distance_m;
    s.scans = result.scans;
    s.readings = result.readings;
    s.cell_updates = result.cell_updates;
    const auto counts = grid.update_counts();
    s.observed_cells = static_cast<std::uint64_t>(
        std::count_if(counts.begin(), counts.end(), [](std::uint32_t c) { return c > 0; }));
    if (truth) {
      s.error = map_error(grid, *truth);
      for (std::size_t i = 0; i < counts.size(); ++i) {
        s.truth_cells += (counts[i] > 0 && truth->labels[i] != CellLabel::unknown) ? 1U : 0U;
      }
    }
    for (IndicatorState& st : indicators) {
      IndicatorSample is;
      const std::size_t n = st.plugin->point_count();
      is.score.resize(n);
      is.suspect.resize(n);
      for (std::size_t p = 0; p < n; ++p) {
        st.plugin->point(p, st.point);
        st.indicator->evaluate(ParamPoint{st.point}, st.map);
        is.score[p] = conflict_score(st.map, aggregation, counts);
        is.suspect[p] = static_cast<std::uint32_t>(
            std::count(st.map.suspect.begin(), st.map.suspect.end(), std::uint8_t{1}));
      }
      s.indicators.push_back(std::move(is));
    }
    result.samples.push_back(std::move(s));
  };

  int next_sample = 0;
  Point2 last{scan.robot.x, scan.robot.y};
  std::uint32_t reading_index = 0;
  auto last_progress = std::chrono::steady_clock::now();
  do {
    if (options.cancel != nullptr && options.cancel->load(std::memory_order_relaxed)) {
      throw Interrupted();
    }
    const double dx = scan.robot.x - last.x;
    const double dy = scan.robot.y - last.y;
    result.distance_m += std::sqrt(dx * dx + dy * dy);
    last = Point2{scan.robot.x, scan.robot.y};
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
    const int sensor = device_sensor[scan.device];
    ++result.scans;
    if (sensor >= 0) {
      const Device& device = devices[scan.device];
      if (scan.ranges.size() != device.beams.size()) {
        throw DataError(Location{source->description(), static_cast<int>(scan.source_line)},
                        "scan has " + std::to_string(scan.ranges.size()) + " ranges, device '" +
                            device.name + "' has " + std::to_string(device.beams.size()) +
                            " beams");
      }
      const SensorModel& model = *models[static_cast<std::size_t>(sensor)];
      beam_ends.compute(scan.robot, device, scan.ranges);  // Reading::prev_end / next_end
      updates.clear();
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
        beam_ends.fill(b, r);
        const std::size_t n = model.rasterize(r, std::span<CellEvidence>(evidence));
        grid.apply(r.sensor, r.index, std::span<const CellEvidence>(evidence).first(n), updates);
        ++result.readings;
      }
      result.cell_updates += updates.size();
      for (IndicatorState& st : indicators) st.indicator->observe(updates);
    }
    if (options.progress) {
      const auto now = std::chrono::steady_clock::now();
      if (now - last_progress > std::chrono::seconds(5)) {
        last_progress = now;
        std::fprintf(stderr, "  %s: %.1f m, %llu scans...\n", job.name.c_str(), result.distance_m,
                     static_cast<unsigned long long>(result.scans));
      }
    }
  } while (source->next(scan));

  result.clamped_updates = grid.clamped_updates();
  for (IndicatorState& st : indicators) {
    st.plugin->point(st.plugin->default_point(), st.point);
    st.indicator->evaluate(ParamPoint{st.point}, st.map);
    result.final_suspect.push_back(static_cast<std::uint32_t>(
        std::count(st.map.suspect.begin(), st.map.suspect.end(), std::uint8_t{1})));
  }
  if (!options.image_dir.empty() && (options.images || options.maps)) {
    write_final_images(options.image_dir / job.name, options, grid, truth, indicators);
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace dsc
