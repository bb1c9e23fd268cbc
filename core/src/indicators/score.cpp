#include "dsc/score.hpp"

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

double conflict_score(const IndicatorMap& map, ScoreAggregation how,
                      std::span<const std::uint32_t> update_counts) {
  const std::size_t cells = map.value.size();
  double sum = 0.0;
  std::size_t suspect = 0;
  for (std::size_t i = 0; i < cells; ++i) {
    sum += static_cast<double>(map.value[i]);
    suspect += map.suspect[i] != 0 ? 1U : 0U;
  }
  switch (how) {
    case ScoreAggregation::kMeanSuspect:
      return suspect == 0 ? 0.0 : sum / static_cast<double>(suspect);
    case ScoreAggregation::kMeanGrid:
      return cells == 0 ? 0.0 : sum / static_cast<double>(cells);
    case ScoreAggregation::kMeanObserved: {
      if (update_counts.size() != cells) {
        throw std::invalid_argument("conflict_score(mean_observed) needs one update count per cell");
      }
      std::size_t observed = 0;
      for (const std::uint32_t n : update_counts) observed += n != 0 ? 1U : 0U;
      return observed == 0 ? 0.0 : sum / static_cast<double>(observed);
    }
    case ScoreAggregation::kFractionSuspect:
      return cells == 0 ? 0.0 : static_cast<double>(suspect) / static_cast<double>(cells);
  }
  return 0.0;
}

}  // namespace dsc
