// Cold helpers of dsc/accumulators.hpp: validation and connected components.
#include "dsc/accumulators.hpp"

#include <sstream>
#include <string>

#include "dsc/error.hpp"

namespace dsc {

void expect_point_size(ParamPoint point, std::size_t n, std::string_view plugin) {
  if (point.size() == n) return;
  throw PluginError(std::string(plugin) + ": evaluate() needs " + std::to_string(n) +
                    " swept parameter value(s), got " + std::to_string(point.size()));
}

std::string_view to_string(SensorTrait trait) noexcept {
  switch (trait) {
    case SensorTrait::kAngularResolutionDeg:
      return "angular_resolution_deg";
    case SensorTrait::kRangeResolutionCm:
      return "range_resolution_cm";
    case SensorTrait::kUpdateRateHz:
      return "update_rate_hz";
  }
  return "unknown";
}

std::vector<double> sensor_divisors(const IndicatorContext& context, SensorTrait trait,
                                    std::string_view plugin) {
  std::vector<double> out;
  out.reserve(context.sensors.size());
  for (std::size_t i = 0; i < context.sensors.size(); ++i) {
    const SensorTraits& t = context.sensors[i];
    double v = 0.0;
    switch (trait) {
      case SensorTrait::kAngularResolutionDeg:
        v = t.angular_resolution_deg;
        break;
      case SensorTrait::kRangeResolutionCm:
        v = t.range_resolution_cm;
        break;
      case SensorTrait::kUpdateRateHz:
        v = t.update_rate_hz;
        break;
    }
    if (!(std::isfinite(v) && v > 0.0)) {
      std::ostringstream msg;
      msg << plugin << ": sensor " << i << " has " << to_string(trait) << " = " << v
          << "; this indicator divides Con by it, so it must be a positive number "
             "(set it in the sensor model or the sensor's config)";
      throw DataError(msg.str());
    }
    out.push_back(v);
  }
  return out;
}

void throw_unknown_sensor(std::uint16_t sensor, std::size_t sensors) {
  throw DataError("cell update from sensor " + std::to_string(sensor) + ", but the run has " +
                  std::to_string(sensors) + " sensor(s) in the indicator context");
}

std::vector<double> prepared_sweep(const IndicatorContext& context, std::size_t index,
                                   std::size_t count, const ParamSpec& spec) {
  if (context.sweep.empty()) return default_sweep(spec);
  if (context.sweep.size() != count) {
    throw ConfigError("indicator context gives " + std::to_string(context.sweep.size()) +
                      " sweep list(s) for " + std::to_string(count) + " swept parameter(s)");
  }
  if (context.sweep[index].empty()) {
    throw ConfigError("the sweep of parameter '" + spec.name + "' has no values");
  }
  return context.sweep[index];
}

std::vector<double> prepared_sweep(const IndicatorContext& context,
                                   std::span<const ParamSpec> params, std::string_view name) {
  std::size_t count = 0;
  std::size_t index = params.size();
  const ParamSpec* spec = nullptr;
  for (const ParamSpec& p : params) {
    if (!p.swept) continue;
    if (p.name == name) {
      index = count;
      spec = &p;
    }
    ++count;
  }
  if (spec == nullptr) {
    throw PluginError("prepared_sweep: the schema has no swept parameter '" + std::string(name) +
                      "'");
  }
  return prepared_sweep(context, index, count, *spec);
}

std::size_t find_level(std::span<const double> levels, double value, std::string_view plugin,
                       std::string_view param) {
  for (std::size_t j = 0; j < levels.size(); ++j) {
    if (std::abs(levels[j] - value) <= 1e-9 * std::max(1.0, std::abs(value))) return j;
  }
  std::ostringstream msg;
  msg << plugin << ": " << param << " = " << value
      << " was not in the sweep the indicator was reset with (";
  for (std::size_t j = 0; j < levels.size(); ++j) msg << (j ? ", " : "") << levels[j];
  msg << "); pass the run's sweep in IndicatorContext::sweep";
  throw PluginError(msg.str());
}

std::size_t keep_large_regions(std::span<std::uint8_t> mask, int width, int height,
                               int connectivity, std::size_t min_size,
                               std::vector<std::uint32_t>& scratch) {
  if (connectivity != 4 && connectivity != 8) {
    throw PluginError("connectivity must be 4 or 8, got " + std::to_string(connectivity));
  }
  const auto w = static_cast<std::size_t>(std::max(width, 0));
  const auto h = static_cast<std::size_t>(std::max(height, 0));
  const std::size_t cells = w * h;
  if (mask.size() < cells) throw PluginError("keep_large_regions: mask smaller than the raster");

  // Cell states during the search: 0 = clear, 1 = set and not yet visited,
  // 2 = visited (member of a region found so far). The queue of a region's
  // breadth-first search is kept whole in `scratch`, so after the search
  // scratch[begin, end) lists exactly that region's cells.
  for (std::size_t i = 0; i < cells; ++i) mask[i] = mask[i] != 0 ? 1 : 0;
  if (scratch.size() < cells) scratch.resize(cells);
  std::uint32_t* queue = scratch.data();
  const bool diagonal = connectivity == 8;
  std::size_t kept = 0;
  for (std::size_t start = 0; start < cells; ++start) {
    if (mask[start] != 1) continue;
    std::size_t head = 0;
    std::size_t tail = 0;
    queue[tail++] = static_cast<std::uint32_t>(start);
    mask[start] = 2;
    while (head < tail) {
      const std::uint32_t c = queue[head++];
      const std::size_t x = c % w;
      const std::size_t y = c / w;
      const std::size_t x0 = x > 0 ? x - 1 : x;
      const std::size_t x1 = x + 1 < w ? x + 1 : x;
      const std::size_t y0 = y > 0 ? y - 1 : y;
      const std::size_t y1 = y + 1 < h ? y + 1 : y;
      for (std::size_t ny = y0; ny <= y1; ++ny) {
        for (std::size_t nx = x0; nx <= x1; ++nx) {
          if (!diagonal && nx != x && ny != y) continue;
          const std::size_t n = ny * w + nx;
          if (mask[n] == 1) {
            mask[n] = 2;
            queue[tail++] = static_cast<std::uint32_t>(n);
          }
        }
      }
    }
    if (tail < min_size) {
      for (std::size_t q = 0; q < tail; ++q) mask[queue[q]] = 0;
    } else {
      kept += tail;
    }
  }
  for (std::size_t i = 0; i < cells; ++i) mask[i] = mask[i] != 0 ? 1 : 0;
  return kept;
}

}  // namespace dsc
