#include "dogwalk/render/image.h"

#include <algorithm>

#include "dogwalk/common/check.h"

namespace dogwalk {

void Image::Resize(int width_px, int height_px, bool with_depth) {
  DOGWALK_CHECK_GE(width_px, 0);
  DOGWALK_CHECK_GE(height_px, 0);
  width_ = width_px;
  height_ = height_px;
  has_depth_ = with_depth;
  // resize() never shrinks capacity, so a thread's frames allocate once.
  rgba_.resize(pixel_count() * 4);
  if (with_depth) depth_.resize(pixel_count());
}

void Image::Clear(Rgba background) {
  for (size_t i = 0; i < pixel_count(); ++i) {
    float* p = &rgba_[i * 4];
    p[0] = background.r;
    p[1] = background.g;
    p[2] = background.b;
    p[3] = background.a;
  }
  if (has_depth_) std::fill(depth_.begin(), depth_.begin() + pixel_count(), kNoDepth);
}

Rgba Image::Pixel(int x, int y) const {
  DOGWALK_CHECK(x >= 0 && x < width_ && y >= 0 && y < height_);
  const float* p = &rgba_[Index(x, y) * 4];
  return {p[0], p[1], p[2], p[3]};
}

}  // namespace dogwalk
