// PNG writing/reading with libpng and the grid/truth/mask renderings (see dsc/image.hpp).
#include <png.h>

#include <algorithm>
#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <memory>
#include <string>

#include "dsc/error.hpp"
#include "dsc/image.hpp"

namespace dsc {

RgbImage::RgbImage(int w, int h, Rgb fill) : width(w), height(h) {
  rgb.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 3U);
  for (std::size_t i = 0; i < rgb.size(); i += 3) {
    rgb[i] = fill[0];
    rgb[i + 1] = fill[1];
    rgb[i + 2] = fill[2];
  }
}

Rgb RgbImage::pixel(int x, int y_from_top) const noexcept {
  const std::size_t i = (static_cast<std::size_t>(y_from_top) * static_cast<std::size_t>(width) +
                         static_cast<std::size_t>(x)) *
                        3U;
  return Rgb{rgb[i], rgb[i + 1], rgb[i + 2]};
}

void RgbImage::set(int x, int y_from_top, Rgb c) noexcept {
  const std::size_t i = (static_cast<std::size_t>(y_from_top) * static_cast<std::size_t>(width) +
                         static_cast<std::size_t>(x)) *
                        3U;
  rgb[i] = c[0];
  rgb[i + 1] = c[1];
  rgb[i + 2] = c[2];
}

namespace {

struct FileCloser {
  void operator()(std::FILE* f) const noexcept { std::fclose(f); }
};
using FilePtr = std::unique_ptr<std::FILE, FileCloser>;

// libpng reports errors through longjmp; the message is kept here so that a
// C++ exception can be thrown after the jump, outside libpng's frames.
struct PngErrorState {
  std::jmp_buf jump;
  char message[256] = {0};
};

void on_png_error(png_structp png, png_const_charp msg) {
  auto* st = static_cast<PngErrorState*>(png_get_error_ptr(png));
  std::snprintf(st->message, sizeof st->message, "%s", msg);
  std::longjmp(st->jump, 1);
}
void on_png_warning(png_structp /*png*/, png_const_charp /*msg*/) {}

std::uint8_t unit_to_byte(double v) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0));
}

}  // namespace

void write_png(const std::filesystem::path& path, const RgbImage& image) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() !=
          static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 3U) {
    throw Error("write_png: image size does not match its pixel buffer");
  }
  FilePtr f(std::fopen(path.c_str(), "wb"));
  if (!f) throw DataError(Location{path.string()}, "cannot create PNG file");
  PngErrorState st;
  png_structp png =
      png_create_write_struct(PNG_LIBPNG_VER_STRING, &st, on_png_error, on_png_warning);
  if (png == nullptr) throw DataError(Location{path.string()}, "libpng: out of memory");
  png_infop info = png_create_info_struct(png);
  std::vector<png_bytep> rows(static_cast<std::size_t>(image.height));
  // NOLINTNEXTLINE(cert-err52-cpp): libpng's documented error mechanism.
  if (setjmp(st.jump) != 0) {
    png_destroy_write_struct(&png, &info);
    throw DataError(Location{path.string()}, std::string("libpng: ") + st.message);
  }
  png_init_io(png, f.get());
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width),
               static_cast<png_uint_32>(image.height), 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < image.height; ++y) {
    // libpng takes non-const row pointers but does not write through them.
    rows[static_cast<std::size_t>(y)] =
        const_cast<png_bytep>(image.rgb.data() + static_cast<std::size_t>(y) *
                                                     static_cast<std::size_t>(image.width) * 3U);
  }
  png_write_image(png, rows.data());
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  if (std::fflush(f.get()) != 0) throw DataError(Location{path.string()}, "cannot write PNG file");
}

RgbImage read_png(const std::filesystem::path& path, std::vector<std::uint8_t>* alpha) {
  FilePtr f(std::fopen(path.c_str(), "rb"));
  if (!f) throw DataError(Location{path.string()}, "cannot open PNG file");
  unsigned char sig[8];
  if (std::fread(sig, 1, 8, f.get()) != 8 || png_sig_cmp(sig, 0, 8) != 0) {
    throw DataError(Location{path.string()}, "not a PNG file");
  }
  PngErrorState st;
  png_structp png =
      png_create_read_struct(PNG_LIBPNG_VER_STRING, &st, on_png_error, on_png_warning);
  if (png == nullptr) throw DataError(Location{path.string()}, "libpng: out of memory");
  png_infop info = png_create_info_struct(png);
  // Everything changed after setjmp lives behind this pointer (memory, not
  // locals), so nothing is indeterminate after a longjmp.
  struct Buffers {
    std::vector<std::uint8_t> rgba;
    std::vector<png_bytep> rows;
    png_uint_32 w = 0;
    png_uint_32 h = 0;
    bool bad_layout = false;
  };
  const auto buf = std::make_unique<Buffers>();
  if (setjmp(st.jump) != 0) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw DataError(Location{path.string()}, std::string("libpng: ") + st.message);
  }
  png_init_io(png, f.get());
  png_set_sig_bytes(png, 8);
  png_read_info(png, info);
  if (const std::uint64_t w = png_get_image_width(png, info), h = png_get_image_height(png, info);
      w * h > kMaxMapPixels) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw DataError(Location{path.string()},
                    "PNG declares " + std::to_string(w) + " x " + std::to_string(h) +
                        " pixels, more than the limit of " + std::to_string(kMaxMapPixels) +
                        " (docs/data.md, Limits)");
  }
  // Normalize every colour type to 8-bit RGBA.
  png_set_expand(png);
  png_set_strip_16(png);
  png_set_gray_to_rgb(png);
  png_set_add_alpha(png, 0xFF, PNG_FILLER_AFTER);
  png_read_update_info(png, info);
  buf->w = png_get_image_width(png, info);
  buf->h = png_get_image_height(png, info);
  if (png_get_rowbytes(png, info) != static_cast<std::size_t>(buf->w) * 4U) {
    buf->bad_layout = true;
  } else {
    buf->rgba.resize(static_cast<std::size_t>(buf->w) * buf->h * 4U);
    buf->rows.resize(buf->h);
    for (png_uint_32 y = 0; y < buf->h; ++y) {
      buf->rows[y] = buf->rgba.data() + static_cast<std::size_t>(y) * buf->w * 4U;
    }
    png_read_image(png, buf->rows.data());
    png_read_end(png, nullptr);
  }
  png_destroy_read_struct(&png, &info, nullptr);
  if (buf->bad_layout) throw DataError(Location{path.string()}, "unsupported PNG pixel layout");
  const png_uint_32 w = buf->w;
  const png_uint_32 h = buf->h;
  const std::vector<std::uint8_t>& rgba = buf->rgba;

  RgbImage img(static_cast<int>(w), static_cast<int>(h));
  if (alpha != nullptr) alpha->resize(static_cast<std::size_t>(w) * h);
  for (std::size_t i = 0; i < static_cast<std::size_t>(w) * h; ++i) {
    img.rgb[3 * i] = rgba[4 * i];
    img.rgb[3 * i + 1] = rgba[4 * i + 1];
    img.rgb[3 * i + 2] = rgba[4 * i + 2];
    if (alpha != nullptr) (*alpha)[i] = rgba[4 * i + 3];
  }
  return img;
}

RgbImage render_grid(const FusionGrid& grid, MassColour scheme) {
  const GridGeometry& g = grid.geometry();
  RgbImage img(g.width(), g.height());
  for (int y = 0; y < g.height(); ++y) {
    for (int x = 0; x < g.width(); ++x) {
      const Mass m = grid.cell(g.index(CellCoord{x, y})).shafer();
      Rgb c;
      if (scheme == MassColour::rgb) {
        c = Rgb{unit_to_byte(m.o), unit_to_byte(m.e), unit_to_byte(m.theta)};
      } else {
        const std::uint8_t v = unit_to_byte(1.0 - (m.o + 0.5 * m.theta));
        c = Rgb{v, v, v};
      }
      img.set(x, g.height() - 1 - y, c);
    }
  }
  return img;
}

RgbImage render_truth(const LabelMap& truth) {
  const GridGeometry& g = truth.geometry;
  RgbImage img(g.width(), g.height());
  for (int y = 0; y < g.height(); ++y) {
    for (int x = 0; x < g.width(); ++x) {
      const CellLabel l = truth.at(CellCoord{x, y});
      const Rgb c = l == CellLabel::occupied ? Rgb{0, 0, 0}
                    : l == CellLabel::free   ? Rgb{255, 255, 255}
                                             : Rgb{160, 160, 160};
      img.set(x, g.height() - 1 - y, c);
    }
  }
  return img;
}

RgbImage render_mask(const GridGeometry& g, std::span<const std::uint8_t> mask, Rgb on, Rgb off,
                     const LabelMap* background) {
  if (mask.size() != g.cell_count()) throw Error("render_mask: mask size does not match the grid");
  if (background != nullptr && !(background->geometry == g)) {
    throw Error("render_mask: background geometry does not match the grid");
  }
  RgbImage img(g.width(), g.height());
  // Row y of the grid (row 0 at the bottom) is image row height − 1 − y.
  const auto w = static_cast<std::size_t>(g.width());
  for (int y = 0; y < g.height(); ++y) {
    const std::size_t cell0 = static_cast<std::size_t>(y) * w;
    std::uint8_t* px = img.rgb.data() + static_cast<std::size_t>(g.height() - 1 - y) * w * 3U;
    for (std::size_t x = 0; x < w; ++x, px += 3) {
      const std::size_t i = cell0 + x;
      Rgb c = off;
      if (mask[i] != 0) {
        c = on;
      } else if (background != nullptr && background->labels[i] == CellLabel::occupied) {
        c = Rgb{200, 200, 200};
      }
      px[0] = c[0];
      px[1] = c[1];
      px[2] = c[2];
    }
  }
  return img;
}

}  // namespace dsc
