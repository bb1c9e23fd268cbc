// Attribution inside a run (docs/attribution.md): the per-sample values and
// the final pictures (docs/maps.md).
#include <algorithm>
#include <cmath>

#include "dsc/image.hpp"
#include "run_state.hpp"

namespace fs = std::filesystem;

namespace dsc::detail {

SampleAttribution sample_attribution(const AttributionResult& result, const ShadowStates& shadows,
                                     const LabelMap* truth, std::optional<double> fused_error) {
  SampleAttribution a;
  a.self = result.self;
  a.score = result.score;
  a.blamed = result.blamed_cells;
  a.cross = result.cross;
  a.undecided = result.undecided_cells;
  a.advice = advise(result.verdict, shadows.sensors());
  if (truth != nullptr) {
    a.advice_error = a.advice.size() == shadows.sensors() ? fused_error
                                                          : shadow_error(shadows, a.advice, *truth);
  }
  return a;
}

namespace {

// Light gray under unmarked cells where the truth is occupied, as render_mask.
Rgb background(const std::optional<LabelMap>& truth, std::size_t cell) {
  if (truth && truth->labels[cell] == CellLabel::occupied) return {200, 200, 200};
  return {255, 255, 255};
}

}  // namespace

void write_attribution_images(const fs::path& dir, const GridGeometry& geometry,
                              const AttributionResult& result,
                              const std::vector<std::string>& sensor_names,
                              const std::optional<LabelMap>& truth) {
  fs::create_directories(dir);
  const int h = geometry.height();
  const auto put = [&](RgbImage& img, std::size_t i, Rgb c) {
    const CellCoord cc = geometry.coord(static_cast<std::uint32_t>(i));
    img.set(cc.x, h - 1 - cc.y, c);
  };
  for (std::size_t s = 0; s < sensor_names.size(); ++s) {
    RgbImage img(geometry.width(), h);
    const auto mine = static_cast<std::uint8_t>(1 + s);
    for (std::size_t i = 0; i < result.region_blame.size(); ++i) {
      Rgb c = background(truth, i);
      if (result.region_blame[i] == mine) {
        c = {255, 0, 0};  // the cell's region blames s
      } else if (result.cell_blame[i] == mine) {
        c = {255, 180, 180};  // the cell rule alone blames s
      } else if (result.region_blame[i] == kBlameUndecided) {
        c = {230, 200, 0};  // a region no sensor dominates
      }
      put(img, i, c);
    }
    write_png(dir / blame_file(sensor_names[s]), img);
  }
  RgbImage img(geometry.width(), h);
  for (std::size_t i = 0; i < result.cross_map.size(); ++i) {
    const double x = result.cross_map[i];
    if (!(x > 0.0)) {
      put(img, i, background(truth, i));
      continue;
    }
    // Blue, darker with X: X ≥ kCrossFull is full blue.
    const double v = std::min(x / kCrossFull, 1.0);
    const auto g = static_cast<std::uint8_t>(std::lround(255.0 * (1.0 - v)));
    put(img, i, {g, g, 255});
  }
  write_png(dir / "cross_conflict.png", img);
}

}  // namespace dsc::detail
