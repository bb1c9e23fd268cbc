#include "dsc/paper_values.hpp"

#include <array>

namespace dsc {

namespace {

struct Entry {
  std::string_view plugin;
  PaperRow estimation, isolation, classification;
};

// Tables 2(a) (Pearson r), 3(a) (Δ²) and 4(a) (FLD) of the paper, verbatim.
constexpr std::array<Entry, 11> kPaper = {{
    {"angular_resolution",
     {-0.492, 0.000, -0.484, 20, 0},
     {9.68, 0.00, 9.65, 20, 0},
     {9.94E-3, 7.94E-8, 1.03E-2, 20, 0}},
    {"area",
     {0.090, 0.092, 0.677, 100, 2},
     {7.95, 0.40, 7.39, 100, 0},
     {1.71E-3, 5.33E-6, 9.29E-3, 100, 0}},
    {"average",
     {-0.314, 0.025, 0.033, 20, 0},
     {8.48, 0.18, 7.86, 20, 0},
     {1.72E-3, 1.04E-6, 2.97E-3, 20, 0}},
    {"average_sequence",
     {-0.218, 0.064, 0.064, 20, 0},
     {8.33, 0.09, 7.91, 20, 0},
     {1.80E-3, 3.26E-6, 6.29E-3, 20, 0}},
    {"frequency",
     {-0.041, 0.026, -0.265, 19, 0},
     {8.84, 0.18, 8.04, 19, 0},
     {1.05E-3, 1.59E-6, 3.36E-3, 19, 0}},
    {"gambino",
     {0.331, 0.090, 0.765, 20, 1},
     {7.61, 0.36, 7.37, 20, 0},
     {3.02E-3, 2.95E-5, 1.83E-2, 20, 0}},
    {"increase_frequency",
     {0.033, 0.048, 0.412, 35, 1},
     {7.59, 0.19, 7.37, 76, 0},
     {3.39E-4, 1.45E-7, 1.59E-3, 35, 0}},
    {"maximum_increase",
     {-0.452, 0.011, -0.275, 20, 0},
     {9.20, 0.11, 8.60, 20, 0},
     {7.18E-3, 2.31E-5, 1.95E-2, 20, 0}},
    {"range_resolution",
     {-0.474, 0.000, -0.464, 20, 0},
     {9.30, 0.04, 9.06, 20, 0},
     {8.84E-3, 1.84E-7, 1.00E-2, 20, 0}},
    {"total",
     {-0.474, 0.000, -0.464, 20, 0},
     {9.30, 0.04, 9.06, 20, 0},
     {8.84E-3, 1.84E-7, 1.00E-2, 20, 0}},
    {"update_rate",
     {-0.396, 0.000, -0.351, 20, 0},
     {9.12, 0.04, 8.82, 20, 0},
     {6.30E-3, 5.66E-7, 7.29E-3, 20, 0}},
}};

}  // namespace

std::optional<PaperRow> paper_row(std::string_view plugin, EvalTest test) {
  for (const Entry& e : kPaper) {
    if (e.plugin != plugin) continue;
    switch (test) {
      case EvalTest::kEstimation:
        return e.estimation;
      case EvalTest::kIsolation:
        return e.isolation;
      case EvalTest::kClassification:
        return e.classification;
    }
  }
  return std::nullopt;
}

}  // namespace dsc
