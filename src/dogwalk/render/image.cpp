#include "dogwalk/render/image.h"

#include <algorithm>

#include "dogwalk/common/check.h"

namespace dogwalk {

void Image::Resize(int width_px, int height_px, bool with_depth) {
  DOGWALK_CHECK_GE(width_px, 0);
  DOGWALK_CHECK_GE(height_px, 0);
  if (width_px == width_ && height_px == height_ && with_depth == has_depth_ &&
      slots_.size() == static_cast<size_t>(height_) * kChunksPerRow) {
    Clear(background_);  // a thread's frames all resize to the same size: O(drawn), not O(rows)
    return;
  }
  width_ = width_px;
  height_ = height_px;
  has_depth_ = with_depth;
  chunk_shift_ = 5;
  while ((kChunksPerRow << chunk_shift_) < width_) ++chunk_shift_;
  // The pool keeps its floats, counted in chunks of the new width.
  capacity_ = static_cast<uint32_t>(pool_.size() >> (chunk_shift_ + 2));
  if (has_depth_ && depth_pool_.size() < pool_.size() / 4) depth_pool_.resize(pool_.size() / 4);
  slots_.assign(static_cast<size_t>(height_) * kChunksPerRow, kNoChunk);
  drawn_.assign(static_cast<size_t>(height_), 0);
  owners_.clear();
  used_ = 0;
}

void Image::Clear(Rgba background) {
  for (uint32_t c = 0; c < used_; ++c) {
    slots_[owners_[c]] = kNoChunk;
    drawn_[owners_[c] / kChunksPerRow] = 0;
  }
  owners_.clear();
  used_ = 0;
  background_ = background;
}

uint32_t Image::NewChunk(int chunk, int y) {
  DOGWALK_CHECK(y >= 0 && y < height_ && chunk >= 0 && (chunk << chunk_shift_) < width_);
  const size_t chunk_px = size_t{1} << chunk_shift_;
  if (used_ == capacity_) {
    // Doubling, from a sixteenth of the frame: a thread's pool settles at the
    // most any of its frames drew within a few frames.
    const size_t all = static_cast<size_t>(height_) * kChunksPerRow;
    const size_t grown = std::max<size_t>({size_t{capacity_} * 2, all / 16, 64});
    capacity_ = static_cast<uint32_t>(std::min(grown, all));
    pool_.resize(capacity_ * chunk_px * 4);
    if (has_depth_) depth_pool_.resize(capacity_ * chunk_px);
  }
  const uint32_t c = used_++;
  const size_t cell = static_cast<size_t>(y) * kChunksPerRow + chunk;
  slots_[cell] = c;
  drawn_[y] |= uint64_t{1} << chunk;
  owners_.push_back(static_cast<uint32_t>(cell));
  float* p = &pool_[c * chunk_px * 4];
  for (size_t i = 0; i < chunk_px; ++i, p += 4) {
    p[0] = background_.r;
    p[1] = background_.g;
    p[2] = background_.b;
    p[3] = background_.a;
  }
  if (has_depth_) std::fill_n(&depth_pool_[c * chunk_px], chunk_px, kNoDepth);
  return c;
}

Rgba Image::Pixel(int x, int y) const {
  DOGWALK_CHECK(x >= 0 && x < width_ && y >= 0 && y < height_);
  const uint32_t c = slots_[static_cast<size_t>(y) * kChunksPerRow + (x >> chunk_shift_)];
  if (c == kNoChunk) return background_;
  const float* p = &pool_[PoolIndex(c, x) * 4];
  return {p[0], p[1], p[2], p[3]};
}

float Image::Depth(int x, int y) const {
  DOGWALK_CHECK(x >= 0 && x < width_ && y >= 0 && y < height_);
  if (!has_depth_) return kNoDepth;
  const uint32_t c = slots_[static_cast<size_t>(y) * kChunksPerRow + (x >> chunk_shift_)];
  return c == kNoChunk ? kNoDepth : depth_pool_[PoolIndex(c, x)];
}

void Image::Store(int x, int y, Rgba color) {
  DOGWALK_CHECK(x >= 0 && x < width_ && y >= 0 && y < height_);
  float* p = &pool_[PoolIndex(ChunkOf(x, y), x) * 4];
  p[0] = color.r;
  p[1] = color.g;
  p[2] = color.b;
  p[3] = color.a;
}

size_t Image::memory_bytes() const {
  return (pool_.capacity() + depth_pool_.capacity()) * sizeof(float) +
         (slots_.capacity() + owners_.capacity()) * sizeof(uint32_t) +
         drawn_.capacity() * sizeof(uint64_t);
}

std::vector<float> Image::DenseRgba() const {
  std::vector<float> out(pixel_count() * 4);
  for (int y = 0; y < height_; ++y) {
    for (int x = 0; x < width_; ++x) {
      const Rgba p = Pixel(x, y);
      float* o = &out[(static_cast<size_t>(y) * width_ + x) * 4];
      o[0] = p.r, o[1] = p.g, o[2] = p.b, o[3] = p.a;
    }
  }
  return out;
}

}  // namespace dogwalk
