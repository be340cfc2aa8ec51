#include "dogwalk/render/raster.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace dogwalk {
namespace {

constexpr Rgba kWhite{1, 1, 1, 1};
constexpr Rgba kBlack{0, 0, 0, 1};

double CoverageSum(const Image& image) {
  double sum = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) sum += image.Pixel(x, y).r;
  return sum;
}

// The integral of clamp(r + 0.5 - d) over the plane for a disc of radius r
// is pi r^2 + pi/12 (the 1-px ramp straddles the edge).
double DiscArea(double r) { return std::numbers::pi * r * r + std::numbers::pi / 12; }

TEST(Raster, LongLineCoverageSumsToLengthTimesWidthPlusCaps) {
  Image image(200, 200);
  for (double width : {1.0, 3.0, 5.5}) {
    image.Clear(kBlack);
    const Vec2 a{20.3, 30.7}, b{170.1, 160.2};
    DrawLine(image, a, b, width, kWhite, 1, 1);
    const double length = std::hypot(b.x - a.x, b.y - a.y);
    EXPECT_NEAR(CoverageSum(image), length * width + DiscArea(width / 2), 0.01 * length)
        << "width " << width;
  }
}

TEST(Raster, FillBoxOnPixelBoundariesFillsItsPixelsExactly) {
  Image image(12, 8);
  image.Clear(kBlack);
  const Rgba tint{0.3f, 0.6f, 0.9f, 1};
  FillBox(image, 2, 3, 5, 6, tint);
  for (int y = 0; y < 8; ++y) {
    for (int x = 0; x < 12; ++x) {
      const bool inside = x >= 2 && x < 5 && y >= 3 && y < 6;
      EXPECT_EQ(image.Pixel(x, y), inside ? tint : kBlack) << x << "," << y;
      EXPECT_EQ(image.Depth(x, y), kNoDepth);
    }
  }
}

TEST(Raster, FillBoxCoverageIsTheAreaCovered) {
  Image image(12, 8);
  image.Clear(kBlack);
  // Columns 1..3 covered 0.75, 1, 0.5; rows 2..4 covered 0.5, 1, 0.25.
  FillBox(image, 1.25, 2.5, 3.5, 4.25, kWhite);
  const double cx[3] = {0.75, 1, 0.5}, cy[3] = {0.5, 1, 0.25};
  for (int j = 0; j < 3; ++j) {
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(image.Pixel(1 + i, 2 + j).r, cx[i] * cy[j], 1e-6) << i << "," << j;
    }
  }
  EXPECT_NEAR(CoverageSum(image), 2.25 * 1.75, 1e-5);
  // Clipped to the image, and an empty box draws nothing.
  image.Clear(kBlack);
  FillBox(image, -3, -2, 2, 1, kWhite);
  EXPECT_NEAR(CoverageSum(image), 2, 1e-6);
  FillBox(image, 5, 5, 5, 7, kWhite);
  EXPECT_NEAR(CoverageSum(image), 2, 1e-6);
}

TEST(Raster, AxisAlignedLineCoverageIsExact) {
  Image image(100, 20);
  image.Clear(kBlack);
  // Width 2 centred on y = 10.5: rows 9..11 covered 0.5, 1, 0.5 away from the caps.
  DrawLine(image, {10, 10.5}, {90, 10.5}, 2, kWhite, 1, 1);
  EXPECT_FLOAT_EQ(image.Pixel(50, 9).r, 0.5f);
  EXPECT_FLOAT_EQ(image.Pixel(50, 10).r, 1.0f);
  EXPECT_FLOAT_EQ(image.Pixel(50, 11).r, 0.5f);
  EXPECT_FLOAT_EQ(image.Pixel(50, 8).r, 0.0f);
  EXPECT_FLOAT_EQ(image.Pixel(50, 12).r, 0.0f);
}

TEST(Raster, LineOnPixelEdgeGivesHalfCoverageEachSide) {
  Image image(40, 20);
  image.Clear(kBlack);
  DrawLine(image, {5, 10}, {35, 10}, 1, kWhite, 1, 1);  // y = 10 is between rows 9 and 10
  for (int x = 10; x < 30; ++x) {
    EXPECT_FLOAT_EQ(image.Pixel(x, 9).r, 0.5f) << x;
    EXPECT_FLOAT_EQ(image.Pixel(x, 10).r, 0.5f) << x;
    EXPECT_FLOAT_EQ(image.Pixel(x, 8).r, 0.0f) << x;
    EXPECT_FLOAT_EQ(image.Pixel(x, 11).r, 0.0f) << x;
  }
  // Same for a vertical line on a column edge.
  image.Clear(kBlack);
  DrawLine(image, {20, 2}, {20, 18}, 1, kWhite, 1, 1);
  EXPECT_FLOAT_EQ(image.Pixel(19, 10).r, 0.5f);
  EXPECT_FLOAT_EQ(image.Pixel(20, 10).r, 0.5f);
}

TEST(Raster, DotAreaIsPiRSquared) {
  Image image(64, 64);
  for (double r : {2.0, 5.25, 12.0}) {
    image.Clear(kBlack);
    DrawDot(image, {32.2, 31.7}, r, kWhite, 1);
    EXPECT_NEAR(CoverageSum(image), DiscArea(r), 0.02 * r) << "r " << r;
  }
}

TEST(Raster, LineIsSymmetricInItsEndsAndUnderMirroring) {
  Image ab(60, 60), ba(60, 60), mirrored(60, 60);
  ab.Clear(kBlack), ba.Clear(kBlack), mirrored.Clear(kBlack);
  DrawLine(ab, {10.25, 12.5}, {47.5, 40.75}, 3, kWhite, 1, 1);
  DrawLine(ba, {47.5, 40.75}, {10.25, 12.5}, 3, kWhite, 1, 1);
  DrawLine(mirrored, {60 - 10.25, 12.5}, {60 - 47.5, 40.75}, 3, kWhite, 1, 1);
  for (int y = 0; y < 60; ++y) {
    for (int x = 0; x < 60; ++x) {
      ASSERT_FLOAT_EQ(ab.Pixel(x, y).r, ba.Pixel(x, y).r) << x << "," << y;
      ASSERT_NEAR(ab.Pixel(x, y).r, mirrored.Pixel(59 - x, y).r, 1e-6) << x << "," << y;
    }
  }
}

TEST(Raster, DrawingMatchesCapsuleCoverageEverywhere) {
  // The row-span shortcut must not miss any pixel the capsule touches.
  Image image(50, 50);
  image.Clear(kBlack);
  const Vec2 a{3.3, 44.1}, b{46.2, 8.9};
  DrawLine(image, a, b, 4, kWhite, 1, 1);
  for (int y = 0; y < 50; ++y)
    for (int x = 0; x < 50; ++x)
      ASSERT_NEAR(image.Pixel(x, y).r, CapsuleCoverage({x + 0.5, y + 0.5}, a, b, 2), 1e-6);
}

TEST(Raster, ClipsAtTheImageEdgesAndKeepsNearestDepth) {
  Image image(20, 20);
  image.Clear(kBlack);
  DrawLine(image, {-100, -50}, {120, 70}, 3, kWhite, 5, 5);  // mostly outside
  DrawDot(image, {-3, 25}, 4, kWhite, 5);
  DrawLine(image, {0, 10.5}, {20, 10.5}, 1, {0.5f, 0.5f, 0.5f, 1}, 2, 2);
  EXPECT_EQ(image.Depth(10, 10), 2.0f);
  EXPECT_EQ(image.Depth(0, 0), kNoDepth);
}

TEST(Raster, DepthIsInterpolatedAlongTheLine) {
  Image image(110, 3);
  image.Clear(kBlack);
  DrawLine(image, {5, 1.5}, {105, 1.5}, 1, kWhite, 1, 3);
  EXPECT_NEAR(image.Depth(55, 1), 2.0f, 0.011f);  // pixel centre 55.5: t = 0.505
  EXPECT_NEAR(image.Depth(5, 1), 1.0f, 0.011f);
}

TEST(Raster, CoverageBlendsTowardsTheColour) {
  Image image(10, 10);
  image.Clear({0.2f, 0.2f, 0.2f, 1});
  DrawLine(image, {0, 5}, {10, 5}, 1, {1, 0, 0, 1}, 1, 1);  // on the row 4/5 edge: coverage 0.5
  const Rgba p = image.Pixel(5, 4);
  EXPECT_FLOAT_EQ(p.r, 0.6f);
  EXPECT_FLOAT_EQ(p.g, 0.1f);
  EXPECT_FLOAT_EQ(p.a, 1.0f);
}

TEST(Raster, SoftEllipseIsStrongestInTheMiddleAndLeavesDepth) {
  Image image(40, 20);
  image.Clear(kWhite);
  DrawSoftEllipse(image, {20, 10}, 15, 5, kBlack, 0.5f);
  EXPECT_NEAR(image.Pixel(19, 9).r, 0.5f, 0.02f);
  EXPECT_LT(image.Pixel(19, 9).r, image.Pixel(28, 9).r);
  EXPECT_FLOAT_EQ(image.Pixel(1, 1).r, 1.0f);
  EXPECT_EQ(image.Depth(19, 9), kNoDepth);
}

}  // namespace
}  // namespace dogwalk

namespace dogwalk {
namespace {

TEST(Image, WithoutDepthDrawsTheSameColours) {
  Image with(30, 30), without(30, 30, false);
  for (Image* image : {&with, &without}) {
    image->Clear({0, 0, 0, 1});
    DrawLine(*image, {3, 4}, {25, 27}, 3, {1, 1, 1, 1}, 2, 2);
  }
  EXPECT_FALSE(without.has_depth());
  EXPECT_EQ(without.Depth(14, 15), kNoDepth);
  EXPECT_EQ(with.Depth(14, 15), 2.0f);
  EXPECT_EQ(with.DenseRgba(), without.DenseRgba());
}

}  // namespace
}  // namespace dogwalk
