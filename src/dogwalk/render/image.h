// A frame being drawn: linear-light float RGBA (straight colour, alpha 1 on an
// opaque background) plus a depth channel, both row-major with row 0 at the top.
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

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

class Image {
 public:
  Image() = default;
  Image(int width_px, int height_px, bool with_depth = true) {
    Resize(width_px, height_px, with_depth);
  }

  // Changes the size, keeping the allocation when it is big enough (frames on one
  // thread reuse one Image). Contents are unspecified until Clear(). Without
  // depth (PNG frames need none) a frame takes a fifth less memory.
  void Resize(int width_px, int height_px, bool with_depth = true);
  // Every pixel to background, depth to kNoDepth. When the background is the
  // same as last time only the pixels drawn since are rewritten, so a frame
  // costs what its drawing covers rather than its size (docs/performance.md).
  void Clear(Rgba background);

  // Calls f(RowSpan) for the runs of row y, left to right, outside which every
  // pixel holds exactly the last Clear()'s background() (and kNoDepth) - so
  // writers can encode the rest of the row from the background alone. Runs
  // are whole chunks of 32+ pixels around what was drawn; before the first
  // Clear() after a size change, or after rgba() was written, a run is the row.
  template <class F>
  void ForEachDrawnRun(int y, F&& f) const;
  Rgba background() const { return background_; }

  int width() const { return width_; }
  int height() const { return height_; }
  size_t pixel_count() const { return static_cast<size_t>(width_) * height_; }

  Rgba Pixel(int x, int y) const;
  bool has_depth() const { return has_depth_; }
  // kNoDepth everywhere when the image has no depth channel.
  float Depth(int x, int y) const { return has_depth_ ? depth_[Index(x, y)] : kNoDepth; }
  // Composites colour over the pixel with coverage 0..1 (times colour.a) and keeps
  // the nearer depth where coverage is not zero.
  void Blend(int x, int y, Rgba color, float coverage, float depth_m);

  // Interleaved R,G,B,A floats, pixel_count() * 4 of them. The writable view
  // marks every pixel drawn (its user may write anywhere) until the next Clear().
  std::span<float> rgba() {
    MarkAllDrawn();
    return {rgba_.data(), pixel_count() * 4};
  }
  std::span<const float> rgba() const { return {rgba_.data(), pixel_count() * 4}; }
  // Empty without depth.
  std::span<const float> depth() const {
    return {depth_.data(), has_depth_ ? pixel_count() : 0};
  }

 private:
  size_t Index(int x, int y) const { return static_cast<size_t>(y) * width_ + x; }
  void MarkAllDrawn();
  int width_ = 0, height_ = 0;
  bool has_depth_ = true;
  std::vector<float> rgba_;
  std::vector<float> depth_;
  // Bit k of drawn_[y]: pixels [k << chunk_shift_, (k + 1) << chunk_shift_) of
  // row y may differ from background_ (64 chunks of at least 32 pixels a row).
  std::vector<uint64_t> drawn_;
  int chunk_shift_ = 5;
  Rgba background_;
  bool all_drawn_ = true;
};

inline void Image::Blend(int x, int y, Rgba color, float coverage, float depth_m) {
  const float c = coverage * color.a;
  if (c <= 0) return;
  const size_t i = Index(x, y);
  float* p = &rgba_[i * 4];
  p[0] += (color.r - p[0]) * c;
  p[1] += (color.g - p[1]) * c;
  p[2] += (color.b - p[2]) * c;
  p[3] += (1.0f - p[3]) * c;
  if (has_depth_ && depth_m < depth_[i]) depth_[i] = depth_m;
  drawn_[y] |= uint64_t{1} << (x >> chunk_shift_);
}

template <class F>
void Image::ForEachDrawnRun(int y, F&& f) const {
  uint64_t mask = drawn_[y];
  int chunk = 0;
  while (mask != 0) {
    const int skip = std::countr_zero(mask);
    chunk += skip;
    mask >>= skip;
    const int run = std::countr_one(mask);
    const int begin = chunk << chunk_shift_;
    const int end = (chunk + run) << chunk_shift_;
    f(RowSpan{begin, end < width_ ? end : width_});
    chunk += run;
    mask = run < 64 ? mask >> run : 0;
  }
}

}  // namespace dogwalk
