#include <cmath>
#include <numbers>
#include <set>

#include "dsc/error.hpp"
#include "dsc/rig.hpp"
#include "dsc/yaml_reader.hpp"

namespace dsc {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

Pose2 pose_triple(const yaml::Value& v) {
  const std::vector<double> p = v.as_double_list();
  if (p.size() != 3)
    v.fail("expected [x, y, theta_deg], got " + std::to_string(p.size()) + " numbers");
  return Pose2{p[0], p[1], p[2] * kDeg};
}

Device read_device(yaml::MapReader& m) {
  const std::string name = m.required("name").as_string();
  if (name.empty()) m.fail("device name must not be empty");
  const std::string kind = m.get_choice("kind", "laser", {"laser", "sonar"});
  const double max_range = m.required("max_range").as_double_in(1e-3, 1e6);
  const double min_range = m.get_double("min_range", 0.0, 0.0, max_range);
  Pose2 mount;
  if (auto v = m.optional("mount")) mount = pose_triple(*v);
  const int shapes = (m.has("ring") ? 1 : 0) + (m.has("fan") ? 1 : 0) + (m.has("beams") ? 1 : 0);
  if (shapes != 1) m.fail("a device needs exactly one of 'ring', 'fan' or 'beams'");
  Device d;
  if (m.has("ring")) {
    yaml::MapReader r = m.map("ring");
    const auto count = static_cast<int>(r.get_int("count", 16, 1, 100000));
    const double radius = r.get_double("radius", 0.0, 0.0, 100.0);
    const double first = r.get_double("first", 0.0, -3600.0, 3600.0);
    const double step = r.get_double("step", 360.0 / count, -360.0, 360.0);
    r.finish();
    d = sonar_ring(name, count, radius, first * kDeg, step * kDeg, max_range, min_range, mount);
  } else if (m.has("fan")) {
    yaml::MapReader f = m.map("fan");
    const double fov = f.required("fov").as_double_in(0.0, 360.0);
    const double res = f.required("resolution").as_double_in(1e-4, 360.0);
    const double start = f.get_double("start", -fov / 2.0, -3600.0, 3600.0);
    const double n = fov / res;
    if (std::fabs(n - std::round(n)) > 1e-6) {
      f.required("resolution").fail("fov must be a whole multiple of the resolution");
    }
    f.finish();
    d = laser_fan(name, fov * kDeg, res * kDeg, start * kDeg, max_range, min_range, mount);
  } else {
    const yaml::Value beams = m.required("beams");
    d.name = name;
    d.max_range_m = max_range;
    d.min_range_m = min_range;
    for (const yaml::Value& b : beams.as_sequence())
      d.beams.push_back(compose(mount, pose_triple(b)));
    if (d.beams.empty()) beams.fail("expected at least one beam");
  }
  d.kind = kind;
  m.finish();
  return d;
}

std::vector<Device> read_rig(const YAML::Node& root, const std::string& file) {
  yaml::MapReader top(root, file);
  (void)top.get_int("version", 1, 1, 1);
  (void)top.get_string("name", "");
  (void)top.optional("description");
  std::vector<Device> devices;
  std::set<std::string> names;
  const yaml::Value list = top.required("devices");
  for (const yaml::Value& v : list.as_sequence()) {
    yaml::MapReader m(v);
    Device d = read_device(m);
    if (!names.insert(d.name).second) v.fail("duplicate device name '" + d.name + "'");
    devices.push_back(std::move(d));
  }
  if (devices.empty()) list.fail("a rig needs at least one device");
  top.finish();
  return devices;
}

}  // namespace

namespace {

// A device without beams yet (ranges in metres).
Device device_without_beams(std::string name, const char* kind, double max_range_m,
                            double min_range_m) {
  Device d;
  d.name = std::move(name);
  d.kind = kind;
  d.max_range_m = max_range_m;
  d.min_range_m = min_range_m;
  return d;
}

}  // namespace

Device sonar_ring(std::string name, int count, double radius_m, double first_rad, double step_rad,
                  double max_range_m, double min_range_m, const Pose2& mount) {
  Device d = device_without_beams(std::move(name), "sonar", max_range_m, min_range_m);
  d.beams.reserve(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) {
    const double b = first_rad + i * step_rad;
    d.beams.push_back(compose(mount, Pose2{radius_m * std::cos(b), radius_m * std::sin(b), b}));
  }
  return d;
}

Device laser_fan(std::string name, double fov_rad, double resolution_rad, double start_rad,
                 double max_range_m, double min_range_m, const Pose2& mount) {
  Device d = device_without_beams(std::move(name), "laser", max_range_m, min_range_m);
  const auto n = static_cast<long>(std::llround(fov_rad / resolution_rad)) + 1;
  d.beams.reserve(static_cast<std::size_t>(n));
  for (long i = 0; i < n; ++i) {
    d.beams.push_back(
        compose(mount, Pose2{0.0, 0.0, start_rad + static_cast<double>(i) * resolution_rad}));
  }
  return d;
}

std::vector<Device> load_rig(const std::filesystem::path& path) {
  return read_rig(yaml::load_file(path), path.string());
}

std::vector<Device> parse_rig(const std::string& text, const std::string& name) {
  return read_rig(yaml::load_string(text, name), name);
}

}  // namespace dsc
