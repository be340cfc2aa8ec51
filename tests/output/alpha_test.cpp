// A transparent background (docs/render.md, "Background and alpha"): the
// frame is premultiplied RGBA, and laid over the default colour it is the
// opaque frame, HUD text and semi-transparent shadow and grid included; PNG
// frames store it as straight 8-bit RGBA.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include "dogwalk/output/frame_writer.h"
#include "dogwalk/output/srgb.h"
#include "dogwalk/output/text.h"
#include "dogwalk/render/camera.h"
#include "dogwalk/render/frame_painter.h"
#include "render/stick_dog.h"
#include "test_util.h"

namespace dogwalk {
namespace {

constexpr int kW = 320, kH = 180;

// Frame 7 of the trotting stick dog, with the HUD, over `background`.
Image Paint(CameraKind kind, Rgba background) {
  const testing::StickDog dog(30, 2.0);
  const Camera camera = MakeCamera(kind, FramingOf(dog.PoseAt(0)), dog.TravelM(7), 0, kW, kH);
  FrameStyle style = DefaultStyle(kH);
  style.background = background;
  Image image(kW, kH, /*with_depth=*/false);
  FramePainter(dog.skeleton(), dog.hull()).Paint(dog.PoseAt(7).world_m, camera, style, image);
  DrawText(image, 4, 14, "t 0.23 s   2.00 m/s   trot", 10, style.center);
  return image;
}

TEST(AlphaTest, PremultipliedToStraightSrgb8) {
  const float px[] = {0, 0, 0, 0,             // nothing: all zero
                      0.1f, 0.2f, 0.4f, 0.5f,  // half covered: colour 0.2, 0.4, 0.8
                      0.3f, 0.6f, 0.9f, 1,     // opaque: as LinearToSrgb8
                      0.5f, 0.5f, 0.5f, 0.25f, // over-bright after dividing: clamps to 255
                      0.1f, 0.1f, 0.1f, -1,    // alpha below 0: all zero
                      1e-3f, 1e-3f, 1e-3f, 1.5e-3f};  // alpha rounds to code 0: all zero
  uint8_t out[24];
  PremultipliedToSrgb8Rgba(px, out);
  const std::vector<int> got(out, out + 24);
  const std::vector<int> want{0, 0, 0, 0,
                              LinearToSrgb8(0.2f), LinearToSrgb8(0.4f), LinearToSrgb8(0.8f), 128,
                              LinearToSrgb8(0.3f), LinearToSrgb8(0.6f), LinearToSrgb8(0.9f), 255,
                              255, 255, 255, 64,
                              0, 0, 0, 0,
                              0, 0, 0, 0};
  EXPECT_EQ(got, want);
}

// The unit test of the "done when": transparent composited over the
// default colour equals the opaque render, to within 8-bit rounding.
TEST(AlphaTest, TransparentOverTheDefaultColourIsTheOpaqueFrame) {
  const Rgba bg = FrameStyle{}.background;
  for (CameraKind kind : {CameraKind::kFollow, CameraKind::kThreeQuarter}) {
    SCOPED_TRACE(static_cast<int>(kind));
    const Image opaque = Paint(kind, bg);
    const Image clear = Paint(kind, {0, 0, 0, 0});
    int edges = 0, largest_code_step = 0;
    double largest_linear = 0;
    for (int y = 0; y < kH; ++y) {
      for (int x = 0; x < kW; ++x) {
        const Rgba o = opaque.Pixel(x, y), t = clear.Pixel(x, y);
        ASSERT_GE(t.a, 0.0f);
        ASSERT_LE(t.a, 1.0f);
        // Premultiplied: no channel above alpha (1e-6: float rounding).
        ASSERT_LE(std::max({t.r, t.g, t.b}), t.a + 1e-6f) << x << "," << y;
        if (t.a > 0 && t.a < 1) ++edges;
        const float comp[3] = {t.r + (1 - t.a) * bg.r, t.g + (1 - t.a) * bg.g,
                               t.b + (1 - t.a) * bg.b};
        const float want[3] = {o.r, o.g, o.b};
        for (int c = 0; c < 3; ++c) {
          largest_linear = std::max(largest_linear, double(std::abs(comp[c] - want[c])));
          largest_code_step = std::max(
              largest_code_step, std::abs(LinearToSrgb8(comp[c]) - LinearToSrgb8(want[c])));
        }
      }
    }
    EXPECT_EQ(clear.Pixel(kW - 1, 0), (Rgba{0, 0, 0, 0}));  // nothing drawn: A = 0
    EXPECT_GT(edges, 500);  // anti-aliased edges, the shadow, the grid, the HUD
    EXPECT_LT(largest_linear, 1e-5);
    EXPECT_LE(largest_code_step, 1);
  }
}

// The shadow is black at its opacity: over nothing it is a grey-free layer,
// colour 0 and alpha = the shadow's, so laid over any plate it darkens it.
TEST(AlphaTest, ShadowIsABlackSemiTransparentLayer) {
  const Image clear = Paint(CameraKind::kThreeQuarter, {0, 0, 0, 0});
  const testing::StickDog dog(30, 2.0);
  const Camera camera =
      MakeCamera(CameraKind::kThreeQuarter, FramingOf(dog.PoseAt(0)), dog.TravelM(7), 0, kW, kH);
  // The shadow's centre, on the ground below the body's middle.
  const Pose pose = dog.PoseAt(7);
  double lo = pose.world_m[0].x, hi = lo;
  for (const Vec3& p : pose.world_m) lo = std::min(lo, p.x), hi = std::max(hi, p.x);
  const Vec2 c = camera.ToPixel({(lo + hi) / 2, 0, 0});
  // Around the centre, pixels only the shadow covers: black, at most the
  // shadow's opacity, which they nearly reach where it is darkest.
  bool found = false;
  float darkest = 0;
  for (int dy = -6; dy <= 6; ++dy) {
    for (int dx = -20; dx <= 20; ++dx) {
      const Rgba p = clear.Pixel(static_cast<int>(c.x) + dx, static_cast<int>(c.y) + dy);
      if (p.r == 0 && p.g == 0 && p.b == 0 && p.a > 0) {
        found = true;
        darkest = std::max(darkest, p.a);
      }
    }
  }
  EXPECT_LE(darkest, FrameStyle{}.shadow_opacity + 1e-6f);
  EXPECT_GT(darkest, 0.8f * FrameStyle{}.shadow_opacity);
  EXPECT_TRUE(found) << "no shadow-only pixel near " << c.x << "," << c.y;
}

// PNG stores straight alpha: the file's colour is the premultiplied colour
// divided by alpha, and laid back over the default colour it is the opaque
// PNG within two codes (8-bit colour and 8-bit alpha each round once).
TEST(AlphaTest, TransparentPngIsStraightRgbaAndCompositesBackToTheOpaqueFrame) {
  testing::TempDir dir;
  const Rgba bg = FrameStyle{}.background;
  const Image clear = Paint(CameraKind::kFollow, {0, 0, 0, 0});
  const Image opaque = Paint(CameraKind::kFollow, bg);
  FrameWriter writer({ImageFormat::kPng, 1});
  const std::string clear_path = (dir.path() / "clear.png").string();
  const std::string opaque_path = (dir.path() / "opaque.png").string();
  writer.Write(clear, {}, clear_path);
  writer.Write(opaque, {}, opaque_path);
  // Leave alpha as stored (OpenImageIO would otherwise premultiply on reading).
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  OIIO::ImageBuf png(clear_path, 0, 0, nullptr, &config), ref(opaque_path);
  ASSERT_TRUE(png.read(0, 0, true, OIIO::TypeDesc::UINT8)) << png.geterror();
  ASSERT_TRUE(ref.read(0, 0, true, OIIO::TypeDesc::UINT8)) << ref.geterror();
  ASSERT_EQ(png.spec().nchannels, 4);
  ASSERT_EQ(ref.spec().nchannels, 3);
  std::vector<uint8_t> rgba(kW * kH * 4), rgb(kW * kH * 3);
  png.get_pixels(OIIO::ROI(0, kW, 0, kH, 0, 1, 0, 4), OIIO::TypeDesc::UINT8, rgba.data());
  ref.get_pixels(OIIO::ROI(0, kW, 0, kH, 0, 1, 0, 3), OIIO::TypeDesc::UINT8, rgb.data());
  int edges = 0, largest = 0;
  for (int i = 0; i < kW * kH; ++i) {
    const Rgba t = clear.Pixel(i % kW, i / kW);
    const uint8_t* p = &rgba[i * 4];
    ASSERT_EQ(p[3], static_cast<int>(std::lround(t.a * 255))) << i;
    if (p[3] == 0) {
      ASSERT_EQ(p[0] + p[1] + p[2], 0) << i;
      continue;
    }
    if (p[3] < 255) ++edges;
    const float a = p[3] / 255.0f;
    const float bgc[3] = {bg.r, bg.g, bg.b};
    for (int c = 0; c < 3; ++c) {
      const double comp = SrgbToLinear(p[c] / 255.0) * a + (1 - a) * bgc[c];
      largest = std::max(largest, std::abs(LinearToSrgb8(static_cast<float>(comp)) - rgb[i * 3 + c]));
    }
  }
  EXPECT_GT(edges, 300);
  EXPECT_LE(largest, 2);
}

}  // namespace
}  // namespace dogwalk
