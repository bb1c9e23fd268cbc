// The pictures and maps of a run's final state (README, docs/maps.md).
#include <algorithm>
#include <cmath>
#include <limits>

#include "dsc/image.hpp"
#include "dsc/map_error.hpp"
#include "run_state.hpp"

namespace fs = std::filesystem;

namespace dsc::detail {

void write_final_images(const fs::path& dir, const RunOptions& options, const OutputConfig& output,
                        const FusionGrid& grid, const std::optional<LabelMap>& truth,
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
      for (const MapAt& at : output.maps_at) {
        if (at.indicator != s.plugin->name) continue;
        s.point = map_at_point(at, *s.plugin);
        s.indicator->evaluate(ParamPoint{s.point}, s.map);
        write_png(dir / conflict_map_file(s.plugin->name, format_point(*s.plugin, s.point)),
                  render_mask(grid.geometry(), s.map.suspect, {255, 0, 0}, {255, 255, 255},
                              truth ? &*truth : nullptr));
      }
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
      const Mass m = grid.cells()[i].shafer();
      p[i] = counts[i] == 0 ? std::numeric_limits<float>::quiet_NaN()
                            : static_cast<float>(m.o + 0.5 * m.theta);
    }
    write_map_server_probability(grid.geometry(), p, dir / "grid.yaml");
  }
}

std::vector<std::vector<std::vector<std::uint32_t>>> final_maps(
    std::vector<IndicatorState>& indicators) {
  std::vector<std::vector<std::vector<std::uint32_t>>> out(indicators.size());
  for (std::size_t i = 0; i < indicators.size(); ++i) {
    IndicatorState& s = indicators[i];
    out[i].resize(s.plugin->point_count());
    for (std::size_t p = 0; p < out[i].size(); ++p) {
      s.evaluate(p);
      // Suspect cells lie in map.nonzero only.
      const std::size_t end = std::min(s.map.nonzero.end, s.map.suspect.size());
      for (std::size_t c = s.map.nonzero.begin; c < end; ++c) {
        if (s.map.suspect[c] != 0) out[i][p].push_back(static_cast<std::uint32_t>(c));
      }
    }
  }
  return out;
}

}  // namespace dsc::detail

namespace dsc {

std::string conflict_map_file(const std::string& indicator, const std::string& point_label) {
  std::string name = "conflict_" + indicator + "_";
  for (const char c : point_label) name += (c == ';') ? '_' : c;
  return name + ".png";
}

void write_run_best_maps(const fs::path& dir, const GridGeometry& geometry,
                         const std::vector<std::vector<std::vector<std::uint32_t>>>& final_maps,
                         const LabelMap* truth, const SampleTable& table,
                         const Analysis& analysis) {
  if (analysis.scores.empty()) return;
  const std::size_t k = analysis.scores.front();
  std::vector<std::uint8_t> mask(geometry.cell_count());
  for (std::size_t i = 0; i < table.indicators.size() && i < final_maps.size(); ++i) {
    const TestSummary* s = find_summary(analysis, k, i, EvalTest::kIsolation);
    if (s == nullptr || !s->best_point) continue;
    std::fill(mask.begin(), mask.end(), std::uint8_t{0});
    for (const std::uint32_t c : final_maps[i].at(*s->best_point)) mask[c] = 1;
    write_png(dir / ("conflict_" + table.indicators[i].name + "_best.png"),
              render_mask(geometry, mask, {255, 0, 0}, {255, 255, 255}, truth));
  }
}

void write_best_maps(const fs::path& image_dir, const Config& config, const RunInputs& inputs,
                     const std::vector<RunResult>& results, const SampleTable& table,
                     const Analysis& analysis) {
  if (analysis.scores.empty()) return;
  for (const RunResult& r : results) {
    if (r.final_maps.empty()) continue;
    const fs::path dir = image_dir / r.job.name;
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) continue;
    std::optional<LabelMap> truth;
    if (inputs.truth) truth = inputs.truth(config.runs[r.job.entry], r.job.seed, r.geometry);
    write_run_best_maps(dir, r.geometry, r.final_maps, truth ? &*truth : nullptr, table, analysis);
  }
}

}  // namespace dsc
