// Planning the runs of an experiment: entries × seeds × sensors (DESIGN §6).
#include <algorithm>

#include "dsc/error.hpp"
#include "dsc/experiment.hpp"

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

}  // namespace dsc
