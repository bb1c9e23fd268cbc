// attribution.csv and attribution.md of a result folder (experiment.hpp,
// docs/attribution.md): the rule's accuracy where the truth is known.
#include <fmt/core.h>
#include <fmt/os.h>

#include <map>

#include "dsc/error.hpp"
#include "dsc/experiment.hpp"

namespace fs = std::filesystem;

namespace dsc {

namespace {

// The name of a run's sensor k, or "undecided".
std::string verdict_name(const Config& config, const RunJob& job, int verdict) {
  if (verdict == kUndecided) return "undecided";
  return config.sensors[job.sensors[static_cast<std::size_t>(verdict)]].model.name;
}

// Right/decided counts of one scope (runs or regions) of one environment.
struct Tally {
  std::size_t judged = 0;     // cases whose truth names a sensor
  std::size_t rule = 0;       // the rule named it
  std::size_t undecided = 0;  // the rule named none
  std::size_t larger_con = 0;
  std::map<std::string, std::size_t> always;  // "always blame s" right, per sensor name

  void add(const Config& config, const RunJob& job, int truth, int rule_v, int con_v) {
    if (truth == kUndecided) return;
    ++judged;
    rule += rule_v == truth ? 1 : 0;
    undecided += rule_v == kUndecided ? 1 : 0;
    larger_con += con_v == truth ? 1 : 0;
    for (const SensorConfig& sc : config.sensors) always[sc.model.name] += 0;
    always[verdict_name(config, job, truth)] += 1;
  }
  void merge(const Tally& o) {
    judged += o.judged;
    rule += o.rule;
    undecided += o.undecided;
    larger_con += o.larger_con;
    for (const auto& [k, v] : o.always) always[k] += v;
  }
};

std::string percent(std::size_t n, std::size_t of) {
  return of == 0 ? std::string("–")
                 : fmt::format("{:.0f} % ({}/{})",
                               100.0 * static_cast<double>(n) / static_cast<double>(of), n, of);
}

std::string ratio_text(std::uint64_t n, std::uint64_t of) {
  return of == 0 ? std::string("–")
                 : fmt::format("{:.3f}", static_cast<double>(n) / static_cast<double>(of));
}

}  // namespace

std::string format_attribution_accuracy(const Config& config,
                                        const std::vector<RunResult>& results) {
  std::vector<std::string> envs;
  std::map<std::string, Tally> runs, regions;
  std::map<std::string, std::map<std::string, CellCounts>> cells;  // env -> sensor -> counts
  for (const RunResult& r : results) {
    if (!r.attribution) continue;
    const std::string& env = config.runs[r.job.entry].name;
    if (runs.find(env) == runs.end()) envs.push_back(env);
    const AttributionOutcome& o = *r.attribution;
    runs[env].add(config, r.job, o.truth, o.rule, o.larger_con);
    for (const RegionOutcome& ro : o.regions) {
      regions[env].add(config, r.job, ro.truth, ro.rule, ro.larger_con);
    }
    for (std::size_t k = 0; k < o.cells.size(); ++k) {
      CellCounts& c = cells[env][config.sensors[r.job.sensors[k]].model.name];
      c.blamed += o.cells[k].blamed;
      c.wrong += o.cells[k].wrong;
      c.both += o.cells[k].both;
    }
  }
  std::string md = "# Attribution against the truth\n\n";
  if (envs.empty()) {
    return md + "No fused run with a truth map: nothing to score (docs/attribution.md).\n";
  }
  md += fmt::format(
      "Rule: conflicted cells Σ Con ≥ {}, a sensor blamed when its share ≥ {} × every other, "
      "regions of ≥ {} cells ({}-connected). The truth blames the sensor whose own map has the "
      "larger Error (Eq. 2); cases where the Errors tie are not counted (docs/attribution.md).\n",
      config.attribution.rule.threshold, config.attribution.rule.ratio,
      config.attribution.rule.min_region_cells, config.attribution.rule.connectivity);
  std::vector<std::string> names;
  for (const SensorConfig& sc : config.sensors) names.push_back(sc.model.name);
  const auto table = [&](const char* title, std::map<std::string, Tally>& tallies) {
    md += fmt::format("\n## {}\n\n| environment | judged | rule right | rule undecided |", title);
    for (const std::string& n : names) md += fmt::format(" always {} |", n);
    md += " larger total Con |\n|---|---|---|---|";
    for (std::size_t i = 0; i < names.size(); ++i) md += "---|";
    md += "---|\n";
    Tally all;
    const auto row = [&](const std::string& label, Tally& t) {
      md += fmt::format("| {} | {} | {} | {} |", label, t.judged, percent(t.rule, t.judged),
                        percent(t.undecided, t.judged));
      for (const std::string& n : names) md += fmt::format(" {} |", percent(t.always[n], t.judged));
      md += fmt::format(" {} |\n", percent(t.larger_con, t.judged));
    };
    for (const std::string& e : envs) {
      row(e, tallies[e]);
      all.merge(tallies[e]);
    }
    row("**overall**", all);
  };
  table("Per run (final map)", runs);
  table("Per region (final map)", regions);
  md +=
      "\n## Per cell (final map)\n\nBlamed: cells whose region blames the sensor. Wrong: cells "
      "the sensor updated, labelled by the truth, whose own-map cell error > 0.5.\n\n"
      "| environment | sensor | blamed | wrong | both | precision | recall |\n"
      "|---|---|---|---|---|---|---|\n";
  std::map<std::string, CellCounts> overall;
  for (const std::string& e : envs) {
    for (const std::string& n : names) {
      const auto it = cells[e].find(n);
      if (it == cells[e].end()) continue;
      const CellCounts& c = it->second;
      md += fmt::format("| {} | {} | {} | {} | {} | {} | {} |\n", e, n, c.blamed, c.wrong, c.both,
                        ratio_text(c.both, c.blamed), ratio_text(c.both, c.wrong));
      overall[n].blamed += c.blamed;
      overall[n].wrong += c.wrong;
      overall[n].both += c.both;
    }
  }
  for (const std::string& n : names) {
    const auto it = overall.find(n);
    if (it == overall.end()) continue;
    const CellCounts& c = it->second;
    md += fmt::format("| **overall** | {} | {} | {} | {} | {} | {} |\n", n, c.blamed, c.wrong,
                      c.both, ratio_text(c.both, c.blamed), ratio_text(c.both, c.wrong));
  }
  return md;
}

void write_attribution_files(const fs::path& dir, const Config& config,
                             const std::vector<RunResult>& results) {
  const fs::path csv = dir / "attribution.csv";
  try {
    auto out = fmt::output_file(csv.string());
    out.print("run,entry,scope,region,cells");
    for (const SensorConfig& sc : config.sensors) {
      out.print(",{},{},{},{}", csv_field(fmt::format("error_{}", sc.model.name)),
                csv_field(fmt::format("blamed_cells_{}", sc.model.name)),
                csv_field(fmt::format("wrong_cells_{}", sc.model.name)),
                csv_field(fmt::format("both_cells_{}", sc.model.name)));
    }
    out.print(",truth,rule,larger_con\n");
    for (const RunResult& r : results) {
      if (!r.attribution) continue;
      const AttributionOutcome& o = *r.attribution;
      const std::string head =
          fmt::format("{},{}", csv_field(r.job.name), csv_field(config.runs[r.job.entry].name));
      // Per config sensor: the run's sensor index, or none.
      const auto local = [&](std::size_t c) -> int {
        for (std::size_t k = 0; k < r.job.sensors.size(); ++k) {
          if (r.job.sensors[k] == c) return static_cast<int>(k);
        }
        return -1;
      };
      std::uint64_t cells_total = 0;
      for (const RegionOutcome& ro : o.regions) cells_total += ro.cells;
      out.print("{},map,,{}", head, cells_total);
      for (std::size_t c = 0; c < config.sensors.size(); ++c) {
        const int k = local(c);
        if (k < 0) {
          out.print(",,,,");
          continue;
        }
        const CellCounts& cc = o.cells[static_cast<std::size_t>(k)];
        out.print(",{},{},{},{}", o.error[static_cast<std::size_t>(k)], cc.blamed, cc.wrong,
                  cc.both);
      }
      out.print(",{},{},{}\n", csv_field(verdict_name(config, r.job, o.truth)),
                csv_field(verdict_name(config, r.job, o.rule)),
                csv_field(verdict_name(config, r.job, o.larger_con)));
      for (std::size_t g = 0; g < o.regions.size(); ++g) {
        const RegionOutcome& ro = o.regions[g];
        out.print("{},region,{},{}", head, g, ro.cells);
        for (std::size_t c = 0; c < config.sensors.size(); ++c) {
          const int k = local(c);
          if (k < 0) {
            out.print(",,,,");
          } else {
            out.print(",{},,,", ro.error[static_cast<std::size_t>(k)]);
          }
        }
        out.print(",{},{},{}\n", csv_field(verdict_name(config, r.job, ro.truth)),
                  csv_field(verdict_name(config, r.job, ro.rule)),
                  csv_field(verdict_name(config, r.job, ro.larger_con)));
      }
    }
  } catch (const std::system_error& e) {
    throw DataError(Location{csv.string()}, std::string("cannot write: ") + e.what());
  }
  const fs::path md = dir / "attribution.md";
  try {
    auto out = fmt::output_file(md.string());
    out.print("{}", format_attribution_accuracy(config, results));
  } catch (const std::system_error& e) {
    throw DataError(Location{md.string()}, std::string("cannot write: ") + e.what());
  }
}

}  // namespace dsc
