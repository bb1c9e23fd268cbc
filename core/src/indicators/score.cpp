#include "dsc/score.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <string>

namespace dsc {

namespace {
constexpr std::array<std::string_view, 4> kNames = {"mean_suspect", "mean_grid", "mean_observed",
                                                    "fraction_suspect"};
}  // namespace

std::string_view to_string(ScoreAggregation how) noexcept {
  return kNames[static_cast<std::size_t>(how)];
}

std::span<const std::string_view> score_aggregation_names() noexcept { return kNames; }

std::optional<ScoreAggregation> try_parse_score_aggregation(std::string_view name) noexcept {
  for (std::size_t i = 0; i < kNames.size(); ++i) {
    if (kNames[i] == name) return static_cast<ScoreAggregation>(i);
  }
  return std::nullopt;
}

ScoreAggregation parse_score_aggregation(std::string_view name, const Location& where) {
  if (auto how = try_parse_score_aggregation(name)) return *how;
  std::string msg = "unknown conflict score '" + std::string(name) + "'; expected one of";
  for (std::size_t i = 0; i < kNames.size(); ++i) {
    msg += (i ? ", " : " ");
    msg += kNames[i];
  }
  throw ConfigError(where, msg);
}

MapTotals map_totals(const IndicatorMap& map) noexcept {
  const std::size_t cells = map.value.size();
  // Four partial sums over cells i ≡ 0, 1, 2, 3 (mod 4), added in a fixed
  // order: deterministic, and not bound by the latency of one addition chain.
  // Only map.nonzero is read (from its start rounded down to a multiple of
  // 4, so every cell keeps its lane): the cells outside hold +0, and adding
  // +0 to a partial sum that starts at +0 never changes its bits, so the
  // totals equal those of the whole map.
  double part[4] = {0.0, 0.0, 0.0, 0.0};
  std::size_t suspect = 0;
  const float* value = map.value.data();
  const std::uint8_t* mask = map.suspect.data();
  const std::size_t full = cells / 4 * 4;  // the last cells % 4 cells go to part[0]
  const std::size_t end = map.nonzero.empty() ? 0 : std::min(map.nonzero.end, cells);
  const std::size_t group_end = std::min((end + 3) / 4 * 4, full);
  for (std::size_t i = map.nonzero.begin / 4 * 4; i < group_end; i += 4) {
    for (std::size_t j = 0; j < 4; ++j) {
      part[j] += static_cast<double>(value[i + j]);
      suspect += mask[i + j] != 0 ? 1U : 0U;
    }
  }
  for (std::size_t i = std::max(full, map.nonzero.begin); i < end; ++i) {
    part[0] += static_cast<double>(value[i]);
    suspect += mask[i] != 0 ? 1U : 0U;
  }
  return MapTotals{(part[0] + part[1]) + (part[2] + part[3]), suspect, cells};
}

double conflict_score(const MapTotals& t, ScoreAggregation how, std::size_t observed) noexcept {
  switch (how) {
    case ScoreAggregation::kMeanSuspect:
      return t.suspect == 0 ? 0.0 : t.sum / static_cast<double>(t.suspect);
    case ScoreAggregation::kMeanGrid:
      return t.cells == 0 ? 0.0 : t.sum / static_cast<double>(t.cells);
    case ScoreAggregation::kMeanObserved:
      return observed == 0 ? 0.0 : t.sum / static_cast<double>(observed);
    case ScoreAggregation::kFractionSuspect:
      return t.cells == 0 ? 0.0 : static_cast<double>(t.suspect) / static_cast<double>(t.cells);
  }
  return 0.0;
}

double conflict_score(const IndicatorMap& map, ScoreAggregation how,
                      std::span<const std::uint32_t> update_counts) {
  std::size_t observed = 0;
  if (how == ScoreAggregation::kMeanObserved) {
    if (update_counts.size() != map.value.size()) {
      throw std::invalid_argument("conflict_score(mean_observed) needs one update count per cell");
    }
    for (const std::uint32_t n : update_counts) observed += n != 0 ? 1U : 0U;
  }
  return conflict_score(map_totals(map), how, observed);
}

}  // namespace dsc
