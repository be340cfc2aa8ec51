// dogwalk's own deflate compressor (run_deflate.h): its streams decoded by
// libdeflate's own (strict) decompressor, and its length-limited codes.
#include "dogwalk/output/run_deflate.h"

#include <libdeflate.h>

#include <cstdint>
#include <numeric>
#include <random>
#include <vector>

#include <gtest/gtest.h>

namespace dogwalk {
namespace {

// Compresses and decodes `data`; checks the stream against the bound and
// that it decodes to exactly `data`. Returns the compressed size.
size_t RoundTrip(const std::vector<uint8_t>& data, size_t pixel_bytes, size_t row_bytes) {
  RunDeflate c;
  std::vector<uint8_t> out(RunDeflate::Bound(data.size()));
  const size_t n = c.Compress(data.data(), data.size(), pixel_bytes, row_bytes, out.data());
  EXPECT_LE(n, out.size());
  libdeflate_decompressor* d = libdeflate_alloc_decompressor();
  std::vector<uint8_t> back(data.size() + 1);
  size_t got = 0;
  const libdeflate_result r = libdeflate_deflate_decompress(d, out.data(), n, back.data(), back.size(), &got);
  libdeflate_free_decompressor(d);
  EXPECT_EQ(r, LIBDEFLATE_SUCCESS);
  back.resize(r == LIBDEFLATE_SUCCESS ? got : 0);
  EXPECT_EQ(back, data);
  return n;
}

// Rows of a frame-like image: a background with lines of varying colour
// across it, some rows all background, a gradient band (the shadow).
std::vector<uint8_t> FrameLike(int width, int height, int channels, std::mt19937& rng) {
  const size_t row_bytes = 1 + static_cast<size_t>(width) * channels;
  std::vector<uint8_t> data(row_bytes * height);
  for (int y = 0; y < height; ++y) {
    uint8_t* row = data.data() + y * row_bytes;
    row[0] = 0;
    for (int x = 0; x < width; ++x) {
      uint8_t* px = row + 1 + x * channels;
      for (int c = 0; c < channels; ++c) px[c] = static_cast<uint8_t>(230 - 4 * c);
      if (y > height / 2 && y < height / 2 + 8) px[1] = static_cast<uint8_t>(200 + x / 40);
    }
    if (y % 5 == 0) continue;  // a background row
    for (int line = 0; line < 6; ++line) {
      const int x0 = static_cast<int>(rng() % static_cast<uint32_t>(width));
      for (int k = 0; k < 3 && x0 + k < width; ++k) {
        for (int c = 0; c < channels; ++c) {
          row[1 + (x0 + k) * channels + c] = static_cast<uint8_t>(rng() % 200);
        }
      }
    }
  }
  return data;
}

TEST(RunDeflate, DecodesToItsInputForEveryKindOfData) {
  std::mt19937 rng(5);
  for (const int channels : {3, 4}) {
    const std::vector<uint8_t> frame = FrameLike(333, 97, channels, rng);
    const size_t row_bytes = 1 + 333 * static_cast<size_t>(channels);
    const size_t n = RoundTrip(frame, channels, row_bytes);
    EXPECT_LT(n, frame.size() / 10) << "a frame-like image compresses well";
    RoundTrip(frame, channels, 0);  // no rows given
  }
  // Noise: each block is stored, smaller than any code for it (5 bytes of
  // header for each of about 13 blocks of 16384 tokens).
  std::vector<uint8_t> noise(200000);
  for (uint8_t& b : noise) b = static_cast<uint8_t>(rng());
  const size_t n = RoundTrip(noise, 3, 0);
  EXPECT_LE(n, noise.size() + 100);
  // Long runs (more than one block's worth of tokens), and every small size.
  RoundTrip(std::vector<uint8_t>(3000000, 7), 3, 3841);
  for (size_t size = 0; size < 40; ++size) {
    std::vector<uint8_t> small(size);
    for (uint8_t& b : small) b = static_cast<uint8_t>(rng() % 3);
    RoundTrip(small, 3, 5);
  }
  // Text-like data with repeats far apart and near the 32 KB window's edge.
  std::vector<uint8_t> text;
  for (int i = 0; i < 20000; ++i) text.push_back(static_cast<uint8_t>('a' + rng() % 26));
  const std::vector<uint8_t> head(text.begin(), text.begin() + 15000);
  text.insert(text.end(), head.begin(), head.end());
  RoundTrip(text, 1, 32768);
}

// Random mixtures of runs, noise and copies of earlier stretches (near and
// up to the window's reach), at random pixel and row sizes: every block
// boundary and kind of match the compressor makes.
TEST(RunDeflate, DecodesRandomMixturesOfRunsNoiseAndRepeats) {
  std::mt19937 rng(23);
  for (int trial = 0; trial < 40; ++trial) {
    std::vector<uint8_t> data;
    const size_t target = rng() % 300000;
    while (data.size() < target) {
      const uint32_t kind = rng() % 4;
      const size_t n = 1 + rng() % (kind == 0 ? 5000 : 300);
      if (kind == 0) {  // a run of one pixel
        uint8_t px[4] = {static_cast<uint8_t>(rng()), static_cast<uint8_t>(rng()),
                         static_cast<uint8_t>(rng()), static_cast<uint8_t>(rng())};
        for (size_t i = 0; i < n; ++i) data.push_back(px[i % 3]);
      } else if (kind == 1 || data.size() < 10) {  // noise
        for (size_t i = 0; i < n; ++i) data.push_back(static_cast<uint8_t>(rng()));
      } else {  // a copy from up to 40000 bytes back
        const size_t back = 1 + rng() % std::min<size_t>(data.size(), 40000);
        const size_t from = data.size() - back;
        for (size_t i = 0; i < n; ++i) data.push_back(data[from + i]);
      }
    }
    const size_t pixel_bytes = 1 + rng() % 4, row_bytes = rng() % 2 ? 0 : 1 + rng() % 40000;
    RoundTrip(data, pixel_bytes, row_bytes);
  }
}

// The Kraft sum of the lengths, in units of 2^-15.
int64_t Kraft(const std::vector<uint8_t>& lengths) {
  int64_t k = 0;
  for (const uint8_t l : lengths) {
    if (l) k += int64_t{1} << (15 - l);
  }
  return k;
}

TEST(RunDeflate, LimitedHuffmanLengthsMakeCompleteCodesWithinTheLimit) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 2 + static_cast<int>(rng() % 285);
    const int max_bits = trial % 3 == 0 ? 7 : 15;
    if ((1 << max_bits) < n) continue;
    std::vector<uint32_t> counts(n);
    for (uint32_t& c : counts) {
      // Skewed: many symbols rare, a few very common; some not counted.
      const uint32_t r = rng();
      c = r % 4 == 0 ? 0 : (r % 7 == 0 ? 1u << (r % 24) : 1 + r % 50);
    }
    std::vector<uint8_t> lengths(n);
    LimitedHuffmanLengths(counts.data(), n, max_bits, lengths.data());
    int counted = 0;
    for (int s = 0; s < n; ++s) {
      EXPECT_LE(lengths[s], max_bits);
      if (counts[s]) {
        EXPECT_GT(lengths[s], 0) << "symbol " << s;
      }
      counted += counts[s] != 0;
    }
    if (counted >= 2) {
      for (int s = 0; s < n; ++s) {
        if (!counts[s]) {
          EXPECT_EQ(lengths[s], 0);
        }
      }
    }
    EXPECT_EQ(Kraft(lengths), int64_t{1} << 15) << "trial " << trial;
  }
  // Fibonacci counts: Huffman's code would be 29 deep.
  std::vector<uint32_t> fib(30);
  fib[0] = fib[1] = 1;
  for (size_t i = 2; i < fib.size(); ++i) fib[i] = fib[i - 1] + fib[i - 2];
  std::vector<uint8_t> lengths(fib.size());
  LimitedHuffmanLengths(fib.data(), static_cast<int>(fib.size()), 15, lengths.data());
  EXPECT_EQ(Kraft(lengths), int64_t{1} << 15);
  EXPECT_EQ(*std::max_element(lengths.begin(), lengths.end()), 15);
  // Unlimited in effect, it is Huffman's: two symbols of 1 and 3 get 1 bit each.
  const uint32_t two[2] = {1, 3};
  uint8_t two_lengths[2];
  LimitedHuffmanLengths(two, 2, 15, two_lengths);
  EXPECT_EQ(two_lengths[0], 1);
  EXPECT_EQ(two_lengths[1], 1);
  // One symbol counted: it and another get one bit, a complete code.
  const uint32_t one[4] = {0, 0, 9, 0};
  uint8_t one_lengths[4];
  LimitedHuffmanLengths(one, 4, 15, one_lengths);
  EXPECT_EQ(one_lengths[2], 1);
  EXPECT_EQ(one_lengths[0], 1);
  EXPECT_EQ(one_lengths[1] + one_lengths[3], 0);
}

}  // namespace
}  // namespace dogwalk
