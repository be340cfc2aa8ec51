// Image's sparse storage (the writers' partial conversion rests on it):
// outside the drawn chunks every pixel is exactly the background, a reused
// image gives the same floats as a fresh one, its memory follows what was
// drawn rather than the frame's size, and frames written from a reused image
// are the same bytes as from a fresh one and as converting every pixel.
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
#include "test_util.h"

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

std::vector<float> DenseDepth(const Image& image) {
  std::vector<float> depth;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) depth.push_back(image.Depth(x, y));
  return depth;
}

bool SameFloats(const Image& a, const Image& b) {
  return SameBits(a.DenseRgba(), b.DenseRgba()) && SameBits(DenseDepth(a), DenseDepth(b));
}

// Which pixels of row y are inside a drawn chunk, checking the chunks are
// sorted, disjoint, non-empty, inside the row, and hold the pixels' values.
std::vector<bool> DrawnPixels(const Image& image, int y) {
  std::vector<bool> drawn(image.width(), false);
  int last_end = -1;
  image.ForEachDrawnChunk(y, [&](const DrawnChunk& c) {
    EXPECT_GE(c.span.begin_px, last_end);
    EXPECT_LT(c.span.begin_px, c.span.end_px);
    EXPECT_LE(c.span.end_px, image.width());
    EXPECT_LE(c.span.end_px - c.span.begin_px, image.chunk_width_px());
    EXPECT_EQ(c.depth != nullptr, image.has_depth());
    for (int x = c.span.begin_px; x < c.span.end_px; ++x) {
      drawn[x] = true;
      const float* p = c.rgba + (x - c.span.begin_px) * 4;
      EXPECT_EQ((Rgba{p[0], p[1], p[2], p[3]}), image.Pixel(x, y)) << x << "," << y;
      if (c.depth) {
        EXPECT_EQ(c.depth[x - c.span.begin_px], image.Depth(x, y)) << x << "," << y;
      }
    }
    last_end = c.span.end_px;
  });
  return drawn;
}

TEST(ImageSpanTest, OutsideTheDrawnChunksEveryPixelIsTheBackground) {
  for (int width : {200, 2048, 2049, 3000}) {  // 64 chunks of 32, and wider chunks
    Image image(width, 120);
    image.Clear(kBackground);
    DrawScene(image, 1);
    size_t drawn_pixels = 0;
    for (int y = 0; y < image.height(); ++y) {
      const std::vector<bool> drawn = DrawnPixels(image, y);
      EXPECT_EQ(image.RowHasDrawing(y), std::count(drawn.begin(), drawn.end(), true) > 0) << y;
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

TEST(ImageSpanTest, AReusedImageGivesTheSameFloatsAsAFreshImage) {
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

TEST(ImageSpanTest, MemoryFollowsTheDrawingNotTheFrameSize) {
  Image image(1920, 1080);
  image.Clear(kBackground);
  EXPECT_EQ(image.drawn_chunk_count(), 0u);
  DrawDot(image, {100.5, 100.5}, 3, {0, 0, 0, 1}, 1);  // 7 rows, one 32-px chunk each
  EXPECT_EQ(image.drawn_chunk_count(), 7u);
  DrawLine(image, {0, 500.5}, {1919, 500.5}, 1, {0, 0, 0, 1}, 1, 1);  // rows 500, 501 at most
  EXPECT_LE(image.drawn_chunk_count(), 7u + 2 * 60);
  EXPECT_EQ(image.Pixel(1500, 500), image.Pixel(20, 500));
  // A dense 1080p frame with depth is 41 MB; this holds a sixteenth of it
  // (the pool's first size) and its tables.
  EXPECT_LT(image.memory_bytes(), image.pixel_count() * 20 / 12) << image.memory_bytes();
  image.Clear(kBackground);
  EXPECT_EQ(image.drawn_chunk_count(), 0u);
  EXPECT_EQ(image.Pixel(100, 100), kBackground);
  EXPECT_EQ(image.Depth(100, 100), kNoDepth);
}

TEST(ImageSpanTest, StoreSetsOnePixelExactly) {
  Image image(40, 20);
  image.Clear(kBackground);
  EXPECT_EQ(DrawnPixels(image, 7), std::vector<bool>(40, false));  // nothing drawn yet
  image.Store(30, 7, {0.5f, 0.25f, 0.125f, 1});  // as the HUD text does
  EXPECT_EQ(image.Pixel(30, 7), (Rgba{0.5f, 0.25f, 0.125f, 1}));
  EXPECT_EQ(image.Depth(30, 7), kNoDepth);
  EXPECT_EQ(image.Pixel(31, 7), kBackground);
  std::vector<bool> chunk(40, false);
  for (int x = 0; x < 40; ++x) chunk[x] = x >= 0 && x < 32;  // the chunk around it, no more
  EXPECT_EQ(DrawnPixels(image, 7), chunk);
  EXPECT_EQ(DrawnPixels(image, 8), std::vector<bool>(40, false));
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
  DrawScene(image, 4);
  image.Resize(50, 30);  // the same size: the drawing is forgotten too
  EXPECT_EQ(image.drawn_chunk_count(), 0u);
  for (int y = 0; y < 30; ++y) EXPECT_EQ(DrawnPixels(image, y), std::vector<bool>(50, false));
  EXPECT_TRUE(std::signbit(image.Pixel(10, 10).r));  // still the last background
  DrawScene(image, 4);
  image.Resize(3000, 30);  // wider chunks: the pool is reused, nothing is drawn
  EXPECT_EQ(image.drawn_chunk_count(), 0u);
  for (int y = 0; y < 30; ++y) EXPECT_EQ(DrawnPixels(image, y), std::vector<bool>(3000, false));
  image.Clear(kBackground);
  DrawScene(image, 5);
  Image fresh(3000, 30);
  fresh.Clear(kBackground);
  DrawScene(fresh, 5);
  EXPECT_TRUE(SameFloats(image, fresh));
}

// The writers convert only the drawn chunks; the files must be what converting
// every pixel gives, and the same from a reused image as from a fresh one.
TEST(ImageSpanTest, WrittenFramesMatchAFullConversion) {
  const testing::TempDir tmp;
  const fs::path& dir = tmp.path();
  // 2049 x 300: 64-px chunks with a partial last one, and two 256-row EXR blocks.
  for (const auto& [w, h] : {std::pair{96, 54}, std::pair{2049, 300}}) {
    const std::string size = std::to_string(w) + "x" + std::to_string(h);
    SCOPED_TRACE(size);  // and in the file names: OIIO caches what it read by name
    Image reused(w, h);
    for (unsigned frame = 0; frame < 3; ++frame) {
      reused.Clear(kBackground);
      DrawScene(reused, 10 + frame);
    }
    Image fresh(w, h);
    fresh.Clear(kBackground);
    DrawScene(fresh, 12);
    for (ImageFormat format : {ImageFormat::kPng, ImageFormat::kExr}) {
      const char* ext = format == ImageFormat::kPng ? ".png" : ".exr";
      FrameWriter writer({format, 1});
      writer.Write(reused, {}, (dir / ("reused-" + size + ext)).string());
      FrameWriter other({format, 1});
      other.Write(fresh, {}, (dir / ("fresh-" + size + ext)).string());
      EXPECT_EQ(testing::ReadAll(dir / ("reused-" + size + ext)), testing::ReadAll(dir / ("fresh-" + size + ext)))
          << ext;
    }
    OIIO::ImageBuf png((dir / ("reused-" + size + ".png")).string());
    ASSERT_TRUE(png.read(0, 0, true, OIIO::TypeDesc::UINT8)) << png.geterror();
    std::vector<uint8_t> expected(fresh.pixel_count() * 3), got(fresh.pixel_count() * 3);
    const std::vector<float> rgba = fresh.DenseRgba();
    const std::vector<float> depth = DenseDepth(fresh);
    LinearToSrgb8(rgba, expected, 3);
    png.get_pixels(png.roi(), OIIO::TypeDesc::UINT8, got.data());
    EXPECT_EQ(got, expected);
    OIIO::ImageBuf exr((dir / ("reused-" + size + ".exr")).string());
    ASSERT_TRUE(exr.read(0, 0, true, OIIO::TypeDesc::HALF)) << exr.geterror();
    std::vector<uint16_t> halves(fresh.pixel_count() * 5);
    exr.get_pixels(exr.roi(), OIIO::TypeDesc::HALF, halves.data());
    size_t mismatches = 0, drawn = 0;
    for (size_t i = 0; i < fresh.pixel_count(); ++i) {
      for (int c = 0; c < 4; ++c) mismatches += halves[i * 5 + c] != imath_float_to_half(rgba[i * 4 + c]);
      mismatches += halves[i * 5 + 4] != imath_float_to_half(depth[i]);
      drawn += depth[i] != kNoDepth;
    }
    EXPECT_EQ(mismatches, 0u);
    EXPECT_GT(drawn, 100u);  // the comparison saw drawing, not only background
  }
}

}  // namespace
}  // namespace dogwalk
