// Conflict score aggregation (docs/design.md §4): hand-computed on a 4-cell map.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "dsc/error.hpp"
#include "dsc/score.hpp"

namespace dsc {
namespace {

// values 0, 2, 0, 4; suspect cells 1 and 3; update counts 0, 1, 3, 2
//   mean_suspect     = (2 + 4) / 2 = 3
//   mean_grid        = 6 / 4       = 1.5
//   mean_observed    = 6 / 3       = 2   (cells 1, 2, 3 were updated)
//   fraction_suspect = 2 / 4       = 0.5
IndicatorMap sample_map() {
  IndicatorMap m;
  m.value = {0.0F, 2.0F, 0.0F, 4.0F};
  m.suspect = {0, 1, 0, 1};
  return m;
}

TEST(CoreScore, AllAggregations) {
  const IndicatorMap m = sample_map();
  const std::vector<std::uint32_t> counts = {0, 1, 3, 2};
  EXPECT_DOUBLE_EQ(conflict_score(m, ScoreAggregation::kMeanSuspect), 3.0);
  EXPECT_DOUBLE_EQ(conflict_score(m, ScoreAggregation::kMeanGrid), 1.5);
  EXPECT_DOUBLE_EQ(conflict_score(m, ScoreAggregation::kMeanObserved, counts), 2.0);
  EXPECT_DOUBLE_EQ(conflict_score(m, ScoreAggregation::kFractionSuspect), 0.5);
  EXPECT_EQ(kDefaultScoreAggregation, ScoreAggregation::kMeanSuspect);
}

TEST(CoreScore, EmptyConflictMapScoresZero) {
  IndicatorMap m;
  m.value = {0.0F, 0.0F, 0.0F};
  m.suspect = {0, 0, 0};
  const std::vector<std::uint32_t> none = {0, 0, 0};
  for (auto how : {ScoreAggregation::kMeanSuspect, ScoreAggregation::kMeanGrid,
                   ScoreAggregation::kFractionSuspect}) {
    EXPECT_EQ(conflict_score(m, how), 0.0) << to_string(how);
  }
  EXPECT_EQ(conflict_score(m, ScoreAggregation::kMeanObserved, none), 0.0);
}

// map_totals reads only map.nonzero, with every cell in the lane (i mod 4)
// the whole-map loop gives it: the same bits as reading everything.
TEST(CoreScore, MapTotalsReadsTheNonzeroRangeWithTheSameBits) {
  IndicatorMap m;
  m.resize(11);  // 8 cells in groups of 4, then a tail of 3
  const std::vector<float> v = {0.0F, 0.0F, 0.0F, 0.0F, 0.0F, 3e7F, 1.0F, 0.1F, 3e7F, 1.0F, 0.1F};
  for (std::size_t i = 0; i < v.size(); ++i) {
    m.value[i] = v[i];
    m.suspect[i] = v[i] > 0.0F ? 1 : 0;
  }
  const MapTotals all = map_totals(m);
  EXPECT_EQ(all.suspect, 6U);
  EXPECT_EQ(all.cells, 11U);
  m.nonzero = CellRange{5, 11};
  const MapTotals part = map_totals(m);
  EXPECT_EQ(part.sum, all.sum);  // bit for bit
  EXPECT_EQ(part.suspect, all.suspect);
  // Cells before the range's first group of 4 are not read (a writer that
  // broke the contract would lose them): from cell 8 on, cells 5–7 are out.
  m.nonzero = CellRange{8, 11};
  EXPECT_EQ(map_totals(m).suspect, 3U);
  m.nonzero = CellRange{6, 11};  // rounded down to cell 4: cell 5 is read
  EXPECT_EQ(map_totals(m).suspect, 6U);
  m.nonzero = CellRange{};
  EXPECT_EQ(map_totals(m).suspect, 0U);
  EXPECT_EQ(map_totals(m).sum, 0.0);
}

TEST(CoreScore, MeanObservedNeedsOneCountPerCell) {
  const std::vector<std::uint32_t> short_counts = {1, 1};
  EXPECT_THROW((void)conflict_score(sample_map(), ScoreAggregation::kMeanObserved, short_counts),
               std::invalid_argument);
}

TEST(CoreScore, NamesRoundTripAndUnknownNameIsAConfigError) {
  ASSERT_EQ(score_aggregation_names().size(), 4U);
  for (std::string_view name : score_aggregation_names()) {
    const auto how = try_parse_score_aggregation(name);
    ASSERT_TRUE(how.has_value()) << name;
    EXPECT_EQ(to_string(*how), name);
  }
  EXPECT_EQ(parse_score_aggregation("mean_grid"), ScoreAggregation::kMeanGrid);
  EXPECT_FALSE(try_parse_score_aggregation("mean").has_value());
  try {
    (void)parse_score_aggregation("average", Location{"exp.yaml", 12, 10});
    FAIL() << "no exception";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("average"), std::string::npos) << what;
    EXPECT_NE(what.find("mean_suspect"), std::string::npos) << what;
    EXPECT_EQ(e.where().line, 12);
  }
}

}  // namespace
}  // namespace dsc
