#include "dogwalk/output/frame_check.h"

#include <array>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string_view>
#include <vector>

#include <fmt/format.h>

namespace dogwalk {
namespace {

uint32_t Be32(const uint8_t* p) {
  return (uint32_t{p[0]} << 24) | (uint32_t{p[1]} << 16) | (uint32_t{p[2]} << 8) | p[3];
}
uint32_t Le32(const uint8_t* p) {
  return uint32_t{p[0]} | (uint32_t{p[1]} << 8) | (uint32_t{p[2]} << 16) | (uint32_t{p[3]} << 24);
}
uint64_t Le64(const uint8_t* p) { return Le32(p) | (uint64_t{Le32(p + 4)} << 32); }

uint32_t Crc32(const uint8_t* data, size_t size) {
  static const std::array<uint32_t, 256> table = [] {
    std::array<uint32_t, 256> t{};
    for (uint32_t n = 0; n < 256; ++n) {
      uint32_t c = n;
      for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[n] = c;
    }
    return t;
  }();
  uint32_t crc = 0xFFFFFFFFu;
  for (size_t i = 0; i < size; ++i) crc = table[(crc ^ data[i]) & 0xFF] ^ (crc >> 8);
  return crc ^ 0xFFFFFFFFu;
}

std::string SizeProblem(long long w, long long h, int width, int height) {
  if (w == width && h == height) return "";
  return fmt::format("it is {}x{}, expected {}x{}", w, h, width, height);
}

std::string PngProblem(const std::vector<uint8_t>& f, int width, int height, bool alpha) {
  static constexpr uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  if (f.size() < 8 || std::memcmp(f.data(), kSignature, 8) != 0) return "it is not a PNG file";
  size_t at = 8;
  bool first = true;
  while (true) {
    if (f.size() - at < 12) return "it is truncated";
    const uint32_t length = Be32(&f[at]);
    if (length > f.size() - at - 12) return "it is truncated";
    const std::string_view type(reinterpret_cast<const char*>(&f[at + 4]), 4);
    const uint8_t* data = &f[at + 8];
    if (Crc32(&f[at + 4], length + 4) != Be32(data + length)) return "a chunk's checksum is wrong";
    if (first) {
      if (type != "IHDR" || length != 13) return "it is not a PNG file";
      if (std::string p = SizeProblem(Be32(data), Be32(data + 4), width, height); !p.empty()) return p;
      // Colour type 2 is RGB, 6 RGBA: a frame of the other kind is rendered again.
      if (data[8] != 8 || data[9] != (alpha ? 6 : 2)) {
        return alpha ? "it is not an 8-bit RGBA PNG" : "it is not an 8-bit RGB PNG";
      }
      first = false;
    }
    at += 12 + length;
    if (type == "IEND") return at == f.size() ? "" : "it has bytes after its end";
  }
}

// Scanlines per block of each EXR compression (OpenEXR's file layout).
int ExrLinesPerBlock(uint8_t compression) {
  static constexpr int kLines[] = {1, 1, 1, 16, 32, 16, 32, 32, 32, 256};
  return compression < std::size(kLines) ? kLines[compression] : 0;
}

std::string ExrProblem(const std::vector<uint8_t>& f, int width, int height) {
  if (f.size() < 8 || Le32(f.data()) != 20000630u) return "it is not an EXR file";
  const uint32_t version = Le32(&f[4]);
  if ((version & 0xFF) != 2 || (version & 0x1200) != 0) return "it is not a single-part scanline EXR";
  size_t at = 8;
  bool have_window = false;
  int lines = 0;
  int32_t box[4] = {};
  while (true) {  // attributes: name \0 type \0 size value; an empty name ends them
    if (at >= f.size()) return "it is truncated";
    if (f[at] == 0) {
      ++at;
      break;
    }
    const auto* name_end = static_cast<const uint8_t*>(std::memchr(&f[at], 0, f.size() - at));
    if (!name_end) return "it is truncated";
    const std::string_view name(reinterpret_cast<const char*>(&f[at]), name_end - &f[at]);
    at += name.size() + 1;
    if (at >= f.size()) return "it is truncated";
    const auto* type_end = static_cast<const uint8_t*>(std::memchr(&f[at], 0, f.size() - at));
    if (!type_end) return "it is truncated";
    at = static_cast<size_t>(type_end - f.data()) + 1;
    if (f.size() - at < 4) return "it is truncated";
    const uint32_t size = Le32(&f[at]);
    at += 4;
    if (size > f.size() - at) return "it is truncated";
    if (name == "dataWindow" && size == 16) {
      for (int i = 0; i < 4; ++i) box[i] = static_cast<int32_t>(Le32(&f[at + 4 * i]));
      have_window = true;
    } else if (name == "compression" && size == 1) {
      lines = ExrLinesPerBlock(f[at]);
    }
    at += size;
  }
  if (!have_window || lines == 0) return "it is not an EXR file dogwalk can read";
  const long long w = static_cast<long long>(box[2]) - box[0] + 1;
  const long long h = static_cast<long long>(box[3]) - box[1] + 1;
  if (std::string p = SizeProblem(w, h, width, height); !p.empty()) return p;
  const size_t blocks = static_cast<size_t>((h + lines - 1) / lines);
  if ((f.size() - at) / 8 < blocks) return "it is truncated";
  uint64_t end = at + 8 * blocks;
  for (size_t i = 0; i < blocks; ++i) {
    const uint64_t offset = Le64(&f[at + 8 * i]);
    if (offset < at + 8 * blocks || offset > f.size() || f.size() - offset < 8) return "it is truncated";
    const int32_t y = static_cast<int32_t>(Le32(&f[offset]));
    const uint32_t size = Le32(&f[offset + 4]);
    if (y != box[1] + static_cast<long long>(i) * lines) return "its scanline blocks are out of place";
    if (size > f.size() - offset - 8) return "it is truncated";
    end = std::max<uint64_t>(end, offset + 8 + size);
  }
  return end == f.size() ? "" : "it has bytes after its end";
}

}  // namespace

std::string FrameFileProblem(const std::string& path, ImageFormat format, int width, int height,
                             bool alpha) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return fmt::format("cannot read it: {}", std::strerror(errno));
  std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) return fmt::format("cannot read it: {}", std::strerror(errno));
  if (bytes.empty()) return "it is empty";
  return format == ImageFormat::kExr ? ExrProblem(bytes, width, height)
                                     : PngProblem(bytes, width, height, alpha);
}

}  // namespace dogwalk
