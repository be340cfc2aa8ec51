// Bounds (docs/robustness.md, "Bounds"): inputs that were accepted and then
// ran for days, never ended, read gigabytes, blocked, wrapped around or echoed
// whole files. Each runs the real binary under `timeout` (a case that would
// hang fails instead of blocking the suite) and asserts all of stderr, the
// exit code, an empty stdout and that nothing was written, like the
// bad-input catalogue.
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include "cli/run_binary.h"
#include "robustness/catalogue.h"

namespace dogwalk::testing {
namespace {

// Seconds a case may take before it counts as a hang (each takes well under one).
constexpr int kTimeoutS = 20;

std::string DogScript(const std::string& dog_name) { return "dog " + dog_name + "\n0 0\n1 1\n"; }

// The default dog with every leg bone `length` long.
std::string ShortLegs(const std::string& length) {
  std::string dog = DefaultDog();
  for (const char* bone : {"humerus_m 0.152", "radius_m 0.178", "metacarpus_m 0.072",
                           "femur_m 0.160", "tibia_m 0.180", "metatarsus_m 0.108"}) {
    const std::string key = std::string(bone).substr(0, std::string(bone).find(' '));
    dog = Replace(dog, std::string("\n") + bone, "\n" + key + " " + length);
  }
  return dog;
}

std::vector<BadInput> Bounds() {
  const std::string dog = DefaultDog();
  const std::string cycles = LegCycles();
  const std::string short_legs = ShortLegs("0.003");
  const std::string long_tail = Replace(dog, "\ntail_segment_m 0.055", "\ntail_segment_m 0.3");
  const std::string digits300 = "1" + std::string(299, '0');
  const std::string huge_bone = Replace(dog, "\nhumerus_m 0.152", "\nhumerus_m " + digits300);
  const std::string hex_number = Replace(dog, "swing_s 0.295", "swing_s 0x1");
  const std::string passwd =
      "root:x:0:0:root:/root:/bin/bash-and-a-long-shell-path-after-it\n"
      "daemon:x:1:1:daemon:/usr/sbin:/usr/sbin/nologin\nbin:x:2:2:bin:/bin:/usr/sbin/nologin\n";
  const std::string fps_range = " is not a frame rate; expected a number from 0.01 to 1000\n";
  const std::string size_msg = "' is not an image size; expected WIDTHxHEIGHT such as 1280x720, "
                               "each side 1 to 16384 pixels\n";
  const std::string in_script = "; expected a finite number of seconds from 0 to the script's "
                                "duration 1 s\n";
  const std::string past_end = " s is past the end of the script; expected a time from 0 to the "
                               "script's duration 1 s\n";
  return {
      // --- 6: duration, fps and frame count ------------------------------------
      {"LowFpsLongDuration", {{"s.txt", "duration 1e9\nfps 0.001\n0 0\n"}}, {"check", "@/s.txt"}, 2,
       "@/s.txt:1:10: duration must be at most 14400 s (4 h), got '1e9'\n"
       "@/s.txt:2:5: fps must be at least 0.01 and at most 1000, got '0.001'\n"},
      {"TinyFpsHugeDuration", {{"s.txt", "fps 1e-308\nduration 1e308\n0 0\n"}},
       {"render", "@/s.txt"}, 2,
       "@/s.txt:1:5: fps must be at least 0.01 and at most 1000, got '1e-308'\n"
       "@/s.txt:2:10: duration must be at most 14400 s (4 h), got '1e308'\n"},
      {"DurationInMinutesOverTheLimit", {{"s.txt", "duration 2000min\n0 0\n"}}, {"check", "@/s.txt"}, 2,
       "@/s.txt:1:10: duration must be at most 14400 s (4 h), got '2000min' (120000 s)\n"},
      {"KeyframeOverTheLimit", {{"s.txt", "0 0\n1e9 1\n"}}, {"check", "@/s.txt"}, 2,
       "@/s.txt:2:1: time must be at most 14400 s (4 h), got '1e9'\n"},
      {"FpsOptionLiftsTheFrameLimit", {{"s.txt", "duration 12000\nfps 1\n0 0\n"}},
       {"render", "@/s.txt", "--fps", "1000"}, 2,
       "--fps: duration 12000 s at 1000 fps is 12000000 frames, more than the 10000000-frame "
       "limit\n"},
      {"FpsOptionTooLow", {{"s.txt", kOk}}, {"render", "@/s.txt", "--fps", "0.001"}, 2,
       "--fps: 0.001" + fps_range},
      {"FpsOptionTiny", {{"s.txt", kOk}}, {"render", "@/s.txt", "--fps", "1e-308"}, 2,
       "--fps: 1e-308" + fps_range},
      // --- 7: diagram time range ----------------------------------------------
      {"DiagramEndInfinite", {{"s.txt", kOk}}, {"diagram", "@/s.txt", "-o", "@/d.png", "--end", "inf"}, 2,
       "--end: inf is not a time" + in_script},
      {"DiagramEndNan", {{"s.txt", kOk}}, {"diagram", "@/s.txt", "-o", "@/d.png", "--end", "nan"}, 2,
       "--end: nan is not a time" + in_script},
      {"DiagramFarRange", {{"s.txt", kOk}},
       {"diagram", "@/s.txt", "-o", "@/d.png", "--start", "1e20", "--end", "2e20"}, 2,
       "--start: 1e+20" + past_end},
      {"DiagramEndPastTheScript", {{"s.txt", kOk}},
       {"diagram", "@/s.txt", "-o", "@/d.png", "--end", "1e9"}, 2, "--end: 1e+09" + past_end},
      // --- 8: inputs that are not regular files ---------------------------------
      {"DevZeroScript", {}, {"check", "/dev/zero"}, 2,
       "/dev/zero: is a character device, expected a regular text file\n"},
      {"DevZeroDog", {{"s.txt", DogScript("/dev/zero")}}, {"check", "@/s.txt"}, 2,
       "@/s.txt:1:5: cannot read the dog definition: /dev/zero: is a character device, "
       "expected a regular text file\n"},
      {"FifoScript", {}, {"check", "@/p.txt"}, 2,
       "@/p.txt: is a FIFO, expected a regular text file\n", {"p.txt"}},
      {"FifoScriptRender", {}, {"render", "@/p.txt"}, 2,
       "@/p.txt: is a FIFO, expected a regular text file\n", {"p.txt"}},
      {"FifoDog", {{"s.txt", DogScript("p.dog")}}, {"check", "@/s.txt"}, 2,
       "@/s.txt:1:5: cannot read the dog definition: @/p.dog: is a FIFO, expected a regular "
       "text file\n", {"p.dog"}},
      {"FifoLegCycles", {{"s.txt", DogScript("d.dog")}, {"d.dog", dog}}, {"check", "@/s.txt"}, 2,
       "@/leg-cycles.txt: is a FIFO, expected a regular text file\n", {"leg-cycles.txt"}},
      // --- 10: one size syntax --------------------------------------------------
      {"SizeOptionWrapsAround", {{"s.txt", kOk}}, {"render", "@/s.txt", "--size", "4294967360x1"}, 2,
       "--size: '4294967360x1" + size_msg},
      {"SizeOptionSignedHeight", {{"s.txt", kOk}}, {"render", "@/s.txt", "--size", "1280x+720"}, 2,
       "--size: '1280x+720" + size_msg},
      {"SizeOptionBlankHeight", {{"s.txt", kOk}}, {"render", "@/s.txt", "--size", "1280x 720"}, 2,
       "--size: '1280x 720" + size_msg},
      {"SizeScriptWrapsAround", {{"s.txt", "size 4294967360x1\n" + kOk}}, {"check", "@/s.txt"}, 2,
       "@/s.txt:1:6: size must be 1 to 16384 pixels on each side, got '4294967360x1'\n"},
      // --- 11: check refuses what render refuses -------------------------------
      {"CheckOutputWithoutExtension", {{"s.txt", "output #\n" + kOk}}, {"check", "@/s.txt"}, 2,
       "@/s.txt:1:8: output pattern '#' has no extension; expected a pattern ending in .png "
       "(dogwalk writes .png and .exr frames)\n"},
      {"CheckOutputJpg", {{"s.txt", "output a.####.jpg\n" + kOk}}, {"check", "@/s.txt"}, 2,
       "@/s.txt:1:8: output pattern 'a.####.jpg' ends in .jpg; expected a pattern ending in "
       ".png (dogwalk writes .png and .exr frames)\n"},
      {"CheckFrameAreaCap", {{"s.txt", "size 16384x16384\n" + kOk}}, {"check", "@/s.txt"}, 2,
       "@/s.txt:1:6: 16384x16384 is 268435456 pixels; expected at most 33177600 (7680x4320)\n"},
      // --- smaller ones -----------------------------------------------------------
      {"LineWidthNan", {{"s.txt", kOk}}, {"render", "@/s.txt", "--line-width", "nan"}, 2,
       "--line-width: nan is not a line width; expected a number of pixels above 0 and at "
       "most 256\n"},
      {"LineWidthHuge", {{"s.txt", kOk}}, {"render", "@/s.txt", "--line-width", "1e300"}, 2,
       "--line-width: 1e+300 is not a line width; expected a number of pixels above 0 and at "
       "most 256\n"},
      {"HundredsOfDigitsInAScript", {{"s.txt", "duration " + digits300 + "\n"}},
       {"check", "@/s.txt"}, 2,
       "@/s.txt:1:10: duration must be at most 14400 s (4 h), got '" + digits300.substr(0, 40) +
           "...'\n"},
      {"HundredsOfDigitsInADog",
       {{"s.txt", DogScript("d.dog")}, {"d.dog", huge_bone}, {"leg-cycles.txt", cycles}},
       {"check", "@/s.txt"}, 2,
       "@/d.dog:" + PositionOf(huge_bone, "\nhumerus_m 1", 11) +
           ": 'humerus_m' must be between 0.001 and 5, got " + digits300.substr(0, 40) + "...\n"},
      {"DogHexNumber", {{"s.txt", DogScript("d.dog")}, {"d.dog", hex_number}, {"leg-cycles.txt", cycles}},
       {"check", "@/s.txt"}, 2,
       "@/d.dog:" + PositionOf(hex_number, "swing_s 0x1", 8) +
           ": 'swing_s' must be a number, got '0x1'\n"},
      {"DogFileIsNotADog", {{"s.txt", DogScript("d.dog")}, {"d.dog", passwd}}, {"check", "@/s.txt"}, 2,
       "@/d.dog:1:1: 'root:x:0:0:root:/root:/bin/bash-and-a-lo...' is outside any section, "
       "expected a '[section]' header first\n"},
      {"DogLegsTooShort",
       {{"s.txt", DogScript("d.dog")}, {"d.dog", short_legs}, {"leg-cycles.txt", cycles}},
       {"check", "@/s.txt"}, 2,
       "@/d.dog:" + PositionOf(short_legs, "\nshoulder_height_m", 1) +
           ": 'shoulder_height_m' 0.32 m is out of the fore legs' reach, expected at most 98 % "
           "of humerus_m + radius_m + metacarpus_m (0.00882 m)\n"
           "@/d.dog:" +
           PositionOf(short_legs, "\nhip_height_m 0.36\nshoulder_half", 1) +
           ": 'hip_height_m' 0.36 m is out of the hind legs' reach, expected at most 98 % of "
           "femur_m + tibia_m + metatarsus_m (0.00882 m)\n"},
      {"DogTailBelowTheGround",
       {{"s.txt", DogScript("d.dog")}, {"d.dog", long_tail}, {"leg-cycles.txt", cycles}},
       {"check", "@/s.txt"}, 2,
       "@/d.dog:" + PositionOf(long_tail, "\n[skeleton]", 1) +
           ": the standing dog's 'tail_tip' is 0.741 m below the ground, expected proportions "
           "(bone lengths, heights, tail) that keep every joint above the paws\n"},
  };
}

class BoundsTest : public ::testing::TestWithParam<BadInput> {};

TEST_P(BoundsTest, IsRefusedBeforeAnyWorkWithItsMessage) { ExpectRefused(GetParam(), kTimeoutS); }

INSTANTIATE_TEST_SUITE_P(Bounds, BoundsTest, ::testing::ValuesIn(Bounds()),
                         [](const auto& info) { return info.param.name; });

// What the bounds still accept.
TEST(BoundsAcceptTest, SymlinkToAScriptIsFollowed) {
  TempDir dir;
  const std::string script = dir.Write("s.txt", kOk);
  const std::string link = (dir.path() / "l.txt").string();
  ASSERT_EQ(symlink(script.c_str(), link.c_str()), 0);
  const RunResult r = RunDogwalk({"check", link});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
}

// The scripts' number syntax in dog files too: a leading '+' is a number.
TEST(BoundsAcceptTest, DogNumbersTakeTheScriptsSyntax) {
  TempDir dir;
  dir.Write("d.dog", Replace(Replace(DefaultDog(), "swing_s 0.295", "swing_s +0.295"),
                             "stance_s 0.615", "stance_s .615"));
  dir.Write("leg-cycles.txt", LegCycles());
  const std::string script = dir.Write("s.txt", DogScript("d.dog"));
  const RunResult r = RunDogwalk({"check", script});
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

// The lowest fps: a 100 s frame, written as a small positive number to BVH
// and EXR (it was `0/1000` frames per second in EXR below 0.0005 fps).
TEST(BoundsAcceptTest, LowestFpsWritesSaneFrameTimes) {
  TempDir dir;
  const std::string script = dir.Write("s.txt", "fps 0.01\nduration 100\n0 0\n");
  const RunResult bvh = RunDogwalk({"export", script, "-o", "-"});
  ASSERT_EQ(bvh.exit_code, 0) << bvh.err;
  EXPECT_NE(bvh.out.find("\nFrames: 1\nFrame Time: 100.000000000\n"), std::string::npos);
  const std::string frame = (dir.path() / "f.0000.exr").string();
  const RunResult exr = RunDogwalk({"render", script, "--size", "64x36", "--quiet", "--output",
                                    (dir.path() / "f.####.exr").string()});
  ASSERT_EQ(exr.exit_code, 0) << exr.err;
  auto in = OIIO::ImageInput::open(frame);
  ASSERT_TRUE(in);
  const OIIO::ParamValue* fps = in->spec().find_attribute("framesPerSecond");
  ASSERT_NE(fps, nullptr);
  const int* rational = static_cast<const int*>(fps->data());
  EXPECT_EQ(rational[0], 10);
  EXPECT_EQ(rational[1], 1000);
}

}  // namespace
}  // namespace dogwalk::testing
