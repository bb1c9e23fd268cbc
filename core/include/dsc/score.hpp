// The conflict score of a conflict map (docs/design.md §4, paper §4.1): one number per
// sample and parameter point, aggregated from the thresholded per-cell values
// (IndicatorMap::value, which is 0 on cells that are not suspect).
//
//   mean_suspect     Σ value / #suspect cells, 0 if none (default; the reading
//                    that fits the paper's reported Gambino scores: "0.0" for
//                    accurate maps, "3.0 or more" for degraded ones)
//   mean_grid        Σ value / #cells of the grid (the paper's literal wording,
//                    "the average ... over the entire grid")
//   mean_observed    Σ value / #cells updated at least once, 0 if none
//   fraction_suspect #suspect cells / #cells of the grid, in [0, 1]
//
// Sums are taken in double in a fixed order (deterministic for any thread count).
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

#include "dsc/error.hpp"
#include "dsc/indicator.hpp"

namespace dsc {

enum class ScoreAggregation { kMeanSuspect, kMeanGrid, kMeanObserved, kFractionSuspect };

inline constexpr ScoreAggregation kDefaultScoreAggregation = ScoreAggregation::kMeanSuspect;

// "mean_suspect", "mean_grid", "mean_observed", "fraction_suspect".
[[nodiscard]] std::string_view to_string(ScoreAggregation how) noexcept;

// The names above, in that order (for help texts and error messages).
[[nodiscard]] std::span<const std::string_view> score_aggregation_names() noexcept;

[[nodiscard]] std::optional<ScoreAggregation> try_parse_score_aggregation(
    std::string_view name) noexcept;

// As try_parse, but throws ConfigError at `where` listing the valid names.
[[nodiscard]] ScoreAggregation parse_score_aggregation(std::string_view name,
                                                       const Location& where = {});

// The conflict score of `map`. `update_counts` (per cell, e.g.
// FusionGrid::update_counts()) is needed by mean_observed only; it must then
// have one entry per cell, else std::invalid_argument is thrown.
[[nodiscard]] double conflict_score(const IndicatorMap& map, ScoreAggregation how,
                                    std::span<const std::uint32_t> update_counts = {});

// The sums a score is made of, taken in one pass over a map, so that every
// aggregation of one map costs one pass (the sampler computes several).
struct MapTotals {
  double sum = 0.0;         // Σ value
  std::size_t suspect = 0;  // #suspect cells
  std::size_t cells = 0;    // #cells of the grid
};
[[nodiscard]] MapTotals map_totals(const IndicatorMap& map) noexcept;

// The score from the totals; `observed` = #cells updated at least once
// (mean_observed only). Equal to conflict_score(map, how, counts).
[[nodiscard]] double conflict_score(const MapTotals& totals, ScoreAggregation how,
                                    std::size_t observed) noexcept;

}  // namespace dsc
