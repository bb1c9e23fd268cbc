// The pictures and maps of a run's final state (README, docs/maps.md).
#include <cmath>
#include <limits>

#include "dsc/image.hpp"
#include "dsc/map_error.hpp"
#include "run_state.hpp"

namespace fs = std::filesystem;

namespace dsc::detail {

void write_final_images(const fs::path& dir, const RunOptions& options, const FusionGrid& grid,
                        const std::optional<LabelMap>& truth,
                        std::vector<IndicatorState>& indicators) {
  fs::create_directories(dir);
  if (options.images) {
    write_png(dir / "grid.png", render_grid(grid, MassColour::rgb));
    write_png(dir / "grid_gray.png", render_grid(grid, MassColour::gray));
    if (truth) write_png(dir / "truth.png", render_truth(*truth));
    for (IndicatorState& s : indicators) {
      s.evaluate(s.plugin->default_point());
      write_png(dir / ("conflict_" + s.plugin->name + ".png"),
                render_mask(grid.geometry(), s.map.suspect, {255, 0, 0}, {255, 255, 255},
                            truth ? &*truth : nullptr));
    }
    if (truth) {
      std::vector<float> err;
      std::vector<std::uint8_t> counted;
      error_image(grid, *truth, err, counted);
      RgbImage img(grid.geometry().width(), grid.geometry().height(), {160, 160, 160});
      const int h = grid.geometry().height();
      for (std::size_t i = 0; i < err.size(); ++i) {
        if (counted[i] == 0) continue;
        const CellCoord c = grid.geometry().coord(static_cast<std::uint32_t>(i));
        const auto v = static_cast<std::uint8_t>(std::lround(255.0 * (1.0 - err[i])));
        img.set(c.x, h - 1 - c.y, {v, v, v});
      }
      write_png(dir / "error.png", img);
    }
  }
  if (options.maps) {
    // Pignistic probability BetP(O) = mO + mΘ/2; never-updated cells unknown.
    std::vector<float> p(grid.cells().size());
    const auto counts = grid.update_counts();
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Mass& m = grid.cells()[i].shafer;
      p[i] = counts[i] == 0 ? std::numeric_limits<float>::quiet_NaN()
                            : static_cast<float>(m.o + 0.5 * m.theta);
    }
    write_map_server_probability(grid.geometry(), p, dir / "grid.yaml");
  }
}

}  // namespace dsc::detail
