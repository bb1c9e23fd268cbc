// Strict reading of YAML files (yaml-cpp) with errors that name the file,
// line, column and key path, e.g.
//   configs/x.yaml:12:5: sensors[0].params.beta: expected a number, got 'wide'
//
// A MapReader wraps one YAML map. Each key that is read is marked used;
// finish() rejects any key that was not, listing the keys allowed there.
// Every error is a dsc::ConfigError.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "dsc/error.hpp"

namespace dsc::yaml {

// Limits of every YAML file (config, world, rig): docs/config.md, Limits.
inline constexpr std::uintmax_t kMaxYamlFileBytes = 4u << 20;  // 4 MiB
inline constexpr int kMaxYamlDepth = 64;                       // nested maps/lists

// Parses a YAML file; a syntax error or a missing file is a ConfigError at
// the place yaml-cpp reports. Only regular files of at most
// kMaxYamlFileBytes are read (a folder, FIFO or device is refused by name).
[[nodiscard]] YAML::Node load_file(const std::filesystem::path& path);
// Parses YAML text; `name` stands for the file in messages. Rejects invalid
// UTF-8 (file:line:col of the first bad byte) and a key given twice in one
// map (both places named).
[[nodiscard]] YAML::Node load_string(const std::string& text, const std::string& name);
// The contents of a regular file of at most `max_bytes`; `what` names the
// kind of file in the ConfigError thrown otherwise.
[[nodiscard]] std::string read_regular_file(const std::filesystem::path& path,
                                            std::uintmax_t max_bytes, const char* what);

// Location of a node (1-based line and column), or just the file if unknown.
[[nodiscard]] Location location_of(const YAML::Node& node, const std::string& file);

// A node with where it came from: the file and the key path that led to it.
struct Value {
  YAML::Node node;
  std::string file;
  std::string path;  // e.g. "sensors[0].params.beta"

  [[nodiscard]] Location where() const { return location_of(node, file); }
  [[noreturn]] void fail(const std::string& message) const;

  [[nodiscard]] bool is_map() const { return node.IsMap(); }
  [[nodiscard]] bool is_sequence() const { return node.IsSequence(); }
  [[nodiscard]] bool is_scalar() const { return node.IsScalar(); }
  [[nodiscard]] bool is_null() const { return !node.IsDefined() || node.IsNull(); }

  // Typed conversions; each fails with "expected ..., got '...'".
  [[nodiscard]] double as_double() const;                           // finite numbers only
  [[nodiscard]] double as_double_in(double min, double max) const;  // inclusive range
  [[nodiscard]] long long as_int() const;
  [[nodiscard]] long long as_int_in(long long min, long long max) const;
  [[nodiscard]] bool as_bool() const;
  [[nodiscard]] std::string as_string() const;
  // One of `choices`; the error lists them.
  [[nodiscard]] std::string as_choice(const std::vector<std::string>& choices) const;
  [[nodiscard]] std::vector<Value> as_sequence() const;  // fails unless a sequence
  [[nodiscard]] std::vector<double> as_double_list() const;
};

class MapReader {
 public:
  // Fails unless `value` is a map.
  explicit MapReader(Value value);
  MapReader(const YAML::Node& node, std::string file, std::string path = "");

  [[nodiscard]] bool has(const std::string& key) const;
  // The value at `key` (marks it used); required() fails if it is absent.
  [[nodiscard]] Value required(const std::string& key);
  [[nodiscard]] std::optional<Value> optional(const std::string& key);

  // Shorthands for the common cases.
  [[nodiscard]] double get_double(const std::string& key, double fallback, double min, double max);
  [[nodiscard]] long long get_int(const std::string& key, long long fallback, long long min,
                                  long long max);
  [[nodiscard]] bool get_bool(const std::string& key, bool fallback);
  [[nodiscard]] std::string get_string(const std::string& key, const std::string& fallback);
  [[nodiscard]] std::string get_choice(const std::string& key, const std::string& fallback,
                                       const std::vector<std::string>& choices);
  [[nodiscard]] MapReader map(const std::string& key);  // required nested map

  // Every key of the map, in file order (does not mark them used).
  [[nodiscard]] std::vector<std::string> keys() const;

  // Rejects keys that were never read: "unknown key 'x' (allowed: a, b, c)".
  // `also_allowed` are keys accepted without being read.
  void finish(const std::vector<std::string>& also_allowed = {}) const;

  [[nodiscard]] const Value& value() const noexcept { return value_; }
  [[nodiscard]] Location where() const { return value_.where(); }
  [[nodiscard]] std::string child_path(const std::string& key) const;
  [[noreturn]] void fail(const std::string& message) const { value_.fail(message); }

 private:
  Value value_;
  std::set<std::string> used_;
};

}  // namespace dsc::yaml
