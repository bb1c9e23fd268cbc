// dsclog version 1: writer and reader (see dsc/own_log.hpp, docs/log-format.md).
#include "dsc/own_log.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <fstream>
#include <ostream>
#include <string_view>

#include "dsc/error.hpp"

namespace dsc {

namespace {

struct Token {
  std::string_view text;
  int column = 0;  // 1-based
};

// Splits on spaces and tabs; a trailing '\r' (CRLF files) is ignored.
void tokenize(std::string_view line, std::vector<Token>& out) {
  out.clear();
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    if (i >= line.size()) break;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
    out.push_back(Token{line.substr(start, i - start), static_cast<int>(start) + 1});
  }
}

bool blank_or_comment(const std::vector<Token>& toks) {
  return toks.empty() || toks.front().text.front() == '#';
}

// Limits of the numbers of a dsclog (docs/data.md, Limits): positions as the
// CARMEN reader's, headings unwrapped but finite in meaning, ranges (and
// MIN/MAX_RANGE) far beyond any sensor and still finite as a float.
constexpr double kMaxPosition = 1e7;  // m
constexpr double kMaxHeading = 1e6;   // rad
constexpr double kMaxRange = 1e6;     // m

class LineContext {
 public:
  LineContext(const std::filesystem::path& file, std::int64_t line) : file_(file), line_(line) {}
  [[noreturn]] void fail(const Token& t, const std::string& what) const {
    throw DataError(Location{file_.string(), static_cast<int>(line_), t.column}, what);
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw DataError(Location{file_.string(), static_cast<int>(line_), 0}, what);
  }
  double number(const Token& t, const char* what) const {
    double v = 0.0;
    const char* b = t.text.data();
    const char* e = b + t.text.size();
    const auto r = std::from_chars(b, e, v);
    if (r.ec != std::errc() || r.ptr != e) {
      fail(t, std::string(what) + " is not a number: '" + std::string(t.text) + "'");
    }
    if (!std::isfinite(v))
      fail(t, std::string(what) + " must be finite, got '" + std::string(t.text) + "'");
    return v;
  }
  // A number within ±limit; `limit_text` states the limit in the message.
  double bounded(const Token& t, const char* what, double limit, const char* limit_text) const {
    const double v = number(t, what);
    if (std::fabs(v) > limit) {
      fail(t,
           fmt::format("{} = {} is outside {} (docs/data.md, Limits)", what, t.text, limit_text));
    }
    return v;
  }
  double position(const Token& t, const char* what) const {
    return bounded(t, what, kMaxPosition, "±1e7 m");
  }
  double heading(const Token& t, const char* what) const {
    return bounded(t, what, kMaxHeading, "±1e6 rad");
  }
  double range(const Token& t, const char* what) const {
    return bounded(t, what, kMaxRange, "±1e6 m");
  }
  long integer(const Token& t, const char* what, long lo, long hi) const {
    long v = 0;
    const char* b = t.text.data();
    const char* e = b + t.text.size();
    const auto r = std::from_chars(b, e, v);
    if (r.ec != std::errc() || r.ptr != e || v < lo || v > hi) {
      fail(t, std::string(what) + " must be an integer in " + std::to_string(lo) + ".." +
                  std::to_string(hi) + ", got '" + std::string(t.text) + "'");
    }
    return v;
  }
  void count(const std::vector<Token>& toks, std::size_t n, const char* form) const {
    if (toks.size() != n) {
      fail(std::string("expected '") + form + "' (" + std::to_string(n) + " fields), got " +
           std::to_string(toks.size()) + " fields");
    }
  }

 private:
  const std::filesystem::path& file_;
  std::int64_t line_;
};

// Index of the device called `name`, or -1.
int find_device(const std::vector<Device>& devices, std::string_view name) {
  for (std::size_t i = 0; i < devices.size(); ++i) {
    if (devices[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

bool is_word(std::string_view s) {
  if (s.empty() || s == "-") return false;
  for (const char c : s) {
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '#') return false;
  }
  return true;
}

// True if all beams share one position and step evenly in heading.
bool is_fan(const std::vector<Pose2>& beams, double& step) {
  if (beams.size() < 2) return false;
  step = beams[1].theta - beams[0].theta;
  for (std::size_t i = 0; i < beams.size(); ++i) {
    if (beams[i].x != beams[0].x || beams[i].y != beams[0].y) return false;
    const double expect = beams[0].theta + static_cast<double>(i) * step;
    if (std::abs(beams[i].theta - expect) > 1e-9) return false;
  }
  return true;
}

}  // namespace

// ---- writer ----------------------------------------------------------------

OwnLogWriter::OwnLogWriter(std::ostream& out, std::vector<Device> devices,
                           const std::vector<std::pair<std::string, std::string>>& meta)
    : out_(out), devices_(std::move(devices)) {
  out_ << "dsclog " << kOwnLogVersion << "\n";
  for (const auto& [k, v] : meta) {
    if (!is_word(k) || v.find_first_of("\r\n") != std::string::npos) {
      throw Error("dsclog meta: key must be one word and value one line: '" + k + "'");
    }
    out_ << "meta " << k << (v.empty() ? "" : " ") << v << "\n";
  }
  for (const Device& d : devices_) {
    if (!is_word(d.name) || !is_word(d.kind)) {
      throw Error("dsclog device name and kind must be single words: '" + d.name + "'");
    }
    if (d.beams.empty()) throw Error("dsclog device '" + d.name + "' has no beams");
    out_ << fmt::format("device {} {} {} {:.3f} {:.3f}\n", d.name, d.kind, d.beams.size(),
                        d.min_range_m, d.max_range_m);
    double step = 0.0;
    if (is_fan(d.beams, step)) {
      out_ << fmt::format("fan {} {:.4f} {:.4f} {:.9f} {:.9f}\n", d.name, d.beams[0].x,
                          d.beams[0].y, d.beams[0].theta, step);
    } else {
      for (const Pose2& b : d.beams) {
        out_ << fmt::format("beam {} {:.4f} {:.4f} {:.6f}\n", d.name, b.x, b.y, b.theta);
      }
    }
  }
}

void OwnLogWriter::write(const Scan& s) {
  if (s.device >= devices_.size()) throw Error("dsclog write: unknown device index");
  const Device& d = devices_[s.device];
  if (s.ranges.size() != d.beams.size()) {
    throw Error("dsclog write: scan of '" + d.name + "' has " + std::to_string(s.ranges.size()) +
                " ranges, device has " + std::to_string(d.beams.size()) + " beams");
  }
  line_.clear();
  auto it = std::back_inserter(line_);
  fmt::format_to(it, "scan {:.6f} {} {:.4f} {:.4f} {:.6f}", s.time, d.name, s.robot.x, s.robot.y,
                 s.robot.theta);
  if (s.robot_true) {
    fmt::format_to(it, " {:.4f} {:.4f} {:.6f}", s.robot_true->x, s.robot_true->y,
                   s.robot_true->theta);
  } else {
    line_.append(" - - -");
  }
  for (const float r : s.ranges) {
    if (!std::isfinite(r) || r < 0.0F) throw Error("dsclog write: range must be finite and >= 0");
    fmt::format_to(it, " {:.3f}", static_cast<double>(r));
  }
  line_.push_back('\n');
  out_ << line_;
}

// ---- reader ----------------------------------------------------------------

namespace {

// `path` if it is a regular file; a folder, FIFO or device is refused before
// it is opened (opening a FIFO would block).
const std::filesystem::path& require_regular_file(const std::filesystem::path& path) {
  std::error_code ec;
  const std::filesystem::file_status st = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(st)) {
    throw DataError(Location{path.string()}, "cannot open log file: no such file");
  }
  if (std::filesystem::is_directory(st)) {
    throw DataError(Location{path.string()}, "is a folder, not a log file");
  }
  if (!std::filesystem::is_regular_file(st)) {
    throw DataError(Location{path.string()},
                    "is not a regular file (device, FIFO or socket); logs must be files");
  }
  return path;
}

}  // namespace

OwnLogReader::OwnLogReader(const std::filesystem::path& path)
    : path_(path), in_(std::make_unique<std::ifstream>(require_regular_file(path))) {
  if (!*in_) throw DataError(Location{path.string()}, "cannot open log file");
  read_header();
}

OwnLogReader::OwnLogReader(std::unique_ptr<std::istream> in, const std::string& name)
    : path_(name), in_(std::move(in)) {
  if (!in_ || !*in_) throw DataError(Location{name}, "cannot read log stream");
  read_header();
}

namespace {

// The first line: `dsclog VERSION`, VERSION = kOwnLogVersion.
void check_magic(const LineContext& ctx, const std::vector<Token>& toks) {
  if (toks[0].text != "dsclog" || toks.size() != 2) {
    ctx.fail(toks[0], "not a dsclog file: the first line must be 'dsclog " +
                          std::to_string(kOwnLogVersion) + "'");
  }
  const long v = ctx.integer(toks[1], "version", 0, 1000000);
  if (v != kOwnLogVersion) {
    ctx.fail(toks[1], "unsupported dsclog version " + std::to_string(v) +
                          " (this reader: " + std::to_string(kOwnLogVersion) + ")");
  }
}

// `device NAME KIND BEAMS MIN_RANGE MAX_RANGE` (ranges in metres): appends
// the device, without beams yet, and its declared beam count.
void read_device_line(const LineContext& ctx, const std::vector<Token>& toks,
                      std::vector<Device>& devices, std::vector<std::size_t>& beams_declared) {
  ctx.count(toks, 6, "device NAME KIND BEAMS MIN_RANGE MAX_RANGE");
  if (find_device(devices, toks[1].text) >= 0) {
    ctx.fail(toks[1], "device '" + std::string(toks[1].text) + "' declared twice");
  }
  if (devices.size() >= 65535) ctx.fail(toks[0], "too many devices");
  if (toks[1].text == "-") ctx.fail(toks[1], "'-' is not a device name");
  Device d;
  d.name = std::string(toks[1].text);
  d.kind = std::string(toks[2].text);
  const long n = ctx.integer(toks[3], "BEAMS", 1, 100000);
  d.min_range_m = ctx.range(toks[4], "MIN_RANGE");
  d.max_range_m = ctx.range(toks[5], "MAX_RANGE");
  if (d.min_range_m < 0.0 || d.max_range_m <= d.min_range_m) {
    ctx.fail(toks[4], "need 0 <= MIN_RANGE < MAX_RANGE");
  }
  d.beams.reserve(static_cast<std::size_t>(n));
  devices.push_back(std::move(d));
  beams_declared.push_back(static_cast<std::size_t>(n));
}

// `beam NAME X Y THETA` (one mounting pose, metres and radians) or
// `fan NAME X Y THETA_FIRST THETA_STEP` (all of the device's beams at once).
void read_beam_line(const LineContext& ctx, const std::vector<Token>& toks,
                    std::vector<Device>& devices, const std::vector<std::size_t>& beams_declared) {
  const bool fan = toks[0].text == "fan";
  ctx.count(toks, fan ? 6 : 5, fan ? "fan NAME X Y THETA_FIRST THETA_STEP" : "beam NAME X Y THETA");
  const int di = find_device(devices, toks[1].text);
  if (di < 0) ctx.fail(toks[1], "unknown device '" + std::string(toks[1].text) + "'");
  Device& d = devices[static_cast<std::size_t>(di)];
  const std::size_t want = beams_declared[static_cast<std::size_t>(di)];
  const double x = ctx.position(toks[2], "X");
  const double y = ctx.position(toks[3], "Y");
  const double th = ctx.heading(toks[4], "THETA");
  if (fan) {
    if (!d.beams.empty())
      ctx.fail(toks[0], "fan for device '" + d.name + "' that already has beams");
    const double step = ctx.heading(toks[5], "THETA_STEP");
    for (std::size_t i = 0; i < want; ++i) {
      d.beams.push_back(Pose2{x, y, th + static_cast<double>(i) * step});
    }
  } else {
    if (d.beams.size() >= want) {
      ctx.fail(toks[0], "device '" + d.name + "' declared " + std::to_string(want) +
                            " beams; this is one more");
    }
    d.beams.push_back(Pose2{x, y, th});
  }
}

}  // namespace

// Everything up to the first scan line (left in line_, pending_ set).
void OwnLogReader::read_header() {
  const std::filesystem::path& path = path_;
  std::vector<Token> toks;
  std::vector<std::size_t> beams_declared;  // per device
  bool have_magic = false;
  while (read_line()) {
    tokenize(line_, toks);
    if (blank_or_comment(toks)) continue;
    const LineContext ctx(path_, line_no_);
    const std::string_view kw = toks[0].text;
    if (!have_magic) {
      check_magic(ctx, toks);
      have_magic = true;
    } else if (kw == "meta") {
      if (toks.size() < 2) ctx.fail(toks[0], "expected 'meta KEY VALUE...'");
      const std::size_t vstart = toks.size() > 2 ? static_cast<std::size_t>(toks[2].column - 1) : 0;
      std::string value;
      if (vstart > 0) {
        value = line_.substr(vstart);
        if (!value.empty() && value.back() == '\r') value.pop_back();
      }
      meta_.emplace_back(std::string(toks[1].text), value);
    } else if (kw == "device") {
      read_device_line(ctx, toks, devices_, beams_declared);
    } else if (kw == "beam" || kw == "fan") {
      read_beam_line(ctx, toks, devices_, beams_declared);
    } else if (kw == "scan") {
      if (devices_.empty()) ctx.fail(toks[0], "scan before any device line");
      for (std::size_t i = 0; i < devices_.size(); ++i) {
        if (devices_[i].beams.size() != beams_declared[i]) {
          ctx.fail(toks[0], "device '" + devices_[i].name + "' declared " +
                                std::to_string(beams_declared[i]) + " beams but has " +
                                std::to_string(devices_[i].beams.size()) +
                                " beam lines before the first scan");
        }
      }
      pending_ = true;
      return;
    } else {
      ctx.fail(toks[0], "unknown line type '" + std::string(kw) +
                            "' (expected meta, device, beam, fan or scan)");
    }
  }
  if (!have_magic) throw DataError(Location{path.string()}, "empty file: no 'dsclog 1' header");
  if (devices_.empty()) throw DataError(Location{path.string()}, "no device declared");
  for (std::size_t i = 0; i < devices_.size(); ++i) {
    if (devices_[i].beams.size() != beams_declared[i]) {
      throw DataError(Location{path.string()},
                      "device '" + devices_[i].name + "' lacks beam lines");
    }
  }
}

OwnLogReader::~OwnLogReader() = default;

bool OwnLogReader::read_line() {
  if (!std::getline(*in_, line_)) {
    if (in_->bad()) throw DataError(Location{path_.string()}, "read error");
    return false;
  }
  ++line_no_;
  return true;
}

bool OwnLogReader::next(Scan& out) {
  while (true) {
    if (!pending_) {
      if (!read_line()) return false;
    }
    pending_ = false;
    thread_local std::vector<Token> toks;
    tokenize(line_, toks);
    if (blank_or_comment(toks)) continue;
    const LineContext ctx(path_, line_no_);
    if (toks[0].text != "scan") {
      ctx.fail(toks[0], "expected a scan line, got '" + std::string(toks[0].text) +
                            "' (header lines must precede the first scan)");
    }
    if (toks.size() < 9) {
      ctx.fail("truncated scan line: expected 'scan TIME NAME X Y THETA TX TY TTHETA RANGES...'");
    }
    const int di = find_device(devices_, toks[2].text);
    if (di < 0) ctx.fail(toks[2], "unknown device '" + std::string(toks[2].text) + "'");
    const Device& d = devices_[static_cast<std::size_t>(di)];
    const std::size_t n = toks.size() - 9;
    if (n != d.beams.size()) {
      ctx.fail("wrong beam count: device '" + d.name + "' has " + std::to_string(d.beams.size()) +
               " beams, the line has " + std::to_string(n) + " ranges");
    }
    out.time = ctx.number(toks[1], "TIME");
    out.device = static_cast<std::uint16_t>(di);
    out.robot = Pose2{ctx.position(toks[3], "X"), ctx.position(toks[4], "Y"),
                      ctx.heading(toks[5], "THETA")};
    const bool t0 = toks[6].text == "-";
    const bool t1 = toks[7].text == "-";
    const bool t2 = toks[8].text == "-";
    if (t0 && t1 && t2) {
      out.robot_true.reset();
    } else if (t0 || t1 || t2) {
      ctx.fail(toks[6], "true pose must be three numbers or '- - -'");
    } else {
      out.robot_true = Pose2{ctx.position(toks[6], "TX"), ctx.position(toks[7], "TY"),
                             ctx.heading(toks[8], "TTHETA")};
    }
    out.ranges.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const Token& t = toks[9 + i];
      const double r = ctx.range(t, "range");
      if (r < 0.0) ctx.fail(t, "negative range '" + std::string(t.text) + "'");
      out.ranges[i] = static_cast<float>(r);
    }
    out.source_line = line_no_;
    return true;
  }
}

}  // namespace dsc
