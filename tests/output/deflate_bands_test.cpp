// The flat-row deflate blocks, the walk to a libdeflate stream's end, and the
// PNG encoder's banded zlib stream, each decoded by libdeflate's own
// (strict) decompressor.
#include "dogwalk/output/deflate_bands.h"

#include <libdeflate.h>

#include <cstdint>
#include <cstring>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "dogwalk/output/png_encoder.h"

namespace dogwalk {
namespace {

std::vector<uint8_t> Inflate(const uint8_t* data, size_t size, size_t out_size, bool zlib) {
  libdeflate_decompressor* d = libdeflate_alloc_decompressor();
  std::vector<uint8_t> out(out_size + 1);
  size_t got = 0;
  const libdeflate_result r =
      zlib ? libdeflate_zlib_decompress(d, data, size, out.data(), out.size(), &got)
           : libdeflate_deflate_decompress(d, data, size, out.data(), out.size(), &got);
  libdeflate_free_decompressor(d);
  EXPECT_EQ(r, LIBDEFLATE_SUCCESS);
  out.resize(r == LIBDEFLATE_SUCCESS ? got : 0);
  return out;
}

// `rows` rows of `width` pixels, each row one colour.
std::vector<uint8_t> FlatRows(int width, int channels, int rows, std::mt19937& rng) {
  const size_t row_bytes = 1 + static_cast<size_t>(width) * channels;
  std::vector<uint8_t> data(row_bytes * rows);
  for (int r = 0; r < rows; ++r) {
    uint8_t px[4];
    for (uint8_t& c : px) c = static_cast<uint8_t>(rng());
    uint8_t* row = data.data() + r * row_bytes;
    row[0] = 0;
    for (int x = 0; x < width; ++x) std::memcpy(row + 1 + x * channels, px, channels);
  }
  return data;
}

TEST(DeflateBands, FlatRowsBlockDecodesToItsRows) {
  std::mt19937 rng(5);
  // Widths around the 258-byte copy and the 3-byte shortest copy.
  for (int channels : {3, 4}) {
    for (int width : {2, 3, 4, 85, 86, 87, 88, 129, 130, 300, 1280}) {
      for (int rows : {1, 2, 9}) {
        const std::vector<uint8_t> data = FlatRows(width, channels, rows, rng);
        const size_t row_bytes = data.size() / rows;
        std::vector<uint8_t> out(FlatRowsBlockBound(rows, row_bytes));
        DeflateBitWriter w(out.data());
        FlatRowsBlock(w, data.data(), row_bytes, channels, rows, true);
        w.Align();
        ASSERT_LE(w.bytes(), out.size());
        EXPECT_EQ(Inflate(out.data(), w.bytes(), data.size(), false), data)
            << width << " px, " << channels << " channels, " << rows << " rows";
        DeflateEnd end;
        ASSERT_TRUE(FindDeflateEnd(out.data(), w.bytes(), end));
        EXPECT_EQ(end.final_flag_bit, 0u);
        EXPECT_GT(end.end_bit, 8 * (w.bytes() - 1));
        EXPECT_LE(end.end_bit, 8 * w.bytes());
      }
    }
  }
}

TEST(DeflateBands, AdlerOfFlatRowsIsLibdeflatesAdler32) {
  std::mt19937 rng(10);
  for (int channels : {3, 4}) {
    for (int width : {1, 2, 7, 1280, 3840, 10000}) {
      const std::vector<uint8_t> data = FlatRows(width, channels, 5, rng);
      const size_t row_bytes = data.size() / 5;
      for (uint32_t start : {1u, 0xFFF0FFF0u, libdeflate_adler32(1, data.data(), 17)}) {
        EXPECT_EQ(AdlerOfFlatRows(start, data.data(), row_bytes, channels, 5),
                  libdeflate_adler32(start, data.data(), data.size()))
            << width << " px, " << channels << " channels";
      }
    }
  }
}

TEST(DeflateBands, AFlatRowCostsAFewBytes) {
  std::mt19937 rng(6);
  const std::vector<uint8_t> data = FlatRows(1280, 3, 100, rng);
  std::vector<uint8_t> out(FlatRowsBlockBound(100, data.size() / 100));
  DeflateBitWriter w(out.data());
  FlatRowsBlock(w, data.data(), data.size() / 100, 3, 100, true);
  // 3841 bytes a row: 4 literals, 14 copies of 258 bytes and one of 225.
  EXPECT_LT(w.bytes(), 100u * 14);
}

// Images that compress well, badly (noise: stored blocks) and in between, at
// every level: the walk ends exactly where libdeflate's stream ends.
TEST(DeflateBands, FindDeflateEndFindsTheFinalBlocksEnd) {
  std::mt19937 rng(7);
  for (int kind = 0; kind < 3; ++kind) {
    std::vector<uint8_t> data(200000);
    for (size_t i = 0; i < data.size(); ++i) {
      const uint8_t noise = static_cast<uint8_t>(rng());
      data[i] = kind == 0 ? static_cast<uint8_t>(i % 7 == 0 ? noise % 4 : 200)
                : kind == 1 ? noise
                            : static_cast<uint8_t>((i / 3000) % 2 ? noise : i % 251);
    }
    for (int level = 1; level <= 12; ++level) {
      libdeflate_compressor* c = libdeflate_alloc_compressor(level);
      std::vector<uint8_t> out(libdeflate_deflate_compress_bound(c, data.size()));
      const size_t n = libdeflate_deflate_compress(c, data.data(), data.size(), out.data(), out.size());
      libdeflate_free_compressor(c);
      ASSERT_GT(n, 0u);
      DeflateEnd end;
      ASSERT_TRUE(FindDeflateEnd(out.data(), n, end)) << kind << " level " << level;
      EXPECT_GT(end.end_bit, 8 * (n - 1)) << kind << " level " << level;
      EXPECT_LE(end.end_bit, 8 * n) << kind << " level " << level;
      EXPECT_TRUE(out[end.final_flag_bit / 8] >> (end.final_flag_bit % 8) & 1);
      // Cut short, the stream has no end.
      EXPECT_FALSE(FindDeflateEnd(out.data(), n / 2, end)) << kind << " level " << level;
    }
  }
}

// The zlib stream inside a PNG file from PngEncoder (one IDAT chunk).
std::vector<uint8_t> Idat(std::span<const uint8_t> png) {
  size_t at = 8;
  while (at + 12 <= png.size()) {
    const uint32_t n = static_cast<uint32_t>(png[at]) << 24 | png[at + 1] << 16 | png[at + 2] << 8 | png[at + 3];
    if (std::memcmp(&png[at + 4], "IDAT", 4) == 0) return {png.begin() + at + 8, png.begin() + at + 8 + n};
    at += 12 + n;
  }
  return {};
}

// Frames of flat bands (top, middle, bottom, all, none, and the most bands
// there can be: 8 flat rows, one noisy) join into one stream that decodes to
// the rows, within the memory the encoder claims.
TEST(DeflateBands, BandedPngStreamsDecodeToTheRows) {
  std::mt19937 rng(8);
  const int w = 97, h = 90;
  for (int layout = 0; layout < 6; ++layout) {
    for (int channels : {3, 4}) {
      for (int level : {1, 3, 6}) {
        PngEncoder png(level);
        png.Begin(w, h, channels);
        std::vector<uint8_t> rows;
        for (int y = 0; y < h; ++y) {
          const bool flat = layout == 0 ? y < 30 || y >= 70        // top and bottom
                            : layout == 1 ? y >= 40 && y < 60      // middle
                            : layout == 2 ? y >= 60                // bottom
                            : layout == 3 ? true                   // all
                            : layout == 4 ? false                  // none
                                          : y % 9 != 8;            // most bands
          uint8_t* row = png.Row(y);
          const uint8_t base = static_cast<uint8_t>(rng());
          for (int x = 0; x < w * channels; ++x) {
            row[x] = flat ? static_cast<uint8_t>(base + x % channels)
                          : static_cast<uint8_t>(x % 5 == 0 ? rng() : base);
          }
          rows.push_back(0);
          rows.insert(rows.end(), row, row + w * channels);
        }
        const std::span<const uint8_t> file = png.Finish();
        const std::vector<uint8_t> z = Idat(file);
        ASSERT_FALSE(z.empty());
        EXPECT_EQ(Inflate(z.data(), z.size(), rows.size(), true), rows)
            << "layout " << layout << ", " << channels << " channels, level " << level;
        if (channels == 3) {
          EXPECT_LE(rows.size() + file.size(), PngEncoder::MaxBytes(w, h));
        }
      }
    }
  }
}

// At levels 2 and 3 an all-flat frame is one FlatRowsBlock between the zlib
// header and the Adler-32; from level 4 up it goes to libdeflate whole, and
// level 1 is RunDeflate's.
TEST(DeflateBands, FlatFramesAreOneFlatBlockAtLevels2And3) {
  std::mt19937 rng(9);
  const int w = 640, h = 40;
  const std::vector<uint8_t> rows = FlatRows(w, 3, h, rng);
  const size_t row_bytes = rows.size() / h;
  std::vector<uint8_t> block(FlatRowsBlockBound(h, row_bytes));
  DeflateBitWriter bw(block.data());
  FlatRowsBlock(bw, rows.data(), row_bytes, 3, h, true);
  bw.Align();
  block.resize(bw.bytes());
  for (int level : {1, 2, 3, 4, 6}) {
    PngEncoder png(level);
    png.Begin(w, h, 3);
    for (int y = 0; y < h; ++y) std::memcpy(png.Row(y), &rows[y * row_bytes + 1], row_bytes - 1);
    const std::vector<uint8_t> z = Idat(png.Finish());
    ASSERT_GT(z.size(), 6u);
    const std::vector<uint8_t> deflate(z.begin() + 2, z.end() - 4);
    if (level == 1) {  // RunDeflate's (run_deflate_test.cpp), about as small
      EXPECT_LT(deflate.size(), block.size() * 3 / 2) << "flat block " << block.size();
    } else if (level <= 3) {
      EXPECT_EQ(deflate, block) << level;
    } else {
      EXPECT_NE(deflate, block) << level;
    }
    EXPECT_EQ(Inflate(z.data(), z.size(), rows.size(), true), rows) << level;
  }
}

}  // namespace
}  // namespace dogwalk
