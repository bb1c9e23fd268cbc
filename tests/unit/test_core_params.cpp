// Plugin parameters: sweeps (paper Table 1), builders and ParamValues.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "dsc/error.hpp"
#include "dsc/params.hpp"

namespace {

using dsc::sweep_values;

// The double a user gets by writing the decimal `text` (strtod is correctly
// rounded), independent of how sweep_values computes its values.
double decimal(const std::string& text) { return std::strtod(text.c_str(), nullptr); }

TEST(SweepValues, TotalThresholdSweepHas20ExactValues) {
  // 0.25 .. 5.0 step 0.25: (5.0 − 0.25)/0.25 = 19 steps → 20 values. All are
  // multiples of 1/4, exact in binary, so equality is exact.
  const std::vector<double> v = sweep_values(0.25, 5.0, 0.25);
  ASSERT_EQ(v.size(), 20U);
  EXPECT_EQ(v.front(), 0.25);
  EXPECT_EQ(v.back(), 5.0);
  for (std::size_t i = 0; i < v.size(); ++i) EXPECT_EQ(v[i], 0.25 * static_cast<double>(i + 1));
}

TEST(SweepValues, FrequencySweepHas19ValuesEqualToTheirDecimals) {
  // 0.05 .. 0.95 step 0.05: 18 steps → 19 values. Each must be the double
  // nearest the decimal 0.05·(i+1), e.g. exactly 0.15 and 0.95, not
  // 0.05 + 2·0.05 = 0.15000000000000002 or 0.05 + 18·0.05 = 0.9500000000000001.
  const std::vector<double> v = sweep_values(0.05, 0.95, 0.05);
  ASSERT_EQ(v.size(), 19U);
  EXPECT_EQ(v.front(), 0.05);
  EXPECT_EQ(v.back(), 0.95);
  EXPECT_EQ(v[2], 0.15);
  for (std::size_t i = 0; i < v.size(); ++i) {
    char text[16];
    std::snprintf(text, sizeof text, "0.%02zu", 5 * (i + 1));
    EXPECT_EQ(v[i], decimal(text)) << "value " << i << " should be " << text;
  }
}

TEST(SweepValues, TenthsAndFortiethsAreTheirDecimals) {
  const std::vector<double> tenths = sweep_values(0.1, 2.0, 0.1);  // maximum_increase
  ASSERT_EQ(tenths.size(), 20U);
  EXPECT_EQ(tenths[2], 0.3);  // 0.1 + 2·0.1 = 0.30000000000000004 otherwise
  EXPECT_EQ(tenths[12], 1.3);
  EXPECT_EQ(tenths.back(), 2.0);
  const std::vector<double> fortieths = sweep_values(0.025, 0.5, 0.025);  // angular_resolution
  ASSERT_EQ(fortieths.size(), 20U);
  EXPECT_EQ(fortieths[2], 0.075);
  EXPECT_EQ(fortieths[11], 0.3);
  EXPECT_EQ(fortieths.back(), 0.5);
}

TEST(SweepValues, PaperTable1Has355ParameterPoints) {
  // docs/design.md §4: total, angular_resolution, range_resolution, update_rate,
  // maximum_increase, average, average_sequence, frequency,
  // increase_frequency (× magnitude), gambino, area (× size) = 355 points.
  const auto n = [](double lo, double hi, double step) {
    return sweep_values(lo, hi, step).size();
  };
  const std::size_t points = n(0.25, 5.0, 0.25) + n(0.025, 0.5, 0.025) + n(0.25, 5.0, 0.25) +
                             n(0.025, 0.5, 0.025) + n(0.1, 2.0, 0.1) + n(0.025, 0.5, 0.025) +
                             n(0.05, 1.0, 0.05) + n(0.05, 0.95, 0.05) +
                             n(0.05, 0.95, 0.05) * n(0.5, 2.0, 0.5) + n(0.5, 10.0, 0.5) +
                             n(0.25, 5.0, 0.25) * n(50, 250, 50);
  EXPECT_EQ(n(0.5, 2.0, 0.5), 4U);
  EXPECT_EQ(n(50, 250, 50), 5U);
  EXPECT_EQ(points, 355U);
}

TEST(SweepValues, StepThatDoesNotDivideTheRangeStopsAtOrBelowMax) {
  // (1 − 0)/0.4 = 2.5: two whole steps, so {0, 0.4, 0.8}; 1.2 would exceed max.
  const std::vector<double> v = sweep_values(0.0, 1.0, 0.4);
  ASSERT_EQ(v.size(), 3U);
  EXPECT_EQ(v[0], 0.0);
  EXPECT_EQ(v[1], 0.4);
  EXPECT_EQ(v[2], 0.8);
}

TEST(SweepValues, NonDecimalStepUsesMultiplication) {
  // 1/3 has no finite decimal expansion: values are 0 + i·(1/3), i = 0..3.
  const double third = 1.0 / 3.0;
  const std::vector<double> v = sweep_values(0.0, 1.0, third);
  ASSERT_EQ(v.size(), 4U);
  for (std::size_t i = 0; i < v.size(); ++i) {
    EXPECT_EQ(v[i], static_cast<double>(i) * third);
  }
  EXPECT_NEAR(v.back(), 1.0, 1e-15);
}

TEST(SweepValues, DegenerateInputsGiveTheMinimum) {
  EXPECT_EQ(sweep_values(0.7, 0.7, 0.1), std::vector<double>{0.7});
  EXPECT_EQ(sweep_values(0.7, 0.5, 0.1), std::vector<double>{0.7});  // max < min
  EXPECT_EQ(sweep_values(0.7, 2.0, 0.0), std::vector<double>{0.7});  // no step
  EXPECT_EQ(sweep_values(0.7, 2.0, -1.0), std::vector<double>{0.7});
}

TEST(ParamSpecBuilders, FieldsAreSet) {
  const dsc::ParamSpec r = dsc::real_param("tolerance", 0.5, 0.0, 2.0, "m", "half width");
  EXPECT_EQ(r.name, "tolerance");
  EXPECT_EQ(r.type, dsc::ParamType::kReal);
  EXPECT_EQ(r.default_value, 0.5);
  EXPECT_EQ(r.min, 0.0);
  EXPECT_EQ(r.max, 2.0);
  EXPECT_EQ(r.unit, "m");
  EXPECT_EQ(r.description, "half width");
  EXPECT_FALSE(r.swept);

  EXPECT_EQ(dsc::integer_param("size", 50, 1, 1000, "cells").type, dsc::ParamType::kInteger);

  const dsc::ParamSpec b = dsc::bool_param("no_echo_empty", true, "");
  EXPECT_EQ(b.type, dsc::ParamType::kBool);
  EXPECT_EQ(b.default_value, 1.0);
  EXPECT_EQ(b.min, 0.0);
  EXPECT_EQ(b.max, 1.0);
  EXPECT_EQ(dsc::bool_param("x", false, "").default_value, 0.0);

  const dsc::ParamSpec c =
      dsc::choice_param("score", {"mean_suspect", "mean_grid", "mean_observed"}, 1, "aggregate");
  EXPECT_EQ(c.type, dsc::ParamType::kChoice);
  EXPECT_EQ(c.default_value, 1.0);  // index of "mean_grid"
  EXPECT_EQ(c.min, 0.0);
  EXPECT_EQ(c.max, 2.0);  // last index
  ASSERT_EQ(c.choices.size(), 3U);
  EXPECT_EQ(c.choices[2], "mean_observed");

  const dsc::ParamSpec s = dsc::swept_param("threshold", 0.25, 5.0, 0.25, 0.0, 1e9, "", "");
  EXPECT_TRUE(s.swept);
  EXPECT_EQ(s.default_value, 0.25);  // the first sweep value
  EXPECT_EQ(s.sweep_min, 0.25);
  EXPECT_EQ(s.sweep_max, 5.0);
  EXPECT_EQ(s.sweep_step, 0.25);
}

TEST(DefaultSweep, SweptGivesTheSweepFixedGivesTheDefault) {
  const dsc::ParamSpec s = dsc::swept_param("threshold", 0.5, 2.0, 0.5, 0.0, 10.0, "", "");
  EXPECT_EQ(dsc::default_sweep(s), (std::vector<double>{0.5, 1.0, 1.5, 2.0}));
  const dsc::ParamSpec r = dsc::real_param("beta", 15.0, 1.0, 90.0, "deg", "");
  EXPECT_EQ(dsc::default_sweep(r), std::vector<double>{15.0});
}

TEST(ParamValues, SetGetHasAndOverwrite) {
  dsc::ParamValues v;
  EXPECT_FALSE(v.has("beta"));
  v.set("beta", 15.0);
  v.set("size", 2.6);
  v.set("flag", 1.0);
  EXPECT_TRUE(v.has("beta"));
  EXPECT_EQ(v.get("beta"), 15.0);
  v.set("beta", 20.0);  // overwrites, does not add
  EXPECT_EQ(v.get("beta"), 20.0);
  EXPECT_EQ(v.items().size(), 3U);
  EXPECT_EQ(v.items()[0].first, "beta");  // insertion order is kept
  EXPECT_EQ(v.get_int("size"), 3);        // rounded, not truncated
  EXPECT_TRUE(v.get_bool("flag"));
  v.set("flag", 0.0);
  EXPECT_FALSE(v.get_bool("flag"));
}

TEST(ParamValues, MissingParameterThrowsPluginErrorNamingIt) {
  dsc::ParamValues v;
  v.set("beta", 15.0);
  EXPECT_THROW((void)v.get("tolerance"), dsc::PluginError);
  EXPECT_THROW((void)v.get_int("tolerance"), dsc::PluginError);
  EXPECT_THROW((void)v.get_bool("tolerance"), dsc::PluginError);
  try {
    (void)v.get("tolerance");
    FAIL() << "no exception";
  } catch (const dsc::PluginError& e) {
    EXPECT_NE(std::string(e.what()).find("'tolerance'"), std::string::npos) << e.what();
  }
}

}  // namespace
