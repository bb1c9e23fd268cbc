#include <cmath>
#include <numbers>

#include "dsc/udacity.hpp"
#include "io/carmen_lines.hpp"

namespace dsc {

using io_detail::Fields;
using io_detail::LineReader;
using io_detail::Token;

UdacitySonarReader::~UdacitySonarReader() = default;

UdacitySonarReader::UdacitySonarReader(const std::filesystem::path& dir,
                                       const UdacityOptions& options)
    : description_(dir.string()) {
  load(dir / "measurement.txt", dir / "poses.txt", options);
}

UdacitySonarReader::UdacitySonarReader(const std::filesystem::path& measurements,
                                       const std::filesystem::path& poses,
                                       const UdacityOptions& options)
    : description_(measurements.string()) {
  load(measurements, poses, options);
}

void UdacitySonarReader::load(const std::filesystem::path& measurements,
                              const std::filesystem::path& poses, const UdacityOptions& options) {
  constexpr double kDeg = std::numbers::pi / 180.0;
  Device d;
  d.name = "sonar";
  d.kind = "sonar";
  for (double b : options.bearings_deg) d.beams.push_back(Pose2{0.0, 0.0, b * kDeg});
  d.max_range_m = options.max_range_m;
  d.min_range_m = options.min_range_m;
  devices_.push_back(d);
  const std::size_t n = d.beams.size();

  LineReader m(measurements);
  LineReader p(poses);
  std::vector<Token> mt;
  std::vector<Token> pt;
  while (true) {
    // Skip blank lines in both files independently.
    bool have_m = false;
    while ((have_m = m.next())) {
      io_detail::split(m.line(), mt);
      if (!mt.empty()) break;
    }
    bool have_p = false;
    while ((have_p = p.next())) {
      io_detail::split(p.line(), pt);
      if (!pt.empty()) break;
    }
    if (!have_m && !have_p) break;
    if (!have_m) {
      throw DataError(Location{m.path(), m.line_no() + 1, 0},
                      "ends before " + p.path() + " (which has a pose on line " +
                          std::to_string(p.line_no()) + ")");
    }
    if (!have_p) {
      throw DataError(Location{p.path(), p.line_no() + 1, 0},
                      "ends before " + m.path() + " (which has a measurement on line " +
                          std::to_string(m.line_no()) + ")");
    }
    const Fields mf(m, mt);
    const Fields pf(p, pt);
    if (mt.size() != n + 1) {
      if (mt.size() < n + 1) mf.require(n + 1, "measurement");
      mf.fail(n + 1, "wrong beam count: expected timestamp and " + std::to_string(n) +
                         " ranges, found " + std::to_string(mt.size()) + " fields");
    }
    if (pt.size() != 4) {
      if (pt.size() < 4) pf.require(4, "pose");
      pf.fail(4, "expected 4 fields (timestamp x y theta), found " + std::to_string(pt.size()));
    }
    const double tm = mf.finite(0, "timestamp");
    const double tp = pf.finite(0, "timestamp");
    if (tm != tp) {
      pf.fail(0, "timestamp differs from " + m.path() + ":" + std::to_string(m.line_no()));
    }
    Scan s;
    s.time = tm / 1000.0;
    s.robot = Pose2{pf.finite(1, "x") / 1000.0, pf.finite(2, "y") / 1000.0,
                    io_detail::wrap_angle(pf.finite(3, "theta") / 10.0 * kDeg)};
    s.device = 0;
    s.source_line = m.line_no();
    s.ranges.resize(n);
    for (std::size_t b = 0; b < n; ++b) s.ranges[b] = mf.range(b + 1, b, 1e-3);
    scans_.push_back(std::move(s));
  }
  if (scans_.empty()) throw DataError(Location{m.path(), 1, 0}, "empty file");
}

bool UdacitySonarReader::next(Scan& out) { return next_held_scan(scans_, cursor_, out); }

}  // namespace dsc
