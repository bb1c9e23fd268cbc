// The paper's own results (Carlson & Murphy, Tables 2(a), 3(a), 4(a)), shown
// beside ours in summary.md, the report and compare.
#pragma once

#include <optional>
#include <string_view>

#include "dsc/analysis.hpp"

namespace dsc {

struct PaperRow {
  double mean, variance, best;
  int n;
  int stars;  // estimation: 1 = significant at 0.05, 2 = Bonferroni
};

// The paper's row for a plugin (by plugin name, e.g. "gambino") and test.
[[nodiscard]] std::optional<PaperRow> paper_row(std::string_view plugin, EvalTest test);

// The paper's reported Gambino figures at threshold 2.0 (§5): r = 0.77,
// 0 % false positives, 7 % false negatives.
inline constexpr double kPaperGambinoR = 0.765;
inline constexpr double kPaperGambinoFp = 0.0;
inline constexpr double kPaperGambinoFn = 0.07;

}  // namespace dsc
