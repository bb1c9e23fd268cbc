// Plugin parameters: the schema a plugin declares, the fixed values it is
// constructed with, and the points of an indicator's parameter sweep.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace dsc {

enum class ParamType { kReal, kInteger, kBool, kChoice };

// One declared parameter. Values are carried as double: integers are whole,
// bools are 0/1, a choice is the index into `choices`.
//
// A *swept* parameter (indicators only) is not fixed at construction: each
// call of Indicator::evaluate gets one value for it. Its default sweep is
// sweep_min, sweep_min + sweep_step, ..., sweep_max (paper Table 1); a config
// may replace the sweep with another range, a list, or one fixed value.
struct ParamSpec {
  std::string name;
  ParamType type = ParamType::kReal;
  double default_value = 0.0;
  double min = 0.0;  // allowed values: [min, max]
  double max = 0.0;
  std::string unit;  // e.g. "m", "deg", "" for dimensionless
  std::string description;
  std::vector<std::string> choices;  // kChoice only

  bool swept = false;
  double sweep_min = 0.0;
  double sweep_max = 0.0;
  double sweep_step = 0.0;
};

// Builders for the common cases, so that plugin schemas read as one line each.
ParamSpec real_param(std::string name, double default_value, double min, double max,
                     std::string unit, std::string description);
ParamSpec integer_param(std::string name, double default_value, double min, double max,
                        std::string description);
ParamSpec bool_param(std::string name, bool default_value, std::string description);
ParamSpec choice_param(std::string name, std::vector<std::string> choices,
                       std::size_t default_index, std::string description);
// A swept real parameter; its default (used by `plugins` and by single-point
// runs) is the first sweep value unless given.
ParamSpec swept_param(std::string name, double sweep_min, double sweep_max, double sweep_step,
                      double min, double max, std::string unit, std::string description);

// The same builders with every number named (C++20 designated initializers,
// in the order the fields are declared), e.g.
//   swept_param({.name = "threshold", .from = 0.5, .to = 10.0, .step = 0.5,
//                .description = "suspect when ..."})
//   real_param({.name = "max_range", .value = 80.0, .min = 0.1, .max = 1000.0,
//               .unit = "m", .description = "..."})
struct SweptSpec {
  std::string name;
  double from = 0.0;  // the default sweep: from, from + step, ..., to (paper Table 1)
  double to = 0.0;
  double step = 0.0;
  double min = 0.0;  // the values a config may give
  double max = 1e9;
  std::string unit;
  std::string description;
  bool integer = false;  // whole values only (e.g. a region size in cells)
};
struct RealSpec {
  std::string name;
  double value = 0.0;  // the default
  double min = 0.0;
  double max = 0.0;
  std::string unit;
  std::string description;
};
struct IntegerSpec {
  std::string name;
  int value = 0;  // the default
  int min = 0;
  int max = 0;
  std::string description;
};
struct ChoiceSpec {
  std::string name;
  std::vector<std::string> choices;
  std::size_t value = 0;  // index of the default in `choices`
  std::string description;
};
ParamSpec swept_param(SweptSpec spec);
ParamSpec real_param(RealSpec spec);
ParamSpec integer_param(IntegerSpec spec);
ParamSpec choice_param(ChoiceSpec spec);

// The three sensor traits every sensor model declares as parameters, read by
// the normalized indicators (docs/sensors.md): angular_resolution (degrees;
// from angular_min up to 360), range_resolution (centimetres, 0.001–1000) and
// update_rate (scans per second, 0.001–10000). The notes say what the value
// means for the model; they end each parameter's description.
struct TraitParamSpec {
  double angular_resolution = 0.0;  // default, degrees
  double angular_min = 0.001;
  std::string angular_note;
  double range_resolution = 1.0;  // default, centimetres
  double update_rate = 1.0;       // default, Hz
  std::string update_rate_note;
};
std::vector<ParamSpec> trait_params(TraitParamSpec spec);

// The values min + i·step for i = 0..n with n = ⌊(max−min)/step⌋ (up to a
// 1e-9 tolerance), so none exceeds max. Computed without accumulated
// rounding: when min and step are decimals with at most 15 digits after the
// point, each value is the double nearest the exact decimal (0.05..0.95 step
// 0.05 gives 0.15 and 0.95, not 0.15000000000000002 and 0.9500000000000001).
// A non-positive step or max < min gives {min}.
std::vector<double> sweep_values(double min, double max, double step);
std::vector<double> default_sweep(const ParamSpec& spec);

// The fixed parameter values a plugin is constructed with: every non-swept
// parameter of its schema, defaults filled in and validated by the registry.
class ParamValues {
 public:
  ParamValues() = default;
  void set(std::string name, double value);
  [[nodiscard]] bool has(std::string_view name) const noexcept;
  // Throws dsc::PluginError naming the parameter if it is absent.
  [[nodiscard]] double get(std::string_view name) const;
  [[nodiscard]] int get_int(std::string_view name) const;
  [[nodiscard]] bool get_bool(std::string_view name) const;
  // A choice parameter as the plugin's enum E, whose enumerators are the
  // schema's choices in their order (E(0) = the first choice).
  template <class E>
  [[nodiscard]] E get_choice(std::string_view name) const {
    return static_cast<E>(get_int(name));
  }
  [[nodiscard]] const std::vector<std::pair<std::string, double>>& items() const noexcept {
    return values_;
  }

 private:
  std::vector<std::pair<std::string, double>> values_;
};

// One point of an indicator's sweep: one value per swept parameter, in the
// order the plugin declares them.
struct ParamPoint {
  std::span<const double> values;

  [[nodiscard]] double operator[](std::size_t i) const { return values[i]; }
  [[nodiscard]] std::size_t size() const noexcept { return values.size(); }
};

}  // namespace dsc
