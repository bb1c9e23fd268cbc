// monitor_carmen: the online monitor (dsc::Monitor, docs/monitor.md) on a
// CARMEN log, one line per scan.
//
//   monitor_carmen LOG [--grid METRES] [--max-scans N] [--plugins DIR]
//
// Every laser of the log (dsc::CarmenReader's devices) is a laser_beam
// sensor of one grid; two indicators observe it, gambino at 2 events (the
// paper's threshold) and total at Σ Con ≥ 1; with two or more lasers,
// conflict attribution is on. After each scan the monitor is asked for a
// sample, and the program prints
//
//   scan time_s travel_m gambino_suspect gambino_score total_suspect total_score
//        attribution advice
//
// scores: mean over the suspect cells of the indicator's value (the
// mean_suspect conflict score); attribution: A_s per sensor, "name=value"
// joined by ',' ("-" with one sensor); advice: the sensors to map with from
// here on, joined by '+' (all of them with one sensor). Plugins are found on
// the usual search path (DSC_PLUGIN_PATH, the program's own tree) and in
// --plugins DIR. Exit status 0, or 2 with one line on stderr for bad input.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <dsc/carmen.hpp>
#include <dsc/error.hpp>
#include <dsc/monitor.hpp>
#include <exception>
#include <numbers>
#include <string>
#include <vector>

namespace {

int usage() {
  std::fprintf(stderr,
               "usage: monitor_carmen LOG [--grid METRES] [--max-scans N] [--plugins DIR]\n");
  return 2;
}

// The angle between a laser's first two beams, in degrees (laser_beam's
// angular_resolution trait); 0.5 for a device of one beam.
double beam_spacing_deg(const dsc::Device& d) {
  if (d.beams.size() < 2) return 0.5;
  return std::abs(d.beams[1].theta - d.beams[0].theta) * 180.0 / std::numbers::pi;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return usage();
  std::string log = argv[1];
  double grid_m = 80.0;
  long long max_scans = -1;
  std::vector<std::string> plugin_dirs;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 >= argc) return usage();
    if (a == "--grid") {
      grid_m = std::atof(argv[++i]);
    } else if (a == "--max-scans") {
      max_scans = std::atoll(argv[++i]);
    } else if (a == "--plugins") {
      plugin_dirs.emplace_back(argv[++i]);
    } else {
      return usage();
    }
  }
  try {
    dsc::CarmenReader reader(log);
    dsc::MonitorBuilder builder;
    builder.devices(reader.devices()).grid(grid_m, 0.1016);
    for (const std::string& d : plugin_dirs) builder.plugin_path(d);
    // As configs/real/csail_laser.yaml: FLASER's "no return" sentinels are
    // no-echo readings, which give no evidence.
    for (const dsc::Device& d : reader.devices()) {
      builder.sensor(d.name, "laser_beam",
                     {{"max_range", 32.0},
                      {"no_echo", "ignore"},
                      {"max_used_range", 15.0},
                      {"angular_resolution", beam_spacing_deg(d)}});
    }
    builder.indicator("gambino", {{"threshold", 2.0}}).indicator("total", {{"threshold", 1.0}});
    if (reader.devices().size() >= 2) builder.attribution();
    dsc::Monitor monitor = builder.build();

    std::printf(
        "# scan time_s travel_m gambino_suspect gambino_score total_suspect total_score "
        "attribution advice\n");
    dsc::Scan scan;
    std::vector<std::size_t> all;
    for (std::size_t s = 0; s < monitor.sensor_names().size(); ++s) all.push_back(s);
    while ((max_scans < 0 || static_cast<long long>(monitor.scans()) < max_scans) &&
           reader.next(scan)) {
      monitor.add_scan(scan);
      const dsc::Sample s = monitor.sample();
      // One point per indicator, one score aggregation (mean_suspect).
      std::printf("%llu %.3f %.2f %u %.4f %u %.4f ", static_cast<unsigned long long>(s.scans - 1),
                  scan.time, s.distance_m, s.indicators[0].suspect[0], s.indicators[0].score[0],
                  s.indicators[1].suspect[0], s.indicators[1].score[0]);
      if (s.attribution) {
        for (std::size_t k = 0; k < s.attribution->score.size(); ++k) {
          std::printf("%s%s=%.3f", k == 0 ? "" : ",", monitor.sensor_names()[k].c_str(),
                      s.attribution->score[k]);
        }
      } else {
        std::printf("-");
      }
      std::printf(" %s\n",
                  monitor.advice_label(s.attribution ? s.attribution->advice : all).c_str());
    }
  } catch (const dsc::Error& e) {
    std::fprintf(stderr, "monitor_carmen: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "monitor_carmen: internal error: %s\n", e.what());
    return 1;
  }
  return 0;
}
