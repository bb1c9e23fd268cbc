// fuzz_make_seeds SOURCE_DIR OUT_DIR: writes the seed inputs of the fuzz
// targets that are not shipped files (tools/fuzz.sh copies configs/, worlds
// and rigs itself, and samples of the real logs when they are present):
//   OUT/fuzz_dsclog/    a short simulated run of configs/worlds/narrow.yaml
//   OUT/fuzz_map_pgm/   its truth map as map_server PGM (P5), alone and with
//                       its YAML; a P2 and a 16-bit P5 image
//   OUT/fuzz_map_png/   the same map as PNG, alone and with its YAML
//   OUT/fuzz_carmen/    FLASER, RLASER, ROBOTLASER1, RAWLASER1 + ODOM lines
//   OUT/fuzz_carmen_gz/ the same, gzip-compressed
#include <zlib.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

#include "dsc/error.hpp"
#include "dsc/image.hpp"
#include "dsc/map_io.hpp"
#include "dsc/own_log.hpp"
#include "dsc/sim/simulator.hpp"
#include "dsc/sim/world.hpp"
#include "fuzz_readers.hpp"

namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void put(const fs::path& p, const std::string& bytes) {
  fs::create_directories(p.parent_path());
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << bytes;
  if (!out) throw dsc::DataError(dsc::Location{p.string()}, "cannot write seed");
}

// `scans` scans of the narrow hallway with a coarse laser (19 beams).
void write_dsclog(const dsc::sim::World& world, const fs::path& out, int scans) {
  dsc::sim::SimOptions options;
  options.laser.resolution = 3.14159265358979323846 / 18.0;
  auto source = dsc::sim::make_source(world, options, 1);
  std::ostringstream text;
  dsc::OwnLogWriter writer(text, source->devices(), {{"world", "narrow"}, {"seed", "1"}});
  dsc::Scan scan;
  for (int i = 0; i < scans && source->next(scan); ++i) writer.write(scan);
  put(out, text.str());
}

constexpr const char* kCarmen =
    "# a CARMEN sample: every laser message family\n"
    "PARAM robot_frontlaser_offset 0.1 nohost 0\n"
    "PARAM robot_rearlaser_offset 0.2 nohost 0\n"
    "FLASER 5 1.00 2.50 81.91 3.0 0.5 1.0 2.0 0.5 0.9 1.9 0.4 100.5 host 0.1\n"
    "RLASER 5 1.10 2.60 3.00 2.0 1.0 1.5 2.0 7.0 1.4 1.9 6.9 100.6 host 0.2\n"
    "FLASER 5 1.20 2.40 3.10 2.9 0.6 1.1 2.1 0.6 1.0 2.0 0.5 100.7 host 0.3\n";
constexpr const char* kCarmenRobot =
    "ROBOTLASER1 0 -1.0 2.0 1.0 50.0 0.01 0 3 1.0 2.0 3.0 0 "
    "1 2 0.5 1 2 0.5 0 0 0.5 0.5 0 7 h 7\n"
    "ODOM 10 20 0.5 0 0 0 7 h 7\n"
    "RAWLASER1 0 -1.0 2.0 1.0 50.0 0.01 0 3 1.0 2.0 3.0 0 7 h 7\n"
    "ROBOTLASER1 0 -1.0 2.0 1.0 50.0 0.01 0 3 1.5 2.5 3.5 2 9 9 "
    "1.1 2 0.6 1.1 2 0.6 0 0 0.5 0.5 0 8 h 8\n";
constexpr const char* kCarmenRaw =
    "ODOM 10 20 0.5 0 0 0 7 h 7\n"
    "RAWLASER3 0 -0.5 1.0 0.5 8.0 0.01 0 3 1.5 2.5 3.5 0 7 h 7\n"
    "ODOM 10.5 20 0.5 0 0 0 8 h 8\n"
    "RAWLASER3 0 -0.5 1.0 0.5 8.0 0.01 0 3 1.4 2.4 3.4 0 8 h 8\n";

void put_gzip(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  gzFile f = gzopen(p.string().c_str(), "wb");
  if (f == nullptr) throw dsc::DataError(dsc::Location{p.string()}, "cannot write seed");
  gzwrite(f, text.data(), static_cast<unsigned>(text.size()));
  gzclose(f);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: fuzz_make_seeds SOURCE_DIR OUT_DIR\n");
    return 2;
  }
  const fs::path src = argv[1];
  const fs::path out = argv[2];
  try {
    const dsc::sim::World world = dsc::sim::load_world(src / "configs/worlds/narrow.yaml");
    write_dsclog(world, out / "fuzz_dsclog/narrow-5.dsclog", 5);
    write_dsclog(world, out / "fuzz_dsclog/narrow-1.dsclog", 1);

    // The truth map around the start on a 6 m, 0.2 m grid (30 × 30 cells).
    const fs::path tmp = out / "tmp";
    fs::create_directories(tmp);
    const dsc::GridGeometry g = dsc::sim::default_geometry(world, 6.0, 0.2);
    const dsc::LabelMap truth = dsc::sim::truth_map(world, g);
    dsc::write_map_server(truth, tmp / "map.yaml");
    std::string yaml = slurp(tmp / "map.yaml");
    const std::string pgm = slurp(tmp / "map.pgm");
    const std::string sep(dsc::fuzz::kMapImageSeparator);
    put(out / "fuzz_map_pgm/truth.pgm", pgm);
    put(out / "fuzz_map_pgm/truth-yaml.map", yaml + sep + pgm);
    put(out / "fuzz_map_pgm/ascii.pgm",
        "P2\n# a comment\n4 3\n255\n0 254 205 0\n1 2 3 4\n255 0 0 9\n");
    put(out / "fuzz_map_pgm/16bit.pgm",
        std::string("P5 2 2 65535\n\xff\xff\x00\x00\x80\x00\x00\x01", 21));
    dsc::write_png(tmp / "map.png", dsc::render_truth(truth));
    const std::string png = slurp(tmp / "map.png");
    const std::size_t at = yaml.find("map.pgm");
    if (at != std::string::npos) yaml.replace(at, 7, "map.png");
    put(out / "fuzz_map_png/truth.png", png);
    put(out / "fuzz_map_png/truth-yaml.map", yaml + sep + png);
    fs::remove_all(tmp);

    put(out / "fuzz_carmen/flaser.clf", kCarmen);
    put(out / "fuzz_carmen/robotlaser.clf", kCarmenRobot);
    put(out / "fuzz_carmen/rawlaser.clf", kCarmenRaw);
    put_gzip(out / "fuzz_carmen_gz/flaser.clf.gz", kCarmen);
    put_gzip(out / "fuzz_carmen_gz/robotlaser.clf.gz", kCarmenRobot);
    put_gzip(out / "fuzz_carmen_gz/rawlaser.clf.gz", kCarmenRaw);
  } catch (const dsc::Error& e) {
    std::fprintf(stderr, "fuzz_make_seeds: %s\n", e.what());
    return 2;
  }
  return 0;
}
