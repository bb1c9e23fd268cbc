#include "sources.hpp"

#include <fmt/core.h>
#include <zlib.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <map>
#include <mutex>

#include "dsc/carmen.hpp"
#include "dsc/error.hpp"
#include "dsc/map_io.hpp"
#include "dsc/own_log.hpp"
#include "dsc/rig.hpp"
#include "dsc/sim/simulator.hpp"
#include "dsc/sim/world.hpp"
#include "dsc/udacity.hpp"

namespace fs = std::filesystem;

namespace dsc::cli {

namespace {

// The log format of a run entry: as configured, or guessed: a folder holding
// measurement.txt is the udacity set, a file starting with "dsclog" is ours,
// anything else is read as CARMEN.
std::string log_format(const RunConfig& entry) {
  if (entry.format != "auto") return entry.format;
  if (fs::is_directory(entry.path) && fs::exists(entry.path / "measurement.txt")) return "udacity";
  std::ifstream in(entry.path);
  std::string first;
  std::getline(in, first);
  if (first.rfind("dsclog", 0) == 0) return "dsclog";
  return "carmen";
}

// A source whose devices are replaced by a rig's devices of the same name
// (mounting poses, range limits); the beam counts must agree.
class RiggedSource final : public ScanSource {
 public:
  RiggedSource(std::unique_ptr<ScanSource> inner, const std::vector<Device>& rig,
               const RunConfig& entry)
      : inner_(std::move(inner)), devices_(inner_->devices()) {
    for (const Device& r : rig) {
      bool found = false;
      for (Device& d : devices_) {
        if (d.name != r.name) continue;
        if (d.beams.size() != r.beams.size()) {
          throw ConfigError(entry.where,
                            "rig device '" + r.name + "' has " + std::to_string(r.beams.size()) +
                                " beams but the log's has " + std::to_string(d.beams.size()));
        }
        d = r;
        found = true;
      }
      if (!found) {
        throw ConfigError(entry.where,
                          "rig device '" + r.name + "' is not in the log " + inner_->description());
      }
    }
  }
  const std::vector<Device>& devices() const override { return devices_; }
  bool next(Scan& out) override { return inner_->next(out); }
  std::string description() const override { return inner_->description(); }

 private:
  std::unique_ptr<ScanSource> inner_;
  std::vector<Device> devices_;
};

// Refuses what a log reader must not open: a missing path (reported at the
// run entry of the config), a FIFO, device or socket (reading would block or
// never end), and a folder unless it is a udacity log folder.
void check_log_path(const RunConfig& entry) {
  std::error_code ec;
  const fs::file_status st = fs::status(entry.path, ec);
  if (ec || !fs::exists(st)) {
    throw DataError(entry.where, "log '" + entry.path.string() + "' does not exist");
  }
  if (fs::is_directory(st)) {
    if (fs::exists(entry.path / "measurement.txt", ec)) return;
    throw DataError(Location{entry.path.string()},
                    "is a folder, not a log file (a udacity log folder holds measurement.txt)");
  }
  if (!fs::is_regular_file(st)) {
    throw DataError(Location{entry.path.string()},
                    "is not a regular file (device, FIFO or socket); logs must be files");
  }
}

// A log held in memory, shared by the runs of a study entry (read once).
struct HeldLog {
  std::vector<Device> devices;
  std::vector<Scan> scans;
  std::string description;
};

class HeldLogSource final : public ScanSource {
 public:
  explicit HeldLogSource(std::shared_ptr<const HeldLog> log) : log_(std::move(log)) {}
  const std::vector<Device>& devices() const override { return log_->devices; }
  bool next(Scan& out) override { return next_held_scan(log_->scans, cursor_, out); }
  std::string description() const override { return log_->description; }

 private:
  std::shared_ptr<const HeldLog> log_;
  std::size_t cursor_ = 0;
};

void check_file(const fs::path& p, const Location& where, const char* what) {
  std::error_code ec;
  const fs::file_status st = fs::status(p, ec);
  if (ec || !fs::exists(st)) {
    throw DataError(where, fmt::format("{} '{}' does not exist", what, p.string()));
  }
  if (!fs::is_regular_file(st)) {
    throw DataError(Location{p.string()}, "is not a regular file; logs must be files");
  }
}

// The scans of a study entry: a raw log paired with its corrected log
// (CarmenPairedSource; every corrected scan must be found in the raw log), or
// a CARMEN log whose poses are the corrected ones (log_poses: corrected).
std::shared_ptr<const HeldLog> read_study_log(const RunConfig& entry) {
  check_log_path(entry);
  auto log = std::make_shared<HeldLog>();
  if (entry.corrected) {
    check_file(*entry.corrected, entry.corrected_where, "corrected log");
    CarmenPairedSource paired(entry.path, *entry.corrected);
    if (paired.unmatched() > 0) {
      throw DataError(
          Location{entry.corrected->string(), static_cast<int>(paired.first_unmatched_line())},
          fmt::format("run '{}', key 'corrected': {} of the {} scans of this log are not in {} "
                      "(no raw scan, in order, has the same ranges within 0.011 m); this is the "
                      "first — is it the corrected log of the same run?",
                      entry.name, paired.unmatched(), paired.unmatched() + paired.matched(),
                      entry.path.string()));
    }
    log->devices = paired.devices();
    log->scans = paired.scans();
    log->description = paired.description();
  } else {
    CarmenOptions options;
    options.poses_corrected = entry.log_poses_corrected;
    CarmenReader reader(entry.path, options);
    log->devices = reader.devices();
    log->scans = reader.scans();
    log->description = reader.description();
  }
  return log;
}

std::unique_ptr<ScanSource> open_log(const RunConfig& entry) {
  check_log_path(entry);
  const std::string format = log_format(entry);
  std::unique_ptr<ScanSource> source;
  if (format == "dsclog") {
    source = std::make_unique<OwnLogReader>(entry.path);
  } else if (format == "udacity") {
    source = std::make_unique<UdacitySonarReader>(entry.path);
  } else {
    source = std::make_unique<CarmenReader>(entry.path);
  }
  if (entry.rig)
    source = std::make_unique<RiggedSource>(std::move(source), load_rig(*entry.rig), entry);
  return source;
}

// The lines of a log file, plain or gzip (zlib reads both): its records, of
// which the scans are most (for the shard balance: shard.hpp).
double count_lines(const fs::path& file) {
  gzFile f = gzopen(file.c_str(), "rb");
  if (f == nullptr) return 0.0;
  static constexpr unsigned kChunk = 1U << 16;
  std::vector<char> buf(kChunk);
  double lines = 0.0;
  int n = 0;
  while ((n = gzread(f, buf.data(), kChunk)) > 0) {
    lines += static_cast<double>(std::count(buf.data(), buf.data() + n, '\n'));
  }
  gzclose(f);
  return lines;
}

// The scans a run entry is expected to deliver: for a world, the simulated
// drive's duration × the enabled devices' firing rates (scaled down to the
// entry's max_distance_m); for a log, its lines (a udacity folder: those of
// measurement.txt).
double expected_scans(const RunConfig& entry, std::uint64_t seed) {
  if (entry.kind == RunConfig::Kind::kWorld) {
    const sim::World world = sim::load_world(entry.path);
    const sim::SimOptions o = entry.sim ? sim::read_sim_options(*entry.sim) : sim::SimOptions{};
    const double rate = (o.sonar.enabled ? 1.0 / o.sonar.period : 0.0) +
                        (o.laser.enabled ? 1.0 / o.laser.period : 0.0);
    double scans = sim::RobotPath(world.trajectory, seed).end_time() * rate;
    if (entry.max_distance_m && *entry.max_distance_m < world.trajectory.distance) {
      scans *= *entry.max_distance_m / world.trajectory.distance;
    }
    return scans;
  }
  std::error_code ec;
  if (fs::is_directory(entry.path, ec)) return count_lines(entry.path / "measurement.txt");
  return count_lines(entry.path);
}

}  // namespace

RunInputs make_run_inputs(const Config& /*config*/) {
  RunInputs in;
  // Study logs by entry name, read once (runs of one entry run in parallel).
  struct Held {
    std::mutex mutex;
    std::map<std::string, std::shared_ptr<const HeldLog>> logs;
  };
  auto held = std::make_shared<Held>();
  in.open_source = [held](const RunConfig& entry,
                          std::uint64_t seed) -> std::unique_ptr<ScanSource> {
    if (entry.kind == RunConfig::Kind::kLog && (entry.is_study() || entry.has_corrected_poses())) {
      std::shared_ptr<const HeldLog> log;
      {
        std::lock_guard lock(held->mutex);
        auto& slot = held->logs[entry.name];
        if (!slot) slot = read_study_log(entry);
        log = slot;
      }
      std::unique_ptr<ScanSource> source = std::make_unique<HeldLogSource>(std::move(log));
      if (entry.rig) {
        source = std::make_unique<RiggedSource>(std::move(source), load_rig(*entry.rig), entry);
      }
      return source;
    }
    if (entry.kind == RunConfig::Kind::kWorld) {
      const sim::SimOptions options =
          entry.sim ? sim::read_sim_options(*entry.sim) : sim::SimOptions{};
      return sim::make_source(sim::load_world(entry.path), options, seed);
    }
    return open_log(entry);
  };
  in.truth = [](const RunConfig& entry, std::uint64_t /*seed*/,
                const GridGeometry& geometry) -> std::optional<LabelMap> {
    if (entry.truth) return resample(read_map_server(*entry.truth).map, geometry);
    if (entry.kind == RunConfig::Kind::kWorld) {
      return sim::truth_map(sim::load_world(entry.path), geometry);
    }
    return std::nullopt;
  };
  in.truth_geometry = [](const RunConfig& entry) -> std::optional<GridGeometry> {
    if (entry.truth) return read_map_server(*entry.truth).map.geometry;
    return std::nullopt;
  };
  in.expected_scans = expected_scans;
  return in;
}

}  // namespace dsc::cli
