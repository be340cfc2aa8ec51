// Scanline EXR files written chunk by chunk (internal to the output stage):
// the header and the line-offset table as Imf::OutputFile writes them, the
// line blocks that hold drawing compressed by OpenEXR's own compressors (an
// Imf::OutputFile over just those rows, on OpenEXR's pool), and the blocks of
// pure background copied from a cache.
//
// A frame is mostly background (render/image.h), and a block of background
// rows is the same input to the compressor wherever it sits in the frame, so
// it compresses to the same bytes every time (lossy DWA and B44 included: it
// is the same computation on the same input). The cache keeps one compressed
// block per block height (a frame's last block may be shorter), for one
// width, background, compression and channel list; anything else empties it.
// Files are byte-identical to one Imf::OutputFile writing every row
// (tests/output/exr_chunk_writer_test.cpp), for any thread count and frames.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <vector>

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfCompression.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>

#include "dogwalk/common/atomic_file.h"
#include "dogwalk/common/uninitialized.h"
#include "dogwalk/render/image.h"

namespace dogwalk {

// Rows in one line block of `c`: 1 (none, rle, zips), 16 (zip, pxr24), 32
// (piz, b44, b44a, dwaa) or 256 (dwab); OpenEXR's figures.
int ExrLinesPerBlock(Imf::Compression c);

// Fills `fb` with slices that address pixel (x, y) of the frame for rows
// [y0, y1) (only those rows are read), the pixels converted from the image.
using ExrRows = std::function<void(int y0, int y1, Imf::FrameBuffer& fb)>;

class ExrChunkWriter {
 public:
  ExrChunkWriter();
  ~ExrChunkWriter();
  // Writes `header` (a scanline image of image's size, data window from
  // (0, 0), increasing y) and every row of `image` through `rows` into file.
  // Rows in blocks with nothing drawn (Image::RowHasDrawing) are never
  // converted once their block is cached. Throws what OpenEXR throws.
  void Write(const Imf::Header& header, const Image& image, const ExrRows& rows, AtomicFile& file);

  // Background blocks taken from the cache, and compressed, since construction
  // (tests, benchmarks).
  long long cached_blocks() const { return cached_blocks_; }
  long long compressed_blocks() const { return compressed_blocks_; }

 private:
  // Compresses rows [y0, y1) (whole blocks) with OpenEXR into mini_ and
  // appends each block to file; blocks flagged in `store` also go to the cache.
  void CompressRows(const Imf::Header& header, int y0, int y1, const ExrRows& rows,
                    const std::vector<bool>& store, int first_block, AtomicFile& file);
  void AppendChunk(int y, const char* data, size_t size, AtomicFile& file);
  // CompressRows for NO_COMPRESSION, the slices copied into the blocks
  // directly; false (nothing written) when they cannot be.
  bool WriteUncompressedRows(const Imf::Header& header, int y0, int y1, const ExrRows& rows,
                             const std::vector<bool>& store, int first_block, AtomicFile& file);

  // What the cached blocks were compressed for.
  bool cache_valid_ = false;
  Imf::Compression compression_ = Imf::NO_COMPRESSION;
  int zip_level_ = 0;
  float dwa_level_ = 0;
  Imf::ChannelList channels_;
  int width_ = 0;
  Rgba background_;
  std::map<int, std::vector<char>> background_blocks_;  // block height -> its compressed bytes

  std::vector<uint64_t> offsets_;  // this file's line-offset table
  UninitializedVector<char> mini_;  // an Imf::OutputFile of some blocks, in memory
  std::vector<char> line_;         // one uncompressed line block
  long long cached_blocks_ = 0, compressed_blocks_ = 0;
};

}  // namespace dogwalk
