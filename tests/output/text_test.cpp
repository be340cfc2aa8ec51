// The HUD text is drawn into a copy of the pixels around it and copied back
// into the sparse frame; the result must be what OpenImageIO's render_text
// gives on the whole frame, including text running off an edge.
#include <gtest/gtest.h>
#include <algorithm>
#include <cstdlib>
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include "dogwalk/output/text.h"
#include "dogwalk/render/raster.h"

namespace dogwalk {
namespace {

TEST(HudText, MatchesRenderTextOnTheWholeFrame) {
  struct Case {
    int x, y, size_px;
  };
  for (const Case& c : {Case{16, 48, 32}, Case{5, 14, 9}, Case{300, 20, 24}, Case{-10, 190, 40}}) {
    Image image(360, 200);
    image.Clear({0.83f, 0.81f, 0.76f, 1});
    DrawLine(image, {0, 30}, {359, 60}, 3, {0.2f, 0.06f, 0.015f, 1}, 2, 2);  // under the text
    std::vector<float> dense = image.DenseRgba();
    OIIO::ImageBuf whole(OIIO::ImageSpec(360, 200, 4, OIIO::TypeDesc::FLOAT), dense.data());
    const Rgba color{0.035f, 0.025f, 0.02f, 1};
    const float rgba[4] = {color.r, color.g, color.b, color.a};
    const std::string text = "t 12.47 s   6.50 m/s   to gallop";
    ASSERT_TRUE(OIIO::ImageBufAlgo::render_text(whole, c.x, c.y, text, c.size_px, kHudFontPath,
                                                rgba, OIIO::ImageBufAlgo::TextAlignX::Left,
                                                OIIO::ImageBufAlgo::TextAlignY::Baseline, 0, {}, 1));
    DrawText(image, c.x, c.y, text, c.size_px, color);
    const std::vector<float> got = image.DenseRgba();
    size_t changed = 0, differ = 0;
    const std::vector<float> before = [&] {
      Image plain(360, 200);
      plain.Clear({0.83f, 0.81f, 0.76f, 1});
      DrawLine(plain, {0, 30}, {359, 60}, 3, {0.2f, 0.06f, 0.015f, 1}, 2, 2);
      return plain.DenseRgba();
    }();
    for (size_t i = 0; i < got.size(); ++i) {
      changed += got[i] != before[i];
      differ += got[i] != dense[i];
    }
    EXPECT_GT(changed, 100u) << c.x << "," << c.y;  // some text was drawn
    EXPECT_EQ(differ, 0u) << c.x << "," << c.y;
  }
}

// MeasureText is OpenImageIO's text_size box; aligned text ends (kRight) or
// is centred (kCenter) on the pen position, measured on the drawn ink.
TEST(HudText, MeasureAndAlignMatchTheDrawnText) {
  const std::string text = "LF_j2 withers";
  const TextBox box = MeasureText(text, 14);
  const OIIO::ROI roi = OIIO::ImageBufAlgo::text_size(text, 14, kHudFontPath);
  EXPECT_EQ(box.x0, roi.xbegin);
  EXPECT_EQ(box.x1, roi.xend);
  EXPECT_EQ(box.y0, roi.ybegin);
  EXPECT_EQ(box.y1, roi.yend);
  EXPECT_EQ(MeasureText("", 14).width(), 0);
  for (TextAlign align : {TextAlign::kLeft, TextAlign::kCenter, TextAlign::kRight}) {
    Image image(300, 60);
    image.Clear({0, 0, 0, 0});
    const int x = AlignedTextX(text, 14, 150, align);
    DrawText(image, x, 40, text, 14, {1, 1, 1, 1});
    int ink0 = 300, ink1 = 0;
    for (int py = 0; py < 60; ++py) {
      for (int px = 0; px < 300; ++px) {
        if (image.Pixel(px, py).a <= 0) continue;
        ink0 = std::min(ink0, px), ink1 = std::max(ink1, px + 1);
        EXPECT_GE(px, x + box.x0);
        EXPECT_LT(px, x + box.x1);
        EXPECT_GE(py, 40 + box.y0);
        EXPECT_LT(py, 40 + box.y1);
      }
    }
    ASSERT_LT(ink0, ink1);
    // The box is one pixel wider than the bitmaps on the right (text_size's rule).
    if (align == TextAlign::kLeft) EXPECT_LE(std::abs(ink0 - (150 + box.x0)), 1);
    if (align == TextAlign::kRight) EXPECT_LE(std::abs(ink1 - 150), 2);
    if (align == TextAlign::kCenter) EXPECT_LE(std::abs((ink0 + ink1) / 2 - 150), 2);
  }
}

}  // namespace
}  // namespace dogwalk
