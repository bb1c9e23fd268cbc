#include "sources.hpp"

#include <fstream>

#include "dsc/error.hpp"
#include "dsc/map_io.hpp"
#include "dsc/own_log.hpp"
#include "dsc/sim/simulator.hpp"
#include "dsc/sim/world.hpp"

namespace fs = std::filesystem;

namespace dsc::cli {

namespace {

// The log format of a run entry: as configured, or guessed from the file.
std::string log_format(const RunConfig& entry) {
  if (entry.format != "auto") return entry.format;
  std::ifstream in(entry.path);
  std::string first;
  std::getline(in, first);
  if (first.rfind("dsclog", 0) == 0) return "dsclog";
  return "carmen";
}

std::unique_ptr<ScanSource> open_log(const RunConfig& entry) {
  if (!fs::exists(entry.path)) {
    throw DataError(Location{entry.path.string()}, "log file does not exist");
  }
  const std::string format = log_format(entry);
  if (format == "dsclog") return std::make_unique<OwnLogReader>(entry.path);
  throw ConfigError(entry.where, "log format '" + format + "' is not supported by this build");
}

}  // namespace

RunInputs make_run_inputs(const Config& /*config*/) {
  RunInputs in;
  in.open_source = [](const RunConfig& entry, std::uint64_t seed) -> std::unique_ptr<ScanSource> {
    if (entry.kind == RunConfig::Kind::kWorld) {
      return sim::make_source(sim::load_world(entry.path), sim::SimOptions{}, seed);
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
  return in;
}

}  // namespace dsc::cli
