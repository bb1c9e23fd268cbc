// The experiment configuration: YAML -> typed config (docs/design.md §6, docs/config.md).
//
// load_config() checks the structure (unknown keys, types, ranges, required
// keys: every error names file:line:col and the key path). The config is data:
// resolve_plugins() (dsc/resolved_plugins.hpp) then checks each plugin's
// params against the schema the plugin declares.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "dsc/attribution.hpp"
#include "dsc/eval/baddeley.hpp"
#include "dsc/odometry_noise.hpp"
#include "dsc/params.hpp"
#include "dsc/score.hpp"
#include "dsc/yaml_reader.hpp"

namespace dsc {

// Limits of a config (docs/config.md, Limits); each is enforced by
// load_config with a ConfigError at the offending key.
inline constexpr long long kMaxRuns = 10000;  // runs after expanding seeds × sensors
inline constexpr long long kMaxSensors = 64;
inline constexpr long long kMaxIndicators = 256;
// The ranges the config accepts for `grid` and `attribution` (docs/config.md);
// MonitorBuilder checks its settings against the same ones.
inline constexpr double kGridSizeMin = 0.1;  // metres
inline constexpr double kGridSizeMax = 10000.0;
inline constexpr double kGridResolutionMin = 0.001;  // metres
inline constexpr double kGridResolutionMax = 100.0;
inline constexpr double kMaxGridCells = 1.0e8;
inline constexpr double kAttributionThresholdMin = 1e-9;
inline constexpr double kAttributionThresholdMax = 1e6;
inline constexpr double kAttributionRatioMin = 1.0;
inline constexpr double kAttributionRatioMax = 1e6;
inline constexpr int kMaxNameLength = 100;
// Names of the experiment, runs, sensors and indicators are single path
// components: a letter or digit, then letters, digits, '_', '-', '.'.
inline constexpr const char* kNamePattern = "[A-Za-z0-9][A-Za-z0-9_.-]*";

// A plugin as a config names it, with its params still as YAML (checked by
// resolve_plugins against the plugin's schema).
struct PluginUse {
  std::string name;    // label in outputs (defaults to the plugin name)
  std::string plugin;  // plugin name in the registry
  Location where;
  std::vector<std::pair<std::string, yaml::Value>> params;
};

struct SensorConfig {
  PluginUse model;     // a sensor-model plugin; model.name is the sensor's name
  std::string device;  // device of the scan source it reads (defaults to the name)
  std::optional<double> update_rate_hz;  // overrides the model's trait if set
};

struct GridConfig {
  double size_m = 28.0;
  double resolution_m = 0.1016;
  std::optional<Point2> centre;  // nothing = centred on the run's first pose
};

struct SamplingConfig {
  double first_m = 1.0;  // first sample after this much travel
  double every_m = 0.5;  // then every this much
  int count = 10;        // number of samples per run
};

// How samples are evaluated (docs/design.md §5, docs/config.md `evaluation`, docs/evaluation.md).
struct EvaluationConfig {
  // Conflict-score aggregations, in the order listed (at least one, no
  // duplicates); the first is the primary one.
  std::vector<ScoreAggregation> scores{kDefaultScoreAggregation};
  std::optional<double> error_threshold =
      300.0;  // degraded: Error >= this; nothing = k-means (k = 3)
  enum class Binarize { kOtsu, kLevel } binarize = Binarize::kOtsu;  // the error image
  double binarize_level = 0.5;  // kLevel: error > this is highlighted
  double baddeley_c = 100.0;    // Δ² cut-off, cells
  eval::BaddeleyX baddeley_x = eval::BaddeleyX::kUnion;
};

// A conflict map to draw at a chosen point (output.maps_at): the indicator's
// swept parameters listed here take these values, the others their default.
struct MapAt {
  std::string indicator;  // an indicator's name in this config
  std::vector<std::pair<std::string, double>> values;
  Location where;
};

// Conflict attribution in fused runs (docs/attribution.md, docs/config.md
// `attribution`): off unless asked for, so runs that do not ask pay nothing.
struct AttributionConfig {
  bool enabled = false;
  AttributionRule rule;
};

struct OutputConfig {
  std::filesystem::path dir;  // relative paths are relative to the working directory
  bool images = true;
  bool maps = true;  // map_server YAML + PGM of the final grid
  std::vector<MapAt> maps_at;
};

// Real-data studies (docs/real-data.md): which poses a log entry's runs map
// with. kLog: the poses as read; kCorrected: the corrected (SLAM) path,
// interpolated between corrected scans; kOdometry: the corrected pose at the
// run's first scan, then the log's own pose increments (raw odometry).
enum class PoseMode { kLog, kCorrected, kOdometry };
[[nodiscard]] const char* to_string(PoseMode mode) noexcept;  // "log", "corrected", "odometry"

// runs[].segments: the log cut into consecutive pieces of `length_m` of
// corrected travel, each starting at a scan with a corrected pose.
struct SegmentsConfig {
  double length_m = 6.0;
  int count = 0;  // at most this many, spread evenly over the log; 0 = all
  Location where;
};

// runs[].odometry_noise: Thrun et al.'s model (odometry_noise.hpp) applied to
// the increments of each pose mode; severity k uses α = k·alpha, one run per
// severity (0 = no noise: the poses unchanged).
struct OdometryNoiseConfig {
  OdometryAlphas alpha{};
  std::vector<double> severities;
  Location where;
};
inline constexpr double kMaxOdometrySeverity = 10.0;
inline constexpr double kMaxOdometryAlpha = 1.0;

// Where a run's scans come from: a log file or a simulated world.
struct RunConfig {
  std::string name;
  Location where;
  enum class Kind { kLog, kWorld } kind = Kind::kLog;
  std::filesystem::path path;                  // log file or world file (absolute after loading)
  std::string format = "auto";                 // logs: auto | carmen | dsclog | udacity
  std::optional<std::filesystem::path> rig;    // devices for formats without them
  std::optional<std::filesystem::path> truth;  // map_server YAML of the truth map
  std::vector<std::uint64_t> seeds;            // worlds: one run per seed
  std::vector<std::string> sensors;            // configured sensors used (empty = all)
  bool fuse = false;  // false: one run per sensor; true: all sensors into one grid
  std::optional<double> max_distance_m;  // stop after this much travel
  std::optional<long long> max_scans;    // stop after this many scans
  // Worlds: simulator options as YAML (read by the simulator, which checks
  // them strictly: docs/simulator.md). Absent = the simulator's defaults.
  std::optional<yaml::Value> sim;
  // Real-data studies (docs/real-data.md, docs/config.md `runs`).
  std::optional<std::filesystem::path> corrected;  // SLAM-corrected log of the same run
  Location corrected_where;
  bool log_poses_corrected = false;  // `log_poses: corrected`: the log's own poses are corrected
  bool truth_reference = false;      // `truth: reference`: built from the corrected scans
  Location truth_where;              // the `truth` key
  std::optional<SegmentsConfig> segments;
  std::vector<PoseMode> poses{PoseMode::kLog};
  std::optional<OdometryNoiseConfig> odometry_noise;
  // True if the entry's runs need the whole log in memory (segments, pose
  // modes, noise, a reference map).
  [[nodiscard]] bool is_study() const noexcept {
    return segments || odometry_noise || truth_reference || poses.size() != 1 ||
           poses.front() != PoseMode::kLog;
  }
  // True if the scans carry corrected poses (Scan::robot_true).
  [[nodiscard]] bool has_corrected_poses() const noexcept {
    return corrected.has_value() || log_poses_corrected;
  }
};

struct Config {
  std::filesystem::path file;  // the config file itself
  std::string name;
  std::vector<std::filesystem::path> plugin_paths;  // absolute
  std::optional<std::filesystem::path> data_dir;    // absolute
  GridConfig grid;
  std::vector<SensorConfig> sensors;
  bool all_indicators = false;  // `indicators: all`
  std::vector<PluginUse> indicators;
  std::vector<RunConfig> runs;
  SamplingConfig sampling;
  EvaluationConfig evaluation;
  AttributionConfig attribution;
  OutputConfig output;
  std::uint64_t seed = 0;  // base seed for anything random in the experiment
};

struct LoadOptions {
  // Overrides the config's data_dir (CLI --data-dir); DSC_DATA_DIR is used
  // when neither this nor the config sets it.
  std::optional<std::filesystem::path> data_dir;
};

// Reads and structurally validates a config. Throws ConfigError.
[[nodiscard]] Config load_config(const std::filesystem::path& file,
                                 const LoadOptions& options = {});
// The same from the config's text: `file` names it in messages and anchors
// its relative paths; it is not read (the file size limit is load_config's).
// Throws ConfigError.
[[nodiscard]] Config parse_config(const std::string& text, const std::filesystem::path& file,
                                  const LoadOptions& options = {});

}  // namespace dsc
