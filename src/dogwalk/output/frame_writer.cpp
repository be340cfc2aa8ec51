#include "dogwalk/output/frame_writer.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <system_error>

#include <Imath/half.h>
#include <OpenImageIO/imageio.h>
#include <fmt/format.h>

#include "dogwalk/common/atomic_file.h"
#include "dogwalk/common/check.h"
#include "dogwalk/common/diagnostic.h"
#include "dogwalk/output/atomic_file_proxy.h"
#include "dogwalk/output/srgb.h"
#include "dogwalk/script/script.h"  // kMinFps, kMaxFps

namespace dogwalk {
namespace fs = std::filesystem;
namespace {

constexpr int kPngFilterNone = 0x08;  // PNG_FILTER_NONE from png.h

// PNG rows go to OIIO one at a time: a row with nothing drawn is the
// background row converted once per frame, handed over as it is, and a drawn
// row is converted into a one-row buffer that stays in cache for the encoder.
// EXR rows go in blocks that are multiples of 16 rows (a zip line block) and
// larger, so OpenEXR's thread pool has 16 line blocks to compress in parallel
// per call: with 32 rows an EXR frame took 1.6x as long as writing it whole.
// Either way the buffers are rows, not frames, and the encoded file goes to
// disk as it is made (AtomicFile buffers 256 KB): docs/performance.md.
constexpr int kExrRowsPerBlock = 256;

// The background as one 8-bit sRGB RGB row, rebuilt when the size or the
// background changes.
void Srgb8BackgroundRow(const Image& image, std::vector<uint8_t>& background_row) {
  const size_t stride = static_cast<size_t>(image.width()) * 3;
  const Rgba bg = image.background();
  const uint8_t code[3] = {LinearToSrgb8(bg.r), LinearToSrgb8(bg.g), LinearToSrgb8(bg.b)};
  if (background_row.size() != stride || (stride > 0 && (background_row[0] != code[0] ||
      background_row[1] != code[1] || background_row[2] != code[2]))) {
    background_row.resize(stride);
    for (size_t i = 0; i < stride; ++i) background_row[i] = code[i % 3];
  }
}

// Row y as 8-bit sRGB RGB: the background row itself when nothing was drawn
// in it, else `row` with the drawn chunks (Image::ForEachDrawnChunk)
// converted and the rest copied from the background row - the same bytes
// (those pixels are the background) at a fraction of the cost.
const uint8_t* Srgb8Row(const Image& image, int y, std::vector<uint8_t>& row,
                        const std::vector<uint8_t>& background_row) {
  if (!image.RowHasDrawing(y)) return background_row.data();
  const int w = image.width();
  row.resize(static_cast<size_t>(w) * 3);
  uint8_t* out = row.data();
  int done = 0;  // pixels of the row written so far
  image.ForEachDrawnChunk(y, [&](const DrawnChunk& c) {
    std::memcpy(out + done * 3, background_row.data() + done * 3,
                static_cast<size_t>(c.span.begin_px - done) * 3);
    const size_t count = static_cast<size_t>(c.span.end_px - c.span.begin_px);
    LinearToSrgb8({c.rgba, count * 4}, {out + c.span.begin_px * 3, count * 3}, 3);
    done = c.span.end_px;
  });
  std::memcpy(out + done * 3, background_row.data() + done * 3, static_cast<size_t>(w - done) * 3);
  return out;
}

// Rows [y0, y1) as half R, G, B, A, Z interleaved: drawn chunks converted,
// the rest copied from a background row, as in Srgb8Row.
void ToHalfRgbaz(const Image& image, int y0, int y1, std::vector<uint16_t>& out,
                 std::vector<uint16_t>& background_row) {
  const int w = image.width();
  const size_t stride = static_cast<size_t>(w) * 5;
  out.resize(stride * (y1 - y0));
  const Rgba bg = image.background();
  const uint16_t bg_half[5] = {imath_float_to_half(bg.r), imath_float_to_half(bg.g),
                               imath_float_to_half(bg.b), imath_float_to_half(bg.a),
                               imath_float_to_half(kNoDepth)};
  if (background_row.size() != stride ||
      !std::equal(bg_half, bg_half + 5, background_row.begin())) {
    background_row.resize(stride);
    for (size_t i = 0; i < stride; ++i) background_row[i] = bg_half[i % 5];
  }
  for (int y = y0; y < y1; ++y) {
    uint16_t* row = out.data() + (y - y0) * stride;
    int done = 0;
    image.ForEachDrawnChunk(y, [&](const DrawnChunk& c) {
      std::memcpy(row + done * 5, background_row.data(), static_cast<size_t>(c.span.begin_px - done) * 5 * sizeof(uint16_t));
      const int count = c.span.end_px - c.span.begin_px;
      uint16_t* o = row + c.span.begin_px * 5;
      for (int i = 0; i < count; ++i, o += 5) {
        for (int ch = 0; ch < 4; ++ch) o[ch] = imath_float_to_half(c.rgba[i * 4 + ch]);
        o[4] = c.depth ? imath_float_to_half(c.depth[i]) : bg_half[4];
      }
      done = c.span.end_px;
    });
    std::memcpy(row + done * 5, background_row.data(), static_cast<size_t>(w - done) * 5 * sizeof(uint16_t));
  }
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

FrameWriter::FrameWriter(EncodeOptions options) : options_(options) {
  DOGWALK_CHECK(options_.png_compression >= 0 && options_.png_compression <= 9);
}

void FrameWriter::Write(const Image& image, const FrameInfo& info, const std::string& path) {
  // The render job has decided what happens to a file already there
  // (RunRenderJob); a frame is a file, never a device or a FIFO.
  AtomicFile file(path, OutputRules{.overwrite = true, .streams = false, .inputs = {}});
  Encode(image, info, file);
  file.Commit();
}

void FrameWriter::Encode(const Image& image, const FrameInfo& info, AtomicFile& file) {
  const std::string& path = file.path();
  const bool exr = options_.format == ImageFormat::kExr;
  // The encoder writes through the file's checked writes: OpenImageIO's PNG
  // writer ignores failed writes (on a full disk it reported success for a
  // truncated frame; tests/robustness). The proxy is made first so that it
  // outlives `out`, whose destructor closes through it when an error cut the
  // encoding short.
  AtomicFileProxy proxy(file);
  auto out = OIIO::ImageOutput::create(exr ? "openexr" : "png");
  if (!out) throw OutputError(fmt::format("cannot write {}: {}", path, OIIO::geterror()));
  DOGWALK_CHECK(out->supports("ioproxy"));
  const int w = image.width(), h = image.height();
  OIIO::ImageSpec spec;
  OIIO::TypeDesc type;
  if (exr) {
    spec = OIIO::ImageSpec(w, h, 5, OIIO::TypeDesc::HALF);
    spec.channelnames = {"R", "G", "B", "A", "Z"};
    spec.alpha_channel = 3;
    spec.z_channel = 4;
    spec.attribute("compression", "zip");
    int rational[2];
    FpsRational(info.fps, &rational[0], &rational[1]);
    // The OpenEXR standard attribute is framesPerSecond (lower-case f).
    spec.attribute("framesPerSecond", OIIO::TypeRational, rational);
    spec.attribute("DateTime", kFixedDateTime);
    spec.attribute("dogwalk:frame", static_cast<int>(info.frame));
    spec.attribute("dogwalk:time_s", static_cast<float>(info.time_s));
    spec.attribute("dogwalk:speed_mps", static_cast<float>(info.speed_mps));
    spec.attribute("dogwalk:gait", std::string(info.gait));
    spec.attribute("dogwalk:connecting", info.connecting ? 1 : 0);
    type = OIIO::TypeDesc::HALF;
  } else {
    spec = OIIO::ImageSpec(w, h, 3, OIIO::TypeDesc::UINT8);
    spec.attribute("png:compressionLevel", options_.png_compression);
    spec.attribute("png:filter", kPngFilterNone);
    type = OIIO::TypeDesc::UINT8;
  }
  bool ok = out->set_ioproxy(&proxy) && out->open(path, spec);
  if (exr) {
    for (int y0 = 0; ok && y0 < h; y0 += kExrRowsPerBlock) {
      const int y1 = std::min(h, y0 + kExrRowsPerBlock);
      ToHalfRgbaz(image, y0, y1, half_, background_row_half_);
      ok = out->write_scanlines(y0, y1, 0, type, half_.data());
    }
  } else {
    Srgb8BackgroundRow(image, background_row_);
    for (int y = 0; ok && y < h; ++y) {
      ok = out->write_scanline(y, 0, type, Srgb8Row(image, y, row_, background_row_));
    }
  }
  if (!ok || !out->close()) {
    std::string why = out->geterror();
    if (why.empty()) why = OIIO::geterror();
    throw OutputError(fmt::format("cannot write {}: {}", path, why.empty() ? "unknown error" : why));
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
