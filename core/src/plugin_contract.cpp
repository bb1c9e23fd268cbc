// The indicator contract checker (dsc/plugin_contract.hpp).
#include "dsc/plugin_contract.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdint>
#include <exception>
#include <functional>
#include <memory>
#include <random>
#include <span>
#include <utility>

#include "dsc/fusion_grid.hpp"
#include "dsc/indicator.hpp"

namespace dsc {

namespace {

constexpr int kW = 40;
constexpr int kH = 30;
constexpr std::size_t kCells = static_cast<std::size_t>(kW) * kH;

IndicatorContext contract_context() {
  IndicatorContext c;
  c.geometry = GridGeometry(kW, kH, 0.1, Point2{0.0, 0.0});
  c.sensors = {SensorTraits{15.0, 1.0, 2.0, 10.0, 0.0}, SensorTraits{0.5, 5.0, 37.5, 8.0, 0.0}};
  return c;
}

using History = std::vector<std::vector<CellUpdate>>;

// Cell updates from a real fusion grid (see the header): readings alternate
// between the two sensors, 60 distinct random cells each.
History history(bool conflict, int readings, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<std::uint32_t> cell(0, kCells - 1);
  std::uniform_real_distribution<float> mass(0.3F, 0.9F);
  std::bernoulli_distribution occupied(0.5);
  FusionGrid grid(contract_context().geometry);
  History out;
  std::vector<std::uint8_t> used(kCells);
  for (int r = 0; r < readings; ++r) {
    std::vector<CellEvidence> ev;
    std::fill(used.begin(), used.end(), std::uint8_t{0});
    while (ev.size() < 60) {
      const std::uint32_t c = cell(rng);
      if (used[c] != 0) continue;
      used[c] = 1;
      const bool hot = conflict && static_cast<int>(c % kW) >= 16;
      const float m = mass(rng);
      ev.push_back(hot && occupied(rng) ? CellEvidence{c, m, 0.0F} : CellEvidence{c, 0.0F, m});
    }
    std::vector<CellUpdate> updates;
    grid.apply(static_cast<std::uint16_t>(r % 2), static_cast<std::uint32_t>(r), ev, updates);
    out.push_back(std::move(updates));
  }
  return out;
}

std::vector<const ParamSpec*> swept(const PluginSchema& s) {
  std::vector<const ParamSpec*> out;
  for (const ParamSpec& p : s.params) {
    if (p.swept) out.push_back(&p);
  }
  return out;
}

// Every point of the default sweep, last parameter fastest.
std::vector<std::vector<double>> all_points(const PluginSchema& s) {
  std::vector<std::vector<double>> points = {{}};
  for (const ParamSpec* p : swept(s)) {
    std::vector<std::vector<double>> next;
    for (const auto& prefix : points) {
      for (double v : default_sweep(*p)) {
        next.push_back(prefix);
        next.back().push_back(v);
      }
    }
    points = std::move(next);
  }
  return points;
}

std::vector<IndicatorMap> evaluate_all(const Indicator& ind,
                                       const std::vector<std::vector<double>>& points) {
  std::vector<IndicatorMap> maps(points.size());
  for (std::size_t k = 0; k < points.size(); ++k) ind.evaluate(ParamPoint{points[k]}, maps[k]);
  return maps;
}

bool same(const IndicatorMap& a, const IndicatorMap& b) {
  return a.value == b.value && a.suspect == b.suspect;
}

std::size_t suspect_count(const IndicatorMap& m) {
  std::size_t n = 0;
  for (const std::uint8_t s : m.suspect) n += s != 0 ? 1U : 0U;
  return n;
}

// A plugin object fed as the replay feeds one: the context's update counts
// follow every record given to observe() (the grid's ordinals), and the
// object observes every record or, with `eventful`, only the eventful ones
// (CellUpdate::kEventful).
class Fed {
 public:
  Fed(std::unique_ptr<Indicator> indicator, bool eventful)
      : indicator_(std::move(indicator)), eventful_(eventful) {
    reset();
  }

  void reset() {
    counter_.reset(kCells);
    IndicatorContext c = contract_context();
    c.update_counts = counter_.counts();
    indicator_->reset(c);
  }

  void observe(std::span<const CellUpdate> batch) {
    counter_.follow(batch);
    if (!eventful_) {
      indicator_->observe(batch);
      return;
    }
    kept_.clear();
    for (const CellUpdate& u : batch) {
      if ((u.flags & CellUpdate::kEventful) != 0) kept_.push_back(u);
    }
    indicator_->observe(kept_);
  }

  [[nodiscard]] const Indicator& indicator() const noexcept { return *indicator_; }
  Indicator* operator->() const noexcept { return indicator_.get(); }

 private:
  std::unique_ptr<Indicator> indicator_;
  bool eventful_;
  UpdateCounter counter_;
  std::vector<CellUpdate> kept_;
};

// A check body returns "" when it passes, else what failed.
using Body = std::function<std::string()>;

class Checker {
 public:
  explicit Checker(const LoadedPlugin& plugin) : plugin_(plugin) {
    report_.plugin = plugin.info->name;
  }

  void run(const char* name, const Body& body) {
    ContractCheck c;
    c.name = name;
    try {
      c.detail = body();
    } catch (const std::exception& e) {
      c.detail = fmt::format("threw: {}", e.what());
    }
    c.passed = c.detail.empty();
    report_.checks.push_back(std::move(c));
  }

  // A new object, reset; `eventful`: fed only the eventful updates (Fed).
  [[nodiscard]] std::unique_ptr<Fed> make(bool eventful = false) const {
    return std::make_unique<Fed>(
        plugin_.create_indicator(default_fixed_params(plugin_.info->schema)), eventful);
  }

  ContractReport take() { return std::move(report_); }

 private:
  const LoadedPlugin& plugin_;
  ContractReport report_;
};

std::string check_schema(const PluginSchema& s) {
  const auto sw = swept(s);
  if (sw.empty()) return "no swept parameter";
  if (sw.front()->name != "threshold") {
    return fmt::format("the first swept parameter is '{}', not 'threshold'", sw.front()->name);
  }
  for (const ParamSpec& spec : s.params) {
    if (spec.description.empty()) return fmt::format("'{}' has no description", spec.name);
    if (!(spec.default_value >= spec.min && spec.default_value <= spec.max)) {
      return fmt::format("'{}': default {} outside [{}, {}]", spec.name, spec.default_value,
                         spec.min, spec.max);
    }
    if (!spec.swept) continue;
    const std::vector<double> v = default_sweep(spec);
    if (v.empty()) return fmt::format("'{}': empty default sweep", spec.name);
    for (const double x : v) {
      if (!(x >= spec.min && x <= spec.max)) {
        return fmt::format("'{}': sweep value {} outside [{}, {}]", spec.name, x, spec.min,
                           spec.max);
      }
    }
  }
  return {};
}

std::string check_quiet(const Indicator& ind, const std::vector<std::vector<double>>& points) {
  for (std::size_t k = 0; k < points.size(); ++k) {
    IndicatorMap m;
    ind.evaluate(ParamPoint{points[k]}, m);
    if (m.suspect.size() != kCells) {
      return fmt::format("the map has {} cells, the grid {}", m.suspect.size(), kCells);
    }
    const std::size_t n = suspect_count(m);
    if (n != 0) return fmt::format("{} suspect cells at point {} without any conflict", n, k);
    for (std::size_t c = 0; c < kCells; ++c) {
      if (m.value[c] != 0.0F) return fmt::format("value {} at cell {}, point {}", m.value[c], c, k);
    }
  }
  return {};
}

std::string check_values(const std::vector<IndicatorMap>& maps) {
  for (std::size_t k = 0; k < maps.size(); ++k) {
    for (std::size_t c = 0; c < maps[k].value.size(); ++c) {
      const float v = maps[k].value[c];
      if (!std::isfinite(v)) return fmt::format("value {} at cell {}, point {}", v, c, k);
      if ((maps[k].suspect[c] != 0) != (v > 0.0F)) {
        return fmt::format("cell {}, point {}: suspect {} with value {}", c, k,
                           static_cast<int>(maps[k].suspect[c]), v);
      }
    }
  }
  return {};
}

std::string check_monotone(const PluginSchema& s, const std::vector<IndicatorMap>& maps) {
  const auto sw = swept(s);
  std::vector<std::size_t> sizes;
  sizes.reserve(sw.size());
  for (const ParamSpec* q : sw) sizes.push_back(default_sweep(*q).size());
  for (std::size_t k = 0; k < maps.size(); ++k) {
    std::size_t stride = 1;
    for (std::size_t q = sw.size(); q-- > 0;) {
      const std::size_t digit = (k / stride) % sizes[q];
      if (digit + 1 < sizes[q]) {
        const IndicatorMap& lo = maps[k];
        const IndicatorMap& hi = maps[k + stride];
        for (std::size_t c = 0; c < lo.suspect.size(); ++c) {
          if (hi.suspect[c] > lo.suspect[c]) {
            return fmt::format("cell {} becomes suspect when '{}' grows (point {} to {})", c,
                               sw[q]->name, k, k + stride);
          }
        }
      }
      stride *= sizes[q];
    }
  }
  return {};
}

}  // namespace

namespace {

// The "eventful" check: `maps` are the maps after observing every record of
// `data`; an object fed the eventful records only must give them too, and
// the same maps as one fed everything midway.
std::string check_eventful(const Checker& check, const History& data,
                           const std::vector<std::vector<double>>& points,
                           const std::vector<IndicatorMap>& maps) {
  const std::unique_ptr<Fed> all = check.make(false);
  const std::unique_ptr<Fed> eventful = check.make(true);
  const std::size_t half = data.size() / 2;
  for (std::size_t i = 0; i < half; ++i) {
    all->observe(data[i]);
    eventful->observe(data[i]);
  }
  const std::vector<IndicatorMap> all_mid = evaluate_all(all->indicator(), points);
  const std::vector<IndicatorMap> eventful_mid = evaluate_all(eventful->indicator(), points);
  for (std::size_t i = half; i < data.size(); ++i) eventful->observe(data[i]);
  const std::vector<IndicatorMap> eventful_end = evaluate_all(eventful->indicator(), points);
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (!same(eventful_mid[k], all_mid[k])) {
      return fmt::format("point {}: the eventful updates only give another map midway", k);
    }
    if (!same(eventful_end[k], maps[k])) {
      return fmt::format("point {}: the eventful updates only give another final map", k);
    }
  }
  return {};
}

}  // namespace

bool ContractReport::passed() const noexcept {
  for (const ContractCheck& c : checks) {
    if (!c.passed) return false;
  }
  return !checks.empty();
}

std::string ContractReport::text() const {
  std::string out;
  for (const ContractCheck& c : checks) {
    out += c.passed ? fmt::format("ok   {}\n", c.name)
                    : fmt::format("FAIL {}: {}\n", c.name, c.detail);
  }
  return out;
}

ContractReport check_indicator_contract(const LoadedPlugin& plugin) {
  Checker check(plugin);
  if (plugin.info->kind != PluginKind::kIndicator || plugin.create_indicator == nullptr) {
    check.run("create", [] { return std::string("not an indicator plugin"); });
    return check.take();
  }
  const PluginSchema& schema = plugin.info->schema;
  check.run("schema", [&] { return check_schema(schema); });
  const auto points = all_points(schema);
  std::unique_ptr<Fed> ind;
  check.run("create", [&] {
    ind = check.make();
    return std::string();
  });
  if (!ind) return check.take();

  const History quiet = history(false, 120, 7);
  check.run("no_conflict", [&] {
    for (const auto& batch : quiet) ind->observe(batch);
    return check_quiet(ind->indicator(), points);
  });

  // Observe "conflict" reading by reading, evaluating every point halfway.
  const History data = history(true, 400, 11);
  std::vector<IndicatorMap> maps;
  check.run("values", [&] {
    ind = check.make();
    const std::size_t half = data.size() / 2;
    for (std::size_t i = 0; i < half; ++i) ind->observe(data[i]);
    (void)evaluate_all(ind->indicator(), points);
    for (std::size_t i = half; i < data.size(); ++i) ind->observe(data[i]);
    maps = evaluate_all(ind->indicator(), points);
    return check_values(maps);
  });
  if (maps.size() != points.size()) return check.take();
  check.run("reaches", [&] {
    const std::size_t n = suspect_count(maps.front());
    if (n == 0 || n == kCells) {
      return fmt::format("{} of {} cells suspect at the first sweep point", n, kCells);
    }
    return std::string();
  });
  check.run("monotone", [&] { return check_monotone(schema, maps); });
  check.run("repeatable", [&] {
    IndicatorMap reused;
    for (std::size_t k = points.size(); k-- > 0;) {
      ind->indicator().evaluate(ParamPoint{points[k]}, reused);
      if (!same(reused, maps[k])) return fmt::format("point {} differs when evaluated again", k);
    }
    return std::string();
  });
  check.run("stateless", [&] {
    std::vector<CellUpdate> all;
    for (const auto& b : data) all.insert(all.end(), b.begin(), b.end());
    auto fresh = check.make();
    fresh->observe(all);
    const std::vector<IndicatorMap> again = evaluate_all(fresh->indicator(), points);
    for (std::size_t k = 0; k < points.size(); ++k) {
      if (!same(again[k], maps[k])) {
        return fmt::format(
            "point {}: one batch gives another map than reading by reading with evaluations "
            "between",
            k);
      }
    }
    return std::string();
  });
  check.run("reset", [&] {
    ind->reset();
    const std::vector<IndicatorMap> after = evaluate_all(ind->indicator(), points);
    for (std::size_t k = 0; k < after.size(); ++k) {
      const std::size_t n = suspect_count(after[k]);
      if (n != 0) return fmt::format("{} suspect cells at point {} after reset", n, k);
    }
    return std::string();
  });
  if (ind->indicator().observed() == Observed::kEventfulUpdates) {
    check.run("eventful", [&] { return check_eventful(check, data, points, maps); });
  }
  return check.take();
}

}  // namespace dsc
