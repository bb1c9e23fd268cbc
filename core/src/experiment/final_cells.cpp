// runs/<run>/final_cells.bin of a shard (final_cells.hpp, docs/cluster.md).
#include "dsc/final_cells.hpp"

#include <zlib.h>

#include <bit>
#include <cmath>
#include <cstring>
#include <string>
#include <string_view>

#include "dsc/error.hpp"

namespace fs = std::filesystem;

namespace dsc {

namespace {

constexpr std::string_view kMagic = "dscfcel1";

void put_varint(std::string& out, std::uint64_t v) {
  while (v >= 0x80) {
    out += static_cast<char>((v & 0x7F) | 0x80);
    v >>= 7;
  }
  out += static_cast<char>(v);
}

void put_double(std::string& out, double d) {
  static_assert(std::endian::native == std::endian::little,
                "the file stores little-endian doubles");
  char b[sizeof d];
  std::memcpy(b, &d, sizeof d);
  out.append(b, sizeof d);
}

void put_cells(std::string& out, const std::vector<std::uint32_t>& cells) {
  put_varint(out, cells.size());
  std::uint32_t prev = 0;
  for (const std::uint32_t c : cells) {
    put_varint(out, c - prev);
    prev = c;
  }
}

// Reads the decompressed bytes; every failure names the file.
class Reader {
 public:
  Reader(std::string_view bytes, const fs::path& file) : b_(bytes), file_(file) {}
  std::uint64_t varint() {
    std::uint64_t v = 0;
    for (int shift = 0; shift < 64; shift += 7) {
      if (pos_ >= b_.size()) fail("the file ends early");
      const auto c = static_cast<unsigned char>(b_[pos_++]);
      v |= static_cast<std::uint64_t>(c & 0x7F) << shift;
      if ((c & 0x80) == 0) return v;
    }
    fail("a number is too long");
  }
  double real() {
    if (b_.size() - pos_ < sizeof(double)) fail("the file ends early");
    double d = 0.0;
    std::memcpy(&d, b_.data() + pos_, sizeof d);
    pos_ += sizeof d;
    return d;
  }
  // A cell list of a grid of `cell_count` cells.
  std::vector<std::uint32_t> cells(std::uint64_t cell_count) {
    const std::uint64_t n = varint();
    if (n > cell_count) fail("a cell list is longer than the grid");
    std::vector<std::uint32_t> out;
    out.reserve(n);
    std::uint64_t at = 0;
    for (std::uint64_t i = 0; i < n; ++i) {
      const std::uint64_t gap = varint();
      if (i > 0 && gap == 0) fail("cell indices are not ascending");
      if (gap >= cell_count || (i > 0 && at + gap >= cell_count)) {
        fail("a cell index is outside the grid");
      }
      at = (i == 0) ? gap : at + gap;
      out.push_back(static_cast<std::uint32_t>(at));
    }
    return out;
  }
  bool at_end() const { return pos_ == b_.size(); }
  [[noreturn]] void fail(const std::string& what) const {
    throw DataError(Location{file_.string()}, "not a valid final-cells file: " + what);
  }

 private:
  std::string_view b_;
  std::size_t pos_ = 0;
  const fs::path& file_;
};

}  // namespace

std::optional<LabelMap> FinalCells::truth_background() const {
  if (!has_truth) return std::nullopt;
  LabelMap m(geometry);
  for (const std::uint32_t c : truth_occupied) m.labels[c] = CellLabel::occupied;
  return m;
}

void write_final_cells(const fs::path& file, const FinalCells& cells) {
  std::string out(kMagic);
  put_varint(out, static_cast<std::uint64_t>(cells.geometry.width()));
  put_varint(out, static_cast<std::uint64_t>(cells.geometry.height()));
  put_double(out, cells.geometry.resolution());
  put_double(out, cells.geometry.origin().x);
  put_double(out, cells.geometry.origin().y);
  put_varint(out, cells.has_truth ? 1 : 0);
  if (cells.has_truth) put_cells(out, cells.truth_occupied);
  put_varint(out, cells.suspect.size());
  for (const auto& indicator : cells.suspect) {
    put_varint(out, indicator.size());
    for (const auto& point : indicator) put_cells(out, point);
  }
  // Level 1: the varint gaps are already small; speed matters more.
  gzFile f = gzopen(file.c_str(), "wb1");
  if (f == nullptr) throw DataError(Location{file.string()}, "cannot write");
  const bool ok = out.empty() || gzwrite(f, out.data(), static_cast<unsigned>(out.size())) ==
                                     static_cast<int>(out.size());
  if (gzclose(f) != Z_OK || !ok) throw DataError(Location{file.string()}, "cannot write");
}

FinalCells read_final_cells(const fs::path& file) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) {
    throw DataError(Location{file.string()}, "missing or not a regular file");
  }
  gzFile f = gzopen(file.c_str(), "rb");
  if (f == nullptr) throw DataError(Location{file.string()}, "cannot read");
  std::string bytes;
  char buf[1 << 16];
  int n = 0;
  while ((n = gzread(f, buf, sizeof buf)) > 0) bytes.append(buf, static_cast<std::size_t>(n));
  const bool ok = n == 0;
  gzclose(f);
  if (!ok)
    throw DataError(Location{file.string()}, "not a valid final-cells file: corrupt gzip data");
  if (bytes.compare(0, kMagic.size(), kMagic) != 0) {
    throw DataError(Location{file.string()},
                    "not a valid final-cells file: it does not start with 'dscfcel1'");
  }
  Reader body(std::string_view(bytes).substr(kMagic.size()), file);
  const std::uint64_t width = body.varint();
  const std::uint64_t height = body.varint();
  if (width == 0 || height == 0 || width > (1U << 20) || height > (1U << 20) ||
      width * height > (1ULL << 32)) {
    body.fail("implausible grid size");
  }
  const double resolution = body.real();
  const double ox = body.real();
  const double oy = body.real();
  if (!(resolution > 0.0) || !std::isfinite(resolution) || !std::isfinite(ox) ||
      !std::isfinite(oy)) {
    body.fail("implausible grid resolution or origin");
  }
  FinalCells c;
  c.geometry =
      GridGeometry(static_cast<int>(width), static_cast<int>(height), resolution, Point2{ox, oy});
  const std::uint64_t cell_count = width * height;
  const std::uint64_t has_truth = body.varint();
  if (has_truth > 1) body.fail("the truth flag is not 0 or 1");
  c.has_truth = has_truth == 1;
  if (c.has_truth) c.truth_occupied = body.cells(cell_count);
  const std::uint64_t indicators = body.varint();
  if (indicators > 100000) body.fail("implausible indicator count");
  c.suspect.resize(indicators);
  for (auto& indicator : c.suspect) {
    const std::uint64_t points = body.varint();
    if (points > 100000000) body.fail("implausible point count");
    indicator.reserve(points);
    for (std::uint64_t p = 0; p < points; ++p) indicator.push_back(body.cells(cell_count));
  }
  if (!body.at_end()) body.fail("trailing bytes after the last cell list");
  return c;
}

}  // namespace dsc
