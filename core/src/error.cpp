#include "dsc/error.hpp"

namespace dsc {

std::string Location::str() const {
  // Built with append(): GCC 12's -Wrestrict misfires on `s += ":" + ...`.
  std::string s = file.empty() ? std::string("<input>") : file;
  if (line > 0) {
    s.append(1, ':').append(std::to_string(line));
    if (column > 0) s.append(1, ':').append(std::to_string(column));
  }
  return s;
}

namespace {
std::string with_location(const Location& where, const std::string& what) {
  std::string s = where.str();
  s.append(": ").append(what);
  return s;
}
}  // namespace

Error::Error(const std::string& what) : std::runtime_error(what) {}
Error::Error(const Location& where, const std::string& what)
    : std::runtime_error(with_location(where, what)), where_(where) {}
Error::~Error() = default;
ConfigError::~ConfigError() = default;
DataError::~DataError() = default;
PluginError::~PluginError() = default;

}  // namespace dsc
