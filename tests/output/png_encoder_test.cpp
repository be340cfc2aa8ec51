// dogwalk's own PNG framing over libdeflate: every level decodes (through
// OpenImageIO's libpng reader) to exactly the pixels given, the chunks and
// CRCs pass the frame check, and level 0 stores the rows in blocks of at most
// 65535 bytes.
#include "dogwalk/output/png_encoder.h"

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include "dogwalk/output/frame_check.h"
#include "test_util.h"

namespace dogwalk {
namespace {

// A frame-like picture: a flat background, a few lines, and a noisy block
// that does not compress.
std::vector<uint8_t> Picture(int w, int h) {
  std::vector<uint8_t> rgb(static_cast<size_t>(w) * h * 3);
  uint32_t seed = 12345;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      uint8_t* p = &rgb[(static_cast<size_t>(y) * w + x) * 3];
      p[0] = 233, p[1] = 231, p[2] = 226;
      if ((x + 2 * y) % 97 < 3) p[0] = p[1] = p[2] = 20;
      if (x < w / 4 && y < h / 4) {
        for (int c = 0; c < 3; ++c) p[c] = static_cast<uint8_t>((seed = seed * 1103515245u + 12345u) >> 24);
      }
    }
  }
  return rgb;
}

std::string WritePng(const std::filesystem::path& path, std::span<const uint8_t> bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  return path.string();
}

TEST(PngEncoder, EveryLevelDecodesToThePixelsGiven) {
  testing::TempDir dir;
  const int w = 300, h = 170;  // 153,170 bytes of rows: level 0 needs three stored blocks
  const std::vector<uint8_t> rgb = Picture(w, h);
  size_t size_1 = 0, size_9 = 0, size_0 = 0;
  for (int level = 0; level <= 9; ++level) {
    PngEncoder png(level);
    for (int pass = 0; pass < 2; ++pass) {  // the second image reuses the buffers
      png.Begin(w, h);
      for (int y = 0; y < h; ++y) std::memcpy(png.Row(y), &rgb[static_cast<size_t>(y) * w * 3], w * 3);
      const std::span<const uint8_t> file = png.Finish();
      const std::string path = WritePng(dir.path() / ("f" + std::to_string(level) + ".png"), file);
      EXPECT_EQ(FrameFileProblem(path, ImageFormat::kPng, w, h), "") << level;
      auto in = OIIO::ImageInput::open(path);
      ASSERT_TRUE(in) << OIIO::geterror();
      ASSERT_EQ(in->spec().width, w);
      ASSERT_EQ(in->spec().height, h);
      ASSERT_EQ(in->spec().nchannels, 3);
      std::vector<uint8_t> back(rgb.size());
      ASSERT_TRUE(in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, back.data())) << in->geterror();
      EXPECT_EQ(back, rgb) << "level " << level;
      if (level == 0) size_0 = file.size();
      if (level == 1) size_1 = file.size();
      if (level == 9) size_9 = file.size();
    }
  }
  // Stored: every row byte, its filter byte, 5 bytes a block, and the framing.
  EXPECT_EQ(size_0, 8u + 25 + 12 + 2 + 3 * 5 + (w * 3 + 1) * h + 4 + 12);
  EXPECT_LT(size_1, size_0 / 2);
  EXPECT_LE(size_9, size_1);
}

// MaxBytes (what FrameBufferBytes counts for a PNG thread) holds the rows
// and the largest file any level makes, noise that does not compress included.
TEST(PngEncoder, MaxBytesHoldsTheRowsAndAnyFile) {
  const int w = 200, h = 90;
  std::vector<uint8_t> noise(static_cast<size_t>(w) * h * 3);
  uint32_t state = 12345;
  for (uint8_t& v : noise) v = static_cast<uint8_t>((state = state * 1664525u + 1013904223u) >> 24);
  const uint64_t rows = static_cast<uint64_t>(h) * (1 + w * 3);
  for (int level = 0; level <= 9; ++level) {
    PngEncoder png(level);
    png.Begin(w, h);
    for (int y = 0; y < h; ++y) std::memcpy(png.Row(y), &noise[static_cast<size_t>(y) * w * 3], w * 3);
    const size_t file = png.Finish().size();
    EXPECT_GT(file, rows) << level;  // noise: every level stores or expands it
    EXPECT_LE(rows + file, PngEncoder::MaxBytes(w, h)) << level;
  }
}

TEST(PngEncoder, OnePixel) {
  testing::TempDir dir;
  for (int level : {0, 1, 6}) {
    PngEncoder png(level);
    png.Begin(1, 1);
    png.Row(0)[0] = 1, png.Row(0)[1] = 2, png.Row(0)[2] = 3;
    const std::string path = WritePng(dir.path() / "one.png", png.Finish());
    EXPECT_EQ(FrameFileProblem(path, ImageFormat::kPng, 1, 1), "");
    auto in = OIIO::ImageInput::open(path);
    ASSERT_TRUE(in) << OIIO::geterror();
    uint8_t px[3];
    ASSERT_TRUE(in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, px));
    EXPECT_EQ(px[0], 1);
    EXPECT_EQ(px[1], 2);
    EXPECT_EQ(px[2], 3);
  }
}

}  // namespace
}  // namespace dogwalk
