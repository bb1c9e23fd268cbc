#include "dsc/yaml_reader.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace dsc::yaml {

namespace {

std::string describe(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "nothing";
  if (n.IsMap()) return "a map";
  if (n.IsSequence()) return "a list";
  return "'" + n.Scalar() + "'";
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i > 0) s.append(", ");
    s.append(v[i]);
  }
  return s;
}

Location mark_location(const YAML::Mark& m, const std::string& file) {
  if (m.is_null()) return Location{file, 0, 0};
  return Location{file, m.line + 1, m.column + 1};
}

}  // namespace

YAML::Node load_string(const std::string& text, const std::string& name) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(mark_location(e.mark, name), "invalid YAML: " + e.msg);
  }
}

YAML::Node load_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(Location{path.string()}, "cannot open file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return load_string(buffer.str(), path.string());
}

Location location_of(const YAML::Node& node, const std::string& file) {
  if (!node.IsDefined()) return Location{file, 0, 0};
  return mark_location(node.Mark(), file);
}

void Value::fail(const std::string& message) const {
  throw ConfigError(where(), (path.empty() ? std::string() : path + ": ") + message);
}

double Value::as_double() const {
  if (!node.IsScalar()) fail("expected a number, got " + describe(node));
  const std::string& s = node.Scalar();
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size() || errno == ERANGE || !std::isfinite(v)) {
    fail("expected a finite number, got '" + s + "'");
  }
  return v;
}

double Value::as_double_in(double min, double max) const {
  const double v = as_double();
  if (v < min || v > max) {
    std::ostringstream m;
    m << "value " << v << " is out of range [" << min << ", " << max << "]";
    fail(m.str());
  }
  return v;
}

long long Value::as_int() const {
  if (!node.IsScalar()) fail("expected an integer, got " + describe(node));
  const std::string& s = node.Scalar();
  errno = 0;
  char* end = nullptr;
  const long long v = std::strtoll(s.c_str(), &end, 10);
  if (s.empty() || end != s.c_str() + s.size() || errno == ERANGE) {
    fail("expected an integer, got '" + s + "'");
  }
  return v;
}

long long Value::as_int_in(long long min, long long max) const {
  const long long v = as_int();
  if (v < min || v > max) {
    fail("value " + std::to_string(v) + " is out of range [" + std::to_string(min) + ", " +
         std::to_string(max) + "]");
  }
  return v;
}

bool Value::as_bool() const {
  if (node.IsScalar()) {
    const std::string& s = node.Scalar();
    if (s == "true" || s == "True" || s == "TRUE" || s == "yes" || s == "on") return true;
    if (s == "false" || s == "False" || s == "FALSE" || s == "no" || s == "off") return false;
  }
  fail("expected true or false, got " + describe(node));
}

std::string Value::as_string() const {
  if (!node.IsScalar()) fail("expected a string, got " + describe(node));
  return node.Scalar();
}

std::string Value::as_choice(const std::vector<std::string>& choices) const {
  const std::string s = as_string();
  for (const auto& c : choices) {
    if (c == s) return s;
  }
  fail("expected one of " + join(choices) + ", got '" + s + "'");
}

std::vector<Value> Value::as_sequence() const {
  if (!node.IsSequence()) fail("expected a list, got " + describe(node));
  std::vector<Value> out;
  for (std::size_t i = 0; i < node.size(); ++i) {
    out.push_back(Value{node[i], file, path + "[" + std::to_string(i) + "]"});
  }
  return out;
}

std::vector<double> Value::as_double_list() const {
  std::vector<double> out;
  for (const Value& v : as_sequence()) out.push_back(v.as_double());
  return out;
}

MapReader::MapReader(Value value) : value_(std::move(value)) {
  if (!value_.node.IsMap()) value_.fail("expected a map of keys, got " + describe(value_.node));
}

MapReader::MapReader(const YAML::Node& node, std::string file, std::string path)
    : MapReader(Value{node, std::move(file), std::move(path)}) {}

std::string MapReader::child_path(const std::string& key) const {
  return value_.path.empty() ? key : value_.path + "." + key;
}

bool MapReader::has(const std::string& key) const {
  const YAML::Node n = value_.node[key];
  return n.IsDefined();
}

std::optional<Value> MapReader::optional(const std::string& key) {
  used_.insert(key);
  const YAML::Node n = value_.node[key];
  if (!n.IsDefined()) return std::nullopt;
  return Value{n, value_.file, child_path(key)};
}

Value MapReader::required(const std::string& key) {
  auto v = optional(key);
  if (!v) value_.fail("missing required key '" + key + "'");
  return *v;
}

double MapReader::get_double(const std::string& key, double fallback, double min, double max) {
  auto v = optional(key);
  return v ? v->as_double_in(min, max) : fallback;
}

long long MapReader::get_int(const std::string& key, long long fallback, long long min,
                             long long max) {
  auto v = optional(key);
  return v ? v->as_int_in(min, max) : fallback;
}

bool MapReader::get_bool(const std::string& key, bool fallback) {
  auto v = optional(key);
  return v ? v->as_bool() : fallback;
}

std::string MapReader::get_string(const std::string& key, const std::string& fallback) {
  auto v = optional(key);
  return v ? v->as_string() : fallback;
}

std::string MapReader::get_choice(const std::string& key, const std::string& fallback,
                                  const std::vector<std::string>& choices) {
  auto v = optional(key);
  return v ? v->as_choice(choices) : fallback;
}

MapReader MapReader::map(const std::string& key) { return MapReader(required(key)); }

std::vector<std::string> MapReader::keys() const {
  std::vector<std::string> out;
  for (auto it = value_.node.begin(); it != value_.node.end(); ++it) {
    out.push_back(it->first.IsScalar() ? it->first.Scalar() : std::string("?"));
  }
  return out;
}

void MapReader::finish(const std::vector<std::string>& also_allowed) const {
  for (auto it = value_.node.begin(); it != value_.node.end(); ++it) {
    const std::string key = it->first.IsScalar() ? it->first.Scalar() : std::string("?");
    bool ok = used_.count(key) != 0;
    for (const auto& a : also_allowed) ok = ok || a == key;
    if (ok) continue;
    std::vector<std::string> allowed(used_.begin(), used_.end());
    allowed.insert(allowed.end(), also_allowed.begin(), also_allowed.end());
    throw ConfigError(location_of(it->first, value_.file),
                      (value_.path.empty() ? std::string() : value_.path + ": ") +
                          "unknown key '" + key + "'" +
                          (allowed.empty() ? std::string() : " (allowed: " + join(allowed) + ")"));
  }
}

}  // namespace dsc::yaml
