// Text helpers shared by the analysis' and the learning's output files.
// Internal to core.
#pragma once

#include <fmt/core.h>

#include <optional>
#include <string>

#include "dsc/analysis.hpp"

namespace dsc::detail {

// A CSV field, quoted when it holds a comma, quote or line break.
inline std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

// Shortest round-trip text of a value, empty when undefined.
inline std::string opt(const std::optional<double>& v) { return v ? fmt::format("{}", *v) : ""; }

// A statistic as the paper's tables print it (format_statistic()).
inline std::string shown(const std::optional<double>& v, EvalTest test) {
  return format_statistic(v, test);
}

// A rate in whole percent, "—" when undefined.
inline std::string percent(const std::optional<double>& v) {
  return v ? fmt::format("{:.0f} %", 100.0 * *v) : "—";
}

// The sentence on the degraded rule and the significance levels of an
// analysis (rule_description()).
inline std::string rule_line(const SampleTable& t, const Analysis& a) {
  return rule_description(t, a);
}

}  // namespace dsc::detail
