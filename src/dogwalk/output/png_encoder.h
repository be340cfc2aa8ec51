// PNG encoding without a PNG library: 8-bit RGB or RGBA, not interlaced, every row
// unfiltered (filter type 0), the pixels one zlib stream in one IDAT chunk.
// At level 1 dogwalk's own compressor (run_deflate.h) writes the stream; at
// levels 2-3 runs of rows of one colour are written as dogwalk's own
// deflate blocks and libdeflate compresses the other rows (deflate_bands.h);
// from level 4 up libdeflate compresses the whole image in one call. For
// dogwalk's frames (flat background, thin lines) each is faster than zlib at
// the same level and smaller (docs/performance.md, "PNG: runs and a greedy
// match", "PNG: flat rows"). Internal to the output stage.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "dogwalk/common/uninitialized.h"

struct libdeflate_compressor;

namespace dogwalk {

class RunDeflate;

class PngEncoder {
 public:
  // level: 0 (stored, no compression) .. 9 (smallest); 1 is RunDeflate's,
  // 2-9 libdeflate's, which compress smaller than zlib's of the same number.
  explicit PngEncoder(int level);
  ~PngEncoder();
  PngEncoder(const PngEncoder&) = delete;
  PngEncoder& operator=(const PngEncoder&) = delete;

  // Starts an image of width x height pixels of `channels` bytes, 3 (RGB,
  // colour type 2) or 4 (RGBA, straight alpha, colour type 6): rows are then
  // set with Row(y).
  void Begin(int width, int height, int channels = 3);
  // Where row y's width * channels bytes (R, G, B[, A]) go; valid until the next Begin().
  uint8_t* Row(int y) { return raw_.data() + static_cast<size_t>(y) * stride_ + 1; }
  // The whole PNG file, signature to IEND; valid until the next Begin() or Finish().
  std::span<const uint8_t> Finish();
  // The most an encoder holds for images of this size, bytes: the filtered
  // rows, the file with libdeflate's compression bound (any level) and the
  // compressor's own state (at most 0.7 MB for levels 2-9 with libdeflate 1.14;
  // RunDeflate's 0.2 MB at level 1).
  static uint64_t MaxBytes(int width, int height);

 private:
  // Rows [begin, end), flat (each row one colour) or not.
  struct Band {
    int begin, end;
    bool flat;
  };
  // Splits the rows into bands; true if any is flat.
  bool FindBands();
  // The most bytes BandedZlib() writes for these bands.
  size_t BandedBound() const;
  // The zlib stream of the bands into file_ after the header; its size.
  size_t BandedZlib();

  int level_;
  std::vector<Band> bands_;
  libdeflate_compressor* compressor_ = nullptr;  // levels 2..9
  std::unique_ptr<RunDeflate> run_;              // level 1
  int width_ = 0, height_ = 0, channels_ = 3;
  size_t stride_ = 0;            // 1 filter byte + width * channels
  // The filtered rows, height * stride_: every byte is written by Begin
  // (the filter bytes) and Row() before Finish() reads it.
  UninitializedVector<uint8_t> raw_;
  // The PNG file: signature, IHDR, the IDAT header, then the zlib stream is
  // compressed straight into it, then its CRC and IEND. Not value-initialised:
  // the compression bound is reserved but only what is written is touched.
  std::unique_ptr<uint8_t[]> file_;
  size_t file_capacity_ = 0;
};

}  // namespace dogwalk
