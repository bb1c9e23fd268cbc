// map_server YAML + PGM/PNG maps: round trips, negate, thresholds, origin,
// trinary/scale/raw modes, errors with file:line, resampling (issue 3 item 5).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "dsc/error.hpp"
#include "dsc/image.hpp"
#include "dsc/map_io.hpp"

namespace {

namespace fs = std::filesystem;
using dsc::CellCoord;
using dsc::CellLabel;

fs::path temp_dir() {
  fs::path d = fs::temp_directory_path() / ("dsc_test_map_io_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

void write_text(const fs::path& p, const std::string& s) {
  std::ofstream(p, std::ios::binary) << s;
}

TEST(MapIo, LabelMapRoundTripThroughMapServerFiles) {
  // 4 × 3 cells of 0.05 m at origin (−1.25, 2.5): one cell of each label in
  // known places, the rest free.
  const dsc::GridGeometry g(4, 3, 0.05, dsc::Point2{-1.25, 2.5});
  dsc::LabelMap m(g);
  for (auto& l : m.labels) l = CellLabel::free;
  m.labels[g.index({0, 0})] = CellLabel::occupied;  // bottom-left
  m.labels[g.index({3, 2})] = CellLabel::occupied;  // top-right
  m.labels[g.index({1, 2})] = CellLabel::unknown;
  const fs::path yaml = temp_dir() / "rt.yaml";
  dsc::write_map_server(m, yaml);

  // The PGM stores the top row (y = 2) first: pixels 205 (unknown) at x = 1,
  // 0 (occupied) at x = 3 of the first row; bottom row first pixel 0.
  const dsc::GrayImage img = dsc::read_pgm(temp_dir() / "rt.pgm");
  ASSERT_EQ(img.width, 4);
  ASSERT_EQ(img.height, 3);
  EXPECT_EQ(img.pixels[0 * 4 + 1], 205);
  EXPECT_EQ(img.pixels[0 * 4 + 3], 0);
  EXPECT_EQ(img.pixels[2 * 4 + 0], 0);
  EXPECT_EQ(img.pixels[1 * 4 + 2], 254);

  const dsc::MapServerMap back = dsc::read_map_server(yaml);
  EXPECT_EQ(back.map.geometry, g);
  EXPECT_EQ(back.map.labels, m.labels);
  EXPECT_DOUBLE_EQ(back.params.occupied_thresh, 0.65);
  EXPECT_DOUBLE_EQ(back.params.free_thresh, 0.196);
  EXPECT_FALSE(back.params.negate);
  EXPECT_EQ(back.params.mode, "trinary");
  EXPECT_EQ(back.map.count(CellLabel::occupied), 2U);
  EXPECT_EQ(back.map.count(CellLabel::unknown), 1U);
}

TEST(MapIo, AsciiPgmWithNegateThresholdsAndOrigin) {
  fs::path d = temp_dir();
  // P2, maxval 100 (scaled to 8 bits: v·255/100), 3 × 2, top row first.
  // negate 1: p = v8/255 = v/100. Thresholds occupied 0.6, free 0.3:
  //   top row    10 -> p 0.10 free;  50 -> 0.50 unknown;  61 -> 0.61 occupied
  //   bottom row 60 -> p 0.60 unknown (not > 0.6); 29 -> 0.29 free; 100 -> occupied
  // (scaled: 61·2.55 = 155.55 -> 156 -> p 0.6118; 60 -> 153 -> 0.6 exactly;
  //  29 -> 73.95 -> 74 -> 0.290; 50 -> 127.5 -> 128 -> 0.502.)
  write_text(d / "a.pgm", "P2\n# comment\n3 2\n100\n10 50 61\n60 29 100\n");
  write_text(d / "a.yaml",
             "image: a.pgm\nresolution: 0.1\norigin: [2.0, -3.5, 0.0]\nnegate: 1\n"
             "occupied_thresh: 0.6\nfree_thresh: 0.3\n");
  const dsc::MapServerMap m = dsc::read_map_server(d / "a.yaml");
  EXPECT_EQ(m.map.geometry, dsc::GridGeometry(3, 2, 0.1, dsc::Point2{2.0, -3.5}));
  EXPECT_TRUE(m.params.negate);
  EXPECT_EQ(m.map.at({0, 1}), CellLabel::free);
  EXPECT_EQ(m.map.at({1, 1}), CellLabel::unknown);
  EXPECT_EQ(m.map.at({2, 1}), CellLabel::occupied);
  EXPECT_EQ(m.map.at({0, 0}), CellLabel::unknown);
  EXPECT_EQ(m.map.at({1, 0}), CellLabel::free);
  EXPECT_EQ(m.map.at({2, 0}), CellLabel::occupied);
  // World point (2.25, −3.45) lies in cell (2, 0).
  EXPECT_EQ(m.map.geometry.cell_of({2.25, -3.45}), (CellCoord{2, 0}));

  // The same image without negate: p = (255 − v8)/255 flips the labels:
  // v8 = 26 -> p 0.898 occupied; 128 -> 0.498 unknown; 156 -> 0.388 unknown.
  write_text(d / "b.yaml",
             "image: a.pgm\nresolution: 0.1\norigin: [2.0, -3.5, 0.0]\nnegate: 0\n"
             "occupied_thresh: 0.6\nfree_thresh: 0.3\nmode: trinary\n");
  const dsc::MapServerMap b = dsc::read_map_server(d / "b.yaml");
  EXPECT_EQ(b.map.at({0, 1}), CellLabel::occupied);
  EXPECT_EQ(b.map.at({1, 1}), CellLabel::unknown);
  EXPECT_EQ(b.map.at({2, 1}), CellLabel::unknown);
  EXPECT_EQ(b.map.at({2, 0}), CellLabel::free);  // 255 -> p 0
}

TEST(MapIo, RawModeReadsPercent) {
  fs::path d = temp_dir();
  // Binary P5 1 × 3: values 0, 100, 255 (raw: 0 % free, 100 % occupied, >100 unknown).
  std::ofstream(d / "r.pgm", std::ios::binary) << "P5 1 3 255\n" << '\0' << char(100) << char(255);
  write_text(d / "r.yaml",
             "image: r.pgm\nresolution: 1\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\n"
             "free_thresh: 0.196\nmode: raw\n");
  const dsc::MapServerMap m = dsc::read_map_server(d / "r.yaml");
  EXPECT_EQ(m.map.at({0, 2}), CellLabel::free);
  EXPECT_EQ(m.map.at({0, 1}), CellLabel::occupied);
  EXPECT_EQ(m.map.at({0, 0}), CellLabel::unknown);
}

TEST(MapIo, PngImageMapsAreRead) {
  fs::path d = temp_dir();
  // 2 × 1 RGB PNG: black (occupied) and white (free).
  dsc::RgbImage img(2, 1);
  img.set(1, 0, {255, 255, 255});
  dsc::write_png(d / "p.png", img);
  write_text(d / "p.yaml",
             "image: p.png\nresolution: 0.5\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\n"
             "free_thresh: 0.196\n");
  const dsc::MapServerMap m = dsc::read_map_server(d / "p.yaml");
  EXPECT_EQ(m.map.at({0, 0}), CellLabel::occupied);
  EXPECT_EQ(m.map.at({1, 0}), CellLabel::free);
}

TEST(MapIo, ProbabilityMapsUseScaleMode) {
  const dsc::GridGeometry g(3, 1, 1.0, dsc::Point2{0, 0});
  const std::vector<float> p = {0.875F, 0.125F, std::nanf("")};  // exact in float
  const fs::path yaml = temp_dir() / "prob.yaml";
  dsc::write_map_server_probability(g, p, yaml);
  const dsc::MapServerMap m = dsc::read_map_server(yaml);
  EXPECT_EQ(m.params.mode, "scale");
  // pixels: round(0.125·255) = round(31.875) = 32, round(0.875·255) =
  // round(223.125) = 223, unknown 205.
  EXPECT_EQ(m.pixels[0], 32);
  EXPECT_EQ(m.pixels[1], 223);
  EXPECT_EQ(m.pixels[2], 205);
  EXPECT_EQ(m.map.at({0, 0}), CellLabel::occupied);
  EXPECT_EQ(m.map.at({1, 0}), CellLabel::free);
  EXPECT_EQ(m.map.at({2, 0}), CellLabel::unknown);  // p = 50/255 = 0.196, not < 0.196
}

void expect_yaml_error(const std::string& yaml, int line, const std::string& what) {
  fs::path d = temp_dir();
  write_text(d / "ok.pgm", "P2 1 1 255 0\n");
  write_text(d / "e.yaml", yaml);
  try {
    (void)dsc::read_map_server(d / "e.yaml");
    FAIL() << "no error for " << yaml;
  } catch (const dsc::DataError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(what), std::string::npos) << msg;
    EXPECT_EQ(e.where().line, line) << msg;
  }
}

TEST(MapIo, BadFilesAreErrorsWithLocation) {
  const std::string ok_tail = "occupied_thresh: 0.65\nfree_thresh: 0.196\n";
  expect_yaml_error("image: ok.pgm\nresolution: 0.1\norigin: [0, 0, 0]\n" + ok_tail, 1,
                    "missing map_server key 'negate'");
  expect_yaml_error("image: ok.pgm\nresolution: abc\norigin: [0, 0, 0]\nnegate: 0\n" + ok_tail, 2,
                    "resolution must be a finite number");
  expect_yaml_error("image: ok.pgm\nresolution: 0.1\norigin: [0, 0, 0.5]\nnegate: 0\n" + ok_tail, 3,
                    "yaw must be 0");
  expect_yaml_error(
      "image: ok.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 0\ncolour: 3\n" + ok_tail, 5,
      "unknown map_server key 'colour'");
  expect_yaml_error("image: ok.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 2\n" + ok_tail, 4,
                    "negate must be 0 or 1");
  fs::path d = temp_dir();
  write_text(d / "t.pgm", "P5 4 4 255\nab");
  EXPECT_THROW((void)dsc::read_pgm(d / "t.pgm"), dsc::DataError);  // truncated raster
  write_text(d / "m.pgm", "P6 1 1 255\nabc");
  EXPECT_THROW((void)dsc::read_pgm(d / "m.pgm"), dsc::DataError);  // not a PGM
  EXPECT_THROW((void)dsc::read_map_server(d / "none.yaml"), dsc::DataError);
}

TEST(MapIo, ResampleTakesTheCellUnderEachTargetCentre) {
  // Source 2 × 2 cells of 1 m at (0, 0): labels by cell
  //   (0,1) free     (1,1) occupied
  //   (0,0) occupied (1,0) unknown
  const dsc::GridGeometry sg(2, 2, 1.0, dsc::Point2{0, 0});
  dsc::LabelMap s(sg);
  s.labels[sg.index({0, 0})] = CellLabel::occupied;
  s.labels[sg.index({0, 1})] = CellLabel::free;
  s.labels[sg.index({1, 1})] = CellLabel::occupied;
  // Target 3 × 3 cells of 0.5 m at (0.25, 0.25): centres at 0.5, 1.0, 1.5 in
  // x and y. Centre 1.0 falls in source cell 1 (half-open [1, 2)).
  const dsc::GridGeometry tg(3, 3, 0.5, dsc::Point2{0.25, 0.25});
  const dsc::LabelMap t = dsc::resample(s, tg);
  EXPECT_EQ(t.at({0, 0}), CellLabel::occupied);  // (0.5, 0.5) -> (0, 0)
  EXPECT_EQ(t.at({1, 0}), CellLabel::unknown);   // (1.0, 0.5) -> (1, 0)
  EXPECT_EQ(t.at({0, 1}), CellLabel::free);      // (0.5, 1.0) -> (0, 1)
  EXPECT_EQ(t.at({2, 2}), CellLabel::occupied);  // (1.5, 1.5) -> (1, 1)
  // A target reaching beyond the source is unknown there.
  const dsc::LabelMap u = dsc::resample(s, dsc::GridGeometry(3, 1, 1.0, dsc::Point2{0, 0}));
  EXPECT_EQ(u.at({0, 0}), CellLabel::occupied);
  EXPECT_EQ(u.at({2, 0}), CellLabel::unknown);
}

}  // namespace
