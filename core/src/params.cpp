#include "dsc/params.hpp"

#include <algorithm>
#include <cmath>

#include "dsc/error.hpp"

namespace dsc {

ParamSpec real_param(std::string name, double default_value, double min, double max,
                     std::string unit, std::string description) {
  ParamSpec p;
  p.name = std::move(name);
  p.type = ParamType::kReal;
  p.default_value = default_value;
  p.min = min;
  p.max = max;
  p.unit = std::move(unit);
  p.description = std::move(description);
  return p;
}

ParamSpec integer_param(std::string name, double default_value, double min, double max,
                        std::string description) {
  ParamSpec p = real_param(std::move(name), default_value, min, max, "", std::move(description));
  p.type = ParamType::kInteger;
  return p;
}

ParamSpec bool_param(std::string name, bool default_value, std::string description) {
  ParamSpec p =
      real_param(std::move(name), default_value ? 1.0 : 0.0, 0.0, 1.0, "", std::move(description));
  p.type = ParamType::kBool;
  return p;
}

ParamSpec choice_param(std::string name, std::vector<std::string> choices,
                       std::size_t default_index, std::string description) {
  const double last = choices.empty() ? 0.0 : static_cast<double>(choices.size() - 1);
  ParamSpec p = real_param(std::move(name), static_cast<double>(default_index), 0.0, last, "",
                           std::move(description));
  p.type = ParamType::kChoice;
  p.choices = std::move(choices);
  return p;
}

ParamSpec swept_param(std::string name, double sweep_min, double sweep_max, double sweep_step,
                      double min, double max, std::string unit, std::string description) {
  ParamSpec p =
      real_param(std::move(name), sweep_min, min, max, std::move(unit), std::move(description));
  p.swept = true;
  p.sweep_min = sweep_min;
  p.sweep_max = sweep_max;
  p.sweep_step = sweep_step;
  return p;
}

ParamSpec swept_param(SweptSpec spec) {
  ParamSpec p = swept_param(std::move(spec.name), spec.from, spec.to, spec.step, spec.min, spec.max,
                            std::move(spec.unit), std::move(spec.description));
  if (spec.integer) p.type = ParamType::kInteger;
  return p;
}

ParamSpec real_param(RealSpec spec) {
  return real_param(std::move(spec.name), spec.value, spec.min, spec.max, std::move(spec.unit),
                    std::move(spec.description));
}

std::vector<ParamSpec> trait_params(TraitParamSpec spec) {
  return {
      real_param({.name = "angular_resolution",
                  .value = spec.angular_resolution,
                  .min = spec.angular_min,
                  .max = 360.0,
                  .unit = "deg",
                  .description = std::move(spec.angular_note)}),
      real_param({.name = "range_resolution",
                  .value = spec.range_resolution,
                  .min = 0.001,
                  .max = 1000.0,
                  .unit = "cm",
                  .description = "range quantization (trait for the range_resolution indicator)"}),
      real_param({.name = "update_rate",
                  .value = spec.update_rate,
                  .min = 0.001,
                  .max = 10000.0,
                  .unit = "Hz",
                  .description = std::move(spec.update_rate_note)}),
  };
}

ParamSpec integer_param(IntegerSpec spec) {
  return integer_param(std::move(spec.name), spec.value, spec.min, spec.max,
                       std::move(spec.description));
}

ParamSpec choice_param(ChoiceSpec spec) {
  return choice_param(std::move(spec.name), std::move(spec.choices), spec.value,
                      std::move(spec.description));
}

namespace {

// The smallest power of ten S = 10^d, d ≤ 12, such that x·S is a whole number
// up to rounding, or 0 if there is none: 10^(number of decimals of x). A
// decimal with d digits is stored with relative error ≤ 2^-53 and x·S adds
// another 2^-53, so |x·S − N| ≤ 3.4e-16·|x·S|; the test allows 1e-15·|x·S|.
// Powers of ten up to 10^22 are exact doubles.
double decimal_scale(double x) {
  double s = 1.0;
  for (int d = 0; d <= 12; ++d, s *= 10.0) {
    const double a = x * s;
    if (std::abs(a) >= 1.0e12) return 0.0;
    if (std::abs(a - std::round(a)) <= 1e-15 * std::max(1.0, std::abs(a))) return s;
  }
  return 0.0;
}

}  // namespace

std::vector<double> sweep_values(double min, double max, double step) {
  std::vector<double> v;
  if (!(step > 0.0) || !(max >= min)) {
    v.push_back(min);
    return v;
  }
  // n = ⌊(max − min)/step⌋, tolerating (max − min)/step landing a hair below a
  // whole number, so that no value exceeds max (0..1 step 0.4 is 0, 0.4, 0.8).
  const auto n = static_cast<long>(std::floor((max - min) / step + 1e-9));
  v.reserve(static_cast<std::size_t>(n + 1));
  // When min and step are short decimals (all of Table 1), value i is computed
  // as the integer (A + i·B) divided by 10^d, which is the double nearest the
  // decimal value — what parsing "0.15" gives — rather than min + i·step
  // (0.05 + 2·0.05 = 0.15000000000000002, which a threshold "≥ 0.15" would
  // treat differently from 0.15).
  const double scale_min = decimal_scale(min);
  const double scale_step = decimal_scale(step);
  const double scale = std::max(scale_min, scale_step);
  if (scale_min > 0.0 && scale_step > 0.0 && std::abs(max * scale) < 1.0e15) {
    const double a = std::round(min * scale);
    const double b = std::round(step * scale);
    for (long i = 0; i <= n; ++i) v.push_back((a + static_cast<double>(i) * b) / scale);
  } else {
    for (long i = 0; i <= n; ++i) v.push_back(min + static_cast<double>(i) * step);
  }
  return v;
}

std::vector<double> default_sweep(const ParamSpec& spec) {
  if (!spec.swept) return {spec.default_value};
  return sweep_values(spec.sweep_min, spec.sweep_max, spec.sweep_step);
}

void ParamValues::set(std::string name, double value) {
  for (auto& [n, v] : values_) {
    if (n == name) {
      v = value;
      return;
    }
  }
  values_.emplace_back(std::move(name), value);
}

bool ParamValues::has(std::string_view name) const noexcept {
  for (const auto& [n, v] : values_) {
    if (n == name) return true;
  }
  return false;
}

double ParamValues::get(std::string_view name) const {
  for (const auto& [n, v] : values_) {
    if (n == name) return v;
  }
  throw PluginError("parameter '" + std::string(name) + "' has no value");
}

int ParamValues::get_int(std::string_view name) const {
  return static_cast<int>(std::lround(get(name)));
}

bool ParamValues::get_bool(std::string_view name) const { return get(name) != 0.0; }

}  // namespace dsc
