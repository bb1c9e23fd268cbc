// PNG writing and reading with libpng, and the grid/truth/mask renderings.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "dsc/error.hpp"
#include "dsc/fusion_grid.hpp"
#include "dsc/image.hpp"

namespace {

namespace fs = std::filesystem;

fs::path temp_dir() {
  fs::path d = fs::temp_directory_path() / ("dsc_test_png_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

TEST(Png, WrittenImageReadsBackPixelForPixel) {
  dsc::RgbImage img(5, 3);
  for (int y = 0; y < 3; ++y) {
    for (int x = 0; x < 5; ++x) {
      img.set(x, y,
              {static_cast<std::uint8_t>(50 * x), static_cast<std::uint8_t>(100 * y),
               static_cast<std::uint8_t>(7 * x + y)});
    }
  }
  const fs::path p = temp_dir() / "a.png";
  dsc::write_png(p, img);
  std::vector<std::uint8_t> alpha;
  const dsc::RgbImage back = dsc::read_png(p, &alpha);
  EXPECT_EQ(back.width, 5);
  EXPECT_EQ(back.height, 3);
  EXPECT_EQ(back.rgb, img.rgb);
  ASSERT_EQ(alpha.size(), 15U);
  EXPECT_EQ(alpha[7], 255);
}

TEST(Png, GridRenderingPutsRowZeroAtTheBottom) {
  // 2 × 2 grid; one occupied-evidence update on cell (0, 0) (bottom-left) with
  // mO = 0.6: Shafer state {O .6, Θ .4} -> rgb (153, 0, 102) (0.6·255 = 153,
  // 0.4·255 = 102). Other cells vacuous: (0, 0, 255).
  dsc::FusionGrid grid(dsc::GridGeometry(2, 2, 1.0, dsc::Point2{0, 0}));
  const dsc::CellEvidence ev[] = {{0, 0.6F, 0.0F}};
  grid.apply(ev);
  const dsc::RgbImage img = dsc::render_grid(grid);
  EXPECT_EQ(img.pixel(0, 1), (dsc::Rgb{153, 0, 102}));  // bottom-left of the picture
  EXPECT_EQ(img.pixel(0, 0), (dsc::Rgb{0, 0, 255}));
  // Gray scheme: BetP(O) = 0.6 + 0.4/2 = 0.8 -> (1 − 0.8)·255 = 51; vacuous -> 128.
  const dsc::RgbImage gray = dsc::render_grid(grid, dsc::MassColour::gray);
  EXPECT_EQ(gray.pixel(0, 1), (dsc::Rgb{51, 51, 51}));
  EXPECT_EQ(gray.pixel(1, 1), (dsc::Rgb{128, 128, 128}));
  const fs::path p = temp_dir() / "grid.png";
  dsc::write_png(p, img);
  EXPECT_EQ(dsc::read_png(p).rgb, img.rgb);
}

TEST(Png, TruthAndMaskRenderings) {
  const dsc::GridGeometry g(3, 1, 1.0, dsc::Point2{0, 0});
  dsc::LabelMap t(g);
  t.labels = {dsc::CellLabel::occupied, dsc::CellLabel::free, dsc::CellLabel::unknown};
  const dsc::RgbImage ti = dsc::render_truth(t);
  EXPECT_EQ(ti.pixel(0, 0), (dsc::Rgb{0, 0, 0}));
  EXPECT_EQ(ti.pixel(1, 0), (dsc::Rgb{255, 255, 255}));
  EXPECT_EQ(ti.pixel(2, 0), (dsc::Rgb{160, 160, 160}));
  const std::vector<std::uint8_t> mask = {0, 1, 0};
  const dsc::RgbImage mi = dsc::render_mask(g, mask, {255, 0, 0}, {255, 255, 255}, &t);
  EXPECT_EQ(mi.pixel(0, 0), (dsc::Rgb{200, 200, 200}));  // occupied truth under an unset cell
  EXPECT_EQ(mi.pixel(1, 0), (dsc::Rgb{255, 0, 0}));
  EXPECT_EQ(mi.pixel(2, 0), (dsc::Rgb{255, 255, 255}));
  EXPECT_THROW((void)dsc::render_mask(g, std::vector<std::uint8_t>(2)), dsc::Error);
}

TEST(Png, NonPngFilesAreErrors) {
  const fs::path p = temp_dir() / "x.png";
  std::ofstream(p) << "not a png at all";
  EXPECT_THROW((void)dsc::read_png(p), dsc::DataError);
  EXPECT_THROW((void)dsc::read_png(temp_dir() / "missing.png"), dsc::DataError);
  EXPECT_THROW(dsc::write_png("/nonexistent-dir/x.png", dsc::RgbImage(1, 1)), dsc::DataError);
}

}  // namespace
