// The HUD text is drawn into a copy of the pixels around it and copied back
// into the sparse frame; the result must be what OpenImageIO's render_text
// gives on the whole frame, including text running off an edge.
#include <gtest/gtest.h>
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

}  // namespace
}  // namespace dogwalk
