// A frame being drawn: linear-light float RGBA, premultiplied (colour times
// alpha; on an opaque background alpha is 1 and that is the colour itself),
// plus an optional depth channel, row 0 at the top.
//
// The image is sparse. Each row is cut into at most 64 chunks of 32 or more
// pixels; a chunk gets storage (from a pool the image keeps between frames)
// the first time something is drawn into it, and every other pixel is the
// background. A wireframe covers a few percent of a frame, so memory, clearing
// and conversion cost what the drawing covers rather than the frame's size
// (docs/performance.md).
#pragma once

#include <algorithm>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "dogwalk/common/uninitialized.h"

namespace dogwalk {

// A linear-light colour (not sRGB); components 0..1.
struct Rgba {
  float r = 0, g = 0, b = 0, a = 1;
  bool operator==(const Rgba&) const = default;
};

// Depth where nothing was drawn: +infinity (stored as half infinity in EXR).
inline constexpr float kNoDepth = std::numeric_limits<float>::infinity();

// The pixels [begin_px, end_px) of a row.
struct RowSpan {
  int begin_px = 0, end_px = 0;
};

// The pixels of one drawn chunk: rgba holds (end_px - begin_px) * 4 floats
// for span's pixels, depth (nullptr in an image without depth) one each.
struct DrawnChunk {
  RowSpan span;
  const float* rgba = nullptr;
  const float* depth = nullptr;
};

class Image {
 public:
  Image() = default;
  Image(int width_px, int height_px, bool with_depth = true) {
    Resize(width_px, height_px, with_depth);
  }

  // Changes the size and leaves every pixel background() with no depth. The
  // chunk pool is kept, so frames on one thread allocate only while their
  // drawing grows. Without depth (PNG frames need none) a chunk is a fifth smaller.
  void Resize(int width_px, int height_px, bool with_depth = true);
  // Every pixel to background, depth to kNoDepth: forgets the drawn chunks (a
  // pass over those, whatever the size).
  void Clear(Rgba background);

  // Calls f(DrawnChunk) for the drawn chunks of row y, left to right. Outside
  // them every pixel is exactly background() with kNoDepth, so writers encode
  // the rest of a row from the background alone.
  template <class F>
  void ForEachDrawnChunk(int y, F&& f) const;
  Rgba background() const { return background_; }
  // Whether anything was drawn in row y since the last Clear().
  bool RowHasDrawing(int y) const { return drawn_[y] != 0; }

  int width() const { return width_; }
  int height() const { return height_; }
  size_t pixel_count() const { return static_cast<size_t>(width_) * height_; }
  // Chunks drawn since the last Clear(), and the chunk width in pixels.
  size_t drawn_chunk_count() const { return used_; }
  // Bytes the image holds (its pool and tables), whatever is drawn now.
  size_t memory_bytes() const;
  int chunk_width_px() const { return 1 << chunk_shift_; }

  Rgba Pixel(int x, int y) const;
  bool has_depth() const { return has_depth_; }
  // kNoDepth where nothing with depth was drawn, and everywhere without a depth channel.
  float Depth(int x, int y) const;
  // Composites colour (straight, as given) over the pixel with coverage 0..1
  // (times colour.a), c = coverage * colour.a: rgb += (colour - rgb) * c and
  // a += (1 - a) * c, which is premultiplied "over" (c * colour + (1 - c) * p)
  // whatever the background's alpha. Keeps the nearer depth where c > 0.
  void Blend(int x, int y, Rgba color, float coverage, float depth_m);
  // Sets the pixel's colour exactly, keeping its depth (text drawn elsewhere
  // and copied in).
  void Store(int x, int y, Rgba color);

  // Every pixel's R,G,B,A floats, row-major: pixel_count() * 4 of them (tests,
  // benchmarks; a frame is never made dense to be written).
  std::vector<float> DenseRgba() const;

 private:
  static constexpr int kChunksPerRow = 64;
  static constexpr uint32_t kNoChunk = std::numeric_limits<uint32_t>::max();
  // Index of the chunk holding pixel (x, y) in the pool, allocating it when
  // nothing was drawn there yet.
  uint32_t ChunkOf(int x, int y);
  uint32_t NewChunk(int chunk, int y);
  size_t PoolIndex(uint32_t chunk, int x) const {
    return (static_cast<size_t>(chunk) << chunk_shift_) | (x & ((1 << chunk_shift_) - 1));
  }
  int width_ = 0, height_ = 0;
  bool has_depth_ = true;
  int chunk_shift_ = 5;
  Rgba background_;
  // slots_[y * 64 + k]: the pool chunk holding pixels [k << chunk_shift_,
  // (k + 1) << chunk_shift_) of row y, or kNoChunk; bit k of drawn_[y] is set
  // when it is not kNoChunk.
  std::vector<uint32_t> slots_;
  std::vector<uint64_t> drawn_;
  // Chunks in use, in the order they were first drawn; owners_[c] is chunk
  // c's index in slots_ (so Clear() resets only what was drawn). pool_ holds
  // capacity_ chunks of RGBA floats, depth_pool_ their depths.
  uint32_t used_ = 0;
  std::vector<uint32_t> owners_;
  uint32_t capacity_ = 0;
  UninitializedVector<float> pool_;        // each chunk is filled by NewChunk
  UninitializedVector<float> depth_pool_;
};

inline uint32_t Image::ChunkOf(int x, int y) {
  const int k = x >> chunk_shift_;
  const uint32_t chunk = slots_[static_cast<size_t>(y) * kChunksPerRow + k];
  return chunk != kNoChunk ? chunk : NewChunk(k, y);
}

inline void Image::Blend(int x, int y, Rgba color, float coverage, float depth_m) {
  const float c = coverage * color.a;
  if (c <= 0) return;
  const size_t i = PoolIndex(ChunkOf(x, y), x);
  float* p = &pool_[i * 4];
  p[0] += (color.r - p[0]) * c;
  p[1] += (color.g - p[1]) * c;
  p[2] += (color.b - p[2]) * c;
  p[3] += (1.0f - p[3]) * c;
  if (has_depth_ && depth_m < depth_pool_[i]) depth_pool_[i] = depth_m;
}

template <class F>
void Image::ForEachDrawnChunk(int y, F&& f) const {
  const uint32_t* row = &slots_[static_cast<size_t>(y) * kChunksPerRow];
  for (uint64_t mask = drawn_[y]; mask != 0; mask &= mask - 1) {
    const int k = std::countr_zero(mask);
    const int begin = k << chunk_shift_;
    const int end = std::min(begin + (1 << chunk_shift_), width_);
    const size_t i = PoolIndex(row[k], 0);
    f(DrawnChunk{{begin, end}, &pool_[i * 4], has_depth_ ? &depth_pool_[i] : nullptr});
  }
}

}  // namespace dogwalk
