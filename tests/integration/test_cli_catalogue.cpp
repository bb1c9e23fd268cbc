// The bad-input catalogue (issue 14): one row per hostile but realistic
// input — the command, the exit status it must give, words its one-line
// message must contain, and that it leaves no file behind. It covers the
// cases fixed for issue 14 and the classes that already worked, so that both
// stay that way. Rows that need a running experiment (signals) live in
// test_cli_reliability.cpp.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <zlib.h>

#include <functional>
#include <set>
#include <string>
#include <vector>

#include "cli_util.hpp"

namespace fs = std::filesystem;
using dsc::test::run_cli;
using dsc::test::TempFolder;

namespace {

const std::string kSrc = DSC_SOURCE_DIR;
const std::string kNarrow = kSrc + "/configs/worlds/narrow.yaml";

// A valid config around `runs` (YAML flow list) and `extra` top-level lines.
std::string config(const std::string& runs, const std::string& extra = "") {
  return "name: cat\n"
         "sensors: [{name: laser, plugin: laser_beam}]\n"
         "indicators: [{plugin: total}]\n"
         "runs: " +
         runs +
         "\n"
         "sampling: {first_m: 0.0, every_m: 0.5, count: 1}\n"
         "output: {dir: out, images: false, maps: false}\n" +
         extra;
}
const std::string kWorldRun = "[{world: '" + kNarrow + "'}]";

// A 3-beam FLASER line at pose (x, 0, 0).
std::string flaser(const std::string& x) {
  return "FLASER 3 1.0 2.0 3.0 " + x + " 0 0 " + x + " 0 0 1 h 1\n";
}

std::string robotlaser(const std::string& max_range) {
  return "ROBOTLASER1 0 -1.0 2.0 1.0 " + max_range +
         " 0.01 0 3 1.0 2.0 3.0 0 5 6 0.1 4.9 6 0.1 0 0 0 0 0 7 h 7\n";
}

// A PNG file that is only a signature and an IHDR chunk declaring w × h.
std::string png_header(std::uint32_t w, std::uint32_t h) {
  std::string ihdr = "IHDR";
  for (std::uint32_t v : {w, h}) {
    for (int s = 24; s >= 0; s -= 8) ihdr.push_back(static_cast<char>((v >> s) & 0xFF));
  }
  ihdr += std::string("\x08\x00\x00\x00\x00", 5);  // 8-bit gray, no interlace
  const uLong crc =
      crc32(0, reinterpret_cast<const Bytef*>(ihdr.data()), static_cast<uInt>(ihdr.size()));
  std::string out = "\x89PNG\r\n\x1a\n";
  out += std::string("\x00\x00\x00\x0d", 4) + ihdr;
  for (int s = 24; s >= 0; s -= 8) out.push_back(static_cast<char>((crc >> s) & 0xFF));
  // An empty IDAT chunk: libpng's png_read_info stops at it.
  const uLong idat = crc32(0, reinterpret_cast<const Bytef*>("IDAT"), 4);
  out += std::string("\x00\x00\x00\x00IDAT", 8);
  for (int s = 24; s >= 0; s -= 8) out.push_back(static_cast<char>((idat >> s) & 0xFF));
  return out;
}

std::string map_yaml(const std::string& image) {
  return "image: " + image +
         "\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\n"
         "free_thresh: 0.196\n";
}

std::string world_with_walls(int n) {
  std::string w =
      "world: 1\nname: many\nmaterials: {m: {sonar: {surface: rough}, laser: {type: opaque}}}\n"
      "walls:\n";
  for (int i = 0; i < n; ++i) {
    w += "  - {from: [" + std::to_string(i) + ", 1], to: [" + std::to_string(i) +
         ".5, 1], material: m}\n";
  }
  return w + "trajectory: {start: [0, 0]}\n";
}

// A world with an L-shaped run (start → (4, 0) → (4, 4)) and `extra`
// appended to its trajectory map (line 5) or after it (`tail`, line 6 on).
std::string l_world(const std::string& extra, const std::string& tail = "") {
  return "world: 1\nname: l\n"
         "materials: {m: {sonar: {surface: rough}, laser: {type: opaque}}, g: {sonar: {surface: "
         "smooth}, laser: {type: glass, return_cone_deg: 10, pass_probability: 0.9}}}\n"
         "walls: [{from: [0, 1], to: [1, 1], material: m}]\n"
         "trajectory: {start: [0, 0], waypoints: [[4, 0], [4, 4]]" +
         extra + "}\n" + tail;
}

std::string truncated_plugin(const TempFolder& t) {
  const fs::path p = t.path() / "P";
  fs::create_directories(p);
  std::ifstream in(std::string(DSC_PLUGIN_BUILD_DIR) + "/dsc_gambino.so", std::ios::binary);
  std::string bytes(5000, '\0');
  in.read(bytes.data(), 5000);
  std::ofstream(p / "dsc_gambino.so", std::ios::binary) << bytes;
  return p.string();
}

struct Row {
  const char* id;
  // Writes the row's files into the folder and returns the CLI arguments
  // (may start with VAR=value for the environment).
  std::function<std::string(const TempFolder&)> setup;
  int status;
  std::vector<std::string> words;  // all must appear in the output
  bool one_line = true;            // the message is a single line
};

std::string cfg(const TempFolder& t, const std::string& text,
                const std::string& verb = "validate") {
  t.write("c.yaml", text);
  return verb + " c.yaml";
}

// The catalogue itself: one add() per case, a table that reads top to
// bottom (readability-function-size does not apply to a table).
std::vector<Row> rows() {  // NOLINT(readability-function-size)
  std::vector<Row> r;
  const auto add = [&](const char* id, std::function<std::string(const TempFolder&)> f, int st,
                       std::vector<std::string> w, bool one = true) {
    r.push_back(Row{id, std::move(f), st, std::move(w), one});
  };
  // ---- 1: --jobs range ----------------------------------------------------
  add("jobs-65537",
      [](auto& t) { return "run --quiet --jobs 65537 " + cfg(t, config(kWorldRun), ""); }, 2,
      {"--jobs", "65536"});
  add("jobs-huge",
      [](auto& t) { return "run --quiet --jobs 99999999999 " + cfg(t, config(kWorldRun), ""); }, 2,
      {"worker threads"});
  // ---- 19: --jobs -1 says what is wrong ----------------------------------
  add("jobs-negative",
      [](auto& t) { return "run --quiet --jobs -1 " + cfg(t, config(kWorldRun), ""); }, 2,
      {"worker threads", "'-1'"});
  add("jobs-word",
      [](auto& t) { return "run --quiet --jobs many " + cfg(t, config(kWorldRun), ""); }, 2,
      {"worker threads"});
  // ---- 2: a truncated plugin ---------------------------------------------
  add(
      "plugin-truncated-env",
      [](auto& t) { return "DSC_PLUGIN_PATH='" + truncated_plugin(t) + "' '" DSC_CLI "' plugins"; },
      0, {"warning", "P/dsc_gambino.so", "truncated"}, false);
  add(
      "plugin-truncated-config",
      [](auto& t) {
        truncated_plugin(t);
        return cfg(t, config(kWorldRun, "plugin_paths: [P]\n"));
      },
      0, {"warning", "P/dsc_gambino.so", "truncated", "ok"}, false);
  // ---- 4: huge declared image sizes --------------------------------------
  add("pgm-100000-squared",
      [](auto& t) {
        t.write("t.pgm", "P5\n100000 100000\n255\n" + std::string(1000, 'x'));
        t.write("t.yaml", map_yaml("t.pgm"));
        t.write("a.log", flaser("0") + flaser("0.1"));
        return cfg(t, config("[{log: a.log, truth: t.yaml}]"), "run --quiet");
      },
      2, {"t.pgm", "100000 x 100000", "limit"});
  add("pgm-declared-larger-than-file",
      [](auto& t) {
        t.write("t.pgm", "P5\n5000 5000\n255\n" + std::string(1000, 'x'));
        t.write("t.yaml", map_yaml("t.pgm"));
        t.write("a.log", flaser("0") + flaser("0.1"));
        return cfg(t, config("[{log: a.log, truth: t.yaml}]"), "run --quiet");
      },
      2, {"t.pgm", "truncated PGM", "5000 x 5000"});
  add("png-50000-squared",
      [](auto& t) {
        t.write("t.png", png_header(50000, 50000));
        t.write("t.yaml", map_yaml("t.png"));
        t.write("a.log", flaser("0") + flaser("0.1"));
        return cfg(t, config("[{log: a.log, truth: t.yaml}]"), "run --quiet");
      },
      2, {"t.png", "50000 x 50000", "limit"});
  add("pgm-p2-truncated",
      [](auto& t) {
        t.write("t.pgm", "P2\n300 300\n255\n1 2 3\n");
        t.write("t.yaml", map_yaml("t.pgm"));
        t.write("a.log", flaser("0") + flaser("0.1"));
        return cfg(t, config("[{log: a.log, truth: t.yaml}]"), "run --quiet");
      },
      2, {"t.pgm", "truncated"});
  // ---- 5: devices and FIFOs ----------------------------------------------
  add("validate-dev-zero", [](auto&) { return std::string("validate /dev/zero"); }, 2,
      {"/dev/zero", "not a regular file"});
  add("map-image-dev-zero",
      [](auto& t) {
        t.write("t.yaml", map_yaml("/dev/zero"));
        t.write("a.log", flaser("0") + flaser("0.1"));
        return cfg(t, config("[{log: a.log, truth: t.yaml}]"), "run --quiet");
      },
      2, {"/dev/zero", "not a regular file"});
  add("config-fifo",
      [](auto& t) {
        ::mkfifo((t.path() / "f.yaml").c_str(), 0600);
        return std::string("validate f.yaml");
      },
      2, {"f.yaml", "FIFO"});
  add("log-fifo",
      [](auto& t) {
        ::mkfifo((t.path() / "f.log").c_str(), 0600);
        return cfg(t, config("[{log: f.log}]"));
      },
      2, {"f.log", "not a regular file"});
  add("world-dev-zero", [](auto& t) { return cfg(t, config("[{world: /dev/zero}]")); }, 2,
      {"/dev/zero", "not a regular file"});
  // ---- 6: sizes of YAML files and lists -----------------------------------
  add("config-too-large",
      [](auto& t) { return cfg(t, config(kWorldRun) + "# " + std::string(5u << 20, 'x') + "\n"); },
      2, {"c.yaml", "limit"});
  add("seeds-too-many",
      [](auto& t) {
        std::string s = "[0";
        for (int i = 1; i <= 10000; ++i) s.append(",").append(std::to_string(i));
        return cfg(t, config("[{world: '" + kNarrow + "', seeds: " + s + "]}]"));
      },
      2, {"c.yaml:4:", "runs[0].seeds", "10000"});
  add("runs-expand-too-many",
      [](auto& t) {
        std::string s = "[0";
        for (int i = 1; i < 6000; ++i) s.append(",").append(std::to_string(i));
        return cfg(t,
                   "name: x\nsensors: [{name: a, plugin: laser_beam}, {name: b, plugin: "
                   "laser_beam, device: laser}]\n"
                   "runs: [{world: '" +
                       kNarrow + "', seeds: " + s + "]}]\n");
      },
      2, {"c.yaml:3:", "more than 10000 runs"});
  add("world-too-many-walls",
      [](auto& t) {
        t.write("w.yaml", world_with_walls(10001));
        return cfg(t, config("[{world: w.yaml}]"));
      },
      2, {"w.yaml:5:", "walls", "10000"});
  add("yaml-too-deep",
      [](auto& t) {
        return cfg(t,
                   config(kWorldRun, "x: " + std::string(100, '[') + std::string(100, ']') + "\n"));
      },
      2, {"c.yaml", "deeper"});
  // ---- 7: invalid UTF-8 ----------------------------------------------------
  add("name-invalid-utf8",
      [](auto& t) { return cfg(t, "name: \"bad\xff\"\n" + config(kWorldRun).substr(10)); }, 2,
      {"c.yaml:1:11", "UTF-8"});
  add("world-invalid-utf8",
      [](auto& t) {
        t.write("w.yaml", "world: 1\nname: w\ndescription: \"\xc3\x28\"\n");
        return cfg(t, config("[{world: w.yaml}]"));
      },
      2, {"w.yaml:3:", "UTF-8"});
  // ---- 10, 11: names are single path components ------------------------------
  add("name-dotdot",
      [](auto& t) {
        return cfg(t, "name: ../../x\n" + config(kWorldRun).substr(10), "run --quiet");
      },
      2, {"c.yaml:1:7", "name", "../../x"});
  add("name-empty",
      [](auto& t) { return cfg(t, "name: \"\"\n" + config(kWorldRun).substr(10), "run --quiet"); },
      2, {"c.yaml:1:7", "invalid experiment name"});
  add("name-root",
      [](auto& t) { return cfg(t, "name: \"/\"\n" + config(kWorldRun).substr(10), "run --quiet"); },
      2, {"c.yaml:1:7", "invalid experiment name"});
  add("name-dot",
      [](auto& t) { return cfg(t, "name: .\n" + config(kWorldRun).substr(10), "run --quiet"); }, 2,
      {"invalid experiment name"});
  add("run-name-escapes",
      [](auto& t) {
        return cfg(t, config("[{name: ../../../../x, world: '" + kNarrow + "'}]"), "run --quiet");
      },
      2, {"c.yaml:4:15", "runs[0].name", "invalid run name"});
  add("sensor-name-slash",
      [](auto& t) {
        return cfg(
            t, "name: x\nsensors: [{name: a/b, plugin: laser_beam}]\nruns: " + kWorldRun + "\n");
      },
      2, {"c.yaml:2:18", "sensors[0].name"});
  add("indicator-name-slash",
      [](auto& t) {
        return cfg(t, config(kWorldRun, "")
                          .replace(config(kWorldRun).find("{plugin: total}"), 15,
                                   "{plugin: total, name: ../t}"));
      },
      2, {"indicators[0].name", "invalid indicator name"});
  add("world-name-escapes",
      [](auto& t) {
        std::string w = world_with_walls(2);
        w.replace(w.find("name: many"), 10, "name: ../w");
        t.write("w.yaml", w);
        return std::string("simulate w.yaml --out o");
      },
      2, {"w.yaml:2:7", "invalid world name"});
  // ---- 12: replacing an output folder --------------------------------------
  add("out-empty-manifest",
      [](auto& t) {
        fs::create_directories(t.path() / "D");
        t.write("D/manifest.json", "{}");
        t.write("D/thesis.tex", "precious");
        return "run --quiet --out D " + cfg(t, config(kWorldRun), "");
      },
      2, {"not a dsconflict result folder", "dsconflict_version"});
  add("out-manifest-folder",
      [](auto& t) {
        fs::create_directories(t.path() / "D" / "manifest.json");
        t.write("D/thesis.tex", "precious");
        return "run --quiet --out D " + cfg(t, config(kWorldRun), "");
      },
      2, {"not a dsconflict result folder", "manifest.json"});
  add("out-valid-manifest-plus-thesis",
      [](auto& t) {
        fs::create_directories(t.path() / "D");
        t.write("D/manifest.json", R"({"dsconflict_version": "0.1"})");
        t.write("D/thesis.tex", "precious");
        return "run --quiet --out D " + cfg(t, config(kWorldRun), "");
      },
      2, {"not a dsconflict result folder", "thesis.tex"});
  add("out-invalid-json",
      [](auto& t) {
        fs::create_directories(t.path() / "D");
        t.write("D/manifest.json", "{not json");
        return "run --quiet --out D " + cfg(t, config(kWorldRun), "");
      },
      2, {"not valid JSON"});
  add("out-is-a-file",
      [](auto& t) {
        t.write("D", "precious");
        return "run --quiet --out D " + cfg(t, config(kWorldRun), "");
      },
      2, {"not a dsconflict result folder", "not a folder"});
  add("out-root", [](auto& t) { return "run --quiet --out / " + cfg(t, config(kWorldRun), ""); }, 2,
      {"root folder"});
  // ---- 13: duplicate keys ----------------------------------------------------
  add("duplicate-grid-key",
      [](auto& t) { return cfg(t, config(kWorldRun, "grid: {size_m: 28, size_m: 30}\n")); }, 2,
      {"c.yaml:7:20", "duplicate key 'size_m'", "line 7:8"});
  add("attribution-connectivity",
      [](auto& t) { return cfg(t, config(kWorldRun, "attribution: {connectivity: 6}\n")); }, 2,
      {"c.yaml:7:29", "attribution.connectivity", "expected 4 or 8"});
  add("attribution-ratio",
      [](auto& t) { return cfg(t, config(kWorldRun, "attribution: {ratio: 0.5}\n")); }, 2,
      {"c.yaml:7:22", "attribution.ratio", "out of range"});
  add("duplicate-top-key", [](auto& t) { return cfg(t, config(kWorldRun, "name: again\n")); }, 2,
      {"c.yaml:7:1", "duplicate key 'name'", "line 1:1"});
  add("duplicate-world-key",
      [](auto& t) {
        std::string w = world_with_walls(1);
        t.write("w.yaml", w + "name: twice\n");
        return cfg(t, config("[{world: w.yaml}]"));
      },
      2, {"w.yaml", "duplicate key 'name'"});
  add("duplicate-map-key",
      [](auto& t) {
        t.write("t.yaml", map_yaml("t.pgm") + "resolution: 0.2\n");
        t.write("t.pgm", "P2\n1 1\n255\n0\n");
        t.write("a.log", flaser("0") + flaser("0.1"));
        return cfg(t, config("[{log: a.log, truth: t.yaml}]"), "run --quiet");
      },
      2, {"t.yaml:7:1", "duplicate key 'resolution'"});
  // ---- 14: simulate's options use the config's ranges ----------------------
  add("simulate-seed-negative",
      [](auto&) { return "simulate '" + kNarrow + "' --seed -1 --out o"; }, 2, {"--seed"});
  add("simulate-seed-huge",
      [](auto&) { return "simulate '" + kNarrow + "' --seed 99999999999999999999999 --out o"; }, 2,
      {"--seed"});
  add("simulate-odometry-translation",
      [](auto&) { return "simulate '" + kNarrow + "' --odometry-translation -1 --out o"; }, 2,
      {"--odometry-translation"});
  add("simulate-odometry-rotation",
      [](auto&) { return "simulate '" + kNarrow + "' --odometry-rotation 1e300 --out o"; }, 2,
      {"--odometry-rotation"});
  // ---- 15: absurd CARMEN values ----------------------------------------------
  add("carmen-pose-1e300",
      [](auto& t) {
        t.write("a.log", flaser("0") + flaser("1e300"));
        return cfg(t, config("[{log: a.log}]"));
      },
      2, {"a.log:2:22", "1e7"});
  add("robotlaser-negative-max-range",
      [](auto& t) {
        t.write("a.log", robotlaser("-5"));
        return cfg(t, config("[{log: a.log}]"));
      },
      2, {"a.log:1:28", "maximum_range"});
  add("carmen-pose-inf",
      [](auto& t) {
        t.write("a.log", flaser("inf"));
        return cfg(t, config("[{log: a.log}]"));
      },
      2, {"a.log:1:", "not finite"});
  add("carmen-gzip-garbage",
      [](auto& t) {
        t.write("a.log.gz", std::string("\x1f\x8b\x08\x00garbage", 11));
        return cfg(t, config("[{log: a.log.gz, format: carmen}]"));
      },
      2, {"a.log.gz"});
  // ---- 16: plugin_paths --------------------------------------------------------
  add("plugin-path-missing",
      [](auto& t) { return cfg(t, config(kWorldRun, "plugin_paths: [nowhere]\n")); }, 2,
      {"c.yaml:7:16", "plugin_paths[0]", "does not exist"});
  add("plugin-path-file",
      [](auto& t) {
        t.write("f.txt", "x");
        return cfg(t, config(kWorldRun, "plugin_paths: [f.txt]\n"));
      },
      2, {"c.yaml:7:16", "not a folder"});
  add("plugin-path-bad-relative",
      [](auto& t) {
        return cfg(t, config(kWorldRun, "plugin_paths: ['../../no/such/plugins']\n"));
      },
      2, {"c.yaml:7:16", "does not exist"});
  add(
      "plugin-path-env-missing",
      [](auto&) { return std::string("DSC_PLUGIN_PATH=/no/such/folder '" DSC_CLI "' plugins"); }, 0,
      {"warning: /no/such/folder", "does not exist"}, false);
  // ---- 18: duplicate names at the second one ----------------------------------
  add("duplicate-run-names",
      [](auto& t) {
        return cfg(t, config("[{name: a, world: '" + kNarrow + "'}, {name: a, world: '" + kNarrow +
                             "'}]"));
      },
      2, {"c.yaml:4:", "runs[1].name", "two runs are named 'a'"});
  add("duplicate-sensor-names",
      [](auto& t) {
        return cfg(
            t, "sensors: [{plugin: laser_beam}, {plugin: laser_beam}]\nruns: " + kWorldRun + "\n");
      },
      2, {"c.yaml:1:33", "sensors[1]", "two sensors"});
  add("duplicate-indicator-names",
      [](auto& t) {
        return cfg(t,
                   "sensors: [{plugin: laser_beam}]\nindicators:\n  - {plugin: total}\n  - "
                   "{plugin: area, name: total}\nruns: " +
                       kWorldRun + "\n");
      },
      2, {"c.yaml:4:", "indicators[1].name", "two indicators"});
  // ---- 19: messages that say what is wrong ------------------------------------
  add("log-missing", [](auto& t) { return cfg(t, config("[{log: nope.log}]")); }, 2,
      {"c.yaml:4:", "nope.log", "does not exist"});
  add("log-is-folder",
      [](auto& t) {
        fs::create_directories(t.path() / "L");
        return cfg(t, config("[{log: L, format: carmen}]"));
      },
      2, {"/L", "is a folder"});
  add("world-is-folder",
      [](auto& t) {
        fs::create_directories(t.path() / "W");
        return cfg(t, config("[{world: W}]"));
      },
      2, {"/W", "is a folder"});
  add("rig-is-folder",
      [](auto& t) {
        fs::create_directories(t.path() / "R");
        t.write("a.log", flaser("0"));
        return cfg(t, config("[{log: a.log, rig: R}]"));
      },
      2, {"/R", "is a folder"});
  add("config-is-folder",
      [](auto& t) {
        fs::create_directories(t.path() / "C");
        return std::string("validate C");
      },
      2, {"C", "is a folder"});
  add("unknown-subcommand", [](auto&) { return std::string("frobnicate"); }, 2,
      {"unknown command 'frobnicate'", "validate"});
  // ---- 17: new-indicator names ----------------------------------------------------
  add("new-indicator-keyword", [](auto&) { return std::string("new-indicator class --dir n"); }, 2,
      {"invalid plugin name 'class'"});
  add("new-indicator-scaffold-name",
      [](auto&) { return std::string("new-indicator cell_sums --dir n"); }, 2,
      {"invalid plugin name"});
  add("new-indicator-upper", [](auto&) { return std::string("new-indicator Bad --dir n"); }, 2,
      {"invalid plugin name"});
  // ---- issue 12: real-data study keys ------------------------------------------------
  const std::string two_scans = flaser("0") + flaser("0.1");
  add("paired-scans-differ",
      [two_scans](auto& t) {
        t.write("a.log", two_scans);
        t.write("b.log", flaser("0") + "FLASER 3 1.5 2.5 3.5 0.1 0 0 0.1 0 0 1 h 1\n");
        return cfg(t, config("[{log: a.log, corrected: b.log, poses: corrected}]"));
      },
      2, {"b.log:2", "key 'corrected'", "1 of the 2 scans", "a.log"});
  add("paired-scans-differ-run",
      [two_scans](auto& t) {
        t.write("a.log", two_scans);
        t.write("b.log", flaser("0") + "FLASER 3 1.5 2.5 3.5 0.1 0 0 0.1 0 0 1 h 1\n");
        return cfg(t, config("[{log: a.log, corrected: b.log, poses: corrected}]"), "run --quiet");
      },
      2, {"b.log:2", "key 'corrected'"});
  add("paired-no-scan-matches",
      [two_scans](auto& t) {
        t.write("a.log", two_scans);
        t.write("b.log", "FLASER 3 1.5 2.5 3.5 0.1 0 0 0.1 0 0 1 h 1\n");
        return cfg(t, config("[{log: a.log, corrected: b.log, truth: reference}]"));
      },
      2, {"b.log", "no scan of this log appears in", "a.log"});
  add("corrected-missing",
      [two_scans](auto& t) {
        t.write("a.log", two_scans);
        return cfg(t, config("[{log: a.log, corrected: nope.log, poses: corrected}]"));
      },
      2, {"c.yaml:4:", "corrected log", "nope.log", "does not exist"});
  const auto small_map = [](const TempFolder& t) {
    t.write("t.yaml", map_yaml("t.pgm"));
    t.write("t.pgm", "P5\n10 10\n255\n" + std::string(100, '\xfe'));
  };
  add("truth-not-covering-grid",
      [two_scans, small_map](auto& t) {
        small_map(t);
        t.write("a.log", two_scans);
        return cfg(t, config("[{log: a.log, truth: t.yaml}]"));
      },
      2,
      {"c.yaml:4:", "truth", "covers x 0.00..1.00, y 0.00..1.00 m", "run 'a-laser'",
       "must cover the whole grid"});
  add("truth-not-covering-grid-run",
      [two_scans, small_map](auto& t) {
        small_map(t);
        t.write("a.log", two_scans);
        return cfg(t, config("[{log: a.log, truth: t.yaml}]"), "run --quiet");
      },
      2, {"c.yaml:4:", "must cover the whole grid"});
  add("truth-not-covering-world",
      [small_map](auto& t) {
        small_map(t);
        return cfg(t, config("[{world: '" + kNarrow + "', truth: t.yaml}]"));
      },
      2, {"truth", "must cover the whole grid"});
  add("truth-reference-needs-corrected",
      [two_scans](auto& t) {
        t.write("a.log", two_scans);
        return cfg(t, config("[{log: a.log, truth: reference}]"));
      },
      2, {"c.yaml:4:", "truth: reference", "corrected"});
  add("severity-out-of-range",
      [two_scans](auto& t) {
        t.write("a.log", two_scans);
        return cfg(t, config("[{log: a.log, log_poses: corrected, odometry_noise: {alpha: [0.1, "
                             "0.01, 0.1, 0.01], severities: [0, 12]}}]"));
      },
      2, {"c.yaml:4:", "severity 12", "out of the range [0, 10]"});
  add("severity-negative",
      [two_scans](auto& t) {
        t.write("a.log", two_scans);
        return cfg(t, config("[{log: a.log, log_poses: corrected, odometry_noise: {alpha: [0.1, "
                             "0.01, 0.1, 0.01], severities: [-1]}}]"));
      },
      2, {"c.yaml:4:", "severity -1", "out of the range"});
  add("odometry-alpha-out-of-range",
      [two_scans](auto& t) {
        t.write("a.log", two_scans);
        return cfg(t, config("[{log: a.log, log_poses: corrected, odometry_noise: {alpha: [0.1, 2, "
                             "0, 0], severities: [1]}}]"));
      },
      2, {"c.yaml:4:", "α2 = 2", "[0, 1]"});
  add("odometry-alpha-count",
      [two_scans](auto& t) {
        t.write("a.log", two_scans);
        return cfg(t, config("[{log: a.log, log_poses: corrected, odometry_noise: {alpha: [0.1], "
                             "severities: [1]}}]"));
      },
      2, {"c.yaml:4:", "four", "got 1"});
  add("poses-need-corrected",
      [two_scans](auto& t) {
        t.write("a.log", two_scans);
        return cfg(t, config("[{log: a.log, poses: [corrected, odometry]}]"));
      },
      2, {"c.yaml:4:", "poses: corrected", "needs corrected poses"});
  add("segments-shorter-than-sampling",
      [two_scans](auto& t) {
        t.write("a.log", two_scans);
        std::string c = config("[{log: a.log, log_poses: corrected, segments: {length_m: 6}}]");
        c.replace(c.find("count: 1"), 8, "count: 20");
        return cfg(t, c);
      },
      2, {"c.yaml:4:", "segments.length_m 6 m", "9.5 m"});
  add("segments-longer-than-log",
      [two_scans](auto& t) {
        t.write("a.log", two_scans);
        return cfg(t, config("[{log: a.log, log_poses: corrected, segments: {length_m: 6}}]"));
      },
      2, {"c.yaml:4:", "shorter than one segment of 6 m"});
  add("study-keys-on-world",
      [](auto& t) {
        return cfg(t, config("[{world: '" + kNarrow + "', segments: {length_m: 6}}]"));
      },
      2, {"c.yaml:4:", "segments applies to log entries only"});
  // ---- classes that already worked ----------------------------------------------------
  add("config-missing", [](auto&) { return std::string("validate /nonexistent/x.yaml"); }, 2,
      {"/nonexistent/x.yaml", "cannot open file"});
  add("config-empty", [](auto& t) { return cfg(t, ""); }, 2, {"c.yaml", "empty"});
  add("yaml-syntax", [](auto& t) { return cfg(t, "sensors: [\n"); }, 2,
      {"c.yaml:", "invalid YAML"});
  add("unknown-key", [](auto& t) { return cfg(t, config(kWorldRun, "colour: blue\n")); }, 2,
      {"c.yaml:7:1", "unknown key 'colour'"});
  add("no-sensors", [](auto& t) { return cfg(t, "runs: " + kWorldRun + "\n"); }, 2,
      {"missing required key 'sensors'"});
  add("no-runs", [](auto& t) { return cfg(t, "sensors: [{plugin: laser_beam}]\nruns: []\n"); }, 2,
      {"c.yaml:2:7", "at least one run"});
  add("param-out-of-range",
      [](auto& t) {
        return cfg(t, "sensors: [{plugin: laser_beam, params: {max_range: -3}}]\nruns: " +
                          kWorldRun + "\n");
      },
      2, {"c.yaml:1:52", "max_range", "out of the range"});
  add("unknown-plugin",
      [](auto& t) { return cfg(t, "sensors: [{plugin: no_such}]\nruns: " + kWorldRun + "\n"); }, 2,
      {"c.yaml:1:", "no_such"});
  add("unknown-param",
      [](auto& t) {
        return cfg(
            t, "sensors: [{plugin: laser_beam, params: {colour: 1}}]\nruns: " + kWorldRun + "\n");
      },
      2, {"has no parameter 'colour'"});
  add("grid-too-many-cells",
      [](auto& t) {
        return cfg(t, config(kWorldRun, "grid: {size_m: 10000, resolution_m: 0.001}\n"));
      },
      2, {"10^8 cells"});
  add("sampling-count-zero",
      [](auto& t) {
        return cfg(t, config(kWorldRun).replace(config(kWorldRun).find("count: 1"), 8, "count: 0"));
      },
      2, {"sampling.count", "out of range"});
  add("log-and-world", [](auto& t) { return cfg(t, config("[{log: a.log, world: w.yaml}]")); }, 2,
      {"exactly one of 'log' or 'world'"});
  add("unknown-variable", [](auto& t) { return cfg(t, config("[{log: '${nope}/a.log'}]")); }, 2,
      {"unknown variable"});
  add("data-dir-unset",
      [](auto& t) {
        return "DSC_DATA_DIR= '" DSC_CLI "' " + cfg(t, config("[{log: '${data_dir}/a.log'}]"));
      },
      2, {"${data_dir} is used but not set"});
  add("world-unknown-material",
      [](auto& t) {
        std::string w = world_with_walls(1);
        w.replace(w.find("material: m}"), 12, "material: x}");
        t.write("w.yaml", w);
        return cfg(t, config("[{world: w.yaml}]"));
      },
      2, {"w.yaml:5:", "unknown material 'x'"});
  add("carmen-empty",
      [](auto& t) {
        t.write("a.log", "");
        return cfg(t, config("[{log: a.log}]"));
      },
      2, {"a.log:1", "empty file"});
  add("carmen-no-scans",
      [](auto& t) {
        t.write("a.log", "ODOM 0 0 0 0 0 0 1 h 1\n");
        return cfg(t, config("[{log: a.log}]"));
      },
      2, {"a.log:1", "no laser scans"});
  add("carmen-nan-range",
      [](auto& t) {
        t.write("a.log", "FLASER 3 1.0 nan 3.0 0 0 0 0 0 0 1 h 1\n");
        return cfg(t, config("[{log: a.log}]"));
      },
      2, {"a.log:1:14", "NaN"});
  add("carmen-beam-count",
      [](auto& t) {
        t.write("a.log", "FLASER 999999 1\n");
        return cfg(t, config("[{log: a.log}]"));
      },
      2, {"a.log:1:8", "beam count"});
  add("dsclog-bad-header",
      [](auto& t) {
        t.write("a.dsclog", "dsclog 99\n");
        return cfg(t, config("[{log: a.dsclog}]"));
      },
      2, {"a.dsclog:1"});
  add("map-missing-key",
      [](auto& t) {
        t.write("t.yaml", "image: t.pgm\n");
        t.write("a.log", flaser("0") + flaser("0.1"));
        return cfg(t, config("[{log: a.log, truth: t.yaml}]"), "run --quiet");
      },
      2, {"t.yaml", "missing map_server key"});
  add(
      "run-missing-config-arg", [](auto&) { return std::string("run"); }, 2, {"config"}, false);
  add("analyze-not-results",
      [](auto& t) {
        fs::create_directories(t.path() / "A");
        return std::string("analyze A");
      },
      2, {"A"});
  add("simulate-missing-world", [](auto&) { return std::string("simulate nope.yaml --out o"); }, 2,
      {"nope.yaml", "no such file"});
  add("rig-bad",
      [](auto& t) {
        t.write("r.yaml", "devices: [{name: laser}]\n");
        t.write("a.log", flaser("0"));
        return cfg(t, config("[{log: a.log, rig: r.yaml}]"));
      },
      2, {"r.yaml:1:"});
  // ---- issue 17 item 5: waypoint trajectories and moving obstacles ---------
  const auto sim_world = [](const std::string& text) {
    return [text](auto& t) {
      t.write("w.yaml", text);
      return std::string("simulate w.yaml --out o --quiet");
    };
  };
  add("world-waypoints-and-heading", sim_world(l_world(", heading_deg: 3")), 2,
      {"w.yaml:5:", "trajectory.heading_deg", "cannot be given with waypoints"});
  add("world-turn-does-not-fit", sim_world(l_world(", turn_radius_m: 5")), 2,
      {"w.yaml:5:", "trajectory.waypoints[0]", "turns at its ends need 5.000 m"});
  add("world-waypoint-repeats",
      sim_world(
          "world: 1\nname: l\nmaterials: {m: {sonar: {}, laser: {}}}\nwalls: [{from: [0, 1], to: "
          "[1, 1], material: m}]\ntrajectory: {start: [0, 0], waypoints: [[4, 0], [4, 0]]}\n"),
      2, {"w.yaml:5:", "trajectory.waypoints[1]", "zero length"});
  add("world-waypoint-u-turn",
      sim_world(
          "world: 1\nname: l\nmaterials: {m: {sonar: {}, laser: {}}}\nwalls: [{from: [0, 1], to: "
          "[1, 1], material: m}]\ntrajectory: {start: [0, 0], waypoints: [[4, 0], [0, 0.01]]}\n"),
      2, {"w.yaml:5:", "trajectory.waypoints[0]", "no U-turns"});
  add("world-distance-beyond-waypoints", sim_world(l_world(", distance_m: 9")), 2,
      {"w.yaml:5:", "trajectory.distance_m", "longer than the waypoints' centre line (7.785 m)"});
  add("world-wobble-beyond-turn", sim_world(l_world(", turn_radius_m: 0.1, lateral_wobble_m: 0.1")),
      2, {"w.yaml:5:", "trajectory.lateral_wobble_m", "smaller than turn_radius_m"});
  add("world-turn-radius-straight",
      sim_world("world: 1\nname: l\nmaterials: {m: {sonar: {}, laser: {}}}\nwalls: [{from: [0, 1], "
                "to: [1, 1], material: m}]\ntrajectory: {start: [0, 0], turn_radius_m: 1}\n"),
      2, {"w.yaml:5:", "trajectory.turn_radius_m", "waypoints only"});
  add("world-obstacle-glass",
      sim_world(l_world("", "obstacles: [{material: g, path: [[1, 1], [2, 1]]}]\n")), 2,
      {"w.yaml:6:", "obstacles[0].material", "opaque to the laser"});
  add("world-obstacle-one-point",
      sim_world(l_world("", "obstacles: [{material: m, path: [[1, 1]]}]\n")), 2,
      {"w.yaml:6:", "obstacles[0].path", "at least two points"});
  add("world-obstacle-speed",
      sim_world(l_world("", "obstacles: [{material: m, path: [[1, 1], [2, 1]], speed_mps: 0}]\n")),
      2, {"w.yaml:6:", "obstacles[0].speed_mps"});
  add("world-obstacle-repeat",
      sim_world(l_world("", "obstacles: [{material: m, path: [[1, 1], [2, 1]], repeat: twice}]\n")),
      2, {"w.yaml:6:", "obstacles[0].repeat", "twice"});
  add("world-obstacle-unknown-key",
      sim_world(l_world("", "obstacles: [{material: m, path: [[1, 1], [2, 1]], colour: red}]\n")),
      2, {"w.yaml:6:", "colour"});
  add("world-obstacle-in-run",
      [](auto& t) {
        t.write("w.yaml", l_world("", "obstacles: [{material: x, path: [[1, 1], [2, 1]]}]\n"));
        return cfg(t, config("[{world: w.yaml}]"));
      },
      2, {"w.yaml:6:", "obstacles[0].material", "unknown material 'x'"});
  // ---- found by fuzzing (tools/fuzz.sh, docs/testing.md) --------------------
  // fuzz_world: a wall end at 1e105 m overflowed the truth map's cell walk.
  add("world-point-far",
      [](auto& t) {
        std::string w = world_with_walls(1);
        w.replace(w.find("from: [0, 1]"), 12, "from: [0, 1.8e105]");
        t.write("w.yaml", w);
        return cfg(t, config("[{world: w.yaml}]"), "run --quiet");
      },
      2, {"w.yaml:5:", "walls[0].from", "outside", "10000 m"});
  // The same class in the dsclog reader (as CARMEN row 15): travel was inf.
  add("dsclog-pose-far",
      [](auto& t) {
        t.write("a.dsclog",
                "dsclog 1\ndevice laser laser 1 0.01 8\nbeam laser 0 0 0\n"
                "scan 0 laser 0 0 0 - - - 1\nscan 1 laser 1e300 0 0 - - - 1\n");
        return cfg(t, config("[{log: a.dsclog}]"), "run --quiet");
      },
      2, {"a.dsclog:5:14", "X = 1e300", "outside"});
  return r;
}

std::set<std::string> listing(const fs::path& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    out.insert(fs::relative(e.path(), dir).string());
  }
  return out;
}

TEST(BadInputCatalogue, EveryRowGivesItsStatusMessageAndLeavesNothing) {
  const std::vector<Row> table = rows();
  EXPECT_GE(table.size(), 60U);
  std::set<std::string> ids;
  for (const Row& row : table) {
    SCOPED_TRACE(row.id);
    EXPECT_TRUE(ids.insert(row.id).second) << "duplicate row id";
    TempFolder t(std::string("cat_") + row.id);
    const std::string args = row.setup(t);
    const std::set<std::string> before = listing(t.path());
    dsc::test::CliResult res;
    if (args.find('=') != std::string::npos && args.find('=') < args.find(' ') &&
        args.rfind("DSC_", 0) == 0) {
      // "VAR=value 'cli' ARGS": run through the shell as given.
      const std::string cmd = "cd '" + t.path().string() + "' && " + args + " 2>&1";
      FILE* pipe = ::popen(cmd.c_str(), "r");
      std::array<char, 4096> buf{};
      std::size_t n = 0;
      while ((n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0)
        res.output.append(buf.data(), n);
      const int st = ::pclose(pipe);
      res.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
    } else {
      res = run_cli(args, t.path());
    }
    EXPECT_EQ(res.status, row.status) << res.output;
    for (const std::string& w : row.words) {
      EXPECT_NE(res.output.find(w), std::string::npos) << "'" << w << "' not in: " << res.output;
    }
    if (row.one_line && row.status == 2) {
      EXPECT_EQ(res.output.find('\n'), res.output.size() - 1) << "not one line: " << res.output;
      EXPECT_NE(res.output.find("error"), std::string::npos) << res.output;
    }
    if (row.status == 2) {
      EXPECT_LT(res.output.size(), 2000U) << "message too long";
    }
    EXPECT_EQ(listing(t.path()), before) << "files were added or removed";
    if (fs::exists(t.path() / "D" / "thesis.tex")) {
      std::ifstream in(t.path() / "D" / "thesis.tex");
      std::string s;
      in >> s;
      EXPECT_EQ(s, "precious");
    }
  }
}

}  // namespace
