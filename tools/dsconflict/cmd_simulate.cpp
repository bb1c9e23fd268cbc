// `dsconflict simulate WORLD --seed S --out DIR`: simulates one run of a world
// file and writes DIR/<world>-s<seed>.dsclog (sonar ring + laser, dsclog 1)
// and the truth map DIR/<world>-truth.{yaml,pgm,png} (map_server + PNG) on the
// paper's grid (28 m square, 0.1016 m cells, centred on the start). Files are
// written under temporary names and renamed at the end.
#include <fmt/core.h>
#include <unistd.h>

#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "dsc/error.hpp"
#include "dsc/image.hpp"
#include "dsc/map_io.hpp"
#include "dsc/sim/simulator.hpp"
#include "dsc/sim/world.hpp"

namespace dsc::cli {

namespace {

namespace fs = std::filesystem;

struct SimulateArgs {
  std::string world;
  long long seed = 1;  // 0..2^62, as the config's seeds
  std::string out = ".";
  double grid_size = 28.0;
  double resolution = 0.1016;
  double odom_trans = 0.0;
  double odom_rot = 0.0;
  bool no_sonar = false;
  bool no_laser = false;
  double laser_resolution_deg = 0.5;
  double laser_max_range = 80.0;
  bool quiet = false;
};

// The temporary files being written, for the signal handler: on SIGINT,
// SIGTERM, SIGHUP or SIGQUIT it removes them (unlink/rmdir are
// async-signal-safe) and exits with 128 + signal, so nothing is left.
char g_log_tmp[4096] = {};
char g_truth_dir[4096] = {};
char g_truth_files[3][4096] = {};

extern "C" void on_simulate_signal(int sig) {
  if (g_log_tmp[0] != '\0') ::unlink(g_log_tmp);
  for (const char* f : g_truth_files) {
    if (f[0] != '\0') ::unlink(f);
  }
  if (g_truth_dir[0] != '\0') ::rmdir(g_truth_dir);
  static const char msg[] = "dsconflict: interrupted; no files were written\n";
  (void)!::write(STDERR_FILENO, msg, sizeof msg - 1);
  ::_exit(128 + sig);
}

void remember(char (&slot)[4096], const fs::path& p) {
  const std::string s = p.string();
  if (s.size() < sizeof slot) std::memcpy(slot, s.c_str(), s.size() + 1);
}

void commit(const fs::path& tmp, const fs::path& final_path) {
  std::error_code ec;
  fs::rename(tmp, final_path, ec);
  if (ec) throw DataError(Location{final_path.string()}, "cannot rename output: " + ec.message());
}

void run_simulate(const SimulateArgs& a) {
  const sim::World world = sim::load_world(a.world);
  sim::SimOptions opt;
  opt.odometry_translation = a.odom_trans;
  opt.odometry_rotation = a.odom_rot;
  opt.sonar.enabled = !a.no_sonar;
  opt.laser.enabled = !a.no_laser;
  opt.laser.resolution = a.laser_resolution_deg * 3.14159265358979323846 / 180.0;
  opt.laser.physics.max_range = a.laser_max_range;
  if (a.laser_max_range <= 8.0) opt.laser.quantum = 0.001;  // SICK mm mode

  // The grid first: bad --grid-size/--resolution fail before anything is written.
  const GridGeometry geometry = sim::default_geometry(world, a.grid_size, a.resolution);

  const fs::path dir = a.out;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw DataError(Location{dir.string()}, "cannot create output folder: " + ec.message());

  const std::string stem = world.name + "-s" + std::to_string(a.seed);
  const fs::path log_path = dir / (stem + ".dsclog");
  const fs::path log_tmp = dir / (stem + ".dsclog.tmp");
  const fs::path tdir = dir / (".truth-" + stem + ".tmp");
  std::size_t scans = 0;
  LabelMap truth;
  remember(g_log_tmp, log_tmp);
  remember(g_truth_dir, tdir);
  {
    int i = 0;
    for (const char* ext : {".yaml", ".pgm", ".png"}) {
      remember(g_truth_files[i++], tdir / (world.name + "-truth" + ext));
    }
  }
  struct sigaction sa {};
  sa.sa_handler = on_simulate_signal;
  sigemptyset(&sa.sa_mask);
  for (const int sig : {SIGINT, SIGTERM, SIGHUP, SIGQUIT}) ::sigaction(sig, &sa, nullptr);
  try {
    {
      std::ofstream out(log_tmp, std::ios::binary);
      if (!out) throw DataError(Location{log_tmp.string()}, "cannot create file");
      scans = sim::write_log(world, opt, static_cast<std::uint64_t>(a.seed), out);
      out.flush();
      if (!out) throw DataError(Location{log_tmp.string()}, "cannot write file");
    }
    truth = sim::truth_map(world, geometry);
    fs::create_directories(tdir, ec);
    write_map_server(truth, tdir / (world.name + "-truth.yaml"));
    write_png(tdir / (world.name + "-truth.png"), render_truth(truth));
  } catch (...) {
    // Leave nothing half-written behind.
    fs::remove(log_tmp, ec);
    fs::remove_all(tdir, ec);
    throw;
  }
  for (const char* ext : {".yaml", ".pgm", ".png"}) {
    const std::string name = world.name + "-truth" + ext;
    commit(tdir / name, dir / name);
  }
  fs::remove(tdir, ec);
  commit(log_tmp, log_path);
  if (!a.quiet) {
    fmt::print("{}: {} scans -> {}; truth map {} ({} occupied, {} free cells)\n", a.world, scans,
               log_path.string(), (dir / (world.name + "-truth.yaml")).string(),
               truth.count(CellLabel::occupied), truth.count(CellLabel::free));
  }
}

}  // namespace

void add_simulate_command(CLI::App& app) {
  auto args = std::make_shared<SimulateArgs>();
  auto* cmd = app.add_subcommand("simulate", "Simulate a run in a world file: dsclog + truth map");
  cmd->add_option("world", args->world, "World file (YAML), e.g. configs/worlds/narrow.yaml")
      ->required();
  cmd->add_option("--seed", args->seed, "Random seed of the run (0..2^62)")
      ->capture_default_str()
      ->check(CLI::Range(0LL, 1LL << 62));
  cmd->add_option("--out", args->out, "Output folder")->capture_default_str();
  cmd->add_option("--grid-size", args->grid_size, "Truth map side (m)")
      ->capture_default_str()
      ->check(CLI::Range(0.1, 10000.0));
  cmd->add_option("--resolution", args->resolution, "Truth map cell size (m)")
      ->capture_default_str()
      ->check(CLI::Range(0.001, 100.0));
  cmd->add_option("--odometry-translation", args->odom_trans,
                  "Odometry noise: σ of distance as a fraction of distance")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));  // the world's sim.odometry.translation range
  cmd->add_option("--odometry-rotation", args->odom_rot,
                  "Odometry noise: σ of heading change per metre (rad/m)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 10.0));  // sim.odometry.rotation
  cmd->add_option("--laser-resolution", args->laser_resolution_deg, "Laser beam spacing (deg)")
      ->check(CLI::IsMember({0.25, 0.5, 1.0}))
      ->capture_default_str();
  cmd->add_option("--laser-max-range", args->laser_max_range,
                  "Laser range mode: 80 (cm mode) or 8 (mm mode)")
      ->check(CLI::IsMember({8.0, 80.0}))
      ->capture_default_str();
  cmd->add_flag("--no-sonar", args->no_sonar, "Leave the sonar ring out");
  cmd->add_flag("--no-laser", args->no_laser, "Leave the laser out");
  cmd->add_flag("--quiet", args->quiet, "Print nothing on success");
  cmd->callback([args]() { run_simulate(*args); });
}

}  // namespace dsc::cli
