// Line and token reading shared by the CARMEN and udacity readers (private to
// core). Reads plain or gzip-compressed text through zlib (gzopen reads an
// uncompressed file transparently), one line at a time, any line length.
// Every error is a dsc::DataError naming file:line:col.
#pragma once

#include <zlib.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "dsc/error.hpp"

namespace dsc::io_detail {

class LineReader {
 public:
  explicit LineReader(const std::filesystem::path& path) : path_(path.string()) {
    std::error_code ec;
    const std::filesystem::file_status st = std::filesystem::status(path, ec);
    if (ec || !std::filesystem::exists(st)) {
      throw DataError(Location{path_, 0, 0}, "cannot open: no such file");
    }
    if (std::filesystem::is_directory(st)) {
      throw DataError(Location{path_, 0, 0}, "is a folder, not a log file");
    }
    if (!std::filesystem::is_regular_file(st)) {
      throw DataError(Location{path_, 0, 0},
                      "is not a regular file (device, FIFO or socket); logs must be files");
    }
    file_ = gzopen(path_.c_str(), "rb");
    if (file_ == nullptr) throw DataError(Location{path_, 0, 0}, "cannot open for reading");
    gzbuffer(file_, 1 << 17);
  }
  LineReader(const LineReader&) = delete;
  LineReader& operator=(const LineReader&) = delete;
  ~LineReader() {
    if (file_ != nullptr) gzclose(file_);
  }

  // Reads the next line (without its '\n' or "\r\n") into line(); false at end.
  bool next() {
    line_.clear();
    bool got = false;
    while (true) {
      if (gzgets(file_, buf_, sizeof buf_) == nullptr) {
        int err = 0;
        const char* msg = gzerror(file_, &err);
        if (err != Z_OK && err != Z_STREAM_END) {
          throw DataError(Location{path_, static_cast<int>(line_no_ + 1), 0},
                          std::string("read error: ") + (msg != nullptr ? msg : "zlib error"));
        }
        break;
      }
      got = true;
      const std::string_view chunk(buf_);
      line_.append(chunk);
      if (!chunk.empty() && chunk.back() == '\n') break;
    }
    if (!got) return false;
    ++line_no_;
    while (!line_.empty() && (line_.back() == '\n' || line_.back() == '\r')) line_.pop_back();
    return true;
  }

  [[nodiscard]] const std::string& line() const noexcept { return line_; }
  [[nodiscard]] int line_no() const noexcept { return static_cast<int>(line_no_); }
  [[nodiscard]] const std::string& path() const noexcept { return path_; }

 private:
  std::string path_;
  gzFile file_ = nullptr;
  char buf_[8192];
  std::string line_;
  std::int64_t line_no_ = 0;
};

// One whitespace-separated word of a line with its 1-based column.
struct Token {
  std::string_view text;
  int column = 0;
};

inline void split(const std::string& line, std::vector<Token>& out) {
  out.clear();
  const std::size_t n = line.size();
  std::size_t i = 0;
  while (i < n) {
    while (i < n && (line[i] == ' ' || line[i] == '\t')) ++i;
    if (i >= n) break;
    const std::size_t start = i;
    while (i < n && line[i] != ' ' && line[i] != '\t') ++i;
    out.push_back(
        Token{std::string_view(line).substr(start, i - start), static_cast<int>(start) + 1});
  }
}

// Field access with file:line:col errors.
class Fields {
 public:
  Fields(const LineReader& reader, const std::vector<Token>& tokens)
      : reader_(reader), tokens_(tokens) {}

  [[nodiscard]] std::size_t size() const noexcept { return tokens_.size(); }

  [[noreturn]] void fail(std::size_t i, const std::string& what) const {
    const int col = i < tokens_.size() ? tokens_[i].column : 0;
    throw DataError(Location{reader_.path(), reader_.line_no(), col}, what);
  }

  // Requires at least `n` fields; `what` names the message for the error.
  void require(std::size_t n, std::string_view what) const {
    if (tokens_.size() < n) {
      throw DataError(Location{reader_.path(), reader_.line_no(), 0},
                      "truncated " + std::string(what) + " line: expected at least " +
                          std::to_string(n) + " fields, found " + std::to_string(tokens_.size()));
    }
  }

  [[nodiscard]] double number(std::size_t i, std::string_view name) const {
    if (i >= tokens_.size()) fail(i, "missing field " + std::string(name));
    const std::string_view t = tokens_[i].text;
    double v = 0.0;
    const char* first = t.data();
    if (!t.empty() && t.front() == '+') ++first;
    const auto [ptr, ec] = std::from_chars(first, t.data() + t.size(), v);
    if (ec != std::errc() || ptr != t.data() + t.size()) {
      fail(i, "field " + std::string(name) + " is not a number: '" + std::string(t) + "'");
    }
    return v;
  }

  [[nodiscard]] double finite(std::size_t i, std::string_view name) const {
    const double v = number(i, name);
    if (!std::isfinite(v)) fail(i, "field " + std::string(name) + " is not finite");
    return v;
  }

  [[nodiscard]] long integer(std::size_t i, std::string_view name) const {
    if (i >= tokens_.size()) fail(i, "missing field " + std::string(name));
    const std::string_view t = tokens_[i].text;
    long v = 0;
    const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (ec != std::errc() || ptr != t.data() + t.size()) {
      fail(i, "field " + std::string(name) + " is not an integer: '" + std::string(t) + "'");
    }
    return v;
  }

  // A range in metres: finite and ≥ 0, else an error naming the beam.
  [[nodiscard]] float range(std::size_t i, std::size_t beam, double scale = 1.0) const {
    const double v = number(i, "range");
    if (std::isnan(v)) fail(i, "range of beam " + std::to_string(beam) + " is NaN");
    if (!std::isfinite(v)) fail(i, "range of beam " + std::to_string(beam) + " is infinite");
    if (v < 0.0) fail(i, "range of beam " + std::to_string(beam) + " is negative");
    return static_cast<float>(v * scale);
  }

  [[nodiscard]] std::string_view text(std::size_t i) const { return tokens_[i].text; }

 private:
  const LineReader& reader_;
  const std::vector<Token>& tokens_;
};

// Heading wrapped to (−π, π].
inline double wrap_angle(double a) noexcept {
  const double w = std::remainder(a, 2.0 * 3.14159265358979323846);
  return w <= -3.14159265358979323846 ? w + 2.0 * 3.14159265358979323846 : w;
}

}  // namespace dsc::io_detail
