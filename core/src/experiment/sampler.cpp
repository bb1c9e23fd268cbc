// Sampling a run's state (docs/design.md §5–6): Error (Eq. 2), the conflict scores
// and suspect cells of every indicator point, and Baddeley's Δ² (Eq. 6) of
// each conflict map against the binarized error image.
#include <algorithm>

#include "dsc/eval/binarize.hpp"
#include "dsc/map_error.hpp"
#include "dsc/score.hpp"
#include "run_state.hpp"

namespace dsc::detail {

Sampler::Sampler(const EvaluationConfig& evaluation, const GridGeometry& geometry,
                 const LabelMap* truth)
    : evaluation_(evaluation), geometry_(geometry), truth_(truth) {}

Sample Sampler::take(int index, const FusionGrid& grid, std::vector<IndicatorState>& indicators) {
  Sample s;
  s.index = index;
  const auto counts = grid.update_counts();
  s.observed_cells = static_cast<std::uint64_t>(
      std::count_if(counts.begin(), counts.end(), [](std::uint32_t c) { return c > 0; }));
  if (truth_ != nullptr) {
    s.error = map_error(grid, *truth_);
    error_image(grid, *truth_, error_, counted_);
    s.truth_cells =
        static_cast<std::uint64_t>(std::count(counted_.begin(), counted_.end(), std::uint8_t{1}));
    const double level = evaluation_.binarize == EvaluationConfig::Binarize::kOtsu
                             ? eval::otsu_level(error_, counted_)
                             : evaluation_.binarize_level;
    eval::binarize(error_, counted_, level, error_mask_);
    baddeley_.set_reference(error_mask_, geometry_.width(), geometry_.height(),
                            evaluation_.baddeley_c, evaluation_.baddeley_x);
  }
  const std::vector<ScoreAggregation>& scores = evaluation_.scores;
  for (IndicatorState& st : indicators) {
    IndicatorSample is;
    const std::size_t n = st.plugin->point_count();
    is.score.resize(n * scores.size());
    is.suspect.resize(n);
    if (truth_ != nullptr) is.delta2.resize(n);
    for (std::size_t p = 0; p < n; ++p) {
      st.evaluate(p);
      const MapTotals totals = map_totals(st.map);
      for (std::size_t k = 0; k < scores.size(); ++k) {
        is.score[p * scores.size() + k] = conflict_score(totals, scores[k], s.observed_cells);
      }
      is.suspect[p] = static_cast<std::uint32_t>(totals.suspect);
      if (truth_ != nullptr) {
        is.delta2[p] = baddeley_.delta2(st.map.suspect, st.map.nonzero.begin, st.map.nonzero.end);
      }
    }
    s.indicators.push_back(std::move(is));
  }
  return s;
}

}  // namespace dsc::detail
