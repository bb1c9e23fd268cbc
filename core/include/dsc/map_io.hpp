// Label maps (truth maps) and the ROS map_server map format (docs/design.md §7).
//
// A LabelMap gives every cell of a GridGeometry one of three labels:
// occupied, free or unknown. Truth maps are label maps; the evaluation counts
// only cells labelled occupied or free (paper footnote 1: cells beyond the
// walls are unlabelled and excluded from Error).
//
// map_server format (ROS 1 map_server / ROS 2 nav2_map_server): a YAML file
//   image: map.pgm          # relative to the YAML file's folder
//   resolution: 0.05        # metres per cell
//   origin: [x, y, yaw]     # world pose of the lower-left corner of the image
//   occupied_thresh: 0.65   # p > this -> occupied
//   free_thresh: 0.196      # p < this -> free
//   negate: 0               # 0: p = (255 - v)/255, 1: p = v/255
//   mode: trinary           # optional; trinary (default), scale or raw
// and a grayscale image whose top row is the row of largest y. The image may
// be PGM (P5 binary or P2 ASCII, maxval 1..65535, scaled to 8 bits) or PNG
// (gray, gray+alpha, RGB or RGBA; colours averaged, alpha 0 = unknown, as
// map_server does). Labels follow map_server's interpretation exactly:
//   trinary / scale: p > occupied_thresh -> occupied, p < free_thresh -> free,
//                    otherwise unknown;
//   raw:             v is the occupancy in percent (0..100) compared with the
//                    thresholds × 100, v > 100 -> unknown.
// A non-zero origin yaw is refused (GridGeometry has no rotation; map_server
// itself ignores yaw in most consumers).
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "dsc/grid.hpp"

namespace dsc {

enum class CellLabel : std::uint8_t { unknown = 0, free = 1, occupied = 2 };

struct LabelMap {
  GridGeometry geometry;
  std::vector<CellLabel> labels;  // geometry.cell_count() entries, linear index (row 0 = bottom)

  LabelMap() = default;
  explicit LabelMap(const GridGeometry& g)
      : geometry(g), labels(g.cell_count(), CellLabel::unknown) {}

  [[nodiscard]] CellLabel at(CellCoord c) const noexcept { return labels[geometry.index(c)]; }
  [[nodiscard]] std::size_t count(CellLabel label) const noexcept;
};

// The map_server parameters that are not geometry.
struct MapServerParams {
  double occupied_thresh = 0.65;
  double free_thresh = 0.196;
  bool negate = false;
  std::string mode = "trinary";  // "trinary", "scale" or "raw"
};

// A map read from map_server files: labels plus the parameters it was written
// with and the 8-bit pixel values (row 0 = bottom) for callers that want them.
struct MapServerMap {
  LabelMap map;
  MapServerParams params;
  std::vector<std::uint8_t> pixels;
  std::filesystem::path image_path;
};

// Reads a map_server YAML file and its image. Any problem (missing file or
// key, unknown key, bad value, truncated image) -> dsc::DataError naming the
// file and, for the YAML, line:col.
[[nodiscard]] MapServerMap read_map_server(const std::filesystem::path& yaml_path);

// Writes `map` as `yaml_path` plus a binary PGM (P5) beside it with the same
// stem, in map_saver's trinary convention: occupied 0, free 254, unknown 205,
// occupied_thresh 0.65, free_thresh 0.196, negate 0. Throws dsc::DataError if a
// file cannot be written.
void write_map_server(const LabelMap& map, const std::filesystem::path& yaml_path);

// Writes an occupancy probability map (one value per cell in [0, 1], NaN =
// unknown) as map_server files in mode `scale`: pixel = round((1 − p)·255),
// unknown cells 205. Readers in trinary mode get occupied for p > 0.65 and
// free for p < 0.196.
void write_map_server_probability(const GridGeometry& geometry, std::span<const float> p_occupied,
                                  const std::filesystem::path& yaml_path);

// Binary PGM I/O (top row first in the file; row 0 = bottom in memory).
// read_pgm accepts P5 and P2, comments, maxval ≤ 65535 (scaled to 0..255).
struct GrayImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;  // row-major, row 0 = TOP row (file order)
};
[[nodiscard]] GrayImage read_pgm(const std::filesystem::path& path);
void write_pgm(const std::filesystem::path& path, const GrayImage& image);

// Resamples a label map onto another geometry (e.g. the evaluation grid of a
// run): each target cell takes the label of the source cell containing the
// target cell's centre (nearest-neighbour sampling), unknown if that centre
// lies outside the source map. Exact when the geometries share resolution and
// a cell-aligned origin.
[[nodiscard]] LabelMap resample(const LabelMap& source, const GridGeometry& target);

}  // namespace dsc
