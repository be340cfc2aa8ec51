// dogwalk's own deflate compressor for PNG rows at --png-compression 1
// (docs/performance.md, "PNG: runs and a greedy match"). A frame is mostly
// one background colour with thin lines across it: most of its bytes are
// long runs of one pixel. A general compressor at its fastest level still
// hashes every byte of those runs; this one finds a run by comparing the
// bytes with the pixel before (and the row above) 16 at a time, and only
// the bytes that are in no run are looked up in a hash table of earlier
// positions (one candidate, greedy, as libdeflate's level 1). The matches go
// into dynamic-Huffman blocks with codes built from each block's counts
// (length-limited to 15 bits), or a stored block where that is smaller.
// Internal to the output stage.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace dogwalk {

class RunDeflate {
 public:
  struct Tokens;  // a block's literals and matches with their counts (run_deflate.cpp)

  RunDeflate();
  ~RunDeflate();
  RunDeflate(const RunDeflate&) = delete;
  RunDeflate& operator=(const RunDeflate&) = delete;

  // The most bytes Compress() writes for `size` input bytes.
  static size_t Bound(size_t size);
  // A raw deflate stream (RFC 1951) of data[0, size), ending with a final
  // block, into out (Bound(size) bytes); returns its size in bytes.
  // `pixel_bytes` and `row_bytes` say where runs and rows repeat: a byte
  // is first compared with the one pixel_bytes before it and row_bytes
  // before it (0: no rows).
  size_t Compress(const uint8_t* data, size_t size, size_t pixel_bytes, size_t row_bytes,
                  uint8_t* out);

 private:
  std::vector<uint32_t> head_;    // hash of 4 bytes -> the last position + 1 (0: none)
  std::unique_ptr<Tokens> tokens_;  // a block's literals and matches, with their counts
};

// A raw deflate stream of data[0, size) in stored (uncompressed) blocks of
// up to 65535 bytes, the last one final, into out: StoredDeflateSize(size)
// bytes. PNG's level 0, and RunDeflate's blocks where no code is smaller.
size_t StoredDeflateSize(size_t size);
void StoredDeflate(const uint8_t* data, size_t size, uint8_t* out);

// Code lengths (at most max_bits, max_bits <= 15) of a prefix code for
// symbols 0..n-1 with the given counts: an optimal Huffman code, lengthened
// where it is deeper than max_bits until the lengths again make a complete
// code (their Kraft sum exactly 1). Symbols with count 0 get length 0; when
// fewer than two symbols are counted, the counted one (if any) and the
// lowest other symbol get length 1, so the code is always complete (as
// zlib's inflate requires).
void LimitedHuffmanLengths(const uint32_t* counts, int n, int max_bits, uint8_t* lengths);

}  // namespace dogwalk
