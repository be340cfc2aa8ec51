// ResolveRenderSettings from strings: the script's settings against the
// command line's, every refusal asserted verbatim with its position.
#include "dogwalk/app/render_settings.h"

#include <limits>
#include <string>

#include <gtest/gtest.h>

namespace dogwalk {
namespace {

Script Parse(std::string_view text) { return ParseScript(text, "scenes/walk.txt"); }

RenderSettings Resolve(std::string_view text, const RenderOverrides& o = {}) {
  return ResolveRenderSettings(Parse(text), o);
}

// The message of resolving `text` with `o`, "" when it resolves.
std::string Error(std::string_view text, const RenderOverrides& o = {}) {
  try {
    Resolve(text, o);
    return "";
  } catch (const InputError& e) {
    return e.what();
  }
}

const char* const kOk = "duration 1\n0 0\n1 1\n";

TEST(RenderSettingsTest, DefaultsComeFromTheScript) {
  const RenderSettings r = Resolve(kOk);
  EXPECT_EQ(r.fps, 30.0);
  EXPECT_EQ(r.frame_count, 30);
  EXPECT_EQ(r.width_px, 1280);
  EXPECT_EQ(r.height_px, 720);
  EXPECT_EQ(r.camera, CameraKind::kFollow);
  EXPECT_FALSE(r.hud);
  EXPECT_EQ(r.style, DrawStyle::kHull);
  EXPECT_EQ(r.format, ImageFormat::kPng);
  EXPECT_EQ(r.pattern, "out/walk/walk.####.png");
  EXPECT_EQ(r.line_width_px, 0.0);
}

TEST(RenderSettingsTest, ScriptSettingsAreUsed) {
  const RenderSettings r = Resolve(
      "duration 2\nfps 24\nsize 640x360\ncamera fixed\nhud on\nformat exr\n"
      "output o/a.%04d.exr\nstyle both\n");
  EXPECT_EQ(r.style, DrawStyle::kBoth);
  EXPECT_EQ(r.fps, 24.0);
  EXPECT_EQ(r.frame_count, 48);
  EXPECT_EQ(r.width_px, 640);
  EXPECT_EQ(r.height_px, 360);
  EXPECT_EQ(r.camera, CameraKind::kFixed);
  EXPECT_TRUE(r.hud);
  EXPECT_EQ(r.format, ImageFormat::kExr);
  EXPECT_EQ(r.pattern, "o/a.%04d.exr");
}

TEST(RenderSettingsTest, OptionsOverrideTheScript) {
  RenderOverrides o;
  o.fps = 10;
  o.size = "320x200";
  o.camera = CameraKind::kThreeQuarter;
  o.hud = true;
  o.output = "x/f.####.exr";
  o.line_width_px = 2.5;
  o.style = DrawStyle::kSkeleton;
  const RenderSettings r =
      Resolve("duration 2\nfps 24\nsize 640x360\ncamera fixed\nstyle both\n", o);
  EXPECT_EQ(r.style, DrawStyle::kSkeleton);
  EXPECT_EQ(r.fps, 10.0);
  EXPECT_EQ(r.frame_count, 20);
  EXPECT_EQ(r.width_px, 320);
  EXPECT_EQ(r.height_px, 200);
  EXPECT_EQ(r.camera, CameraKind::kThreeQuarter);
  EXPECT_TRUE(r.hud);
  EXPECT_EQ(r.format, ImageFormat::kExr);  // from the pattern's extension
  EXPECT_EQ(r.pattern, "x/f.####.exr");
  EXPECT_EQ(r.line_width_px, 2.5);
  RenderOverrides f;
  f.format = ImageFormat::kExr;
  EXPECT_EQ(Resolve(kOk, f).pattern, "out/walk/walk.####.exr");
}

TEST(RenderSettingsTest, BackgroundOptionOverridesTheScript) {
  EXPECT_EQ(Resolve(kOk).background, Background{});
  const std::string transparent = std::string("background transparent\n") + kOk;
  EXPECT_EQ(Resolve(transparent).background.kind, Background::Kind::kTransparent);
  RenderOverrides o;
  o.background = "#102030";
  EXPECT_EQ(Resolve(transparent, o).background,
            (Background{Background::Kind::kColor, {0x10, 0x20, 0x30}}));
  o.background = "default";
  EXPECT_EQ(Resolve(transparent, o).background, Background{});
  o.background = "transparent";
  EXPECT_EQ(Resolve(kOk, o).background.kind, Background::Kind::kTransparent);
  o.background = "#12345";
  EXPECT_EQ(Error(kOk, o),
            "--background: '#12345' is not a background; expected #rrggbb (an sRGB colour in "
            "hex, e.g. '#336699'), transparent or default");
  o.background = std::string(100, 'x');
  EXPECT_EQ(Error(kOk, o),
            "--background: '" + std::string(40, 'x') + "...' is not a background; expected "
            "#rrggbb (an sRGB colour in hex, e.g. '#336699'), transparent or default");
}

TEST(RenderSettingsTest, FpsOptionIsBounded) {
  const std::string expected = " is not a frame rate; expected a number from 0.01 to 1000";
  for (const auto& [fps, shown] :
       {std::pair<double, const char*>{0, "0"}, {0.001, "0.001"}, {1e-308, "1e-308"},
        {1000.5, "1000.5"}, {std::numeric_limits<double>::quiet_NaN(), "nan"},
        {std::numeric_limits<double>::infinity(), "inf"}}) {
    RenderOverrides o;
    o.fps = fps;
    EXPECT_EQ(Error(kOk, o), std::string("--fps: ") + shown + expected);
  }
  RenderOverrides low;
  low.fps = 0.01;
  EXPECT_EQ(Resolve(kOk, low).frame_count, 1);
}

// The frame limit applies to the fps that is used, the option's included.
TEST(RenderSettingsTest, FrameLimitAppliesAfterTheFpsOption) {
  RenderOverrides o;
  o.fps = 1000;
  EXPECT_EQ(Error("duration 12000\nfps 1\n", o),
            "--fps: duration 12000 s at 1000 fps is 12000000 frames, more than the "
            "10000000-frame limit");
  EXPECT_EQ(Resolve("duration 10000\nfps 1\n", o).frame_count, 10'000'000);
}

TEST(RenderSettingsTest, SizeOptionUsesTheScriptsSyntax) {
  const std::string expected = "' is not an image size; expected WIDTHxHEIGHT such as "
                               "1280x720, each side 1 to 16384 pixels";
  for (const char* bad : {"4294967360x1", "1280x+720", "1280x 720", "+1280x720", "0x0", "12xx",
                          "100000x100000"}) {
    RenderOverrides o;
    o.size = bad;
    EXPECT_EQ(Error(kOk, o), std::string("--size: '") + bad + expected);
  }
  RenderOverrides o;
  o.size = std::string(300, '9') + "x1";
  EXPECT_EQ(Error(kOk, o), "--size: '" + std::string(40, '9') + "..." + expected);
}

TEST(RenderSettingsTest, FrameAreaIsCapped) {
  EXPECT_EQ(Error("size 16384x16384\n" + std::string(kOk)),
            "scenes/walk.txt:1:6: 16384x16384 is 268435456 pixels; expected at most 33177600 "
            "(7680x4320)");
  RenderOverrides o;
  o.size = "7681x4320";
  EXPECT_EQ(Error(kOk, o),
            "--size: 7681x4320 is 33181920 pixels; expected at most 33177600 (7680x4320)");
  o.size = "7680x4320";
  EXPECT_EQ(Error(kOk, o), "");
}

TEST(RenderSettingsTest, LineWidthMustBeFiniteAndSane) {
  const std::string expected = " is not a line width; expected a number of pixels above 0 and "
                               "at most 256";
  for (const auto& [w, shown] : {std::pair<double, const char*>{0, "0"}, {-1, "-1"},
                                 {257, "257"}, {1e300, "1e+300"},
                                 {std::numeric_limits<double>::quiet_NaN(), "nan"}}) {
    RenderOverrides o;
    o.line_width_px = w;
    EXPECT_EQ(Error(kOk, o), std::string("--line-width: ") + shown + expected);
  }
}

// What render refused after check had passed: the same function decides now.
TEST(RenderSettingsTest, ScriptOutputPatternsRenderCannotWrite) {
  EXPECT_EQ(Error("output #\n" + std::string(kOk)),
            "scenes/walk.txt:1:8: output pattern '#' has no extension; expected a pattern "
            "ending in .png (dogwalk writes .png and .exr frames)");
  EXPECT_EQ(Error("output a.####.jpg\n" + std::string(kOk)),
            "scenes/walk.txt:1:8: output pattern 'a.####.jpg' ends in .jpg; expected a pattern "
            "ending in .png (dogwalk writes .png and .exr frames)");
  RenderOverrides o;
  o.format = ImageFormat::kPng;
  EXPECT_EQ(Error("output a.####.exr\n" + std::string(kOk), o),
            "scenes/walk.txt:1:8: output pattern 'a.####.exr' ends in .exr but the format is "
            "png; expected a pattern ending in .png");
  // The option replaces the script's pattern entirely.
  RenderOverrides out;
  out.output = "b.####.png";
  EXPECT_EQ(Resolve("output a.####.jpg\n" + std::string(kOk), out).pattern, "b.####.png");
}

}  // namespace
}  // namespace dogwalk
