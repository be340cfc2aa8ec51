#include "dogwalk/output/frame_writer.h"

#include <unistd.h>

#include <atomic>
#include <array>
#include <cmath>
#include <fstream>
#include <iterator>
#include <filesystem>
#include <system_error>

#include <Imath/half.h>
#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>
#include <fmt/format.h>

#include "dogwalk/common/check.h"
#include "dogwalk/common/diagnostic.h"
#include "dogwalk/output/srgb.h"

namespace dogwalk {
namespace fs = std::filesystem;
namespace {

constexpr int kPngFilterNone = 0x08;  // PNG_FILTER_NONE from png.h

std::string TempPathFor(const std::string& path) {
  // Unique per process and call, hidden, in the same folder so rename() is atomic.
  static std::atomic<unsigned long long> counter{0};
  const fs::path p(path);
  const std::string name = fmt::format(".{}.tmp-{}-{}", p.filename().string(), ::getpid(),
                                       counter.fetch_add(1));
  return (p.parent_path() / name).string();
}

// A PNG file is complete when its chunks, each with a correct CRC, run from
// the signature to an IEND chunk ending exactly at the end of the file.
// OpenImageIO's PNG writer ignores failed writes (on a full disk it reported
// success for a truncated frame; tests/robustness), so frames are checked.
bool IsCompletePng(const std::string& file) {
  static const std::array<uint32_t, 256> table = [] {
    std::array<uint32_t, 256> t{};
    for (uint32_t n = 0; n < 256; ++n) {
      uint32_t c = n;
      for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[n] = c;
    }
    return t;
  }();
  std::ifstream in(file, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto u8 = [&](size_t i) { return static_cast<uint8_t>(bytes[i]); };
  const auto u32 = [&](size_t i) {
    return uint32_t{u8(i)} << 24 | uint32_t{u8(i + 1)} << 16 | uint32_t{u8(i + 2)} << 8 | u8(i + 3);
  };
  if (!in.eof() && in.fail()) return false;
  if (bytes.size() < 8 || bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0) return false;
  size_t pos = 8;
  while (pos + 12 <= bytes.size()) {
    const size_t length = u32(pos);
    if (length > bytes.size() - pos - 12) return false;
    uint32_t crc = 0xFFFFFFFFu;
    for (size_t i = pos + 4; i < pos + 8 + length; ++i) crc = table[(crc ^ u8(i)) & 0xFF] ^ (crc >> 8);
    if ((crc ^ 0xFFFFFFFFu) != u32(pos + 8 + length)) return false;
    const bool iend = bytes.compare(pos + 4, 4, "IEND") == 0;
    pos += 12 + length;
    if (iend) return pos == bytes.size();
  }
  return false;
}

}  // namespace

void FpsRational(double fps, int* numerator, int* denominator) {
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
  const std::string temp = TempPathFor(path);
  try {
    Encode(image, info, temp, path);
  } catch (...) {
    std::error_code ignored;
    fs::remove(temp, ignored);
    throw;
  }
  std::error_code ec;
  fs::rename(temp, path, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(temp, ignored);
    throw OutputError(fmt::format("cannot write {}: {}", path, ec.message()));
  }
}

void FrameWriter::Encode(const Image& image, const FrameInfo& info, const std::string& temp,
                         const std::string& path) {
  const bool exr = options_.format == ImageFormat::kExr;
  auto out = OIIO::ImageOutput::create(exr ? "openexr" : "png");
  if (!out) throw OutputError(fmt::format("cannot write {}: {}", path, OIIO::geterror()));
  const int w = image.width(), h = image.height();
  OIIO::ImageSpec spec;
  const void* pixels = nullptr;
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
    const size_t n = image.pixel_count();
    half_.resize(n * 5);
    const float* rgba = image.rgba().data();
    const float* depth = image.has_depth() ? image.depth().data() : nullptr;
    const uint16_t no_depth = imath_float_to_half(kNoDepth);
    uint16_t* o = half_.data();
    for (size_t i = 0; i < n; ++i, rgba += 4, o += 5) {
      for (int c = 0; c < 4; ++c) o[c] = imath_float_to_half(rgba[c]);
      o[4] = depth ? imath_float_to_half(depth[i]) : no_depth;
    }
    pixels = half_.data();
    type = OIIO::TypeDesc::HALF;
  } else {
    spec = OIIO::ImageSpec(w, h, 3, OIIO::TypeDesc::UINT8);
    spec.attribute("png:compressionLevel", options_.png_compression);
    spec.attribute("png:filter", kPngFilterNone);
    bytes_.resize(image.pixel_count() * 3);
    LinearToSrgb8(image.rgba(), bytes_, 3);
    pixels = bytes_.data();
    type = OIIO::TypeDesc::UINT8;
  }
  if (!out->open(temp, spec) || !out->write_image(type, pixels) || !out->close()) {
    std::string why = out->geterror();
    if (why.empty()) why = OIIO::geterror();
    throw OutputError(fmt::format("cannot write {}: {}", path, why.empty() ? "unknown error" : why));
  }
  if (!exr && !IsCompletePng(temp)) {
    throw OutputError(fmt::format("cannot write {}: the file came out incomplete (disk full or "
                                  "file size limit?)", path));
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
