// map_server YAML + PGM/PNG maps and label-map resampling (see dsc/map_io.hpp).
#include "dsc/map_io.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "dsc/error.hpp"
#include "dsc/image.hpp"
#include "dsc/yaml_reader.hpp"

namespace dsc {

std::size_t LabelMap::count(CellLabel label) const noexcept {
  return static_cast<std::size_t>(std::count(labels.begin(), labels.end(), label));
}

namespace {

namespace fs = std::filesystem;

Location at(const fs::path& file, const YAML::Node& n) {
  const YAML::Mark m = n.Mark();
  if (m.is_null()) return Location{file.string(), 0, 0};
  return Location{file.string(), m.line + 1, m.column + 1};
}

double as_number(const fs::path& file, const YAML::Node& n, const char* key) {
  if (!n.IsScalar()) throw DataError(at(file, n), std::string(key) + " must be a number");
  try {
    const double v = n.as<double>();
    if (!std::isfinite(v)) throw YAML::Exception(n.Mark(), "not finite");
    return v;
  } catch (const YAML::Exception&) {
    throw DataError(at(file, n),
                    std::string(key) + " must be a finite number, got '" + n.Scalar() + "'");
  }
}

// ---- PGM -------------------------------------------------------------------

// Reads the next header token of a PGM file, skipping whitespace and '#'
// comments. Returns false at end of file.
bool pgm_token(std::istream& in, std::string& tok) {
  tok.clear();
  int c = in.get();
  while (c != EOF) {
    if (c == '#') {
      while (c != EOF && c != '\n') c = in.get();
    } else if (std::isspace(c) != 0) {
      c = in.get();
    } else {
      break;
    }
  }
  while (c != EOF && std::isspace(c) == 0 && c != '#') {
    tok.push_back(static_cast<char>(c));
    c = in.get();
  }
  if (c == '#') in.unget();
  return !tok.empty();
}

long pgm_int(std::istream& in, const fs::path& path, const char* what, long lo, long hi) {
  std::string tok;
  if (!pgm_token(in, tok)) {
    throw DataError(Location{path.string()}, std::string("truncated PGM: missing ") + what);
  }
  long v = 0;
  std::size_t used = 0;
  try {
    v = std::stol(tok, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != tok.size() || v < lo || v > hi) {
    throw DataError(Location{path.string()}, std::string("bad PGM ") + what + " '" + tok +
                                                 "' (expected " + std::to_string(lo) + ".." +
                                                 std::to_string(hi) + ")");
  }
  return v;
}

std::uint8_t scale_to_8bit(long v, long maxval) {
  if (maxval == 255) return static_cast<std::uint8_t>(v);
  return static_cast<std::uint8_t>(
      std::lround(static_cast<double>(v) * 255.0 / static_cast<double>(maxval)));
}

void require_writable(const std::ostream& out, const fs::path& path) {
  if (!out) throw DataError(Location{path.string()}, "cannot write file");
}

std::string format_double(double v) {
  // Shortest round-trip form, so written maps read back to the same numbers.
  char buf[64];
  for (int prec = 6; prec <= 17; ++prec) {
    std::snprintf(buf, sizeof buf, "%.*g", prec, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

void write_yaml(const fs::path& yaml_path, const fs::path& image_name, const GridGeometry& g,
                const char* mode) {
  std::ofstream y(yaml_path, std::ios::binary);
  if (!y) throw DataError(Location{yaml_path.string()}, "cannot create file");
  y << "image: " << image_name.string() << "\n"
    << "mode: " << mode << "\n"
    << "resolution: " << format_double(g.resolution()) << "\n"
    << "origin: [" << format_double(g.origin().x) << ", " << format_double(g.origin().y)
    << ", 0.0]\n"
    << "negate: 0\n"
    << "occupied_thresh: 0.65\n"
    << "free_thresh: 0.196\n";
  y.flush();
  require_writable(y, yaml_path);
}

}  // namespace

std::uintmax_t regular_file_size(const fs::path& path, const char* what) {
  const Location where{path.string()};
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st))
    throw DataError(where, std::string("cannot open ") + what + ": no such file");
  if (fs::is_directory(st)) throw DataError(where, std::string("is a folder, expected a ") + what);
  if (!fs::is_regular_file(st)) {
    throw DataError(
        where, std::string("is not a regular file (device, FIFO or socket); expected a ") + what);
  }
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) throw DataError(where, std::string("cannot open ") + what + ": " + ec.message());
  return size;
}

void check_map_pixels(const fs::path& path, std::uint64_t width, std::uint64_t height) {
  if (width * height > kMaxMapPixels) {
    throw DataError(Location{path.string()},
                    "image declares " + std::to_string(width) + " x " + std::to_string(height) +
                        " pixels, more than the limit of " + std::to_string(kMaxMapPixels) +
                        " (docs/data.md, Limits)");
  }
}

GrayImage read_pgm(const fs::path& path) {
  const std::uintmax_t file_size = regular_file_size(path, "PGM file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw DataError(Location{path.string()}, "cannot open PGM file");
  std::string magic;
  if (!pgm_token(in, magic) || (magic != "P5" && magic != "P2")) {
    throw DataError(Location{path.string()}, "not a PGM file (expected P5 or P2 magic)");
  }
  GrayImage img;
  img.width = static_cast<int>(pgm_int(in, path, "width", 1, 1L << 20));
  img.height = static_cast<int>(pgm_int(in, path, "height", 1, 1L << 20));
  const long maxval = pgm_int(in, path, "maxval", 1, 65535);
  const std::size_t n = static_cast<std::size_t>(img.width) * static_cast<std::size_t>(img.height);
  // The declared size is checked before anything is allocated: against the
  // limit, and against the bytes the file has (P5: n or 2n raster bytes;
  // P2: at least two characters per value).
  check_map_pixels(path, static_cast<std::uint64_t>(img.width),
                   static_cast<std::uint64_t>(img.height));
  {
    const auto pos = static_cast<std::uintmax_t>(std::max<std::streamoff>(in.tellg(), 0));
    const std::uintmax_t left = file_size > pos ? file_size - pos : 0;
    const std::uintmax_t need = magic == "P5" ? n * (maxval > 255 ? 2U : 1U) : 2 * n - 1;
    if (need > left) {
      throw DataError(Location{path.string()},
                      "truncated PGM: the header declares " + std::to_string(img.width) + " x " +
                          std::to_string(img.height) + " pixels (at least " + std::to_string(need) +
                          " bytes) but only " + std::to_string(left) + " bytes follow it");
    }
  }
  img.pixels.resize(n);
  if (magic == "P5") {
    // Exactly one whitespace byte separates maxval from the raster; pgm_token
    // consumed it already.
    const std::size_t bpp = maxval > 255 ? 2 : 1;
    std::vector<unsigned char> raw(n * bpp);
    in.read(reinterpret_cast<char*>(raw.data()), static_cast<std::streamsize>(raw.size()));
    if (static_cast<std::size_t>(in.gcount()) != raw.size()) {
      throw DataError(Location{path.string()}, "truncated PGM raster: expected " +
                                                   std::to_string(raw.size()) + " bytes, got " +
                                                   std::to_string(in.gcount()));
    }
    for (std::size_t i = 0; i < n; ++i) {
      long v = bpp == 1 ? raw[i] : (static_cast<long>(raw[2 * i]) << 8) | raw[2 * i + 1];
      if (v > maxval) {
        throw DataError(Location{path.string()}, "PGM pixel value above maxval");
      }
      img.pixels[i] = scale_to_8bit(v, maxval);
    }
  } else {
    for (std::size_t i = 0; i < n; ++i) {
      img.pixels[i] = scale_to_8bit(pgm_int(in, path, "pixel value", 0, maxval), maxval);
    }
  }
  return img;
}

void write_pgm(const fs::path& path, const GrayImage& image) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw DataError(Location{path.string()}, "cannot create PGM file");
  out << "P5\n# written by dsconflict\n" << image.width << ' ' << image.height << "\n255\n";
  out.write(reinterpret_cast<const char*>(image.pixels.data()),
            static_cast<std::streamsize>(image.pixels.size()));
  out.flush();
  require_writable(out, path);
}

namespace {

// The map_server YAML of `yaml_path`: every key known, the required ones
// present and in range. Sets out.params and returns the image path as written
// (relative to the YAML's folder unless absolute) and the geometry's
// resolution (m) and origin (m).
struct MapServerHeader {
  fs::path image;
  double resolution = 0.0;
  Point2 origin;
};
MapServerHeader read_map_server_yaml(const fs::path& yaml_path, MapServerParams& p) {
  if (regular_file_size(yaml_path, "map YAML file") > yaml::kMaxYamlFileBytes) {
    throw DataError(Location{yaml_path.string()}, "map YAML file larger than " +
                                                      std::to_string(yaml::kMaxYamlFileBytes) +
                                                      " bytes (docs/data.md, Limits)");
  }
  // Regular file, UTF-8, no duplicate keys (yaml::load_string's checks).
  const YAML::Node root = yaml::load_file(yaml_path);
  if (!root.IsMap()) throw DataError(at(yaml_path, root), "map YAML must be a mapping");
  static const std::set<std::string> known = {"image",           "resolution",  "origin", "negate",
                                              "occupied_thresh", "free_thresh", "mode"};
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    if (known.count(key) == 0) {
      throw DataError(at(yaml_path, kv.first),
                      "unknown map_server key '" + key +
                          "' (known: image, resolution, origin, negate, occupied_thresh, "
                          "free_thresh, mode)");
    }
  }
  auto need = [&](const char* key) {
    YAML::Node n = root[key];
    if (!n)
      throw DataError(at(yaml_path, root), std::string("missing map_server key '") + key + "'");
    return n;
  };
  MapServerHeader h;
  const YAML::Node image = need("image");
  if (!image.IsScalar() || image.Scalar().empty()) {
    throw DataError(at(yaml_path, image), "image must be a file name");
  }
  h.resolution = as_number(yaml_path, need("resolution"), "resolution");
  if (!(h.resolution > 0.0))
    throw DataError(at(yaml_path, root["resolution"]), "resolution must be > 0");
  const YAML::Node origin = need("origin");
  if (!origin.IsSequence() || origin.size() != 3) {
    throw DataError(at(yaml_path, origin), "origin must be a list [x, y, yaw]");
  }
  h.origin = Point2{as_number(yaml_path, origin[0], "origin x"),
                    as_number(yaml_path, origin[1], "origin y")};
  const double yaw = as_number(yaml_path, origin[2], "origin yaw");
  if (yaw != 0.0) {
    throw DataError(at(yaml_path, origin[2]),
                    "origin yaw must be 0 (rotated maps are not supported)");
  }
  p.occupied_thresh = as_number(yaml_path, need("occupied_thresh"), "occupied_thresh");
  p.free_thresh = as_number(yaml_path, need("free_thresh"), "free_thresh");
  if (p.occupied_thresh < 0.0 || p.occupied_thresh > 1.0 || p.free_thresh < 0.0 ||
      p.free_thresh > p.occupied_thresh) {
    throw DataError(at(yaml_path, root["free_thresh"]),
                    "thresholds must satisfy 0 <= free_thresh <= occupied_thresh <= 1");
  }
  const YAML::Node negate = need("negate");
  const double neg = as_number(yaml_path, negate, "negate");
  if (neg != 0.0 && neg != 1.0) throw DataError(at(yaml_path, negate), "negate must be 0 or 1");
  p.negate = neg == 1.0;
  if (const YAML::Node mode = root["mode"]) {
    p.mode = mode.IsScalar() ? mode.Scalar() : std::string();
    if (p.mode != "trinary" && p.mode != "scale" && p.mode != "raw") {
      throw DataError(at(yaml_path, mode), "mode must be trinary, scale or raw");
    }
  }
  h.image = image.Scalar();
  if (h.image.is_relative()) h.image = yaml_path.parent_path() / h.image;
  return h;
}

// The map image as map_server reads it: a PGM as it is, a PNG as the
// integer mean of its colour channels, with its alpha channel in `alpha`
// (empty when it has none).
GrayImage read_map_image(const fs::path& img_path, std::vector<std::uint8_t>& alpha) {
  GrayImage gray;
  const std::string ext = img_path.extension().string();
  if (ext == ".png" || ext == ".PNG") {
    (void)regular_file_size(img_path, "PNG file");
    const RgbImage rgb = read_png(img_path, &alpha);
    gray.width = rgb.width;
    gray.height = rgb.height;
    gray.pixels.resize(static_cast<std::size_t>(rgb.width) * static_cast<std::size_t>(rgb.height));
    for (std::size_t i = 0; i < gray.pixels.size(); ++i) {
      // map_server averages the colour channels (integer division).
      const int sum = rgb.rgb[3 * i] + rgb.rgb[3 * i + 1] + rgb.rgb[3 * i + 2];
      gray.pixels[i] = static_cast<std::uint8_t>(sum / 3);
    }
  } else {
    gray = read_pgm(img_path);
  }
  return gray;
}

// map_server's label of a pixel of value v (0–255) under params p:
// raw: v ≤ 100 is an occupancy in percent; otherwise occupancy = (255 − v)/255
// (v/255 when negated); occupied above occupied_thresh, free below free_thresh.
CellLabel map_server_label(std::uint8_t v, bool transparent, const MapServerParams& p) {
  if (transparent && p.mode != "raw") return CellLabel::unknown;
  double occ = 0.0;
  if (p.mode == "raw") {
    if (v > 100) return CellLabel::unknown;
    occ = v / 100.0;
  } else {
    occ = p.negate ? v / 255.0 : (255.0 - v) / 255.0;
  }
  return occ > p.occupied_thresh ? CellLabel::occupied
         : occ < p.free_thresh   ? CellLabel::free
                                 : CellLabel::unknown;
}

// The image row of grid row y: image row 0 is the top, grid row 0 the bottom.
std::size_t image_offset(const GridGeometry& g, int x, int y) {
  return static_cast<std::size_t>(g.height() - 1 - y) * static_cast<std::size_t>(g.width()) +
         static_cast<std::size_t>(x);
}

// A width × height image of g whose pixel of cell (x, y) is value(index).
template <class F>
GrayImage grid_image(const GridGeometry& g, F&& value) {
  GrayImage img;
  img.width = g.width();
  img.height = g.height();
  img.pixels.resize(g.cell_count());
  for (int y = 0; y < g.height(); ++y) {
    for (int x = 0; x < g.width(); ++x) {
      img.pixels[image_offset(g, x, y)] = value(g.index(CellCoord{x, y}));
    }
  }
  return img;
}

}  // namespace

MapServerMap read_map_server(const fs::path& yaml_path) {
  MapServerMap out;
  const MapServerHeader h = read_map_server_yaml(yaml_path, out.params);
  out.image_path = h.image;
  std::vector<std::uint8_t> alpha;
  const GrayImage gray = read_map_image(h.image, alpha);
  const GridGeometry g(gray.width, gray.height, h.resolution, h.origin);
  out.map = LabelMap(g);
  out.pixels.resize(g.cell_count());
  for (int y = 0; y < g.height(); ++y) {
    for (int x = 0; x < g.width(); ++x) {
      const std::size_t src = image_offset(g, x, y);
      const std::uint32_t dst = g.index(CellCoord{x, y});
      out.pixels[dst] = gray.pixels[src];
      out.map.labels[dst] =
          map_server_label(gray.pixels[src], !alpha.empty() && alpha[src] == 0, out.params);
    }
  }
  return out;
}

void write_map_server(const LabelMap& map, const fs::path& yaml_path) {
  const GridGeometry& g = map.geometry;
  if (map.labels.size() != g.cell_count()) {
    throw Error("write_map_server: label count does not match the geometry");
  }
  fs::path pgm = yaml_path;
  pgm.replace_extension(".pgm");
  write_pgm(pgm, grid_image(g, [&](std::uint32_t i) -> std::uint8_t {
              const CellLabel l = map.labels[i];
              return l == CellLabel::occupied ? 0 : l == CellLabel::free ? 254 : 205;
            }));
  write_yaml(yaml_path, pgm.filename(), g, "trinary");
}

void write_map_server_probability(const GridGeometry& g, std::span<const float> p_occupied,
                                  const fs::path& yaml_path) {
  if (p_occupied.size() != g.cell_count()) {
    throw Error("write_map_server_probability: value count does not match the geometry");
  }
  fs::path pgm = yaml_path;
  pgm.replace_extension(".pgm");
  write_pgm(pgm, grid_image(g, [&](std::uint32_t i) -> std::uint8_t {
              const float p = p_occupied[i];
              if (std::isnan(p)) return 205;
              const double c = std::clamp(static_cast<double>(p), 0.0, 1.0);
              return static_cast<std::uint8_t>(std::lround((1.0 - c) * 255.0));
            }));
  write_yaml(yaml_path, pgm.filename(), g, "scale");
}

LabelMap resample(const LabelMap& source, const GridGeometry& target) {
  LabelMap out(target);
  const GridGeometry& s = source.geometry;
  for (int y = 0; y < target.height(); ++y) {
    for (int x = 0; x < target.width(); ++x) {
      const CellCoord sc = s.cell_of(target.center(CellCoord{x, y}));
      if (s.contains(sc)) out.labels[target.index(CellCoord{x, y})] = source.labels[s.index(sc)];
    }
  }
  return out;
}

}  // namespace dsc
