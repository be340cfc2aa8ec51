// Linear float -> 8-bit sRGB through a lookup table (65536 entries indexed by
// the linear value quantised to 16 bits; within 0.05 of a code of the exact
// conversion, rounding to nearest). Values outside 0..1 (and NaN) clamp.
#pragma once

#include <cstdint>
#include <span>

namespace dogwalk {

// Exact sRGB transfer functions (IEC 61966-2-1), for tests and the table.
double LinearToSrgb(double linear);
double SrgbToLinear(double encoded);

// One value through the table.
uint8_t LinearToSrgb8(float linear);

// rgba: pixel_count * 4 linear floats. out: pixel_count * 3 bytes (RGB, the
// alpha dropped: frames are opaque) or pixel_count * 4 (RGBA, alpha linear).
void LinearToSrgb8(std::span<const float> rgba, std::span<uint8_t> out, int out_channels);

// Premultiplied linear RGBA (pixel_count * 4 floats) to straight 8-bit sRGB
// RGBA (pixel_count * 4 bytes), as PNG stores alpha: the colour divided by
// alpha, then encoded; alpha linear, rounded. Alpha that rounds to code 0
// (below 1/510, or NaN) gives 0, 0, 0, 0.
void PremultipliedToSrgb8Rgba(std::span<const float> rgba, std::span<uint8_t> out);

}  // namespace dogwalk
