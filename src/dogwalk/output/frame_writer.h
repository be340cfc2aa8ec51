// Writes rendered frames as PNG (8-bit sRGB RGB) or EXR (half-float linear
// RGBA + Z), atomically: encoded into a hidden temporary in the frame's folder
// with checked writes (common/atomic_file.h) and renamed, so a frame's name
// never holds a truncated file. No OpenImageIO type appears here.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "dogwalk/common/atomic_file.h"
#include "dogwalk/common/vocabulary.h"
#include "dogwalk/render/image.h"

namespace dogwalk {

// What a frame shows, stored as EXR metadata (docs/render.md).
struct FrameInfo {
  long long frame = 0;
  double time_s = 0;
  double fps = 30;
  double speed_mps = 0;
  std::string_view gait = "stand";
  bool connecting = false;
};

inline constexpr int kDefaultPngCompression = 1;  // zlib level 0..9; 1 is the fast default

struct EncodeOptions {
  ImageFormat format = ImageFormat::kPng;
  int png_compression = kDefaultPngCompression;  // 0 (none) .. 9 (smallest, slowest)
};

// EXR frames say when their images were made with this fixed DateTime so that
// two runs give the same bytes.
inline constexpr const char* kFixedDateTime = "2000:01:01 00:00:00";

// One per thread: keeps its conversion buffers between frames.
class FrameWriter {
 public:
  explicit FrameWriter(EncodeOptions options);
  // Encodes image to path atomically. Throws OutputError naming the path and
  // the reason (folder missing or read-only, disk full); leaves no temporary.
  void Write(const Image& image, const FrameInfo& info, const std::string& path);

 private:
  void Encode(const Image& image, const FrameInfo& info, AtomicFile& file);
  EncodeOptions options_;
  std::vector<uint8_t> row_;     // sRGB 8-bit, PNG: one row
  std::vector<uint16_t> half_;   // half floats, EXR: one block of rows
  // One row of the background, converted once per frame: rows are copied
  // from it outside Image::ForEachDrawnChunk() instead of converting every pixel.
  std::vector<uint8_t> background_row_;
  std::vector<uint16_t> background_row_half_;
};

// The frames-per-second rational written to EXR: exact for integers and the
// NTSC rates (29.97 or 30000/1001.0 -> 30000/1001), else rounded to 1/1000.
// `fps` must be within kMinFps .. kMaxFps (script.h), so the rational is
// always positive (0.01 fps -> 10/1000); anything else is a programmer error.
void FpsRational(double fps, int* numerator, int* denominator);

// Makes sure the folder that will hold `path` exists (creating missing
// folders) and is writable. Throws OutputError saying which folder and why.
void PrepareOutputFolder(const std::string& path);

}  // namespace dogwalk
