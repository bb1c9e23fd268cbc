// The online monitor (dsc/monitor.hpp, docs/monitor.md): a builder that makes
// the Config and ResolvedPlugins a config file would give, and a monitor
// that drives the batch replay's RunReplay (run_state.hpp) one scan at a time.
#include "dsc/monitor.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "dsc/error.hpp"
#include "dsc/registry.hpp"
#include "dsc/resolved_plugins.hpp"
#include "run_state.hpp"

namespace dsc {

namespace {

// Stand for the config file in the builder's error messages and for the
// log file in add_scan's.
constexpr const char* kBuilderFile = "MonitorBuilder";
constexpr const char* kScanSource = "Monitor::add_scan";
constexpr const char* kMonitor = "Monitor";  // in the answers' errors

struct SensorSpec {
  std::string name, plugin, device;
  MonitorParams params;
};
struct IndicatorSpec {
  std::string name, plugin;
  MonitorParams params;
};

// A builder value as the YAML node a config would hold, so that the config's
// own checks (resolve_plugin_use) apply unchanged. yaml-cpp writes doubles
// with max_digits10 digits: the value read back is the value given.
YAML::Node to_node(const MonitorValue& value) {
  const MonitorValue::Value& v = value.value();
  if (const auto* d = std::get_if<double>(&v)) return YAML::Node(*d);
  if (const auto* b = std::get_if<bool>(&v)) return YAML::Node(*b);
  if (const auto* s = std::get_if<std::string>(&v)) return YAML::Node(*s);
  YAML::Node list(YAML::NodeType::Sequence);
  for (const double x : std::get<std::vector<double>>(v)) list.push_back(x);
  return list;
}

PluginUse plugin_use(const std::string& kind, std::size_t i, const std::string& name,
                     const std::string& plugin, const MonitorParams& params) {
  PluginUse use;
  use.name = name;
  use.plugin = plugin;
  std::string where(kBuilderFile);
  where.append(1, '.').append(kind).append("('").append(name).append("')");
  use.where = Location{where, 0, 0};
  std::string path(kind);
  path.append("s[").append(std::to_string(i)).append("].params.");
  for (const auto& [key, value] : params) {
    use.params.emplace_back(key, yaml::Value{to_node(value), where, path + key});
  }
  return use;
}

[[noreturn]] void fail(const std::string& message) {
  throw ConfigError(Location{kBuilderFile, 0, 0}, message);
}

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s.append(s.empty() ? "" : ", ").append(n);
  return s.empty() ? std::string("none") : s;
}

}  // namespace

struct MonitorBuilder::Spec {
  std::vector<Device> devices;
  std::vector<SensorSpec> sensors;
  std::vector<IndicatorSpec> indicators;
  GridConfig grid;
  std::optional<AttributionRule> attribution;
  EvaluationConfig evaluation;
  std::function<std::optional<LabelMap>(const GridGeometry&)> truth;
  std::vector<std::filesystem::path> plugin_paths;
};

struct Monitor::State {
  Config config;
  ResolvedPlugins plugins;
  RunJob job;
  std::vector<Device> devices;
  std::vector<std::string> sensor_names, indicator_names;
  detail::RunReplay::TruthFn truth;
  std::optional<detail::RunReplay> replay;  // made at build() or at the first scan
  RunResult result;                         // the counters (scans, readings, travel)
  std::optional<Point2> last;               // the previous scan's robot position
  Scan scan;                                // reused by add_scan(device, pose, ranges)
  int samples = 0;

  void make_replay(Point2 start) { replay.emplace(config, plugins, job, devices, start, truth); }
};

MonitorBuilder::MonitorBuilder() : spec_(std::make_unique<Spec>()) {}
MonitorBuilder::~MonitorBuilder() = default;
MonitorBuilder::MonitorBuilder(const MonitorBuilder& o) : spec_(std::make_unique<Spec>(*o.spec_)) {}
MonitorBuilder& MonitorBuilder::operator=(const MonitorBuilder& o) {
  if (this != &o) spec_ = std::make_unique<Spec>(*o.spec_);
  return *this;
}
MonitorBuilder::MonitorBuilder(MonitorBuilder&&) noexcept = default;
MonitorBuilder& MonitorBuilder::operator=(MonitorBuilder&&) noexcept = default;

MonitorBuilder& MonitorBuilder::device(Device device) {
  spec_->devices.push_back(std::move(device));
  return *this;
}
MonitorBuilder& MonitorBuilder::devices(const std::vector<Device>& devices) {
  spec_->devices.insert(spec_->devices.end(), devices.begin(), devices.end());
  return *this;
}
MonitorBuilder& MonitorBuilder::sensor(std::string name, std::string plugin, MonitorParams params,
                                       std::string device) {
  if (device.empty()) device = name;
  spec_->sensors.push_back(
      SensorSpec{std::move(name), std::move(plugin), std::move(device), std::move(params)});
  return *this;
}
MonitorBuilder& MonitorBuilder::indicator(std::string plugin, MonitorParams params,
                                          std::string name) {
  if (name.empty()) name = plugin;
  spec_->indicators.push_back(IndicatorSpec{std::move(name), std::move(plugin), std::move(params)});
  return *this;
}
MonitorBuilder& MonitorBuilder::grid(double size_m, double resolution_m) {
  spec_->grid.size_m = size_m;
  spec_->grid.resolution_m = resolution_m;
  return *this;
}
MonitorBuilder& MonitorBuilder::centre(Point2 centre_m) {
  spec_->grid.centre = centre_m;
  return *this;
}
MonitorBuilder& MonitorBuilder::attribution(const AttributionRule& rule) {
  spec_->attribution = rule;
  return *this;
}
MonitorBuilder& MonitorBuilder::evaluation(const EvaluationConfig& evaluation) {
  spec_->evaluation = evaluation;
  return *this;
}
MonitorBuilder& MonitorBuilder::truth(
    std::function<std::optional<LabelMap>(const GridGeometry&)> truth) {
  spec_->truth = std::move(truth);
  return *this;
}
MonitorBuilder& MonitorBuilder::plugin_path(std::filesystem::path folder) {
  spec_->plugin_paths.push_back(std::move(folder));
  return *this;
}

// The checks load_config makes of the same keys (docs/config.md): devices
// named once with 0 ≤ min < max range, sensors on given devices, names used
// once, a grid of at most 10^8 cells, the attribution rule and the score
// aggregations in range. Throws ConfigError (fail()) on the first problem.
void MonitorBuilder::check(const Spec& spec) {
  std::vector<std::string> device_names;
  for (const Device& d : spec.devices) {
    if (d.name.empty()) fail("a device has no name");
    if (std::find(device_names.begin(), device_names.end(), d.name) != device_names.end()) {
      fail("device '" + d.name + "' is given twice");
    }
    if (!(d.max_range_m > 0.0) || !(d.min_range_m >= 0.0) || !std::isfinite(d.max_range_m)) {
      fail("device '" + d.name + "': expected 0 <= min_range_m and 0 < max_range_m (metres)");
    }
    device_names.push_back(d.name);
  }
  if (spec.sensors.empty()) fail("a monitor needs at least one sensor (MonitorBuilder::sensor)");
  if (spec.sensors.size() > static_cast<std::size_t>(kMaxSensors)) fail("too many sensors");
  if (spec.indicators.size() > static_cast<std::size_t>(kMaxIndicators)) {
    fail("too many indicators");
  }
  std::set<std::string> names;
  for (const SensorSpec& s : spec.sensors) {
    if (!names.insert(s.name).second) fail("sensor name '" + s.name + "' is used twice");
    if (std::find(device_names.begin(), device_names.end(), s.device) == device_names.end()) {
      fail("sensor '" + s.name + "' reads device '" + s.device +
           "', which the builder has not been given (devices: " + joined(device_names) + ")");
    }
  }
  names.clear();
  for (const IndicatorSpec& i : spec.indicators) {
    if (!names.insert(i.name).second) fail("indicator name '" + i.name + "' is used twice");
  }
  const GridConfig& g = spec.grid;
  if (!(g.size_m >= kGridSizeMin && g.size_m <= kGridSizeMax)) {
    fail("grid size_m: expected 0.1 .. 10000 m");
  }
  if (!(g.resolution_m >= kGridResolutionMin && g.resolution_m <= kGridResolutionMax)) {
    fail("grid resolution_m: expected 0.001 .. 100 m");
  }
  const double cells = std::ceil(g.size_m / g.resolution_m);
  if (cells * cells > kMaxGridCells)
    fail("grid has more than 10^8 cells; use a coarser resolution");
  if (g.centre && !(std::isfinite(g.centre->x) && std::isfinite(g.centre->y))) {
    fail("grid centre: expected finite coordinates (metres)");
  }
  if (spec.attribution) {
    const AttributionRule& r = *spec.attribution;
    if (!(r.threshold >= kAttributionThresholdMin && r.threshold <= kAttributionThresholdMax)) {
      fail("attribution threshold: 1e-9 .. 1e6");
    }
    if (!(r.ratio >= kAttributionRatioMin && r.ratio <= kAttributionRatioMax)) {
      fail("attribution ratio: 1 .. 1e6");
    }
    if (r.min_region_cells < 1) fail("attribution min_region_cells: at least 1");
    if (r.connectivity != 4 && r.connectivity != 8) fail("attribution connectivity: 4 or 8");
  }
  const std::vector<ScoreAggregation>& scores = spec.evaluation.scores;
  if (scores.empty()) fail("evaluation: at least one score aggregation");
  for (std::size_t k = 0; k < scores.size(); ++k) {
    if (std::find(scores.begin(), scores.begin() + static_cast<std::ptrdiff_t>(k), scores[k]) !=
        scores.begin() + static_cast<std::ptrdiff_t>(k)) {
      fail("evaluation: score '" + std::string(to_string(scores[k])) + "' is listed twice");
    }
  }
}

Monitor MonitorBuilder::build() const {
  const Spec& spec = *spec_;
  check(spec);
  auto state = std::make_unique<Monitor::State>();
  Config& config = state->config;
  config.file = kBuilderFile;
  config.name = "monitor";
  config.plugin_paths = spec.plugin_paths;
  config.grid = spec.grid;
  config.evaluation = spec.evaluation;
  if (spec.attribution) {
    config.attribution.enabled = true;
    config.attribution.rule = *spec.attribution;
  }
  for (std::size_t i = 0; i < spec.sensors.size(); ++i) {
    const SensorSpec& s = spec.sensors[i];
    config.sensors.push_back(
        SensorConfig{plugin_use("sensor", i, s.name, s.plugin, s.params), s.device, std::nullopt});
    state->sensor_names.push_back(s.name);
    state->job.sensors.push_back(i);
  }
  for (std::size_t i = 0; i < spec.indicators.size(); ++i) {
    const IndicatorSpec& s = spec.indicators[i];
    config.indicators.push_back(plugin_use("indicator", i, s.name, s.plugin, s.params));
    state->indicator_names.push_back(s.name);
  }
  RunConfig run;
  run.name = "monitor";
  run.kind = RunConfig::Kind::kLog;
  run.fuse = true;
  config.runs.push_back(run);
  state->job.entry = 0;
  state->job.name = "monitor";

  // Unknown plugins, unknown parameters, values out of range, plugins that
  // refuse their parameters: the config's own checks.
  state->plugins = resolve_plugins(config, PluginRegistry::instance());
  state->devices = spec.devices;
  state->truth = spec.truth;
  if (config.grid.centre) state->make_replay(*config.grid.centre);
  return Monitor(std::move(state));
}

Monitor::Monitor(std::unique_ptr<State> state) : state_(std::move(state)) {}
Monitor::Monitor(Monitor&&) noexcept = default;
Monitor& Monitor::operator=(Monitor&&) noexcept = default;
Monitor::~Monitor() = default;

void Monitor::add_scan(const Scan& scan) {
  State& st = *state_;
  // Checked before anything changes, so that a refused scan leaves the
  // state as it was (RunReplay::add_scan checks the same after counting).
  if (scan.device >= st.devices.size()) {
    throw DataError(Location{kScanSource, 0, 0},
                    "scan of unknown device " + std::to_string(scan.device) + " (the monitor has " +
                        std::to_string(st.devices.size()) + " devices)");
  }
  const Device& device = st.devices[scan.device];
  if (scan.ranges.size() != device.beams.size()) {
    throw DataError(Location{kScanSource, 0, 0},
                    "scan has " + std::to_string(scan.ranges.size()) + " ranges, device '" +
                        device.name + "' has " + std::to_string(device.beams.size()) + " beams");
  }
  if (!std::isfinite(scan.robot.x) || !std::isfinite(scan.robot.y) ||
      !std::isfinite(scan.robot.theta)) {
    throw DataError(Location{kScanSource, 0, 0}, "scan pose is not finite");
  }
  if (!st.replay) st.make_replay(Point2{scan.robot.x, scan.robot.y});
  // Travel as the batch replay takes it (replay.cpp): the path length of the
  // robot poses, summed in the same order.
  if (!st.last) st.last = Point2{scan.robot.x, scan.robot.y};
  const double dx = scan.robot.x - st.last->x;
  const double dy = scan.robot.y - st.last->y;
  st.result.distance_m += std::sqrt(dx * dx + dy * dy);
  st.last = Point2{scan.robot.x, scan.robot.y};
  st.replay->add_scan(scan, st.result, kScanSource);
}

void Monitor::add_scan(std::size_t device, const Pose2& robot, std::span<const float> ranges,
                       double time_s) {
  Scan& scan = state_->scan;
  if (device > 0xffff) {
    throw DataError(Location{kScanSource, 0, 0},
                    "scan of unknown device " + std::to_string(device));
  }
  scan.device = static_cast<std::uint16_t>(device);
  scan.robot = robot;
  scan.time = time_s;
  scan.ranges.assign(ranges.begin(), ranges.end());  // reuses the capacity
  add_scan(scan);
}

void Monitor::add_scan(std::string_view device, const Pose2& robot, std::span<const float> ranges,
                       double time_s) {
  add_scan(device_index(device), robot, ranges, time_s);
}

std::size_t Monitor::device_index(std::string_view device) const {
  const std::vector<Device>& d = state_->devices;
  for (std::size_t i = 0; i < d.size(); ++i) {
    if (d[i].name == device) return i;
  }
  std::vector<std::string> names;
  names.reserve(d.size());
  for (const Device& x : d) names.push_back(x.name);
  throw DataError(Location{kScanSource, 0, 0}, "scan of unknown device '" + std::string(device) +
                                                   "' (devices: " + joined(names) + ")");
}

const std::vector<Device>& Monitor::devices() const noexcept { return state_->devices; }
const std::vector<std::string>& Monitor::sensor_names() const noexcept {
  return state_->sensor_names;
}
const std::vector<std::string>& Monitor::indicator_names() const noexcept {
  return state_->indicator_names;
}

namespace {
const ResolvedPlugin& indicator_of(const ResolvedPlugins& plugins, std::size_t i) {
  if (i >= plugins.indicators.size()) {
    throw ConfigError(Location{kMonitor, 0, 0},
                      "no indicator " + std::to_string(i) + " (the monitor has " +
                          std::to_string(plugins.indicators.size()) + ")");
  }
  return plugins.indicators[i];
}
}  // namespace

std::size_t Monitor::point_count(std::size_t indicator) const {
  return indicator_of(state_->plugins, indicator).point_count();
}
std::size_t Monitor::default_point(std::size_t indicator) const {
  return indicator_of(state_->plugins, indicator).default_point();
}
std::string Monitor::point_label(std::size_t indicator, std::size_t point) const {
  const ResolvedPlugin& p = indicator_of(state_->plugins, indicator);
  if (point >= p.point_count()) {
    throw ConfigError(Location{kMonitor, 0, 0},
                      "indicator '" + p.name + "' has no point " + std::to_string(point));
  }
  std::vector<double> values;
  p.point(point, values);
  return format_point(p, values);
}

std::optional<GridGeometry> Monitor::geometry() const {
  if (!state_->replay) return std::nullopt;
  return state_->replay->geometry();
}
bool Monitor::attributing() const noexcept {
  return state_->config.attribution.enabled && state_->job.sensors.size() >= 2;
}
std::uint64_t Monitor::scans() const noexcept { return state_->result.scans; }
std::uint64_t Monitor::readings() const noexcept { return state_->result.readings; }
std::uint64_t Monitor::skipped_readings() const noexcept { return state_->result.skipped_readings; }
std::uint64_t Monitor::cell_updates() const noexcept { return state_->result.cell_updates; }
double Monitor::distance_m() const noexcept { return state_->result.distance_m; }

std::size_t Monitor::bytes_per_cell() const noexcept {
  std::size_t bytes = sizeof(CellState) + sizeof(std::uint32_t);  // FusionGrid
  if (attributing()) {
    bytes += state_->job.sensors.size() * (sizeof(ShadowCell) + sizeof(std::uint32_t));
  }
  return bytes;
}

Sample Monitor::sample() {
  State& st = *state_;
  const int index = st.samples++;
  if (!st.replay) {
    Sample s;
    s.index = index;
    return s;
  }
  return st.replay->take_sample(index, st.result);
}

std::vector<std::uint32_t> Monitor::suspect_cells(std::size_t indicator, std::size_t point) {
  State& st = *state_;
  const ResolvedPlugin& p = indicator_of(st.plugins, indicator);
  if (point >= p.point_count()) {
    throw ConfigError(Location{kMonitor, 0, 0},
                      "indicator '" + p.name + "' has no point " + std::to_string(point));
  }
  std::vector<std::uint32_t> cells;
  if (!st.replay) return cells;
  detail::IndicatorState& is = st.replay->indicators()[indicator];
  is.evaluate(point);
  for (std::size_t c = 0; c < is.map.suspect.size(); ++c) {
    if (is.map.suspect[c] != 0) cells.push_back(static_cast<std::uint32_t>(c));
  }
  return cells;
}

std::optional<AttributionResult> Monitor::attribution() const {
  const State& st = *state_;
  if (!st.replay || !st.replay->attributing()) return std::nullopt;
  return attribute(st.replay->shadows(), st.replay->geometry(), st.config.attribution.rule);
}

std::string Monitor::advice_label(const std::vector<std::size_t>& advice) const {
  std::string s;
  for (const std::size_t k : advice) {
    if (k >= state_->sensor_names.size()) continue;
    if (!s.empty()) s.append(1, '+');
    s.append(state_->sensor_names[k]);
  }
  return s;
}

}  // namespace dsc
