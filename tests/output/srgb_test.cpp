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

}  // namespace
}  // namespace dogwalk
