// Reference maps from a log's corrected poses (reference_map.hpp has the rule).
#include "dsc/reference_map.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "dsc/error.hpp"
#include "dsc/image.hpp"
#include "dsc/pose_variants.hpp"
#include "dsc/resolved_plugins.hpp"
#include "run_state.hpp"

namespace fs = std::filesystem;

namespace dsc {

CellLabel reference_label(const Mass& m, std::uint32_t updates) noexcept {
  if (updates == 0) return CellLabel::unknown;
  const double betp = m.o + 0.5 * m.theta;
  if (betp > kReferenceOccupied) return CellLabel::occupied;
  if (betp < kReferenceFree) return CellLabel::free;
  return CellLabel::unknown;
}

namespace {

// The first configured sensor (of the entry's list, if it has one) whose
// device the log has.
std::size_t reference_sensor(const Config& config, const RunConfig& entry,
                             const std::vector<Device>& devices) {
  for (std::size_t i = 0; i < config.sensors.size(); ++i) {
    const SensorConfig& s = config.sensors[i];
    if (!entry.sensors.empty() && std::find(entry.sensors.begin(), entry.sensors.end(),
                                            s.model.name) == entry.sensors.end()) {
      continue;
    }
    for (const Device& d : devices) {
      if (d.name == s.device) return i;
    }
  }
  throw ConfigError(entry.truth_where, "run '" + entry.name +
                                           "': truth: reference needs a configured sensor "
                                           "whose device the log has");
}

GridGeometry reference_geometry(const Config& config, const RunConfig& entry, const PosedLog& log) {
  const double r = config.grid.resolution_m;
  if (config.grid.centre) return run_geometry(config, entry, *config.grid.centre);
  double x0 = std::numeric_limits<double>::infinity();
  double y0 = x0;
  double x1 = -x0;
  double y1 = -x0;
  for (const Scan& s : log.scans) {
    if (!s.robot_true) continue;
    x0 = std::min(x0, s.robot_true->x);
    y0 = std::min(y0, s.robot_true->y);
    x1 = std::max(x1, s.robot_true->x);
    y1 = std::max(y1, s.robot_true->y);
  }
  if (!(x0 <= x1)) {
    throw ConfigError(entry.truth_where, "run '" + entry.name + "': " + log.description +
                                             " has no scan with a corrected pose");
  }
  const GridGeometry g = GridGeometry::centered(config.grid.size_m, r, Point2{0.0, 0.0});
  const double margin = 0.5 * g.width() * r + r;
  const double ox = std::floor((x0 - margin) / r) * r;
  const double oy = std::floor((y0 - margin) / r) * r;
  const auto cells = [&](double lo, double hi) {
    return static_cast<int>(std::ceil((hi + margin - lo) / r));
  };
  const int w = cells(ox, x1);
  const int h = cells(oy, y1);
  if (static_cast<double>(w) * h > 1e8) {
    throw ConfigError(entry.truth_where,
                      fmt::format("run '{}': the reference map would have {} x {} cells (more "
                                  "than 10^8); use a coarser grid.resolution_m",
                                  entry.name, w, h));
  }
  return GridGeometry(w, h, r, Point2{ox, oy});
}

}  // namespace

ReferenceMap build_reference_map(const Config& config, const ResolvedPlugins& plugins,
                                 const RunInputs& inputs, std::size_t e) {
  const RunConfig& entry = config.runs[e];
  PosedLog log;
  {
    const std::unique_ptr<ScanSource> source = inputs.open_source(entry, 0);
    log = load_posed_log(*source);
  }
  const std::size_t si = reference_sensor(config, entry, log.devices);
  const ResolvedPlugin& rp = plugins.sensors[si];
  const GridGeometry geometry = reference_geometry(config, entry, log);

  std::unique_ptr<SensorModel> model = rp.plugin->create_sensor(rp.fixed);
  model->bind(geometry);
  FusionGrid grid(geometry);
  std::vector<CellEvidence> evidence(model->max_cells_per_reading());
  BeamEnds ends;
  RunResult counts;
  std::uint32_t reading_index = 0;
  ReferenceMap out;
  out.entry = entry.name;
  out.sensor = config.sensors[si].model.name;
  Scan posed;
  for (const Scan& s : log.scans) {
    if (!s.robot_true) continue;
    const Device& device = log.devices[s.device];
    if (device.name != config.sensors[si].device) continue;
    posed.robot = *s.robot_true;
    posed.time = s.time;
    posed.device = s.device;
    posed.ranges.assign(s.ranges.begin(), s.ranges.end());
    // Only the map is read: no records.
    detail::integrate_scan(posed, device, 0, *model, reading_index, evidence, ends, grid, {},
                           counts);
    ++out.scans;
  }
  out.map = LabelMap(geometry);
  const auto n = grid.update_counts();
  for (std::size_t i = 0; i < out.map.labels.size(); ++i) {
    out.map.labels[i] = reference_label(grid.cells()[i].shafer(), n[i]);
  }
  return out;
}

std::shared_ptr<const std::vector<ReferenceMap>> use_reference_maps(const Config& config,
                                                                    const ResolvedPlugins& plugins,
                                                                    RunInputs& inputs) {
  auto maps = std::make_shared<std::vector<ReferenceMap>>();
  for (std::size_t e = 0; e < config.runs.size(); ++e) {
    if (config.runs[e].truth_reference) {
      maps->push_back(build_reference_map(config, plugins, inputs, e));
    }
  }
  if (maps->empty()) return maps;
  const auto find = [maps](const RunConfig& entry) -> const ReferenceMap* {
    for (const ReferenceMap& m : *maps) {
      if (m.entry == entry.name) return &m;
    }
    return nullptr;
  };
  auto truth = inputs.truth;
  inputs.truth = [truth, find](const RunConfig& entry, std::uint64_t seed,
                               const GridGeometry& g) -> std::optional<LabelMap> {
    if (const ReferenceMap* m = find(entry)) return resample(m->map, g);
    return truth ? truth(entry, seed, g) : std::nullopt;
  };
  auto geometry = inputs.truth_geometry;
  inputs.truth_geometry = [geometry, find](const RunConfig& entry) -> std::optional<GridGeometry> {
    if (const ReferenceMap* m = find(entry)) return m->map.geometry;
    return geometry ? geometry(entry) : std::nullopt;
  };
  return maps;
}

void write_reference_maps(const fs::path& dir, const std::vector<ReferenceMap>& maps) {
  if (maps.empty()) return;
  fs::create_directories(dir);
  for (const ReferenceMap& m : maps) {
    write_map_server(m.map, dir / (m.entry + ".yaml"));
    write_png(dir / (m.entry + ".png"), render_truth(m.map));
  }
}

}  // namespace dsc
