// Deflate pieces for PNG rows (docs/performance.md, "PNG: flat rows"):
// a frame is mostly rows of one colour, which a general compressor still
// reads byte by byte. A run of such rows is written here as one deflate block
// of long back-references with a fixed, prebuilt code; the other rows are
// compressed by libdeflate, and its streams are joined to these blocks.
// Internal to the output stage.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace dogwalk {

// RFC 1951's tables, for the deflate writers here and in run_deflate.h and
// for the walk (3.2.5: length symbols 257..285, their base lengths and extra
// bits; the distance symbols' extra bits. 3.2.7: the order code-length code
// lengths are sent in).
inline constexpr int kDeflateLitLenSymbols = 286, kDeflateDistanceSymbols = 30;
inline constexpr std::array<uint16_t, 29> kDeflateLengthBase = {
    3, 4, 5, 6, 7, 8, 9, 10, 11, 13, 15, 17, 19, 23, 27, 31, 35, 43, 51, 59, 67, 83, 99, 115, 131, 163, 195, 227, 258};
inline constexpr std::array<uint8_t, 29> kDeflateLengthExtraBits = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2,
                                                                    2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0};
inline constexpr std::array<uint8_t, 30> kDeflateDistanceExtraBits = {
    0, 0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 5, 5, 6, 6, 7, 7, 8, 8, 9, 9, 10, 10, 11, 11, 12, 12, 13, 13};
inline constexpr std::array<uint8_t, 19> kDeflateCodeLengthOrder = {16, 17, 18, 0, 8,  7, 9,  6, 10, 5,
                                                                    11, 4,  12, 3, 13, 2, 14, 1, 15};

// Appends bits LSB-first (deflate's order) to a byte buffer the caller sized.
class DeflateBitWriter {
 public:
  explicit DeflateBitWriter(uint8_t* out) : out_(out) {}
  void Put(uint32_t bits, int count);  // count <= 24
  // Pads to a byte boundary with zero bits.
  void Align();
  // An empty, non-final stored block: ends on a byte boundary, as another
  // compressor's stream must start.
  void EmptyStoredBlock();
  // The writer moves on to `bit` (from the buffer's start), after bytes
  // someone else wrote there; the bits of that last byte beyond `bit` are 0.
  void SkipTo(size_t bit);
  size_t bit() const { return bit_; }
  size_t bytes() const { return (bit_ + 7) / 8; }
  uint8_t* byte_end() { return out_ + bytes(); }

 private:
  uint8_t* out_;
  size_t bit_ = 0;
};

// Canonical Huffman codes (RFC 1951, 3.2.2) of the n code lengths (at most
// 15; 0: no code), bit-reversed for LSB-first output; 0 for unused symbols.
void CanonicalCodes(const uint8_t* lengths, size_t n, uint16_t* codes);

// The most bytes FlatRowsBlock writes for `rows` rows of `row_bytes` bytes
// (the filter byte and the pixels).
size_t FlatRowsBlockBound(size_t rows, size_t row_bytes);

// One dynamic-Huffman block holding `rows` copies of `row` (row_bytes bytes:
// the filter byte, then pixels of `channels` bytes that all equal the first):
// literals for the filter byte and the first pixel, then copies of the pixel
// at distance `channels`, 258 bytes each. The code is fixed: a copy costs 3
// bits, a 1280-pixel RGB row about 12 bytes.
void FlatRowsBlock(DeflateBitWriter& out, const uint8_t* row, size_t row_bytes, int channels,
                   size_t rows, bool final);

// The Adler-32 of `adler` followed by `count` flat rows (as FlatRowsBlock's),
// in closed form: for bytes d_1..d_n, a grows by their sum and b by n times
// the old a plus the sum of (n - i + 1) d_i, which for a repeated pixel is a
// sum over its channels. The same value as libdeflate_adler32 over the rows.
uint32_t AdlerOfFlatRows(uint32_t adler, const uint8_t* rows, size_t row_bytes, int channels,
                         size_t count);

// Where a raw deflate stream's last block is: the bit of its BFINAL flag, and
// the bit just past its end-of-block code. Found by walking the stream's
// blocks and their codes (nothing is decompressed). False if the stream is
// not well formed or has no final block.
struct DeflateEnd {
  size_t final_flag_bit = 0;
  size_t end_bit = 0;
};
bool FindDeflateEnd(const uint8_t* data, size_t size, DeflateEnd& end);

}  // namespace dogwalk
