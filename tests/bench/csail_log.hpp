// The real-log benchmarks' common setup (bench_mrpt, bench_replay_parts):
// the 1,988 FLASER scans of MIT CSAIL with raw odometry, the grid both
// mappers use (0.1016 m cells, an 80 m square centred on the first pose),
// and laser_beam configured as in the same-run comparison with MRPT (ranges
// used up to 8 m; a range ≥ 32 m, the FLASER sentinel, is a no-echo beam
// that clears free space). The log: $DSC_CSAIL_LOG, else <shared data>/
// mit-csail/mit-csail.clf (DSC_SHARED_DATA_DIR); a program checks
// csail::log_path() exists before using the rest.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <dsc/carmen.hpp>
#include <dsc/params.hpp>
#include <dsc/registry.hpp>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace csail {

inline constexpr double kResolution = 0.1016;  // m
inline constexpr double kGridSize = 80.0;      // m
inline constexpr double kUsedRange = 8.0;      // m
inline constexpr double kNoEcho = 32.0;        // m: a range ≥ this is invalid

inline std::filesystem::path log_path() {
  if (const char* p = std::getenv("DSC_CSAIL_LOG")) return p;
  return std::filesystem::path(DSC_SHARED_DATA_DIR) / "mit-csail" / "mit-csail.clf";
}

struct Log {
  std::vector<dsc::Scan> scans;
  dsc::Device device;
  dsc::GridGeometry geometry;
};

// The whole log, read once.
inline const Log& the_log() {
  static const Log log = [] {
    Log l;
    dsc::CarmenOptions options;
    options.pose = dsc::CarmenOptions::PoseSource::kOdometry;
    options.max_range_m = kNoEcho;
    dsc::CarmenReader reader(log_path(), options);
    l.device = reader.devices().at(0);
    l.scans = reader.scans();
    const dsc::Pose2 first = l.scans.front().robot;
    l.geometry = dsc::GridGeometry::centered(kGridSize, kResolution, {first.x, first.y});
    return l;
  }();
  return log;
}

// A plugin from the default search path (the build tree's plugins).
inline const dsc::LoadedPlugin& plugin(dsc::PluginKind kind, const std::string& name) {
  auto& reg = dsc::PluginRegistry::instance();
  if (reg.try_find(kind, name) == nullptr) reg.scan(dsc::plugin_search_path());
  return reg.find(kind, name);
}

// FNV-1a (64 bit) over bytes, continuing from h (kFnvBasis to start): the
// fingerprints the programs print so that a change can show it leaves the
// grid, the records or the evidence bit-identical.
inline constexpr std::uint64_t kFnvBasis = 14695981039346656037ULL;
inline std::uint64_t fnv1a(std::uint64_t h, const void* data, std::size_t bytes) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < bytes; ++i) h = (h ^ p[i]) * 1099511628211ULL;
  return h;
}

// laser_beam with the comparison's ranges, bound to `g`.
inline std::unique_ptr<dsc::SensorModel> laser_model(const dsc::GridGeometry& g) {
  const dsc::LoadedPlugin& p = plugin(dsc::PluginKind::kSensorModel, "laser_beam");
  dsc::ParamValues params = dsc::default_fixed_params(p.info->schema);
  params.set("max_range", kNoEcho);
  params.set("max_used_range", kUsedRange);
  auto model = p.create_sensor(params);
  model->bind(g);
  return model;
}

}  // namespace csail
