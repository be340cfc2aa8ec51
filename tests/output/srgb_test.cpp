#include "dogwalk/output/srgb.h"

#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

namespace dogwalk {
namespace {

TEST(Srgb, TransferFunctionsAreInverse) {
  for (double v = 0; v <= 1; v += 0.01) EXPECT_NEAR(SrgbToLinear(LinearToSrgb(v)), v, 1e-12);
  EXPECT_DOUBLE_EQ(LinearToSrgb(1), 1);
  EXPECT_NEAR(LinearToSrgb(0.18), 0.4613, 1e-4);  // middle grey
}

TEST(Srgb, TableRoundTripsEveryCode) {
  // Every 8-bit code, turned into linear and back through the table, is itself.
  for (int code = 0; code < 256; ++code) {
    EXPECT_EQ(LinearToSrgb8(static_cast<float>(SrgbToLinear(code / 255.0))), code) << code;
  }
}

TEST(Srgb, TableIsWithinAFractionOfACodeOfTheExactConversion) {
  for (int i = 0; i <= 100000; ++i) {
    const double v = i / 100000.0;
    const double exact = LinearToSrgb(v) * 255;
    EXPECT_LE(std::abs(LinearToSrgb8(static_cast<float>(v)) - exact), 0.56) << v;
  }
}

TEST(Srgb, ClampsOutOfRangeAndNan) {
  EXPECT_EQ(LinearToSrgb8(-1.0f), 0);
  EXPECT_EQ(LinearToSrgb8(7.0f), 255);
  EXPECT_EQ(LinearToSrgb8(std::numeric_limits<float>::quiet_NaN()), 0);
  EXPECT_EQ(LinearToSrgb8(std::numeric_limits<float>::infinity()), 255);
}

TEST(Srgb, ConvertsBuffersToRgbAndRgba) {
  const std::vector<float> rgba = {0, 0.18f, 1, 0.5f, 1, 1, 1, 1};
  std::vector<uint8_t> rgb(6), out4(8);
  LinearToSrgb8(rgba, rgb, 3);
  LinearToSrgb8(rgba, out4, 4);
  EXPECT_EQ(rgb, (std::vector<uint8_t>{0, 118, 255, 255, 255, 255}));
  EXPECT_EQ(out4, (std::vector<uint8_t>{0, 118, 255, 128, 255, 255, 255, 255}));
}

TEST(Srgb, RunsOfEqualPixelsConvertLikeSinglePixels) {
  // The buffer conversion reuses the previous pixel's bytes; check it against
  // the one-value path on runs, single changes, NaN and a first pixel that
  // equals the "no previous pixel" marker.
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const std::vector<float> values = {-1, -1, -1, 0.5f, 0.2f, 0.2f, 0.2f, nan, nan, 0.9f, 0.2f};
  std::vector<float> rgba;
  for (size_t i = 0; i < values.size(); ++i) {
    for (float v : {values[i], values[(i + 1) % values.size()], 0.3f, 1.0f}) rgba.push_back(v);
  }
  std::vector<uint8_t> out(values.size() * 3);
  LinearToSrgb8(rgba, out, 3);
  for (size_t i = 0; i < values.size(); ++i) {
    EXPECT_EQ(out[i * 3], LinearToSrgb8(rgba[i * 4])) << i;
    EXPECT_EQ(out[i * 3 + 1], LinearToSrgb8(rgba[i * 4 + 1])) << i;
    EXPECT_EQ(out[i * 3 + 2], LinearToSrgb8(0.3f)) << i;
  }
}

}  // namespace
}  // namespace dogwalk
