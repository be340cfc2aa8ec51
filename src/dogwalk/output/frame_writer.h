// Writes rendered frames as PNG (8-bit sRGB RGB, or straight RGBA when the
// background is transparent; own chunks over libdeflate: output/png_encoder.h)
// or EXR (OpenEXR: half-float linear premultiplied RGBA, 32-bit float Z, the
// camera matrices), atomically: encoded into a hidden temporary in the frame's folder with
// checked writes (common/atomic_file.h) and renamed, so a frame's name never
// holds a truncated file. Neither library's type appears here, and neither
// OpenImageIO nor any other image library is loaded (docs/performance.md).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "dogwalk/common/atomic_file.h"
#include "dogwalk/common/uninitialized.h"
#include "dogwalk/common/vocabulary.h"
#include "dogwalk/render/camera.h"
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
  // The camera the frame was drawn with: EXR worldToCamera and worldToNDC.
  // Null: neither is written.
  const Camera* camera = nullptr;
};

inline constexpr int kDefaultPngCompression = 1;  // zlib level 0..9; 1 is the fast default

// EXR compression, OpenEXR's methods (docs/render.md, "EXR"). zip is the
// default: lossless, and among the lossless methods the one that gave the
// smallest frames for the least time on the bench scene (docs/figures.md).
enum class ExrCompression { kNone, kRle, kZips, kZip, kPiz, kPxr24, kB44, kB44a, kDwaa, kDwab };
inline constexpr ExrCompression kDefaultExrCompression = ExrCompression::kZip;
// "none", "rle", "zips", "zip", "piz", "pxr24", "b44", "b44a", "dwaa", "dwab".
std::string_view ExrCompressionName(ExrCompression c);
// The compression named `name` (as above); false when there is none.
bool ExrCompressionFromName(std::string_view name, ExrCompression* out);

struct EncodeOptions {
  ImageFormat format = ImageFormat::kPng;
  int png_compression = kDefaultPngCompression;  // 0 (none) .. 9 (smallest, slowest)
  ExrCompression exr_compression = kDefaultExrCompression;
};

// EXR frames say when their images were made (capDate) with this fixed date
// so that two runs give the same bytes.
inline constexpr const char* kFixedDateTime = "2000:01:01 00:00:00";

// One per thread: keeps its conversion buffers between frames.
class PngEncoder;
class ExrChunkWriter;

class FrameWriter {
 public:
  explicit FrameWriter(EncodeOptions options);
  ~FrameWriter();
  FrameWriter(FrameWriter&&) noexcept;
  // Encodes image to path atomically. Throws OutputError naming the path and
  // the reason (folder missing or read-only, disk full); leaves no temporary.
  void Write(const Image& image, const FrameInfo& info, const std::string& path);

 private:
  void EncodePng(const Image& image, AtomicFile& file);
  void EncodeExr(const Image& image, const FrameInfo& info, AtomicFile& file);
  EncodeOptions options_;
  std::unique_ptr<PngEncoder> png_;
  std::unique_ptr<ExrChunkWriter> exr_;  // and its cache of background blocks
  UninitializedVector<uint16_t> half_;  // half R, G, B, A, EXR: one block of rows
  UninitializedVector<float> depth_;     // float Z, EXR: the same block
  // One row of the background, converted once per frame: rows are copied
  // from it outside Image::ForEachDrawnChunk() instead of converting every pixel.
  std::vector<uint8_t> background_row_;       // PNG RGB
  std::vector<uint8_t> background_row_rgba_;  // PNG RGBA (a transparent background)
  std::vector<uint16_t> background_row_half_;
};

// The SMPTE time code of a frame (the EXR timeCode attribute), counted from
// 00:00:00:00 at frame 0, hours wrapping at 24. Integer and NTSC rates count
// frames at the nominal rate (30 for 29.97, no drop-frame); other rates (12.5,
// 0.5) take the second from the frame's time, frame / fps. The frame digits
// hold 0-29, so above 30 fps they count in steps of rate / 30 rounded up (60
// fps: frame pairs, as SMPTE 12-1 does).
struct TimeCodeFields {
  int hours = 0, minutes = 0, seconds = 0, frame = 0;
};
TimeCodeFields FrameTimeCode(long long frame, double fps);

// The frames-per-second rational written to EXR: exact for integers and the
// NTSC rates (29.97 or 30000/1001.0 -> 30000/1001), else rounded to 1/1000.
// `fps` must be within kMinFps .. kMaxFps (script.h), so the rational is
// always positive (0.01 fps -> 10/1000); anything else is a programmer error.
void FpsRational(double fps, int* numerator, int* denominator);

// The most one FrameWriter holds for frames of this size, bytes, whatever is
// drawn: PNG, the encoder's rows, file and compressor (PngEncoder::MaxBytes);
// EXR, a 256-row block of half RGBA and float Z converted, the in-memory
// file OpenEXR compresses a run of blocks into (up to twice the block as it
// grows), OpenEXR's line buffers and compressed copies for one call (twice
// the block), the cached background blocks (at most a block) and 1 MiB for
// OpenEXR's own state.
uint64_t WriterBufferBytes(int width_px, int height_px, ImageFormat format);

// Makes sure the folder that will hold `path` exists (creating missing
// folders) and is writable. Throws OutputError saying which folder and why.
void PrepareOutputFolder(const std::string& path);

}  // namespace dogwalk
