// Errors of dsconflict. Every error a user can cause (bad config, bad data, a
// plugin that cannot be loaded) is a dsc::Error that says what went wrong and
// where: file:line:col for config and data. The CLI prints what() on one line
// and exits with status 2.
#pragma once

#include <stdexcept>
#include <string>

namespace dsc {

// A place in an input file. line and column are 1-based; 0 means "unknown".
struct Location {
  std::string file;
  int line = 0;
  int column = 0;

  // "file:line:col", "file:line" or "file" depending on what is known.
  [[nodiscard]] std::string str() const;
};

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what);
  Error(const Location& where, const std::string& what);
  ~Error() override;

  [[nodiscard]] const Location& where() const noexcept { return where_; }

 private:
  Location where_;
};

// A configuration (YAML) that is malformed, has unknown keys, wrong types or
// out-of-range values.
class ConfigError : public Error {
 public:
  using Error::Error;
  ~ConfigError() override;
};

// A data file (log, map) that cannot be read or is malformed.
class DataError : public Error {
 public:
  using Error::Error;
  ~DataError() override;
};

// A plugin that cannot be found, loaded, or has the wrong ABI.
class PluginError : public Error {
 public:
  using Error::Error;
  ~PluginError() override;
};

}  // namespace dsc
