#include "dsc/params.hpp"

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

std::vector<double> sweep_values(double min, double max, double step) {
  std::vector<double> v;
  if (!(step > 0.0) || max < min) {
    v.push_back(min);
    return v;
  }
  const auto n = static_cast<long>(std::llround((max - min) / step));
  v.reserve(static_cast<std::size_t>(n + 1));
  for (long i = 0; i <= n; ++i) v.push_back(min + static_cast<double>(i) * step);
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
