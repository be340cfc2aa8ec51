#include "dogwalk/output/frame_writer.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <system_error>

#include <Imath/half.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfIntAttribute.h>
#include <OpenEXR/ImfStandardAttributes.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <OpenEXR/ImfFloatAttribute.h>
#include <OpenEXR/ImfThreading.h>
#include <fmt/format.h>

#include <mutex>
#include <thread>

#include "dogwalk/common/atomic_file.h"
#include "dogwalk/common/check.h"
#include "dogwalk/common/diagnostic.h"
#include "dogwalk/output/camera_export.h"
#include "dogwalk/output/exr_chunk_writer.h"
#include "dogwalk/output/png_encoder.h"
#include "dogwalk/output/srgb.h"
#include "dogwalk/script/script.h"  // kMinFps, kMaxFps

namespace dogwalk {
namespace fs = std::filesystem;
namespace {

// PNG rows are converted into the encoder's image of filtered rows (a row
// with nothing drawn is a copy of the background row converted once per
// frame), compressed in one libdeflate call. EXR rows are converted only for
// the line blocks that hold drawing, 256 rows at most at a time, and
// compressed by OpenEXR (output/exr_chunk_writer.h); blocks of background
// come from a cache. The encoded file goes to disk as it is made (AtomicFile
// buffers 256 KB): docs/performance.md.

Imf::Compression ToImf(ExrCompression c) {
  switch (c) {
    case ExrCompression::kNone: return Imf::NO_COMPRESSION;
    case ExrCompression::kRle: return Imf::RLE_COMPRESSION;
    case ExrCompression::kZips: return Imf::ZIPS_COMPRESSION;
    case ExrCompression::kZip: return Imf::ZIP_COMPRESSION;
    case ExrCompression::kPiz: return Imf::PIZ_COMPRESSION;
    case ExrCompression::kPxr24: return Imf::PXR24_COMPRESSION;
    case ExrCompression::kB44: return Imf::B44_COMPRESSION;
    case ExrCompression::kB44a: return Imf::B44A_COMPRESSION;
    case ExrCompression::kDwaa: return Imf::DWAA_COMPRESSION;
    case ExrCompression::kDwab: return Imf::DWAB_COMPRESSION;
  }
  return Imf::ZIP_COMPRESSION;
}

constexpr std::string_view kExrCompressionNames[] = {"none", "rle", "zips", "zip", "piz",
                                                     "pxr24", "b44", "b44a", "dwaa", "dwab"};

// The background as one 8-bit sRGB row of `channels` (3: RGB; 4: straight
// RGBA, PremultipliedToSrgb8Rgba), rebuilt when the size or the background changes.
void Srgb8BackgroundRow(const Image& image, int channels, std::vector<uint8_t>& background_row) {
  const size_t stride = static_cast<size_t>(image.width()) * channels;
  const Rgba bg = image.background();
  uint8_t code[4] = {LinearToSrgb8(bg.r), LinearToSrgb8(bg.g), LinearToSrgb8(bg.b), 255};
  if (channels == 4) {
    const float pixel[4] = {bg.r, bg.g, bg.b, bg.a};
    PremultipliedToSrgb8Rgba(pixel, code);
  }
  if (background_row.size() != stride ||
      (stride > 0 && !std::equal(code, code + channels, background_row.begin()))) {
    background_row.resize(stride);
    for (size_t i = 0; i < stride; ++i) background_row[i] = code[i % channels];
  }
}

// Row y as 8-bit sRGB into out (width * channels bytes): the drawn chunks
// (Image::ForEachDrawnChunk) converted and the rest copied from the
// background row - the same bytes (those pixels are the background) at a
// fraction of the cost.
void Srgb8Row(const Image& image, int y, int channels, uint8_t* out,
              const std::vector<uint8_t>& background_row) {
  const size_t w = static_cast<size_t>(image.width()), ch = static_cast<size_t>(channels);
  if (!image.RowHasDrawing(y)) {
    std::memcpy(out, background_row.data(), w * ch);
    return;
  }
  size_t done = 0;  // pixels of the row written so far
  image.ForEachDrawnChunk(y, [&](const DrawnChunk& c) {
    const size_t begin = static_cast<size_t>(c.span.begin_px);
    std::memcpy(out + done * ch, background_row.data() + done * ch, (begin - done) * ch);
    const size_t count = static_cast<size_t>(c.span.end_px) - begin;
    if (channels == 4) {
      PremultipliedToSrgb8Rgba({c.rgba, count * 4}, {out + begin * 4, count * 4});
    } else {
      LinearToSrgb8({c.rgba, count * 4}, {out + begin * 3, count * 3}, 3);
    }
    done = static_cast<size_t>(c.span.end_px);
  });
  std::memcpy(out + done * ch, background_row.data() + done * ch, (w - done) * ch);
}

// Rows [y0, y1) as half R, G, B and A, each row one plane per channel (w
// values of R, then of G, B, A), and float Z: drawn chunks converted, the
// rest copied from a background row, as in Srgb8Row. One plane per channel
// is how an EXR line block holds them, so without compression each plane
// is copied into the block whole (ExrChunkWriter).
void ToHalfRgbaFloatZ(const Image& image, int y0, int y1, UninitializedVector<uint16_t>& out,
                      UninitializedVector<float>& depth, std::vector<uint16_t>& background_row) {
  const int w = image.width();
  const size_t plane = static_cast<size_t>(w), stride = plane * 4;
  out.resize(stride * (y1 - y0));
  depth.resize(plane * (y1 - y0));
  const Rgba bg = image.background();
  const uint16_t bg_half[4] = {imath_float_to_half(bg.r), imath_float_to_half(bg.g),
                               imath_float_to_half(bg.b), imath_float_to_half(bg.a)};
  if (background_row.size() != stride ||
      !(background_row[0] == bg_half[0] && background_row[plane] == bg_half[1] &&
        background_row[2 * plane] == bg_half[2] && background_row[3 * plane] == bg_half[3])) {
    background_row.resize(stride);
    for (int ch = 0; ch < 4; ++ch) std::fill_n(background_row.begin() + ch * plane, plane, bg_half[ch]);
  }
  const auto background = [&](uint16_t* row, float* z, int from, int to) {
    for (int ch = 0; ch < 4; ++ch) {
      std::memcpy(row + ch * plane + from, background_row.data() + ch * plane + from,
                  static_cast<size_t>(to - from) * sizeof(uint16_t));
    }
    std::fill(z + from, z + to, kNoDepth);
  };
  for (int y = y0; y < y1; ++y) {
    uint16_t* row = out.data() + (y - y0) * stride;
    float* z = depth.data() + static_cast<size_t>(y - y0) * plane;
    int done = 0;
    image.ForEachDrawnChunk(y, [&](const DrawnChunk& c) {
      background(row, z, done, c.span.begin_px);
      const int begin = c.span.begin_px, count = c.span.end_px - begin;
      for (int ch = 0; ch < 4; ++ch) {
        uint16_t* o = row + ch * plane + begin;
        for (int i = 0; i < count; ++i) o[i] = imath_float_to_half(c.rgba[i * 4 + ch]);
      }
      for (int i = 0; i < count; ++i) z[begin + i] = c.depth ? c.depth[i] : kNoDepth;
      done = c.span.end_px;
    });
    background(row, z, done, w);
  }
}

// worldToCamera and worldToNDC (camera_export.h), as 32-bit floats (M44f).
void AddCameraMatrices(const Camera& camera, int width_px, int height_px, Imf::Header& header) {
  const ExrCameraMatrices m = ExrCameraMatricesOf(PoseOfCamera(camera, width_px, height_px));
  const auto to_m44f = [](const Mat4& a) {
    Imath::M44f out;
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j) out[i][j] = static_cast<float>(a[i][j]);
    }
    return out;
  };
  Imf::addWorldToCamera(header, to_m44f(m.world_to_camera));
  Imf::addWorldToNDC(header, to_m44f(m.world_to_ndc));
}

}  // namespace

void FpsRational(double fps, int* numerator, int* denominator) {
  DOGWALK_CHECK(fps >= kMinFps && fps <= kMaxFps);
  if (std::abs(fps - std::round(fps)) < 1e-9 && fps < 2e9) {
    *numerator = static_cast<int>(std::round(fps));
    *denominator = 1;
    return;
  }
  // NTSC rates, written 23.976 or 29.97 as often as 24000/1001.
  const double ntsc = std::round(fps * 1.001);
  for (int base : {24, 30, 48, 60, 120, 240}) {
    if (ntsc == base && std::abs(fps - base / 1.001) < 0.005) {
      *numerator = base * 1000;
      *denominator = 1001;
      return;
    }
  }
  *numerator = static_cast<int>(std::lround(fps * 1000));
  *denominator = 1000;
}

std::string_view ExrCompressionName(ExrCompression c) {
  return kExrCompressionNames[static_cast<int>(c)];
}

bool ExrCompressionFromName(std::string_view name, ExrCompression* out) {
  for (size_t i = 0; i < std::size(kExrCompressionNames); ++i) {
    if (name == kExrCompressionNames[i]) {
      *out = static_cast<ExrCompression>(i);
      return true;
    }
  }
  return false;
}

TimeCodeFields FrameTimeCode(long long frame, double fps) {
  DOGWALK_CHECK(frame >= 0 && fps >= kMinFps && fps <= kMaxFps);
  int numerator, denominator;
  FpsRational(fps, &numerator, &denominator);
  long long seconds = 0, within = 0;  // whole seconds, and frames since the last one
  long long rate = 0;                 // frames in a second, rounded up
  if (denominator == 1 || denominator == 1001) {  // integer and NTSC rates: nominal counting
    rate = (numerator + denominator - 1) / denominator;
    seconds = frame / rate;
    within = frame % rate;
  } else {  // other rates: from the frame's time
    rate = static_cast<long long>(std::ceil(fps));
    seconds = static_cast<long long>(std::floor(frame / fps + 1e-9));
    within = frame - static_cast<long long>(std::ceil(seconds * fps - 1e-9));
  }
  TimeCodeFields t;
  t.frame = static_cast<int>(within / ((rate + 29) / 30));  // above 30 fps: steps of rate / 30
  t.seconds = static_cast<int>(seconds % 60);
  t.minutes = static_cast<int>(seconds / 60 % 60);
  t.hours = static_cast<int>(seconds / 3600 % 24);
  return t;
}

uint64_t WriterBufferBytes(int width_px, int height_px, ImageFormat format) {
  const uint64_t w = static_cast<uint64_t>(width_px);
  if (format == ImageFormat::kPng) return PngEncoder::MaxBytes(width_px, height_px) + w * 3;
  const uint64_t block = std::min<uint64_t>(256, static_cast<uint64_t>(height_px)) * w * (4 * 2 + 4);
  return 6 * block + w * 4 * 2 + (1u << 20);
}

FrameWriter::FrameWriter(EncodeOptions options) : options_(options) {
  DOGWALK_CHECK(options_.png_compression >= 0 && options_.png_compression <= 9);
  if (options_.format == ImageFormat::kPng) {
    png_ = std::make_unique<PngEncoder>(options_.png_compression);
  } else {
    exr_ = std::make_unique<ExrChunkWriter>();
    // OpenEXR compresses line blocks on a pool of one thread per core (what
    // OpenImageIO set up when it wrote the frames: docs/performance.md). The
    // blocks are written in order whatever the pool does: same bytes.
    static std::once_flag pool;
    std::call_once(pool, [] {
      Imf::setGlobalThreadCount(static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
    });
  }
}

FrameWriter::~FrameWriter() = default;
FrameWriter::FrameWriter(FrameWriter&&) noexcept = default;

void FrameWriter::Write(const Image& image, const FrameInfo& info, const std::string& path) {
  // The render job has decided what happens to a file already there
  // (RunRenderJob); a frame is a file, never a device or a FIFO.
  AtomicFile file(path, OutputRules{.overwrite = true, .streams = false, .inputs = {}});
  if (options_.format == ImageFormat::kExr) {
    EncodeExr(image, info, file);
  } else {
    EncodePng(image, file);
  }
  file.Commit();
}

void FrameWriter::EncodePng(const Image& image, AtomicFile& file) {
  const int h = image.height();
  // PNG's alpha is straight (not premultiplied); an opaque frame stays RGB.
  const int channels = image.background().a < 1 ? 4 : 3;
  std::vector<uint8_t>& background_row = channels == 4 ? background_row_rgba_ : background_row_;
  Srgb8BackgroundRow(image, channels, background_row);
  png_->Begin(image.width(), h, channels);
  for (int y = 0; y < h; ++y) Srgb8Row(image, y, channels, png_->Row(y), background_row);
  file.Append(png_->Finish());
}

void FrameWriter::EncodeExr(const Image& image, const FrameInfo& info, AtomicFile& file) {
  const int w = image.width(), h = image.height();
  Imf::Header header(w, h);
  header.compression() = ToImf(options_.exr_compression);
  for (const char* name : {"R", "G", "B", "A"}) header.channels().insert(name, Imf::Channel(Imf::HALF));
  header.channels().insert("Z", Imf::Channel(Imf::FLOAT));
  int rational[2];
  FpsRational(info.fps, &rational[0], &rational[1]);
  Imf::addFramesPerSecond(header, Imf::Rational(rational[0], rational[1]));
  const TimeCodeFields tc = FrameTimeCode(info.frame, info.fps);
  Imf::addTimeCode(header, Imf::TimeCode(tc.hours, tc.minutes, tc.seconds, tc.frame));
  Imf::addChromaticities(header, Imf::Chromaticities());  // Rec. 709 primaries, D65 white
  Imf::addCapDate(header, kFixedDateTime);
  if (info.camera) AddCameraMatrices(*info.camera, w, h, header);
  header.insert("dogwalk:frame", Imf::IntAttribute(static_cast<int>(info.frame)));
  header.insert("dogwalk:time_s", Imf::FloatAttribute(static_cast<float>(info.time_s)));
  header.insert("dogwalk:speed_mps", Imf::FloatAttribute(static_cast<float>(info.speed_mps)));
  header.insert("dogwalk:gait", Imf::StringAttribute(std::string(info.gait)));
  header.insert("dogwalk:connecting", Imf::IntAttribute(info.connecting ? 1 : 0));
  // OpenEXR reports failures as exceptions (Iex); a failed write never
  // throws here (the file keeps it for Commit()).
  try {
    exr_->Write(header, image, [&](int y0, int y1, Imf::FrameBuffer& fb) {
      ToHalfRgbaFloatZ(image, y0, y1, half_, depth_, background_row_half_);
      // Slices address pixel (x, y) of the frame; only rows y0..y1 are read.
      const size_t half_row = static_cast<size_t>(w) * 4 * sizeof(uint16_t);
      const size_t float_row = static_cast<size_t>(w) * sizeof(float);
      char* rgba = reinterpret_cast<char*>(half_.data()) - static_cast<ptrdiff_t>(y0 * half_row);
      char* z = reinterpret_cast<char*>(depth_.data()) - static_cast<ptrdiff_t>(y0 * float_row);
      const char* names[4] = {"R", "G", "B", "A"};
      for (int c = 0; c < 4; ++c) {  // one plane per channel in each row
        fb.insert(names[c], Imf::Slice(Imf::HALF, rgba + c * w * sizeof(uint16_t), sizeof(uint16_t), half_row));
      }
      fb.insert("Z", Imf::Slice(Imf::FLOAT, z, sizeof(float), float_row));
    }, file);
  } catch (const std::exception& e) {
    throw OutputError(fmt::format("cannot write {}: {}", file.path(), e.what()));
  }
}

void PrepareOutputFolder(const std::string& path) {
  fs::path folder = fs::path(path).parent_path();
  if (folder.empty()) folder = ".";
  std::error_code ec;
  if (!fs::exists(folder, ec)) {
    fs::create_directories(folder, ec);
    if (ec) {
      throw OutputError(fmt::format("cannot create output folder {}: {}", folder.string(), ec.message()));
    }
  }
  if (!fs::is_directory(folder, ec)) {
    throw OutputError(fmt::format("output folder {} is not a folder", folder.string()));
  }
  if (::access(folder.c_str(), W_OK | X_OK) != 0) {
    throw OutputError(fmt::format("output folder {} is not writable: {}", folder.string(),
                                  std::error_code(errno, std::generic_category()).message()));
  }
}

}  // namespace dogwalk
