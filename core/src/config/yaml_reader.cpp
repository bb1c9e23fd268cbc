#include "dsc/yaml_reader.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string_view>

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

// The first byte of `text` that is not part of valid UTF-8 (overlong forms,
// surrogates and code points above U+10FFFF are invalid), or npos.
std::size_t first_invalid_utf8(std::string_view text) {
  const auto* s = reinterpret_cast<const unsigned char*>(text.data());
  const std::size_t n = text.size();
  std::size_t i = 0;
  while (i < n) {
    const unsigned char c = s[i];
    if (c < 0x80) {
      ++i;
      continue;
    }
    std::size_t len = 0;
    unsigned lo = 0x80;
    unsigned hi = 0xBF;
    if (c >= 0xC2 && c <= 0xDF) {
      len = 2;
    } else if (c >= 0xE0 && c <= 0xEF) {
      len = 3;
      if (c == 0xE0) lo = 0xA0;
      if (c == 0xED) hi = 0x9F;
    } else if (c >= 0xF0 && c <= 0xF4) {
      len = 4;
      if (c == 0xF0) lo = 0x90;
      if (c == 0xF4) hi = 0x8F;
    } else {
      return i;
    }
    if (i + len > n) return i;
    if (s[i + 1] < lo || s[i + 1] > hi) return i;
    for (std::size_t k = 2; k < len; ++k) {
      if (s[i + k] < 0x80 || s[i + k] > 0xBF) return i;
    }
    i += len;
  }
  return std::string_view::npos;
}

// Rejects a map that has the same key twice (yaml-cpp keeps the first), with
// both places in the message; recurses into every map and list.
void check_duplicate_keys(const YAML::Node& node, const std::string& name, int depth) {
  if (depth > kMaxYamlDepth) {
    throw ConfigError(location_of(node, name),
                      "YAML nested deeper than " + std::to_string(kMaxYamlDepth) + " levels");
  }
  if (node.IsMap()) {
    std::map<std::string, YAML::Mark> seen;
    for (auto it = node.begin(); it != node.end(); ++it) {
      if (it->first.IsScalar()) {
        const auto [at, fresh] = seen.emplace(it->first.Scalar(), it->first.Mark());
        if (!fresh) {
          const Location first = mark_location(at->second, name);
          throw ConfigError(location_of(it->first, name), "duplicate key '" + it->first.Scalar() +
                                                              "' (first given at line " +
                                                              std::to_string(first.line) + ":" +
                                                              std::to_string(first.column) + ")");
        }
      }
      check_duplicate_keys(it->second, name, depth + 1);
    }
  } else if (node.IsSequence()) {
    for (auto it = node.begin(); it != node.end(); ++it) check_duplicate_keys(*it, name, depth + 1);
  }
}

}  // namespace

YAML::Node load_string(const std::string& text, const std::string& name) {
  if (const std::size_t bad = first_invalid_utf8(text); bad != std::string_view::npos) {
    const std::string_view before(text.data(), bad);
    const int line = static_cast<int>(std::count(before.begin(), before.end(), '\n')) + 1;
    const std::size_t nl = before.rfind('\n');
    const int col = static_cast<int>(nl == std::string_view::npos ? bad + 1 : bad - nl);
    throw ConfigError(Location{name, line, col}, "invalid UTF-8 (YAML files must be UTF-8 text)");
  }
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(mark_location(e.mark, name), "invalid YAML: " + e.msg);
  }
  check_duplicate_keys(root, name, 0);
  return root;
}

std::string read_regular_file(const std::filesystem::path& path, std::uintmax_t max_bytes,
                              const char* what) {
  namespace fs = std::filesystem;
  const Location where{path.string()};
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) throw ConfigError(where, "cannot open file: no such file");
  if (fs::is_directory(st))
    throw ConfigError(where, std::string("is a folder, expected a ") + what + " file");
  if (!fs::is_regular_file(st)) {
    throw ConfigError(
        where, std::string("is not a regular file (device, FIFO or socket); expected a ") + what +
                   " file");
  }
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) throw ConfigError(where, "cannot open file: " + ec.message());
  if (size > max_bytes) {
    throw ConfigError(where, std::string(what) + " file is " + std::to_string(size) +
                                 " bytes, more than the limit of " + std::to_string(max_bytes) +
                                 " bytes (docs/config.md, Limits)");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(where, "cannot open file");
  std::string text(static_cast<std::size_t>(size), '\0');
  in.read(text.data(), static_cast<std::streamsize>(size));
  text.resize(static_cast<std::size_t>(in.gcount()));
  return text;
}

YAML::Node load_file(const std::filesystem::path& path) {
  return load_string(read_regular_file(path, kMaxYamlFileBytes, "YAML"), path.string());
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
  std::string s = as_string();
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
                      (value_.path.empty() ? std::string() : value_.path + ": ") + "unknown key '" +
                          key + "'" +
                          (allowed.empty() ? std::string() : " (allowed: " + join(allowed) + ")"));
  }
}

}  // namespace dsc::yaml
