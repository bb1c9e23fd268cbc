#include "dsc/map_error.hpp"

#include "dsc/error.hpp"

namespace dsc {

namespace {
void check_same_geometry(const FusionGrid& grid, const LabelMap& truth) {
  if (!(grid.geometry() == truth.geometry) || truth.labels.size() != grid.cells().size()) {
    throw Error("truth map and grid have different geometries (resample the truth map first)");
  }
}
}  // namespace

double map_error(const FusionGrid& grid, const LabelMap& truth) {
  check_same_geometry(grid, truth);
  const auto cells = grid.cells();
  const auto counts = grid.update_counts();
  double sum = 0.0;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (counts[i] == 0 || truth.labels[i] == CellLabel::unknown) continue;
    sum += cell_error(cells[i].shafer(), truth.labels[i]);
  }
  return sum;
}

void error_image(const FusionGrid& grid, const LabelMap& truth, std::vector<float>& error,
                 std::vector<std::uint8_t>& counted) {
  check_same_geometry(grid, truth);
  const auto cells = grid.cells();
  const auto counts = grid.update_counts();
  error.assign(cells.size(), 0.0F);
  counted.assign(cells.size(), 0);
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (counts[i] == 0 || truth.labels[i] == CellLabel::unknown) continue;
    error[i] = static_cast<float>(cell_error(cells[i].shafer(), truth.labels[i]));
    counted[i] = 1;
  }
}

}  // namespace dsc
