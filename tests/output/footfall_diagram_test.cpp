#include "dogwalk/output/footfall_diagram.h"

#include <gtest/gtest.h>

#include <OpenImageIO/imagebuf.h>

#include <array>
#include <cmath>
#include <numbers>
#include <filesystem>

#include "cli/run_binary.h"
#include "dogwalk/app/animation.h"
#include "dogwalk/common/text_file.h"
#include "dogwalk/gait/gait_timeline.h"
#include "gait/gait_test_util.h"
#include "test_util.h"

namespace dogwalk {
namespace {

using testing::Timeline;

// scenes/demo.txt's timeline.
const GaitTimeline& Demo() {
  static const GaitTimeline tl =
      Timeline(SpeedCurve(testing::DemoScript().keys), testing::DemoScript().DurationS());
  return tl;
}

const uint8_t* Pixel(const RgbImage& image, int x, int y) {
  return &image.rgb[(static_cast<size_t>(y) * image.width + x) * 3];
}

TEST(FootfallDiagram, EveryStanceIsFilledAndEverySwingIsNot) {
  FootfallDiagramOptions options;
  const RgbImage image = DrawFootfallDiagram(Demo(), options);
  const FootfallLayout l = LayoutFootfallDiagram(Demo(), options);
  ASSERT_EQ(image.width, 1600);
  ASSERT_EQ(image.height, l.height_px);
  int checked = 0;
  for (int i = 0; i < kLegCount; ++i) {
    const auto& segs = Demo().segments(static_cast<Leg>(i));
    const int y = l.bar_top_px[i] + 2;  // inside the bar, away from the centre line
    for (int x = l.plot_left_px; x < l.plot_right_px; ++x) {
      const double t0 = l.start_s + (x - l.plot_left_px) * (l.end_s - l.start_s) /
                                        (l.plot_right_px - l.plot_left_px);
      const double t1 = t0 + (l.end_s - l.start_s) / (l.plot_right_px - l.plot_left_px);
      // Skip columns a segment boundary crosses: they are blended.
      bool crossed = false;
      bool stance = false;
      for (const LegSegment& s : segs) {
        if (s.start_s > t0 && s.start_s < t1) crossed = true;
        if (s.start_s <= t0 && t1 <= s.end_s) stance = s.stance;
      }
      // and the 1 px interval boundary lines.
      for (const GaitInterval& g : Demo().intervals()) {
        if (std::abs(l.XOfTime(g.start_s) - x) < 1.5) crossed = true;
      }
      if (crossed) continue;
      const uint8_t* p = Pixel(image, x, y);
      if (stance) {
        EXPECT_LT(p[0] + p[1] + p[2], 3 * 60) << "leg " << i << " x " << x;
      } else {
        EXPECT_GT(p[0] + p[1] + p[2], 3 * 170) << "leg " << i << " x " << x;
      }
      ++checked;
    }
  }
  EXPECT_GT(checked, 4 * 1400);
}

TEST(FootfallDiagram, GaitIntervalsAreTintedUnderTheBars) {
  FootfallDiagramOptions options;
  const RgbImage image = DrawFootfallDiagram(Demo(), options);
  const FootfallLayout l = LayoutFootfallDiagram(Demo(), options);
  auto tint_at = [&](double t) {
    const uint8_t* p = Pixel(image, static_cast<int>(l.XOfTime(t)), l.names_top_px + 2);
    return std::array<int, 3>{p[0], p[1], p[2]};
  };
  // walk is greenish, trot bluish, gallop orange, stand grey.
  const auto walk = tint_at(3.0), trot = tint_at(7.0), gallop = tint_at(10.5), stand = tint_at(0.5);
  EXPECT_GT(walk[1], walk[0] + 10);
  EXPECT_GT(trot[2], trot[0] + 10);
  EXPECT_GT(gallop[0], gallop[2] + 30);
  EXPECT_EQ(stand[0], stand[1]);
  EXPECT_EQ(stand[1], stand[2]);
}

// A turning script's strip: every column filled from the zero row by the
// turn rate at its middle time, up in the left turn's colour, down in the
// right's; a straight script's diagram keeps its size and has no strip.
TEST(FootfallDiagram, ATurningScriptsStripShowsItsRateLeftUpAndRightDown) {
  const std::string path = DOGWALK_SOURCE_DIR "/scenes/figure-eight.txt";
  const Animation a = Animation::Load(ParseScript(ReadTextFile(path), path));
  const SpeedCurve turn = TurnCurve(a.script());
  FootfallDiagramOptions options;
  options.turn_radps = &turn;
  const FootfallLayout l = LayoutFootfallDiagram(a.timeline(), options);
  const FootfallLayout straight = LayoutFootfallDiagram(a.timeline(), FootfallDiagramOptions{});
  EXPECT_EQ(straight.turn_top_px, 0);
  EXPECT_EQ(straight.turn_bottom_px, 0);
  EXPECT_EQ(straight.height_px, 470);
  EXPECT_EQ(l.height_px, straight.height_px + 72);
  EXPECT_GT(l.turn_top_px, straight.speed_bottom_px);
  EXPECT_GT(l.axis_y_px, l.turn_bottom_px);
  // 1.3333 rad/s = 76.4 deg/s: the scale is 90 deg/s to half the strip.
  const int half = (l.turn_bottom_px - l.turn_top_px) / 2;
  EXPECT_NEAR(l.turn_px_per_radps, half / (90 * std::numbers::pi / 180), 1e-12);
  const RgbImage image = DrawFootfallDiagram(a.timeline(), options);
  ASSERT_EQ(image.height, l.height_px);
  const int zero = (l.turn_top_px + l.turn_bottom_px) / 2;
  const auto is = [](const uint8_t* p, std::array<int, 3> want) {
    return std::abs(p[0] - want[0]) <= 2 && std::abs(p[1] - want[1]) <= 2 &&
           std::abs(p[2] - want[2]) <= 2;
  };
  const std::array<int, 3> left{41, 140, 128}, right{204, 102, 41};  // sRGB bytes of the colours
  const int plot_w = l.plot_right_px - l.plot_left_px;
  int lefts = 0, rights = 0;
  for (int x = 0; x < plot_w; ++x) {
    const double t0 = l.start_s + (l.end_s - l.start_s) * x / plot_w;
    const double t1 = l.start_s + (l.end_s - l.start_s) * (x + 1) / plot_w;
    const int h = static_cast<int>(std::lround(turn.SpeedAt(0.5 * (t0 + t1)) * l.turn_px_per_radps));
    const int px = l.plot_left_px + x;
    if (h > 0) {
      ++lefts;
      EXPECT_TRUE(is(Pixel(image, px, zero - h), left)) << x;
      EXPECT_TRUE(is(Pixel(image, px, zero - 1), left)) << x;
      EXPECT_FALSE(is(Pixel(image, px, zero - h - 1), left)) << x;
    } else if (h < 0) {
      ++rights;
      EXPECT_TRUE(is(Pixel(image, px, zero - h), right)) << x;
      EXPECT_TRUE(is(Pixel(image, px, zero + 1), right)) << x;
      EXPECT_FALSE(is(Pixel(image, px, zero - h + 1), right)) << x;
    } else {
      EXPECT_FALSE(is(Pixel(image, px, zero - 1), left)) << x;
      EXPECT_FALSE(is(Pixel(image, px, zero + 1), right)) << x;
    }
  }
  // A lap each way: 4.4 s of left turn and 4.4 s of right in 13 s.
  EXPECT_GT(lefts, plot_w / 4);
  EXPECT_GT(rights, plot_w / 4);
}

TEST(FootfallDiagram, IsDeterministic) {
  FootfallDiagramOptions options;
  options.start_s = 4;
  options.end_s = 10;
  options.width_px = 900;
  EXPECT_EQ(DrawFootfallDiagram(Demo(), options).rgb, DrawFootfallDiagram(Demo(), options).rgb);
}

TEST(FootfallDiagram, AMissingFontIsAClearError) {
  FootfallDiagramOptions options;
  options.font_path = "/nonexistent/DejaVuSans.ttf";
  try {
    DrawFootfallDiagram(Demo(), options);
    FAIL() << "no error";
  } catch (const OutputError& e) {
    EXPECT_STREQ(e.what(),
                 "the diagram font /nonexistent/DejaVuSans.ttf is missing; install the "
                 "fonts-dejavu-core package (scripts/setup.sh does)");
  }
}

TEST(FootfallDiagram, WritesAPngWholeWithNoTemporaryLeft) {
  dogwalk::testing::TempDir dir;
  const std::string path = (dir.path() / "f.png").string();
  WriteFootfallDiagram(Demo(), {}, path, OutputRules{});
  OIIO::ImageBuf buf(path);
  ASSERT_TRUE(buf.read()) << buf.geterror();
  EXPECT_EQ(buf.spec().width, 1600);
  EXPECT_EQ(buf.spec().nchannels, 3);
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path()),
                          std::filesystem::directory_iterator()),
            1);
  EXPECT_THROW(WriteFootfallDiagram(Demo(), {}, (dir.path() / "no/f.png").string(), OutputRules{}),
               OutputError);
  EXPECT_THROW(WriteFootfallDiagram(Demo(), {}, path, OutputRules{}), OutputError);  // exists
}

TEST(DiagramCli, WritesThePngAndRefusesBadInput) {
  dogwalk::testing::TempDir dir;
  const std::string path = (dir.path() / "d.png").string();
  auto r = dogwalk::testing::RunDogwalk({"diagram", "scenes/demo.txt", "-o", path});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_TRUE(std::filesystem::exists(path));

  const std::string other = (dir.path() / "e.png").string();
  r = dogwalk::testing::RunDogwalk(
      {"diagram", "scenes/demo.txt", "-o", other, "--start", "5", "--end", "2"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err,
            "--start: the time range 5 .. 2 s is empty; --start must be >= 0 and below --end\n");
  const std::string bad = dir.Write("bad.txt", "0 0\n1 x\n");
  r = dogwalk::testing::RunDogwalk({"diagram", bad, "-o", other});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_FALSE(std::filesystem::exists(other));
  r = dogwalk::testing::RunDogwalk({"diagram", "scenes/demo.txt", "-o", "/nonexistent-dir/d.png"});
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_EQ(r.err, "dogwalk: cannot write /nonexistent-dir/d.png: No such file or directory\n");
}

}  // namespace
}  // namespace dogwalk
