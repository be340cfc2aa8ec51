// The speed-script parser, from strings only. Every message is asserted
// verbatim with its position (docs/script-format.md lists them).
#include <gtest/gtest.h>

#include <chrono>
#include <string>

#include "dogwalk/script/script.h"

namespace dogwalk {
namespace {

// Every diagnostic of parsing `text` as walk.txt, one per line; "" if it parses.
std::string Errors(std::string_view text) {
  try {
    ParseScript(text, "walk.txt");
    return "";
  } catch (const InputError& e) {
    return e.what();
  }
}

Script Parse(std::string_view text) { return ParseScript(text, "walk.txt"); }

TEST(ParserTest, AcceptsTheIssueCoreExactly) {
  const Script s = Parse(
      "# comments start with '#'; blank lines are ignored\n"
      "duration 12        # seconds; default: the time of the last keyframe\n"
      "fps 30             # default 30 (the method's 1/30 s)\n"
      "size 1280x720      # output size, default 1280x720\n"
      "0     0            # keyframe: time (s) and speed (m/s)\n"
      "1.5s  1.0m/s       # units may be written\n"
      "6     2.5\n");
  EXPECT_EQ(s.path, "walk.txt");
  EXPECT_TRUE(s.duration_s.set);
  EXPECT_EQ(s.duration_s.value, 12.0);
  EXPECT_EQ(s.duration_s.loc.line, 2);
  EXPECT_EQ(s.duration_s.loc.column, 10);
  EXPECT_EQ(s.fps.value, 30.0);
  EXPECT_TRUE(s.fps.set);
  EXPECT_EQ(s.width.value, 1280);
  EXPECT_EQ(s.height.value, 720);
  ASSERT_EQ(s.keys.size(), 3u);
  EXPECT_EQ(s.keys[0].time_s, 0.0);
  EXPECT_EQ(s.keys[0].speed_mps, 0.0);
  EXPECT_EQ(s.keys[1].time_s, 1.5);
  EXPECT_EQ(s.keys[1].speed_mps, 1.0);
  EXPECT_EQ(s.keys[2].time_s, 6.0);
  EXPECT_EQ(s.keys[2].speed_mps, 2.5);
  EXPECT_EQ(s.Loc(s.keys[1].at).file, "walk.txt");
  EXPECT_EQ(s.keys[1].at.line, 6);
  EXPECT_EQ(s.keys[1].at.column, 1);
  EXPECT_EQ(s.keys[2].to_next, Segment::kLinear);
  EXPECT_EQ(s.DurationS(), 12.0);
  EXPECT_EQ(s.FrameCount(), 360);
}

TEST(ParserTest, DefaultsWhenNothingIsSet) {
  const Script s = Parse("0 0\n4 1\n");
  EXPECT_FALSE(s.duration_s.set);
  EXPECT_EQ(s.DurationS(), 4.0);  // the last key's time
  EXPECT_EQ(s.fps.value, 30.0);
  EXPECT_FALSE(s.fps.set);
  EXPECT_EQ(s.fps.loc.file, "");
  EXPECT_EQ(s.width.value, 1280);
  EXPECT_EQ(s.height.value, 720);
  EXPECT_EQ(s.camera.value, CameraKind::kFollow);
  EXPECT_EQ(s.format.value, ImageFormat::kPng);
  EXPECT_FALSE(s.output_pattern.set);
  EXPECT_FALSE(s.dog_path.set);
  EXPECT_FALSE(s.hud.value);
  EXPECT_EQ(s.FrameCount(), 120);
}

TEST(ParserTest, TimeAndSpeedUnitsAttachedOrSeparate) {
  const Script s = Parse(
      "0 0\n"
      "500ms 3.6km/h\n"
      "1s 1mph\n"
      "1.5 s 2 m/s\n"
      "2000 ms 7.2 km/h\n"
      "0.05min 10 mph\n"
      "4e0 +1.5e0\n");
  ASSERT_EQ(s.keys.size(), 7u);
  EXPECT_EQ(s.keys[1].time_s, 0.5);
  EXPECT_DOUBLE_EQ(s.keys[1].speed_mps, 1.0);
  EXPECT_EQ(s.keys[2].time_s, 1.0);
  EXPECT_DOUBLE_EQ(s.keys[2].speed_mps, 0.44704);
  EXPECT_EQ(s.keys[3].time_s, 1.5);
  EXPECT_EQ(s.keys[3].speed_mps, 2.0);
  EXPECT_EQ(s.keys[4].time_s, 2.0);
  EXPECT_DOUBLE_EQ(s.keys[4].speed_mps, 2.0);
  EXPECT_DOUBLE_EQ(s.keys[5].time_s, 3.0);
  EXPECT_DOUBLE_EQ(s.keys[5].speed_mps, 4.4704);
  EXPECT_EQ(s.keys[6].time_s, 4.0);
  EXPECT_EQ(s.keys[6].speed_mps, 1.5);
  EXPECT_EQ(Parse("duration 1.5min\n").DurationS(), 90.0);
  EXPECT_EQ(Parse("duration 250 ms\n").DurationS(), 0.25);
}

TEST(ParserTest, SegmentWords) {
  const Script s = Parse("0 0 ease\n1 1 hold\n2 1 linear\n3 2 ease # comment\n");
  ASSERT_EQ(s.keys.size(), 4u);
  EXPECT_EQ(s.keys[0].to_next, Segment::kEase);
  EXPECT_EQ(s.keys[1].to_next, Segment::kHold);
  EXPECT_EQ(s.keys[2].to_next, Segment::kLinear);
  EXPECT_EQ(s.keys[3].to_next, Segment::kEase);
  EXPECT_EQ(Parse("0 1.0m/s ease\n1 2\n").keys[0].to_next, Segment::kEase);
}

TEST(ParserTest, EveryCameraName) {
  for (int k = 0; k < kCameraKindCount; ++k) {
    const auto kind = static_cast<CameraKind>(k);
    const Script s = ParseScript("camera " + std::string(CameraName(kind)) + "\n0 1\n2 1\n", "c.txt");
    EXPECT_EQ(s.camera.value, kind) << CameraName(kind);
    EXPECT_TRUE(s.camera.set);
  }
}

TEST(ParserTest, EverySetting) {
  const Script s = ParseScript(
      "duration 10s\n"
      "fps 29.97\n"
      "size 640x360\n"
      "camera three-quarter\n"
      "format exr\n"
      "output out/x/x.%04d.exr\n"
      "dog ../dogs/small.dog\n"
      "hud on\n"
      "0 1\n",
      "scenes/sub/x.txt");
  EXPECT_EQ(s.duration_s.value, 10.0);
  EXPECT_EQ(s.fps.value, 29.97);
  EXPECT_EQ(s.width.value, 640);
  EXPECT_EQ(s.height.value, 360);
  EXPECT_EQ(s.camera.value, CameraKind::kThreeQuarter);
  EXPECT_EQ(s.format.value, ImageFormat::kExr);
  EXPECT_EQ(s.output_pattern.value, "out/x/x.%04d.exr");
  EXPECT_EQ(s.output_pattern.loc.line, 6);
  EXPECT_EQ(s.output_pattern.loc.column, 8);
  EXPECT_EQ(s.dog_path.value, "scenes/dogs/small.dog");  // relative to the script's folder
  EXPECT_EQ(s.dog_path.loc.column, 5);
  EXPECT_TRUE(s.hud.value);
  EXPECT_EQ(s.FrameCount(), 300);  // ceil(299.7)
  EXPECT_EQ(Parse("camera fixed\n0 1\n1 1\n").camera.value, CameraKind::kFixed);
  EXPECT_EQ(Parse("camera follow\n0 1\n1 1\n").camera.value, CameraKind::kFollow);
  EXPECT_FALSE(Parse("hud off\n0 1\n1 1\n").hud.value);
  EXPECT_TRUE(Parse("hud off\n0 1\n1 1\n").hud.set);
  EXPECT_EQ(ParseScript("dog /abs/d.dog\n0 1\n1 1\n", "s/x.txt").dog_path.value, "/abs/d.dog");
  EXPECT_EQ(ParseScript("dog d.dog\n0 1\n1 1\n", "x.txt").dog_path.value, "d.dog");
}

TEST(ParserTest, BackgroundColourTransparentOrDefault) {
  const Script colour = Parse("background #3366Cc   # a comment\n0 1\n1 1\n");
  EXPECT_TRUE(colour.background.set);
  EXPECT_EQ(colour.background.loc.line, 1);
  EXPECT_EQ(colour.background.loc.column, 12);
  EXPECT_EQ(colour.background.value,
            (Background{Background::Kind::kColor, {0x33, 0x66, 0xCC}}));
  EXPECT_EQ(BackgroundName(colour.background.value), "#3366cc");
  EXPECT_EQ(Parse("background transparent\n0 1\n1 1\n").background.value.kind,
            Background::Kind::kTransparent);
  const Script unset = Parse("0 1\n1 1\n");
  EXPECT_FALSE(unset.background.set);
  EXPECT_EQ(unset.background.value.kind, Background::Kind::kDefault);
  Background b{Background::Kind::kColor, {1, 2, 3}};
  EXPECT_TRUE(ParseBackground("default", &b));
  EXPECT_EQ(b, Background{});
  EXPECT_TRUE(ParseBackground("#000000", &b));
  EXPECT_EQ(b, (Background{Background::Kind::kColor, {0, 0, 0}}));
  EXPECT_TRUE(ParseBackground("#FFfFff", &b));
  EXPECT_EQ(b, (Background{Background::Kind::kColor, {255, 255, 255}}));
  for (const char* bad : {"", "Transparent", "#fff", "#0x1234", "#12345", "#1234567", "# 12345",
                          "#+12345", "ffffff"}) {
    EXPECT_FALSE(ParseBackground(bad, &b)) << bad;
    EXPECT_EQ(b, (Background{Background::Kind::kColor, {255, 255, 255}})) << bad;  // untouched
  }
}

TEST(ParserTest, OutputPatternMayStartWithHashes) {
  const Script s = Parse("output ####.png   # the frame number is the whole name\n0 0\n1 1\n");
  EXPECT_EQ(s.output_pattern.value, "####.png");
  EXPECT_EQ(Parse("output a/b.%d.png\n0 0\n1 1\n").output_pattern.value, "a/b.%d.png");
}

TEST(ParserTest, CrlfAndTabsAndNoFinalNewline) {
  const Script s = Parse("duration 3\r\n\r\n# c\r\n0\t0\r\n2 1.5m/s ease\r\n3 1");
  EXPECT_EQ(s.duration_s.value, 3.0);
  ASSERT_EQ(s.keys.size(), 3u);
  EXPECT_EQ(s.keys[1].to_next, Segment::kEase);
  EXPECT_EQ(Errors("fps x\r\n0 0\r\n1 1\r\n"), "walk.txt:1:5: fps must be a number of frames per second, got 'x'");
}

TEST(ParserTest, SettingsOnlyIsStandingStill) {
  const Script s = Parse("duration 2\n");
  EXPECT_TRUE(s.keys.empty());
  EXPECT_EQ(s.FrameCount(), 60);
}

TEST(ParserTest, KeyAtTheDurationIsAllowed) {
  EXPECT_EQ(Errors("duration 2\n0 0\n2 1\n"), "");
}

TEST(ParserTest, FrameCountIsGuardedAgainstFloatNoise) {
  EXPECT_EQ(Parse("duration 12\nfps 30\n").FrameCount(), 360);
  EXPECT_EQ(Parse("duration 0.1\nfps 30\n").FrameCount(), 3);  // 0.1*30 = 3.0000000000000004
  EXPECT_EQ(Parse("duration 0.7\nfps 30\n").FrameCount(), 21);
  EXPECT_EQ(Parse("duration 1.01\nfps 30\n").FrameCount(), 31);  // 30.3 → 31
  EXPECT_EQ(Parse("duration 1ms\nfps 30\n").FrameCount(), 1);    // at least 1
  EXPECT_EQ(Parse("duration 10\nfps 23.976\n").FrameCount(), 240);  // 239.76 → 240
  const Script s = Parse("duration 12\n");
  EXPECT_EQ(s.FrameTimeS(0), 0.0);
  EXPECT_EQ(s.FrameTimeS(45), 1.5);
  EXPECT_EQ(s.FrameTimeS(359), 359.0 / 30.0);
}

// --- Errors, verbatim ---------------------------------------------------

TEST(ParserErrorTest, SpeedNotANumber) {
  EXPECT_EQ(Errors("0 0\n1 1\n2 fast\n"), "walk.txt:3:3: speed must be a number in m/s, got 'fast'");
  EXPECT_EQ(Errors("0 0\n1   nan\n"), "walk.txt:2:5: speed must be a number in m/s, got 'nan'");
  EXPECT_EQ(Errors("0 inf\n1 1\n"), "walk.txt:1:3: speed must be a number in m/s, got 'inf'");
  EXPECT_EQ(Errors("0 -inf\n1 1\n"), "walk.txt:1:3: speed must be a number in m/s, got '-inf'");
}

TEST(ParserErrorTest, SpeedRange) {
  EXPECT_EQ(Errors("0 -1\n1 1\n"), "walk.txt:1:3: speed must not be negative, got '-1'");
  EXPECT_EQ(Errors("0 0\n1 25\n"), "walk.txt:2:3: speed must be at most 20 m/s, got '25'");
  EXPECT_EQ(Errors("0 0\n1 90km/h\n"),
            "walk.txt:2:3: speed must be at most 20 m/s, got '90km/h' (25 m/s)");
  EXPECT_EQ(Errors("0 0\n1 1e400\n"), "walk.txt:2:3: speed must be at most 20 m/s, got '1e400'");
  EXPECT_EQ(Errors("0 0\n1 20\n"), "");  // the limit itself is allowed
  EXPECT_EQ(Errors("0 0\n1 -0\n"), "");  // -0 is zero
}

TEST(ParserErrorTest, Units) {
  EXPECT_EQ(Errors("0 0\n1 3kn\n"),
            "walk.txt:2:4: unknown speed unit 'kn' in '3kn', expected m/s, km/h or mph");
  EXPECT_EQ(Errors("0 0\n2h 1\n"),
            "walk.txt:2:2: unknown time unit 'h' in '2h', expected s, ms or min");
  EXPECT_EQ(Errors("duration 12x\n"),
            "walk.txt:1:12: unknown duration unit 'x' in '12x', expected s, ms or min");
}

TEST(ParserErrorTest, Times) {
  EXPECT_EQ(Errors("-1 0\n1 1\n"), "walk.txt:1:1: time must not be negative, got '-1'");
  EXPECT_EQ(Errors("0 0\n1e400 1\n"), "walk.txt:2:1: time is too large, got '1e400'");
  EXPECT_EQ(Errors(".x 1\n"),
            "walk.txt:1:1: time must be a number of seconds (s, ms or min), got '.x'");
  EXPECT_EQ(Errors("0 0\n2 1\n1 1\n"),
            "walk.txt:3:1: time must be later than the previous keyframe's 2 s (line 2), got '1'");
  EXPECT_EQ(Errors("0 0\n2 1\n2s 1\n"),
            "walk.txt:3:1: time must be later than the previous keyframe's 2 s (line 2), got '2s'");
  EXPECT_EQ(Errors("0 0\n1.5 1\n1500ms 1\n"),
            "walk.txt:3:1: time must be later than the previous keyframe's 1.5 s (line 2), got "
            "'1500ms'");
}

TEST(ParserErrorTest, KeyShape) {
  EXPECT_EQ(Errors("0 0\n1\n"), "walk.txt:2:2: keyframe needs a speed after the time, e.g. '1.5 1.0'");
  EXPECT_EQ(Errors("0 0\n1   # no speed\n"),
            "walk.txt:2:2: keyframe needs a speed after the time, e.g. '1.5 1.0'");
  EXPECT_EQ(Errors("0 0\n1 1 fast\n"),
            "walk.txt:2:5: unexpected 'fast' after the keyframe, expected turn, ease, hold, linear or "
            "the end of the line");
  EXPECT_EQ(Errors("0 0\n1 1 ease 3\n"),
            "walk.txt:2:10: unexpected '3' after the keyframe, expected the end of the line or a "
            "'#' comment");
}

TEST(ParserErrorTest, KeysBeyondTheDuration) {
  // Only the first key past the end is reported; the rest follow from it.
  EXPECT_EQ(Errors("0 0\n5 1\n6 1\nduration 4\n"),
            "walk.txt:2:1: keyframe at 5 s is after the end of the animation (duration 4 s at "
            "line 4), expected times up to the duration");
}

TEST(ParserErrorTest, Settings) {
  EXPECT_EQ(Errors("durtion 12\n"),
            "walk.txt:1:1: unknown setting 'durtion', expected duration, fps, size, camera, "
            "format, output, dog, hud, style, background or a keyframe 'TIME SPEED'");
  EXPECT_EQ(Errors("duration\n"), "walk.txt:1:9: duration needs a value, e.g. 'duration 12'");
  EXPECT_EQ(Errors("duration 12 13\n"),
            "walk.txt:1:13: unexpected '13' after the duration value, expected the end of the "
            "line or a '#' comment");
  EXPECT_EQ(Errors("duration 0\n"),
            "walk.txt:1:10: duration must be greater than 0 s and finite, got '0'");
  EXPECT_EQ(Errors("duration -3\n"),
            "walk.txt:1:10: duration must be greater than 0 s and finite, got '-3'");
  EXPECT_EQ(Errors("duration 1e999\n"),
            "walk.txt:1:10: duration must be greater than 0 s and finite, got '1e999'");
  EXPECT_EQ(Errors("duration long\n"),
            "walk.txt:1:10: duration must be a number of seconds (s, ms or min), got 'long'");
  EXPECT_EQ(Errors("duration 1\nfps 0\n"),
            "walk.txt:2:5: fps must be at least 0.01 and at most 1000, got '0'");
  EXPECT_EQ(Errors("duration 1\nfps 1001\n"),
            "walk.txt:2:5: fps must be at least 0.01 and at most 1000, got '1001'");
  EXPECT_EQ(Errors("duration 1\nfps 30fps\n"),
            "walk.txt:2:5: fps must be a number of frames per second, got '30fps'");
  EXPECT_EQ(Errors("duration 1\nfps 1000\n"), "");
  EXPECT_EQ(Errors("duration 1\ncamera side\n"),
            "walk.txt:2:8: camera must be follow, fixed, three-quarter or front, got 'side'");
  EXPECT_EQ(Errors("duration 1\nformat jpg\n"),
            "walk.txt:2:8: format must be png or exr, got 'jpg'");
  EXPECT_EQ(Errors("duration 1\nhud yes\n"), "walk.txt:2:5: hud must be on or off, got 'yes'");
  EXPECT_EQ(Errors("duration 1\nstyle wire\n"),
            "walk.txt:2:7: style must be hull, skeleton or both, got 'wire'");
  for (const char* bad : {"blue", "#36c", "#33669g", "336699", "#3366990", "#-36699", "#"}) {
    EXPECT_EQ(Errors(std::string("duration 1\nbackground ") + bad + "\n"),
              std::string("walk.txt:2:12: background must be #rrggbb (an sRGB colour in hex, e.g. "
                          "#336699), transparent or default, got '") + bad + "'");
  }
  EXPECT_EQ(Errors("duration 1\nbackground\n"),
            "walk.txt:2:11: background needs a value, e.g. 'background transparent'");
  EXPECT_EQ(Errors("duration 1\nbackground #336699 x\n"),
            "walk.txt:2:20: unexpected 'x' after the background value, expected the end of the "
            "line or a '#' comment");
  EXPECT_EQ(Errors("duration 1\ndog\n"),
            "walk.txt:2:4: dog needs a value, e.g. 'dog dogs/default.dog'");
  EXPECT_EQ(Errors("duration 1\noutput\n"),
            "walk.txt:2:7: output needs a value, e.g. 'output out/walk/walk.####.png'");
}

TEST(ParserErrorTest, Sizes) {
  const std::string shape = "size must be WIDTHxHEIGHT in pixels, e.g. 1280x720, got ";
  EXPECT_EQ(Errors("duration 1\nsize 12xx\n"), "walk.txt:2:6: " + shape + "'12xx'");
  EXPECT_EQ(Errors("duration 1\nsize 1280X720\n"), "walk.txt:2:6: " + shape + "'1280X720'");
  EXPECT_EQ(Errors("duration 1\nsize 1280x\n"), "walk.txt:2:6: " + shape + "'1280x'");
  EXPECT_EQ(Errors("duration 1\nsize x720\n"), "walk.txt:2:6: " + shape + "'x720'");
  EXPECT_EQ(Errors("duration 1\nsize -1x720\n"), "walk.txt:2:6: " + shape + "'-1x720'");
  EXPECT_EQ(Errors("duration 1\nsize 1.5x720\n"), "walk.txt:2:6: " + shape + "'1.5x720'");
  EXPECT_EQ(Errors("duration 1\nsize 1280 720\n"), "walk.txt:2:6: " + shape + "'1280'");
  EXPECT_EQ(Errors("duration 1\nsize 0x0\n"),
            "walk.txt:2:6: size must be 1 to 16384 pixels on each side, got '0x0'");
  EXPECT_EQ(Errors("duration 1\nsize 16385x720\n"),
            "walk.txt:2:6: size must be 1 to 16384 pixels on each side, got '16385x720'");
  EXPECT_EQ(Errors("duration 1\nsize 99999999999999999999x720\n"),
            "walk.txt:2:6: size must be 1 to 16384 pixels on each side, got "
            "'99999999999999999999x720'");
  const Script s = Parse("duration 1\nsize 16384x1\n");
  EXPECT_EQ(s.width.value, 16384);
  EXPECT_EQ(s.height.value, 1);
}

TEST(ParserErrorTest, OutputPatterns) {
  const std::string msg =
      "output must be a path pattern with one frame-number placeholder (#### or %04d), got ";
  EXPECT_EQ(Errors("duration 1\noutput out/a.png\n"), "walk.txt:2:8: " + msg + "'out/a.png'");
  EXPECT_EQ(Errors("duration 1\noutput a.##.#.png\n"), "walk.txt:2:8: " + msg + "'a.##.#.png'");
  EXPECT_EQ(Errors("duration 1\noutput a.%04d.%d.png\n"), "walk.txt:2:8: " + msg + "'a.%04d.%d.png'");
  EXPECT_EQ(Errors("duration 1\nformat png\noutput out/a.####.exr\n"),
            "walk.txt:3:8: output ends in '.exr' but format is png (line 2), expected a '.png' "
            "pattern");
}

TEST(ParserErrorTest, DuplicateSettingsNameBothLines) {
  EXPECT_EQ(Errors("fps 30\nduration 2\n\nfps 24\n"),
            "walk.txt:4:1: duplicate setting 'fps', first set at line 1");
  EXPECT_EQ(Errors("duration 2\n  duration 2\n"),
            "walk.txt:2:3: duplicate setting 'duration', first set at line 1");
  // A first value that was wrong still counts as written.
  EXPECT_EQ(Errors("duration 2\nhud maybe\nhud on\n"),
            "walk.txt:2:5: hud must be on or off, got 'maybe'\n"
            "walk.txt:3:1: duplicate setting 'hud', first set at line 2");
}

TEST(ParserErrorTest, EmptyAndLengthless) {
  EXPECT_EQ(Errors(""),
            "walk.txt: the script is empty, expected 'duration SECONDS' and/or keyframe lines "
            "'TIME SPEED'");
  EXPECT_EQ(Errors("\n  \r\n\t\n"),
            "walk.txt: the script is empty, expected 'duration SECONDS' and/or keyframe lines "
            "'TIME SPEED'");
  EXPECT_EQ(Errors("# only a comment\nfps 30\n"),
            "walk.txt: the script has no duration and no keyframes, expected 'duration SECONDS' "
            "or keyframe lines 'TIME SPEED'");
  EXPECT_EQ(Errors("fps 30\n0 0\n"),
            "walk.txt:2:1: the animation has no length: no duration is set and the last keyframe "
            "is at 0 s, expected 'duration SECONDS'");
}

TEST(ParserErrorTest, TooManyFrames) {
  EXPECT_EQ(Errors("duration 12000\nfps 1000\n"),
            "walk.txt:1:10: duration 12000 s at 1000 fps is 12000000 frames, more than the "
            "10000000-frame limit");
  EXPECT_EQ(Errors("fps 1000\n0 0\n12000 1\n"),
            "walk.txt:3:1: duration 12000 s at 1000 fps is 12000000 frames, more than the "
            "10000000-frame limit");
  EXPECT_EQ(Errors("duration 10000\nfps 1000\n"), "");  // exactly the limit
}

// Duration and fps are bounded on their own, so a low fps cannot lift the
// frame limit's bound on the work (the gait timeline spans the duration).
TEST(ParserErrorTest, DurationAndFpsBounds) {
  EXPECT_EQ(Errors("duration 14400\nfps 0.01\n"), "");
  EXPECT_EQ(Errors("duration 240min\n"), "");
  EXPECT_EQ(Errors("duration 1e9\nfps 0.001\n"),
            "walk.txt:1:10: duration must be at most 14400 s (4 h), got '1e9'\n"
            "walk.txt:2:5: fps must be at least 0.01 and at most 1000, got '0.001'");
  EXPECT_EQ(Errors("duration 1e308\nfps 1e-308\n"),
            "walk.txt:1:10: duration must be at most 14400 s (4 h), got '1e308'\n"
            "walk.txt:2:5: fps must be at least 0.01 and at most 1000, got '1e-308'");
  EXPECT_EQ(Errors("duration 2000min\n"),
            "walk.txt:1:10: duration must be at most 14400 s (4 h), got '2000min' (120000 s)");
  EXPECT_EQ(Errors("0 0\n14401 1\n"),
            "walk.txt:2:1: time must be at most 14400 s (4 h), got '14401'");
  EXPECT_EQ(Errors("0 0\n25h 1\n"),
            "walk.txt:2:3: unknown time unit 'h' in '25h', expected s, ms or min");
  EXPECT_EQ(Errors("0 0\n241 min 1\n"),
            "walk.txt:2:1: time must be at most 14400 s (4 h), got '241' (14460 s)");
}

// One size syntax for the script and --size (ParseImageSize).
TEST(ImageSizeTest, OneSyntaxWithTheScriptsRules) {
  int w = 0, h = 0;
  EXPECT_EQ(ParseImageSize("1280x720", &w, &h), SizeParse::kOk);
  EXPECT_EQ(w, 1280);
  EXPECT_EQ(h, 720);
  EXPECT_EQ(ParseImageSize("1x16384", &w, &h), SizeParse::kOk);
  EXPECT_EQ(w, 1);
  EXPECT_EQ(h, 16384);
  for (const char* bad : {"1280x+720", "+1280x720", "1280x 720", " 1280x720", "1280x720 ",
                          "1280X720", "1.5x720", "-1x720", "12xx", "x720", "1280x", "",
                          "1280x720x3", "0x10x"}) {
    EXPECT_EQ(ParseImageSize(bad, &w, &h), SizeParse::kMalformed) << "'" << bad << "'";
  }
  // Huge numbers saturate, never wrap (4294967360 is 2^32 + 64).
  for (const char* big : {"4294967360x1", "1x4294967297", "16385x720", "0x0", "0x720",
                          "99999999999999999999999x1"}) {
    EXPECT_EQ(ParseImageSize(big, &w, &h), SizeParse::kOutOfRange) << big;
  }
  EXPECT_EQ(Errors("duration 1\nsize 4294967360x1\n"),
            "walk.txt:2:6: size must be 1 to 16384 pixels on each side, got '4294967360x1'");
  EXPECT_EQ(Errors("duration 1\nsize 1280x+720\n"),
            "walk.txt:2:6: size must be WIDTHxHEIGHT in pixels, e.g. 1280x720, got '1280x+720'");
}

TEST(ParserErrorTest, LongLinesAreRejectedWithAPosition) {
  const std::string ok_line = "# " + std::string(4094, 'x');  // exactly 4096 bytes
  EXPECT_EQ(Errors("duration 1\n" + ok_line + "\n"), "");
  const std::string long_line = "0 " + std::string(5000, '0');
  EXPECT_EQ(Errors("duration 1\n" + long_line + "\n"),
            "walk.txt:2:4097: line is longer than the 4096-byte limit");
  // The limit excludes the CR of a CRLF ending.
  EXPECT_EQ(Errors("duration 1\r\n" + ok_line + "\r\n"), "");
}

TEST(ParserErrorTest, ColumnsCountCodePoints) {
  // "é" is two bytes but one column.
  EXPECT_EQ(Errors("duration 1\ncaméra fixed\n"),
            "walk.txt:2:1: unknown setting 'caméra', expected duration, fps, size, camera, "
            "format, output, dog, hud, style, background or a keyframe 'TIME SPEED'");
  EXPECT_EQ(Errors("duration 1\nhud é x\n"), "walk.txt:2:5: hud must be on or off, got 'é'");
  EXPECT_EQ(Errors("duration 1\nhud on é\n"),
            "walk.txt:2:8: unexpected 'é' after the hud value, expected the end of the line or a "
            "'#' comment");
}

TEST(ParserErrorTest, LongWordsAreShortenedInMessages) {
  EXPECT_EQ(Errors("duration 1\ncamera " + std::string(50, 'a') + "\n"),
            "walk.txt:2:8: camera must be follow, fixed, three-quarter or front, got '" +
                std::string(40, 'a') + "...'");
}

TEST(ParserErrorTest, SeveralErrorsAreAllReported) {
  EXPECT_EQ(Errors("duration 12\n"
                   "fps fast\n"
                   "0 0\n"
                   "1 slow\n"
                   "0.5 1\n"
                   "size 12xx\n"
                   "duration 3\n"),
            "walk.txt:2:5: fps must be a number of frames per second, got 'fast'\n"
            "walk.txt:4:3: speed must be a number in m/s, got 'slow'\n"
            "walk.txt:5:1: time must be later than the previous keyframe's 1 s (line 4), got "
            "'0.5'\n"
            "walk.txt:6:6: size must be WIDTHxHEIGHT in pixels, e.g. 1280x720, got '12xx'\n"
            "walk.txt:7:1: duplicate setting 'duration', first set at line 1");
}

TEST(ParserErrorTest, ReportsAtMostTheBoundAndCountsTheRest) {
  std::string text = "duration 10\n";
  for (int i = 0; i < 30; ++i) text += std::to_string(i) + " fast\n";
  try {
    Parse(text);
    FAIL();
  } catch (const InputError& e) {
    ASSERT_EQ(e.diagnostics().size(), kMaxDiagnostics);
    EXPECT_EQ(e.diagnostics().front().Format(),
              "walk.txt:2:3: speed must be a number in m/s, got 'fast'");
    EXPECT_EQ(e.diagnostics().back().Format(),
              "walk.txt:21:4: speed must be a number in m/s, got 'fast'");
    const std::string what = e.what();
    EXPECT_EQ(what.substr(what.rfind('\n') + 1), "... and 10 more error(s) not shown");
  }
}

// A million keyframes parse in one pass: linear time, one key each. The
// timing is printed, not asserted (benchmarks measure speed).
TEST(ParserTest, AMillionKeyframes) {
  constexpr int kKeys = 1'000'000;
  std::string text = "fps 30\n";
  text.reserve(kKeys * 16);
  for (int i = 0; i < kKeys; ++i) {
    text += std::to_string(i);
    text += "ms ";
    text += std::to_string(i % 7);
    text += i % 3 == 0 ? " ease\n" : "\n";
  }
  const auto start = std::chrono::steady_clock::now();
  const Script s = Parse(text);
  const double elapsed_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("parsed %d keyframes (%zu bytes) in %.3f s\n", kKeys, text.size(), elapsed_s);
  ASSERT_EQ(s.keys.size(), static_cast<size_t>(kKeys));
  EXPECT_EQ(s.keys.back().time_s, 999.999);
  EXPECT_EQ(s.keys.back().speed_mps, (kKeys - 1) % 7);
  EXPECT_EQ(s.keys.back().at.line, kKeys + 1);
  EXPECT_EQ(s.FrameCount(), 30000);  // ceil(999.999 * 30) = 30000
  // A key holds no string: its file is the script's (docs/script-format.md).
  EXPECT_LE(sizeof(SpeedKey), 40u);
  const FileLoc speed = s.Loc(s.keys.back().speed_at);  // "999999ms 6": the 6
  EXPECT_EQ(speed.file, "walk.txt");
  EXPECT_EQ(speed.line, kKeys + 1);
  EXPECT_EQ(speed.column, 10);
}

}  // namespace
}  // namespace dogwalk

namespace dogwalk {
namespace {

// Random scripts from a vocabulary of good and bad words: the parser either
// returns a script that keeps every rule or throws InputError with at most
// kMaxDiagnostics positioned messages; it never crashes or loops.
TEST(ParserPropertyTest, RandomScriptsKeepTheRules) {
  const std::vector<std::string> words = {
      "0", "1", "1.5s", "2", "-1", "25", "3km/h", "500ms", "0.1min", "nan", "1e400", "ease",
      "hold", "linear", "fast", "duration", "fps", "size", "1280x720", "0x0", "camera", "follow",
      "format", "exr", "output", "a.####.exr", "dog", "d.dog", "hud", "on", "#", "# c", "m/s",
      "s", "\t", "\r", "é", "12xx", "x", ",", "30", "1000", "1001"};
  uint64_t state = 12345;
  const auto next = [&state] {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<uint32_t>(state >> 33);
  };
  int parsed = 0;
  for (int trial = 0; trial < 5000; ++trial) {
    // Mostly well-formed keyframes with rising times, some settings, some
    // random words: both outcomes are common.
    std::string text;
    const int lines = 1 + static_cast<int>(next() % 8);
    int time_ms = 0;
    for (int l = 0; l < lines; ++l) {
      const uint32_t kind = next() % 10;
      if (kind < 6) {
        time_ms += static_cast<int>(next() % 1500);
        text += next() % 2 ? std::to_string(time_ms) + "ms " : std::to_string(time_ms / 1000.0) + " ";
        text += std::to_string(next() % 22) + (next() % 3 == 0 ? "km/h" : "");
        if (next() % 3 == 0) text += next() % 2 ? " ease" : " hold";
      } else if (kind < 8) {
        static const char* const kSettings[] = {"duration", "fps",    "size", "camera",
                                                "format",   "output", "dog",  "hud"};
        text += std::string(kSettings[next() % 8]) + " " + words[next() % words.size()];
      } else {
        const int count = static_cast<int>(next() % 5);
        for (int w = 0; w < count; ++w) text += words[next() % words.size()] + " ";
      }
      text += next() % 4 == 0 ? "\r\n" : "\n";
    }
    try {
      const Script s = ParseScript(text, "r.txt");
      ++parsed;
      ASSERT_GT(s.DurationS(), 0.0) << text;
      ASSERT_GE(s.FrameCount(), 1) << text;
      ASSERT_LE(s.FrameCount(), kMaxFrameCount) << text;
      for (size_t i = 0; i < s.keys.size(); ++i) {
        ASSERT_GE(s.keys[i].speed_mps, 0.0) << text;
        ASSERT_LE(s.keys[i].speed_mps, kMaxScriptSpeedMps) << text;
        ASSERT_LE(s.keys[i].time_s, s.DurationS()) << text;
        if (i > 0) {
          ASSERT_GT(s.keys[i].time_s, s.keys[i - 1].time_s) << text;
        }
      }
    } catch (const InputError& e) {
      ASSERT_FALSE(e.diagnostics().empty());
      ASSERT_LE(e.diagnostics().size(), kMaxDiagnostics);
      for (const Diagnostic& d : e.diagnostics()) {
        ASSERT_EQ(d.loc.file, "r.txt");
        ASSERT_LE(d.loc.line, lines) << text;
        ASSERT_FALSE(d.message.empty());
      }
    }
  }
  std::printf("%d of 5000 random scripts parsed\n", parsed);
  EXPECT_GT(parsed, 500);  // both outcomes are exercised
  EXPECT_LT(parsed, 4500);
}

}  // namespace
}  // namespace dogwalk

namespace dogwalk {
namespace {

TEST(ParserTurnTest, ATurnRateIsKeptWithItsKeyAndPosition) {
  const Script s = ParseScript("0 0\n1 1.2 turn 30 deg/s ease\n2 1.2 turn -0.5rad/s\n3 1.2\n",
                               "walk.txt");
  ASSERT_EQ(s.keys.size(), 4u);
  ASSERT_EQ(s.turns.size(), 2u);
  EXPECT_EQ(s.turns[0].key_index, 1u);
  EXPECT_DOUBLE_EQ(s.turns[0].rate_radps, 30 * 3.14159265358979323846 / 180);
  EXPECT_EQ(s.turns[0].at.line, 2);
  EXPECT_EQ(s.turns[0].at.column, 12);
  EXPECT_EQ(s.keys[1].to_next, Segment::kEase);  // the segment word after the rate
  EXPECT_EQ(s.turns[1].key_index, 2u);
  EXPECT_EQ(s.turns[1].rate_radps, -0.5);
  // A zero rate is no turn: the script stays a straight one.
  EXPECT_TRUE(ParseScript("0 0\n1 1 turn 0\n", "walk.txt").turns.empty());
  EXPECT_EQ(sizeof(SpeedKey), 40u);  // the turn channel lives beside the keys
}

}  // namespace
}  // namespace dogwalk
