// PNG images of grids, truth maps and masks, for people (docs/design.md §7).
//
// Every picture of a grid is drawn with the grid's row 0 (smallest y) at the
// bottom of the image and column 0 at the left, so +x points right and +y up,
// as in a ROS map viewer. One pixel per cell.
//
// Colour schemes (documented in docs/maps.md):
// * MassColour::rgb  — R = mO, G = mE, B = mΘ of the Shafer state, each × 255
//   rounded: unknown cells blue, occupied red, empty green; mixtures blend.
// * MassColour::gray — BetP(O) = mO + mΘ/2 as gray level (1 − BetP)·255:
//   occupied black, empty white, unknown mid-gray (128), like map_server.
// * Truth maps: occupied black (0,0,0), free white (255,255,255), unknown
//   gray (160,160,160).
// * Masks (conflict maps, binarized error images): set cells `on` (default
//   red 255,0,0), others `off` (default white); an optional background label
//   map draws occupied truth cells light gray under the mask.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <span>
#include <vector>

#include "dsc/fusion_grid.hpp"
#include "dsc/grid.hpp"
#include "dsc/map_io.hpp"

namespace dsc {

using Rgb = std::array<std::uint8_t, 3>;

struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  // 3 bytes per pixel, row-major, row 0 = TOP row

  RgbImage() = default;
  RgbImage(int w, int h, Rgb fill = {0, 0, 0});
  [[nodiscard]] Rgb pixel(int x, int y_from_top) const noexcept;
  void set(int x, int y_from_top, Rgb c) noexcept;
};

// Writes an 8-bit RGB PNG. Throws dsc::DataError if the file cannot be written.
void write_png(const std::filesystem::path& path, const RgbImage& image);
// Reads any PNG (palette, gray, alpha and 16-bit are converted) as 8-bit RGB;
// `alpha`, if given, receives one alpha byte per pixel (255 if the file has
// none). Throws dsc::DataError if it cannot be read or is not a PNG.
// The most pixels an image read from a file may have (PNG, PGM): the
// declared size is checked before anything is allocated (docs/data.md,
// Limits). Equal to the grid's cell limit.
inline constexpr std::uint64_t kMaxMapPixels = 100'000'000;

[[nodiscard]] RgbImage read_png(const std::filesystem::path& path,
                                std::vector<std::uint8_t>* alpha = nullptr);

enum class MassColour { rgb, gray };

[[nodiscard]] RgbImage render_grid(const FusionGrid& grid, MassColour scheme = MassColour::rgb);
[[nodiscard]] RgbImage render_truth(const LabelMap& truth);
// `mask` has geometry.cell_count() entries; non-zero = set.
[[nodiscard]] RgbImage render_mask(const GridGeometry& geometry, std::span<const std::uint8_t> mask,
                                   Rgb on = {255, 0, 0}, Rgb off = {255, 255, 255},
                                   const LabelMap* background = nullptr);

}  // namespace dsc
