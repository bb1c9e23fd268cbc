// The online monitor (docs/monitor.md, issue 17 item 4): the batch replay's
// grid, sensor models, indicators and conflict attribution, fed one scan at a
// time, answering at any moment what a batch run records at a sample.
//
//   dsc::Monitor monitor = dsc::MonitorBuilder()
//       .device(laser_device)                         // dsc::Device, e.g. a CarmenReader's
//       .sensor("laser", "laser_beam", {{"max_range", 32.0}})
//       .indicator("gambino", {{"threshold", 2.0}})
//       .indicator("total", {{"threshold", 1.0}})
//       .grid(80.0, 0.1016)
//       .build();                                     // throws dsc::Error on bad input
//   for (...) {
//     monitor.add_scan("laser", pose, ranges);        // metres, radians
//     const dsc::Sample s = monitor.sample();         // scores, suspect cells, attribution
//   }
//
// What it computes is exactly what `dsconflict run` computes for a run of one
// source with the builder's sensors fused into one grid (`fuse: true`; one
// sensor: a plain run) — the same plugins, loaded through the same registry,
// and the same per-scan code (core/src/experiment/run_state.hpp, RunReplay):
// a sample taken before the scan the batch run would sample before is equal
// to the batch run's, field by field (tests/unit/test_core_monitor.cpp).
//
// Cost: add_scan allocates nothing once warm (the first scans size the
// buffers; the first scan of a grid centred on it makes the grid) and makes
// one virtual call per reading (the sensor model) and one per indicator per
// scan, none per cell. The
// answers (sample(), suspect_cells(), attribution()) evaluate the indicators
// and the rule on the whole grid: call them at the rate you need them.
//
// A moved-from Monitor or MonitorBuilder may only be destroyed or assigned
// to.
//
// Thread-safety: a Monitor is used by one thread at a time; distinct
// monitors are independent and may run on distinct threads. build() scans
// the process-wide plugin registry, which is not thread-safe: build
// monitors on one thread (or one at a time).
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <initializer_list>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "dsc/attribution.hpp"
#include "dsc/config.hpp"
#include "dsc/experiment.hpp"
#include "dsc/grid.hpp"
#include "dsc/map_io.hpp"
#include "dsc/scan.hpp"

namespace dsc {

// A plugin parameter as given to the builder, checked against the plugin's
// schema exactly as a config's value would be (docs/config.md): a number
// (real or integer parameters; an integer must be whole), a bool, the name
// of a choice, or — for a swept parameter — the list of values to sweep:
//   {"threshold", 2}, {"rise", "relative"}, {"threshold", {0.5, 1.0, 2.0}}
class MonitorValue {
 public:
  using Value = std::variant<double, bool, std::string, std::vector<double>>;
  // Implicit on purpose, so that parameter lists read as above.
  template <typename T>
  requires(std::is_arithmetic_v<T> && !std::is_same_v<T, bool>) MonitorValue(T number)
      : value_(static_cast<double>(number)) {}
  MonitorValue(bool flag) : value_(flag) {}
  MonitorValue(const char* choice) : value_(std::string(choice)) {}
  MonitorValue(std::string choice) : value_(std::move(choice)) {}
  MonitorValue(std::vector<double> sweep) : value_(std::move(sweep)) {}
  MonitorValue(std::initializer_list<double> sweep) : value_(std::vector<double>(sweep)) {}
  [[nodiscard]] const Value& value() const noexcept { return value_; }

 private:
  Value value_;
};
using MonitorParams = std::vector<std::pair<std::string, MonitorValue>>;

class Monitor;

// Builds a Monitor without a config file. Every setter returns *this; every
// check is made by build(), which throws (nothing is half-built):
//   ConfigError  no sensor; a sensor reading a device the builder has not
//                been given; a name used twice; a parameter the plugin does
//                not have or a value out of its schema's range; a plugin
//                that refuses its parameters; a grid out of range;
//   PluginError  no plugin of that name and kind on the search path (the
//                message lists the plugins found and the folders searched).
class MonitorBuilder {
 public:
  MonitorBuilder();
  ~MonitorBuilder();
  MonitorBuilder(const MonitorBuilder&);
  MonitorBuilder& operator=(const MonitorBuilder&);
  MonitorBuilder(MonitorBuilder&&) noexcept;
  MonitorBuilder& operator=(MonitorBuilder&&) noexcept;

  // A device scans may come from (beam mounting poses in the robot frame,
  // range limits in metres: dsc::Device). Devices are indexed in the order
  // given: Scan::device of add_scan(const Scan&) is such an index.
  MonitorBuilder& device(Device device);
  MonitorBuilder& devices(const std::vector<Device>& devices);  // e.g. ScanSource::devices()

  // A sensor: a sensor-model plugin (`plugin`, e.g. "laser_beam",
  // "sonar_cone") with its parameters, reading the scans of device `device`
  // (empty: the device named `name`). Every sensor feeds the one grid.
  MonitorBuilder& sensor(std::string name, std::string plugin, MonitorParams params = {},
                         std::string device = {});
  // An indicator plugin (e.g. "gambino", "total") with its parameters; a
  // swept parameter not given takes the plugin's default sweep. `name`
  // labels it (empty: the plugin's name).
  MonitorBuilder& indicator(std::string plugin, MonitorParams params = {}, std::string name = {});

  // The grid: a square of size_m metres, cells of resolution_m metres
  // (default 28 m at 0.1016 m, the paper's), centred on the first scan's
  // robot pose unless centre() is given.
  MonitorBuilder& grid(double size_m, double resolution_m);
  MonitorBuilder& centre(Point2 centre_m);

  // Conflict attribution (docs/attribution.md) with this rule; used when at
  // least two sensors are built. Off by default: it costs 44 bytes per
  // sensor per cell and a scalar combination per cell update.
  MonitorBuilder& attribution(const AttributionRule& rule = {});

  // The score aggregations and, with a truth map, how Error and Δ² are
  // taken (EvaluationConfig; default: mean_suspect, Otsu, Baddeley c = 100).
  MonitorBuilder& evaluation(const EvaluationConfig& evaluation);
  // A truth map for the grid (called once, when the grid is made): samples
  // then have the map Error (Eq. 2), Δ² per indicator point and the Error of
  // the advised map. A robot has none; tests and simulations do.
  MonitorBuilder& truth(std::function<std::optional<LabelMap>(const GridGeometry&)> truth);

  // A folder searched for plugins before DSC_PLUGIN_PATH and the program's
  // own tree (dsc::plugin_search_path).
  MonitorBuilder& plugin_path(std::filesystem::path folder);

  [[nodiscard]] Monitor build() const;

 private:
  struct Spec;
  // build()'s checks of the builder's settings (throws ConfigError).
  static void check(const Spec& spec);
  std::unique_ptr<Spec> spec_;
};

class Monitor {
 public:
  Monitor(Monitor&&) noexcept;
  Monitor& operator=(Monitor&&) noexcept;
  ~Monitor();

  // ---- Feeding it. Each call is one scan: one firing of one device, its
  // ranges in metres (one per beam, in the device's beam order; a range not
  // finite or below the device's min_range_m is skipped, one at or beyond
  // max_range_m is a no-echo reading), posed by `robot` (metres, radians, in
  // the map frame). Scans of a device no sensor reads are counted and
  // ignored. Throws DataError for an unknown device or a range count that is
  // not the device's beam count; the state is then unchanged. Allocates
  // nothing once the scan buffer has the device's size.
  void add_scan(const Scan& scan);  // scan.device: index into devices()
  void add_scan(std::size_t device, const Pose2& robot, std::span<const float> ranges,
                double time_s = 0.0);
  void add_scan(std::string_view device, const Pose2& robot, std::span<const float> ranges,
                double time_s = 0.0);
  // The index of the device of that name; throws DataError if there is none.
  [[nodiscard]] std::size_t device_index(std::string_view device) const;

  // ---- What it holds.
  [[nodiscard]] const std::vector<Device>& devices() const noexcept;
  [[nodiscard]] const std::vector<std::string>& sensor_names() const noexcept;
  [[nodiscard]] const std::vector<std::string>& indicator_names() const noexcept;
  // Sweep points of indicator i; the index of its default point (each swept
  // parameter at its schema default); "threshold=2" for point p.
  [[nodiscard]] std::size_t point_count(std::size_t indicator) const;
  [[nodiscard]] std::size_t default_point(std::size_t indicator) const;
  [[nodiscard]] std::string point_label(std::size_t indicator, std::size_t point) const;
  // The grid; nothing before the first scan when it is centred on that
  // scan's pose.
  [[nodiscard]] std::optional<GridGeometry> geometry() const;
  [[nodiscard]] bool attributing() const noexcept;  // attribution on and ≥ 2 sensors
  // Counters since build(): scans added, readings integrated, readings
  // skipped (invalid ranges), cell updates, and travel (metres: the path
  // length of the robot poses of the scans added).
  [[nodiscard]] std::uint64_t scans() const noexcept;
  [[nodiscard]] std::uint64_t readings() const noexcept;
  [[nodiscard]] std::uint64_t skipped_readings() const noexcept;
  [[nodiscard]] std::uint64_t cell_updates() const noexcept;
  [[nodiscard]] double distance_m() const noexcept;
  // Bytes of core state per grid cell: the fusion grid's state (36) and the
  // shadow states (44 per sensor, attribution only). The indicators' own
  // per-cell state comes on top (docs/monitor.md has measured totals).
  [[nodiscard]] std::size_t bytes_per_cell() const noexcept;

  // ---- Answers (each reads the state after the last scan added).
  // What a batch run records at a sample (dsc::Sample): for every indicator
  // and every point of its sweep the conflict score under each aggregation
  // (score[p · scores + k]) and the number of suspect cells; with a truth map
  // Error, Δ²; with attribution, per sensor the self-conflict, the
  // attribution score A_s (Σ_s A_s = 1, all 0 with no conflict) and the
  // blamed cells, the cross-conflict, and the source-switch advice (the
  // sensor indices to map with from here on). index = the number of earlier
  // sample() calls; distance_m, scans, readings and cell_updates are the
  // counters above. Before the first scan of a grid centred on it: counters
  // only (no indicators, no attribution).
  [[nodiscard]] Sample sample();
  // The suspect cells (ascending grid indices, GridGeometry::index) of
  // indicator i at sweep point p.
  [[nodiscard]] std::vector<std::uint32_t> suspect_cells(std::size_t indicator, std::size_t point);
  // The blame rule on the current state, per cell, per region and per
  // sensor (docs/attribution.md); nothing unless attributing().
  [[nodiscard]] std::optional<AttributionResult> attribution() const;
  // The names of the sensors of an advice (Sample::attribution->advice),
  // joined by '+' as in samples.csv, e.g. "laser" or "sonar+laser".
  [[nodiscard]] std::string advice_label(const std::vector<std::size_t>& advice) const;

 private:
  friend class MonitorBuilder;
  struct State;
  explicit Monitor(std::unique_ptr<State> state);
  std::unique_ptr<State> state_;
};

}  // namespace dsc
