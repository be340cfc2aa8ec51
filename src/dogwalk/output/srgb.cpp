#include "dogwalk/output/srgb.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "dogwalk/common/check.h"

namespace dogwalk {
namespace {

constexpr int kTableBits = 16;
constexpr int kTableSize = 1 << kTableBits;

struct Table {
  std::array<uint8_t, kTableSize> code;
  Table() {
    for (int i = 0; i < kTableSize; ++i) {
      code[i] = static_cast<uint8_t>(
          std::lround(LinearToSrgb(i / double(kTableSize - 1)) * 255.0));
    }
  }
};

// Built once on first use (thread-safe static), read-only after.
const Table& GetTable() {
  static const Table table;
  return table;
}

inline int Index(float v) {
  // Branch-free clamp (minss/maxss); NaN goes to 0 because max(0, NaN) is 0.
  v = std::min(std::max(0.0f, v), 1.0f);
  return static_cast<int>(v * float(kTableSize - 1) + 0.5f);
}

inline uint8_t Alpha8(float v) {
  if (!(v > 0.0f)) return 0;
  if (!(v < 1.0f)) return 255;
  return static_cast<uint8_t>(v * 255.0f + 0.5f);
}

}  // namespace

double LinearToSrgb(double l) {
  return l <= 0.0031308 ? 12.92 * l : 1.055 * std::pow(l, 1 / 2.4) - 0.055;
}

double SrgbToLinear(double e) {
  return e <= 0.04045 ? e / 12.92 : std::pow((e + 0.055) / 1.055, 2.4);
}

uint8_t LinearToSrgb8(float linear) { return GetTable().code[Index(linear)]; }

void LinearToSrgb8(std::span<const float> rgba, std::span<uint8_t> out, int out_channels) {
  DOGWALK_CHECK(out_channels == 3 || out_channels == 4);
  const size_t n = rgba.size() / 4;
  DOGWALK_CHECK_EQ(out.size(), n * out_channels);
  const uint8_t* code = GetTable().code.data();
  const float* in = rgba.data();
  uint8_t* o = out.data();
  if (out_channels == 3) {
    // Most of a frame is background: a pixel equal to the one before it
    // reuses its bytes instead of three table lookups.
    float last[3] = {-1, -1, -1};
    uint8_t last_code[3] = {0, 0, 0};
    for (size_t i = 0; i < n; ++i, in += 4, o += 3) {
      if (in[0] != last[0] || in[1] != last[1] || in[2] != last[2]) {
        last[0] = in[0], last[1] = in[1], last[2] = in[2];
        last_code[0] = code[Index(in[0])];
        last_code[1] = code[Index(in[1])];
        last_code[2] = code[Index(in[2])];
      }
      o[0] = last_code[0];
      o[1] = last_code[1];
      o[2] = last_code[2];
    }
  } else {
    for (size_t i = 0; i < n; ++i, in += 4, o += 4) {
      o[0] = code[Index(in[0])];
      o[1] = code[Index(in[1])];
      o[2] = code[Index(in[2])];
      o[3] = Alpha8(in[3]);
    }
  }
}

void PremultipliedToSrgb8Rgba(std::span<const float> rgba, std::span<uint8_t> out) {
  const size_t n = rgba.size() / 4;
  DOGWALK_CHECK_EQ(out.size(), n * 4);
  const uint8_t* code = GetTable().code.data();
  const float* in = rgba.data();
  uint8_t* o = out.data();
  for (size_t i = 0; i < n; ++i, in += 4, o += 4) {
    const float a = in[3];
    const uint8_t a8 = Alpha8(a);
    if (a8 == 0) {  // invisible: no stray colour under A = 0
      o[0] = o[1] = o[2] = o[3] = 0;
      continue;
    }
    const float inv = a < 1.0f ? 1.0f / a : 1.0f;
    o[0] = code[Index(in[0] * inv)];
    o[1] = code[Index(in[1] * inv)];
    o[2] = code[Index(in[2] * inv)];
    o[3] = a8;
  }
}

}  // namespace dogwalk
