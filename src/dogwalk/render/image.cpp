#include "dogwalk/render/image.h"

#include <algorithm>
#include <cstring>

#include "dogwalk/common/check.h"

namespace dogwalk {

void Image::Resize(int width_px, int height_px, bool with_depth) {
  DOGWALK_CHECK_GE(width_px, 0);
  DOGWALK_CHECK_GE(height_px, 0);
  if (width_px == width_ && height_px == height_ && with_depth == has_depth_ &&
      drawn_.size() == static_cast<size_t>(height_)) {
    return;  // same pixels, same drawn chunks
  }
  width_ = width_px;
  height_ = height_px;
  has_depth_ = with_depth;
  // resize() never shrinks capacity, so a thread's frames allocate once.
  rgba_.resize(pixel_count() * 4);
  if (with_depth) depth_.resize(pixel_count());
  drawn_.resize(static_cast<size_t>(height_));
  chunk_shift_ = 5;
  while ((64 << chunk_shift_) < width_) ++chunk_shift_;
  MarkAllDrawn();
}

void Image::MarkAllDrawn() {
  const int chunks = width_ == 0 ? 0 : ((width_ - 1) >> chunk_shift_) + 1;
  std::fill(drawn_.begin(), drawn_.end(), chunks >= 64 ? ~uint64_t{0} : (uint64_t{1} << chunks) - 1);
  all_drawn_ = true;
}

void Image::Clear(Rgba background) {
  const float bg[4] = {background.r, background.g, background.b, background.a};
  auto fill = [&](size_t first, size_t last) {  // pixels [first, last)
    for (size_t i = first; i < last; ++i) {
      float* p = &rgba_[i * 4];
      p[0] = bg[0];
      p[1] = bg[1];
      p[2] = bg[2];
      p[3] = bg[3];
    }
    if (has_depth_) std::fill(depth_.begin() + first, depth_.begin() + last, kNoDepth);
  };
  // Bitwise: -0.0 and 0.0 compare equal but give different EXR bytes.
  if (all_drawn_ || std::memcmp(&background, &background_, sizeof background) != 0) {
    fill(0, pixel_count());
  } else {
    for (int y = 0; y < height_; ++y) {
      ForEachDrawnRun(y, [&](RowSpan s) { fill(Index(s.begin_px, y), Index(s.begin_px, y) + (s.end_px - s.begin_px)); });
    }
  }
  background_ = background;
  std::fill(drawn_.begin(), drawn_.end(), 0);
  all_drawn_ = false;
}

Rgba Image::Pixel(int x, int y) const {
  DOGWALK_CHECK(x >= 0 && x < width_ && y >= 0 && y < height_);
  const float* p = &rgba_[Index(x, y) * 4];
  return {p[0], p[1], p[2], p[3]};
}

}  // namespace dogwalk
