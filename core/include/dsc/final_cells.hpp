// The final state of one run as the best-point maps need it: the suspect
// cells of every point of every indicator, and the truth map's occupied cells
// (the maps' grey background). A shard keeps them in runs/<run>/final_cells.bin
// so that the merge of sharded runs can draw conflict_<indicator>_best.png
// once the analysis of the whole table has chosen the best points
// (docs/cluster.md). The merged folder does not hold the file.
//
// File format (zlib gzip stream): the 8 bytes "dscfcel1"; the grid as two
// unsigned LEB128 varints (width, height) and three little-endian IEEE
// doubles (resolution, origin x, origin y); a varint 0/1 "has truth" and the
// occupied truth cells; a varint indicator count, then per indicator a varint
// point count and per point its suspect cells. A cell list is a varint count
// followed by the ascending cell indices as varint gaps (first index, then
// each index minus the one before).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <vector>

#include "dsc/grid.hpp"
#include "dsc/map_io.hpp"

namespace dsc {

inline constexpr const char* kFinalCellsFile = "final_cells.bin";

struct FinalCells {
  GridGeometry geometry;
  bool has_truth = false;
  std::vector<std::uint32_t> truth_occupied;  // ascending cell indices
  // suspect[indicator][point]: ascending indices of the suspect cells.
  std::vector<std::vector<std::vector<std::uint32_t>>> suspect;

  // A label map with the occupied truth cells (others unknown), or none:
  // what render_mask() draws as background.
  [[nodiscard]] std::optional<LabelMap> truth_background() const;
};

// Writes `cells` to `file`. Throws DataError naming the file.
void write_final_cells(const std::filesystem::path& file, const FinalCells& cells);

// Reads a file written by write_final_cells. Throws DataError naming the file
// when it is missing, not such a file, truncated, or a cell index is outside
// the grid or out of order.
[[nodiscard]] FinalCells read_final_cells(const std::filesystem::path& file);

}  // namespace dsc
