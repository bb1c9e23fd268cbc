// Planning the runs of an experiment: entries × seeds × sensors (docs/design.md §6);
// a real-data study entry: segments × pose modes × severities × sensors
// (docs/real-data.md).
#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "dsc/error.hpp"
#include "dsc/experiment.hpp"
#include "dsc/pose_variants.hpp"
#include "dsc/rng.hpp"

namespace dsc {

namespace {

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

// One job per sensor of the entry, or one for all of them fused.
void add_jobs(const Config& config, const RunConfig& entry, std::size_t e,
              const std::vector<std::size_t>& sensors, const std::string& base, std::uint64_t seed,
              const RunVariant& variant, std::vector<RunJob>& jobs) {
  const auto push = [&](std::string name, std::vector<std::size_t> s) {
    if (jobs.size() >= static_cast<std::size_t>(kMaxRuns)) {
      throw ConfigError(entry.where,
                        fmt::format("the config expands to more than {} runs (entries x seeds x "
                                    "segments x poses x severities x sensors; docs/config.md, "
                                    "Limits)",
                                    kMaxRuns));
    }
    jobs.push_back(RunJob{e, std::move(name), seed, std::move(s), variant});
  };
  if (entry.fuse) {
    std::string label;
    for (std::size_t s : sensors)
      label += (label.empty() ? "" : "+") + config.sensors[s].model.name;
    push(base + "-" + label, sensors);
  } else {
    for (std::size_t s : sensors) push(base + "-" + config.sensors[s].model.name, {s});
  }
}

// x ∈ [x0, x1], y ∈ [y0, y1] of a grid, metres.
struct Extent {
  double x0, y0, x1, y1;
};
Extent extent_of(const GridGeometry& g) {
  return Extent{g.origin().x, g.origin().y, g.origin().x + g.width() * g.resolution(),
                g.origin().y + g.height() * g.resolution()};
}

// A truth map must cover the whole grid of every run of its entry.
void check_truth_covers(const RunConfig& entry, const std::optional<GridGeometry>& truth,
                        const GridGeometry& grid, const std::string& run) {
  if (!truth) return;
  const Extent t = extent_of(*truth);
  const Extent g = extent_of(grid);
  const double eps = 1e-6 * grid.resolution();
  if (g.x0 >= t.x0 - eps && g.y0 >= t.y0 - eps && g.x1 <= t.x1 + eps && g.y1 <= t.y1 + eps) {
    return;
  }
  const std::string what = entry.truth_reference ? std::string("the reference map")
                                                 : "the truth map '" + entry.truth->string() + "'";
  throw ConfigError(entry.truth_where,
                    fmt::format("truth: {} covers x {:.2f}..{:.2f}, y {:.2f}..{:.2f} m, but the "
                                "grid of run '{}' spans x {:.2f}..{:.2f}, y {:.2f}..{:.2f} m: a "
                                "truth map must cover the whole grid (move grid.centre, shrink "
                                "grid.size_m or give a larger map)",
                                what, t.x0, t.x1, t.y0, t.y1, run, g.x0, g.x1, g.y0, g.y1));
}

// FNV-1a, 64 bits: a stable hash of a run's name for its noise seed.
std::uint64_t fnv1a(const std::string& s) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const char c : s) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  return h;
}

// A study entry: its whole log in memory, cut into segments (or its
// corrected span), × pose modes × severities.
void plan_study(const Config& config, const RunInputs& inputs, std::size_t e,
                std::vector<RunJob>& jobs) {
  const RunConfig& entry = config.runs[e];
  PosedLog log;
  {
    const std::unique_ptr<ScanSource> source = inputs.open_source(entry, 0);
    log = load_posed_log(*source);
  }
  const std::vector<std::size_t> sensors = entry_sensors(config, entry, log.devices);
  std::vector<LogSegment> pieces;
  if (entry.segments) {
    pieces = cut_segments(log, entry.segments->length_m, entry.segments->count);
    if (pieces.empty()) {
      throw ConfigError(entry.segments->where,
                        fmt::format("run '{}': the corrected path of {} is shorter than one "
                                    "segment of {} m",
                                    entry.name, log.description, entry.segments->length_m));
    }
  } else {
    pieces.push_back(entry.has_corrected_poses() ? corrected_span(log)
                                                 : LogSegment{0, log.scans.size(), -1});
  }
  std::vector<std::optional<double>> severities{std::nullopt};
  if (entry.odometry_noise) {
    severities.assign(entry.odometry_noise->severities.begin(),
                      entry.odometry_noise->severities.end());
  }
  const std::optional<GridGeometry> truth =
      inputs.truth_geometry ? inputs.truth_geometry(entry) : std::nullopt;
  for (const LogSegment& piece : pieces) {
    for (const PoseMode mode : entry.poses) {
      const Pose2 start = mode == PoseMode::kLog || !log.truth[piece.first]
                              ? log.scans[piece.first].robot
                              : *log.truth[piece.first];
      const GridGeometry grid = run_geometry(config, entry, Point2{start.x, start.y});
      for (const std::optional<double>& severity : severities) {
        std::string base = entry.name;
        if (piece.index >= 0) base += fmt::format("-seg{:02}", piece.index);
        base += fmt::format("-{}", to_string(mode));
        if (severity) base += fmt::format("-n{:g}", *severity);
        RunVariant v;
        v.active = true;
        v.segment = piece.index;
        v.first_scan = piece.first;
        v.end_scan = piece.end;
        v.poses = mode;
        v.severity = severity;
        v.noise_seed = splitmix64(config.seed ^ splitmix64(fnv1a(base)));
        const std::size_t before = jobs.size();
        add_jobs(config, entry, e, sensors, base, 0, v, jobs);
        for (std::size_t j = before; j < jobs.size(); ++j) {
          check_truth_covers(entry, truth, grid, jobs[j].name);
        }
      }
    }
  }
}

}  // namespace

GridGeometry run_geometry(const Config& config, const RunConfig& entry, Point2 start) {
  const Point2 centre = config.grid.centre.value_or(start);
  GridGeometry g = GridGeometry::centered(config.grid.size_m, config.grid.resolution_m, centre);
  if (!entry.is_study()) return g;
  const double r = g.resolution();
  return GridGeometry(g.width(), g.height(), r,
                      Point2{std::round(g.origin().x / r) * r, std::round(g.origin().y / r) * r});
}

std::vector<RunJob> plan_runs(const Config& config, const RunInputs& inputs) {
  std::vector<RunJob> jobs;
  for (std::size_t e = 0; e < config.runs.size(); ++e) {
    const RunConfig& entry = config.runs[e];
    if (entry.is_study()) {
      plan_study(config, inputs, e, jobs);
      continue;
    }
    const std::vector<std::uint64_t> seeds =
        entry.kind == RunConfig::Kind::kWorld ? entry.seeds : std::vector<std::uint64_t>{0};
    const std::optional<GridGeometry> truth =
        entry.truth && inputs.truth_geometry ? inputs.truth_geometry(entry) : std::nullopt;
    std::vector<std::size_t> sensors;
    for (std::size_t k = 0; k < seeds.size(); ++k) {
      const std::uint64_t seed = seeds[k];
      std::optional<GridGeometry> grid;
      if (k == 0 || truth) {
        const std::unique_ptr<ScanSource> source = inputs.open_source(entry, seed);
        if (k == 0) sensors = entry_sensors(config, entry, source->devices());
        Scan first;
        if (truth && source->next(first)) {
          grid = run_geometry(config, entry, Point2{first.robot.x, first.robot.y});
        }
      }
      const std::size_t before = jobs.size();
      std::string base = entry.name;
      if (entry.kind == RunConfig::Kind::kWorld) base += "-s" + std::to_string(seed);
      add_jobs(config, entry, e, sensors, base, seed, RunVariant{}, jobs);
      if (grid) {
        for (std::size_t j = before; j < jobs.size(); ++j) {
          check_truth_covers(entry, truth, *grid, jobs[j].name);
        }
      }
    }
  }
  return jobs;
}

}  // namespace dsc
