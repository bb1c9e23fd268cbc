// Splitting the plan into shards by expected work (shard.hpp, docs/cluster.md).
#include <algorithm>
#include <charconv>
#include <map>
#include <numeric>

#include "dsc/error.hpp"
#include "dsc/shard.hpp"

namespace dsc {

namespace {

bool parse_count(std::string_view s, std::size_t& out) {
  if (s.empty()) return false;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && p == s.data() + s.size();
}

}  // namespace

ShardSpec parse_shard(const std::string& text, const std::string& what) {
  const std::size_t slash = text.find('/');
  ShardSpec s;
  const std::string_view t(text);
  const bool ok = slash != std::string::npos && parse_count(t.substr(0, slash), s.index) &&
                  parse_count(t.substr(slash + 1), s.count) && s.count >= 1 &&
                  s.count <= kMaxShards && s.index < s.count;
  if (!ok) {
    throw ConfigError(what + ": expected I/N, shard I (0-based) of N shards, 0 <= I < N <= " +
                      std::to_string(kMaxShards) + ", got '" +
                      (text.size() > 40 ? text.substr(0, 40) + "…" : text) + "'");
  }
  return s;
}

std::string to_string(const ShardSpec& shard) {
  return std::to_string(shard.index) + "/" + std::to_string(shard.count);
}

std::vector<double> expected_work(const Config& config, const RunInputs& inputs,
                                  const std::vector<RunJob>& jobs) {
  std::vector<double> work;
  work.reserve(jobs.size());
  // Each source is estimated once, however many sensors replay it.
  std::map<std::pair<std::size_t, std::uint64_t>, double> estimated;
  for (const RunJob& job : jobs) {
    const RunConfig& entry = config.runs[job.entry];
    const auto key = std::make_pair(job.entry, job.seed);
    auto it = estimated.find(key);
    if (it == estimated.end()) {
      it = estimated
               .emplace(key, inputs.expected_scans ? inputs.expected_scans(entry, job.seed) : 0.0)
               .first;
    }
    // A study run's piece of its log is known exactly (RunVariant).
    double scans = it->second;
    if (job.variant.active && job.variant.end_scan > job.variant.first_scan) {
      scans = static_cast<double>(job.variant.end_scan - job.variant.first_scan);
    }
    if (!(scans > 0.0)) scans = 1.0;  // unknown (or NaN): every run alike
    if (entry.max_scans) scans = std::min(scans, static_cast<double>(*entry.max_scans));
    work.push_back(std::max(scans, 1.0) * static_cast<double>(job.sensors.size()));
  }
  return work;
}

std::vector<std::size_t> assign_shards(const std::vector<double>& work,
                                       const std::vector<std::string>& group, std::size_t count) {
  if (count == 0) throw Error("assign_shards: no shards");
  if (group.size() != work.size()) throw Error("assign_shards: one group per job");
  // Each group's rank: the order of its first appearance.
  std::map<std::string, std::size_t> first_seen;
  std::vector<std::size_t> rank(work.size());
  for (std::size_t j = 0; j < work.size(); ++j) {
    rank[j] = first_seen.emplace(group[j], first_seen.size()).first->second;
  }
  std::vector<std::size_t> order(work.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  // Group by group; within a group longest first, then plan order (stable).
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (rank[a] != rank[b]) return rank[a] < rank[b];
    return work[a] > work[b];
  });
  std::vector<double> load(count, 0.0);
  std::vector<std::size_t> shard(work.size(), 0);
  for (const std::size_t j : order) {
    // The least loaded shard, the lowest index among equals.
    const auto least = std::min_element(load.begin(), load.end());
    const auto s = static_cast<std::size_t>(least - load.begin());
    shard[j] = s;
    load[s] += work[j];
  }
  return shard;
}

std::vector<std::size_t> assign_shards(const std::vector<double>& work, std::size_t count) {
  return assign_shards(work, std::vector<std::string>(work.size()), count);
}

std::vector<std::size_t> shard_jobs(const std::vector<std::size_t>& assignment, std::size_t shard) {
  std::vector<std::size_t> out;
  for (std::size_t j = 0; j < assignment.size(); ++j) {
    if (assignment[j] == shard) out.push_back(j);
  }
  return out;
}

ShardInfo make_shard_info(const Config& config, const std::vector<RunJob>& jobs,
                          const std::vector<double>& work, ShardSpec shard) {
  ShardInfo info;
  info.spec = shard;
  for (const RunJob& job : jobs) {
    info.plan_names.push_back(job.name);
    info.plan_sources.push_back(config.runs[job.entry].path.string());
    std::string sensors;
    for (const std::size_t k : job.sensors) {
      if (!sensors.empty()) sensors += '+';
      sensors += config.sensors[k].model.name;
    }
    info.plan_sensors.push_back(std::move(sensors));
  }
  info.plan_work = work;
  info.runs = shard_jobs(assign_shards(work, info.plan_sensors, shard.count), shard.index);
  return info;
}

}  // namespace dsc
