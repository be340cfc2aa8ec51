// Image's drawn-run bookkeeping (the partial Clear and the writers' partial
// conversion rest on it): outside the drawn runs every pixel is exactly the
// background, a partial Clear gives the same floats as a full one, and frames
// written from a reused image are the same bytes as from a fresh one.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <vector>

#include <Imath/half.h>
#include <OpenImageIO/imagebuf.h>
#include <gtest/gtest.h>

#include "dogwalk/output/frame_writer.h"
#include "dogwalk/output/srgb.h"
#include "dogwalk/render/image.h"
#include "dogwalk/render/raster.h"

namespace dogwalk {
namespace {
namespace fs = std::filesystem;

constexpr Rgba kBackground{0.83f, 0.81f, 0.76f, 1};

// Random lines, dots and a shadow, some partly outside the image.
void DrawScene(Image& image, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> x(-20, image.width() + 20), y(-20, image.height() + 20);
  for (int i = 0; i < 12; ++i) {
    DrawLine(image, {x(rng), y(rng)}, {x(rng), y(rng)}, 1 + i % 4, {0.2f, 0.06f, 0.015f, 1},
             2.0f + i, 3.0f);
  }
  for (int i = 0; i < 6; ++i) DrawDot(image, {x(rng), y(rng)}, 2.7, {0.03f, 0.02f, 0.02f, 1}, 1.5f);
  DrawSoftEllipse(image, {x(rng), y(rng)}, 30, 6, {0, 0, 0, 1}, 0.35f);
}

// Bitwise equality of two float spans; memcmp on an empty span's null data
// pointer is undefined (UBSan reports it), so sizes are compared first.
bool SameBits(std::span<const float> a, std::span<const float> b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size_bytes()) == 0);
}

bool SameFloats(const Image& a, const Image& b) {
  return SameBits(a.rgba(), b.rgba()) && SameBits(a.depth(), b.depth());
}

std::string Bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

// Which pixels of row y are inside a drawn run, checking the runs are sorted,
// disjoint, non-empty and inside the row.
std::vector<bool> DrawnPixels(const Image& image, int y) {
  std::vector<bool> drawn(image.width(), false);
  int last_end = -1;
  image.ForEachDrawnRun(y, [&](RowSpan s) {
    EXPECT_GT(s.begin_px, last_end);
    EXPECT_LT(s.begin_px, s.end_px);
    EXPECT_LE(s.end_px, image.width());
    for (int x = std::max(0, s.begin_px); x < std::min(s.end_px, image.width()); ++x) drawn[x] = true;
    last_end = s.end_px;
  });
  return drawn;
}

TEST(ImageSpanTest, OutsideTheDrawnRunsEveryPixelIsTheBackground) {
  for (int width : {200, 2048, 2049, 3000}) {  // 64 chunks of 32, and wider chunks
    Image image(width, 120);
    image.Clear(kBackground);
    DrawScene(image, 1);
    size_t drawn_pixels = 0;
    for (int y = 0; y < image.height(); ++y) {
      const std::vector<bool> drawn = DrawnPixels(image, y);
      for (int x = 0; x < image.width(); ++x) {
        drawn_pixels += drawn[x];
        if (drawn[x]) continue;
        ASSERT_EQ(image.Pixel(x, y), kBackground) << x << "," << y << " width " << width;
        ASSERT_EQ(image.Depth(x, y), kNoDepth) << x << "," << y;
      }
    }
    EXPECT_GT(drawn_pixels, 0u);
    EXPECT_GT(image.pixel_count() - drawn_pixels, image.pixel_count() / 4);  // much was checked
  }
}

TEST(ImageSpanTest, PartialClearGivesTheSameFloatsAsAFreshImage) {
  for (bool with_depth : {true, false}) {
    Image reused(160, 90, with_depth);
    for (unsigned frame = 0; frame < 5; ++frame) {
      reused.Clear(kBackground);
      DrawScene(reused, frame);
      Image fresh(160, 90, with_depth);
      fresh.Clear(kBackground);
      DrawScene(fresh, frame);
      ASSERT_TRUE(SameFloats(reused, fresh)) << "frame " << frame << " depth " << with_depth;
    }
  }
}

TEST(ImageSpanTest, WritableViewMarksEveryPixelAndClearRestoresIt) {
  Image image(40, 20);
  image.Clear(kBackground);
  EXPECT_EQ(DrawnPixels(image, 7), std::vector<bool>(40, false));  // nothing drawn yet
  image.rgba()[(7 * 40 + 30) * 4] = 0.5f;  // as the HUD text does
  for (int y = 0; y < 20; ++y) EXPECT_EQ(DrawnPixels(image, y), std::vector<bool>(40, true));
  image.Clear(kBackground);
  EXPECT_EQ(image.Pixel(30, 7), kBackground);
}

TEST(ImageSpanTest, NewBackgroundOrNewSizeClearsEverything) {
  Image image(50, 30);
  image.Clear(kBackground);
  DrawScene(image, 3);
  const Rgba other{0.1f, 0.2f, 0.3f, 1};
  image.Clear(other);
  for (int y = 0; y < 30; ++y)
    for (int x = 0; x < 50; ++x) ASSERT_EQ(image.Pixel(x, y), other);
  // -0.0 == 0.0 but its bits differ (and so would its EXR bytes).
  const Rgba zero{0, 0, 0, 1}, negative_zero{-0.0f, 0, 0, 1};
  image.Clear(zero);
  image.Clear(negative_zero);
  EXPECT_TRUE(std::signbit(image.Pixel(10, 10).r));
  image.Resize(60, 30);
  for (int y = 0; y < 30; ++y) EXPECT_EQ(DrawnPixels(image, y), std::vector<bool>(60, true));
}

// The writers convert only the drawn spans; the files must be what converting
// every pixel gives, and the same from a reused image as from a fresh one.
TEST(ImageSpanTest, WrittenFramesMatchAFullConversion) {
  const fs::path dir = fs::temp_directory_path() / ("dogwalk_span_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  Image reused(96, 54);
  for (unsigned frame = 0; frame < 3; ++frame) {
    reused.Clear(kBackground);
    DrawScene(reused, 10 + frame);
  }
  Image fresh(96, 54);
  fresh.Clear(kBackground);
  DrawScene(fresh, 12);
  for (ImageFormat format : {ImageFormat::kPng, ImageFormat::kExr}) {
    const char* ext = format == ImageFormat::kPng ? ".png" : ".exr";
    FrameWriter writer({format, 1});
    writer.Write(reused, {}, (dir / (std::string("reused") + ext)).string());
    FrameWriter other({format, 1});
    other.Write(fresh, {}, (dir / (std::string("fresh") + ext)).string());
    EXPECT_EQ(Bytes(dir / (std::string("reused") + ext)), Bytes(dir / (std::string("fresh") + ext)))
        << ext;
  }
  OIIO::ImageBuf png((dir / "reused.png").string());
  ASSERT_TRUE(png.read(0, 0, true, OIIO::TypeDesc::UINT8)) << png.geterror();
  std::vector<uint8_t> expected(fresh.pixel_count() * 3), got(fresh.pixel_count() * 3);
  LinearToSrgb8(fresh.rgba(), expected, 3);
  png.get_pixels(png.roi(), OIIO::TypeDesc::UINT8, got.data());
  EXPECT_EQ(got, expected);
  OIIO::ImageBuf exr((dir / "reused.exr").string());
  ASSERT_TRUE(exr.read(0, 0, true, OIIO::TypeDesc::HALF)) << exr.geterror();
  std::vector<uint16_t> halves(fresh.pixel_count() * 5);
  exr.get_pixels(exr.roi(), OIIO::TypeDesc::HALF, halves.data());
  size_t mismatches = 0;
  for (size_t i = 0; i < fresh.pixel_count(); ++i) {
    for (int c = 0; c < 4; ++c) mismatches += halves[i * 5 + c] != imath_float_to_half(fresh.rgba()[i * 4 + c]);
    mismatches += halves[i * 5 + 4] != imath_float_to_half(fresh.depth()[i]);
  }
  EXPECT_EQ(mismatches, 0u);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace dogwalk
