// The bad-input catalogue (docs/robustness.md): every way a user can hand
// dogwalk a broken script, dog definition, option or output place, run through
// the real binary. Each case asserts the whole of stderr (file:line:col and what
// was expected), the exit code, an empty stdout, and that nothing was written:
// after the run the test folder holds exactly the files the case put there.
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cli/run_binary.h"
#include "robustness/catalogue.h"

namespace dogwalk::testing {
namespace {
namespace fs = std::filesystem;

std::vector<BadInput> Catalogue() {
  const std::string dog = DefaultDog();
  const std::string cycles = LegCycles();
  const auto dog_script = [](const std::string& dog_name) {
    return "dog " + dog_name + "\n0 0\n1 1\n";
  };
  const std::string bad_number = Replace(dog, "swing_s 0.295", "swing_s fast");
  const std::string bad_range = Replace(dog, "\nhumerus_m 0.152", "\nhumerus_m -0.1");
  const std::string unknown_key = Replace(dog, "\n[body]\n", "\n[body]\nwings 2\n");
  const std::string elbow_range = Replace(dog, "\nmax_elbow_deg 150", "\nmax_elbow_deg 190");
  const std::string flat_chest = Replace(dog, "\nchest_m 0.075 0.115 0.03", "\nchest_m 0 0.1 0");
  const std::string old_body_key = Replace(dog, "\n[body]\n", "\n[body]\nrest_weight 0.15\n");
  const std::string one_neck = Replace(dog, "\nneck_deg 40 34 22", "\nneck_deg 40");
  const std::string one_clearance =
      Replace(dog, "\nfore_clearance_m 0.08 0.104 0.195", "\nfore_clearance_m 0.08");
  const std::string scapula_pivot = Replace(dog, "\nscapula_pivot 0\n", "\nscapula_pivot 0.95\n");
  const std::string no_grip = Replace(dog, "\nfriction 0.7", "\nfriction 0");
  const std::string one_radius = Replace(dog, "\nmin_radius_m 0.4 0.8 1.5", "\nmin_radius_m 0.4");
  std::string missing_key = dog;
  missing_key = Replace(missing_key, "top_speed_mps 9.0", "");
  const std::string missing_cycles = Replace(dog, "\nfile leg-cycles.txt", "\nfile nope.txt");
  const std::string usage = "\nRun with --help for more information.\n";
  const std::string size_msg = "' is not an image size; expected WIDTHxHEIGHT such as 1280x720, "
                               "each side 1 to 16384 pixels\n";
  return {
      // --- script syntax and values -------------------------------------
      {"UnknownSetting", {{"s.txt", "duration 2\n0 0\nfoo 1\n"}}, {"render", "@/s.txt"}, 2,
       "@/s.txt:3:1: unknown setting 'foo', expected duration, fps, size, camera, format, "
       "output, dog, hud, style, background or a keyframe 'TIME SPEED'\n"},
      {"SpeedNotANumber", {{"s.txt", "0 0\n1 fast\n"}}, {"render", "@/s.txt"}, 2,
       "@/s.txt:2:3: speed must be a number in m/s, got 'fast'\n"},
      {"SeveralErrorsEachReported", {{"s.txt", "0 0\nfoo 1\n1 fast\n2x 1\n"}}, {"render", "@/s.txt"}, 2,
       "@/s.txt:2:1: unknown setting 'foo', expected duration, fps, size, camera, format, "
       "output, dog, hud, style, background or a keyframe 'TIME SPEED'\n"
       "@/s.txt:3:3: speed must be a number in m/s, got 'fast'\n"
       "@/s.txt:4:2: unknown time unit 'x' in '2x', expected s, ms or min\n"},
      {"UnknownSpeedUnit", {{"s.txt", "0 0\n1 2furlongs\n"}}, {"render", "@/s.txt"}, 2,
       "@/s.txt:2:4: unknown speed unit 'furlongs' in '2furlongs', expected m/s, km/h or mph\n"},
      {"NegativeSpeed", {{"s.txt", "0 -1\n1 1\n"}}, {"render", "@/s.txt"}, 2,
       "@/s.txt:1:3: speed must not be negative, got '-1'\n"},
      {"NanSpeed", {{"s.txt", "0 0\n1 nan\n"}}, {"render", "@/s.txt"}, 2,
       "@/s.txt:2:3: speed must be a number in m/s, got 'nan'\n"},
      {"InfiniteSpeed", {{"s.txt", "0 0\n1 inf\n"}}, {"render", "@/s.txt"}, 2,
       "@/s.txt:2:3: speed must be a number in m/s, got 'inf'\n"},
      {"AbsurdSpeed", {{"s.txt", "0 0\n1 1e400\n"}}, {"render", "@/s.txt"}, 2,
       "@/s.txt:2:3: speed must be at most 20 m/s, got '1e400'\n"},
      {"SpeedAboveTheDogsTopSpeed", {{"s.txt", "0 0\n1 20\n"}}, {"render", "@/s.txt"}, 2,
       "@/s.txt:2:3: speed 20 m/s is above the dog's top speed 9 m/s (set at "
       "%SRC%/scenes/dogs/default.dog:" + LineOf(dog, "\ntop_speed_mps", 1) + ")\n"},
      {"TimeGoesBackwards", {{"s.txt", "0 0\n2 1\n1 1\n"}}, {"render", "@/s.txt"}, 2,
       "@/s.txt:3:1: time must be later than the previous keyframe's 2 s (line 2), got '1'\n"},
      {"DuplicateSetting", {{"s.txt", "fps 30\nfps 24\n0 0\n1 1\n"}}, {"render", "@/s.txt"}, 2,
       "@/s.txt:2:1: duplicate setting 'fps', first set at line 1\n"},
      {"NoDurationNoKeys", {{"s.txt", "fps 30\n"}}, {"render", "@/s.txt"}, 2,
       "@/s.txt: the script has no duration and no keyframes, expected 'duration SECONDS' or "
       "keyframe lines 'TIME SPEED'\n"},
      {"EmptyScript", {{"s.txt", ""}}, {"render", "@/s.txt"}, 2,
       "@/s.txt: the script is empty, expected 'duration SECONDS' and/or keyframe lines "
       "'TIME SPEED'\n"},
      {"FpsZeroInScript", {{"s.txt", "fps 0\n" + kOk}}, {"render", "@/s.txt"}, 2,
       "@/s.txt:1:5: fps must be at least 0.01 and at most 1000, got '0'\n"},
      {"SizeZeroInScript", {{"s.txt", "size 0x0\n" + kOk}}, {"render", "@/s.txt"}, 2,
       "@/s.txt:1:6: size must be 1 to 16384 pixels on each side, got '0x0'\n"},
      {"SizeMalformedInScript", {{"s.txt", "size 12xx\n" + kOk}}, {"render", "@/s.txt"}, 2,
       "@/s.txt:1:6: size must be WIDTHxHEIGHT in pixels, e.g. 1280x720, got '12xx'\n"},
      {"SizeHugeInScript", {{"s.txt", "size 100000x100000\n" + kOk}}, {"render", "@/s.txt"}, 2,
       "@/s.txt:1:6: size must be 1 to 16384 pixels on each side, got '100000x100000'\n"},
      {"UnknownCamera", {{"s.txt", "camera top\n" + kOk}}, {"render", "@/s.txt"}, 2,
       "@/s.txt:1:8: camera must be follow, fixed, three-quarter or front, got 'top'\n"},
      {"UnknownFormat", {{"s.txt", "format jpg\n" + kOk}}, {"render", "@/s.txt"}, 2,
       "@/s.txt:1:8: format must be png or exr, got 'jpg'\n"},
      {"BadHud", {{"s.txt", "hud maybe\n" + kOk}}, {"render", "@/s.txt"}, 2,
       "@/s.txt:1:5: hud must be on or off, got 'maybe'\n"},
      {"BadStyleInScript", {{"s.txt", "style wire\n" + kOk}}, {"render", "@/s.txt"}, 2,
       "@/s.txt:1:7: style must be hull, skeleton or both, got 'wire'\n"},
      {"BadBackgroundInScript", {{"s.txt", "background blue\n" + kOk}}, {"render", "@/s.txt"}, 2,
       "@/s.txt:1:12: background must be #rrggbb (an sRGB colour in hex, e.g. #336699), "
       "transparent or default, got 'blue'\n"},
      {"UnknownSegment", {{"s.txt", "0 0 wobble\n1 1\n"}}, {"render", "@/s.txt"}, 2,
       "@/s.txt:1:5: unexpected 'wobble' after the keyframe, expected turn, ease, hold, linear or "
       "the end of the line\n"},
      // --- turning (docs/script-format.md, "Turning") ---------------------
      {"TurnWithoutRate", {{"s.txt", "0 0\n1 1 turn\n"}}, {"render", "@/s.txt"}, 2,
       "@/s.txt:2:9: turn needs a rate after it, e.g. 'turn 30 deg/s'\n"},
      {"TurnRateNotANumber", {{"s.txt", "0 0\n1 1 turn left\n"}}, {"render", "@/s.txt"}, 2,
       "@/s.txt:2:10: turn rate must be a number in deg/s, got 'left'\n"},
      {"TurnRateUnknownUnit", {{"s.txt", "0 0\n1 1 turn 30rpm\n"}}, {"render", "@/s.txt"}, 2,
       "@/s.txt:2:12: unknown turn rate unit 'rpm' in '30rpm', expected deg/s or rad/s\n"},
      {"TurnRateTooFast", {{"s.txt", "0 0\n1 1 turn 800\n"}}, {"render", "@/s.txt"}, 2,
       "@/s.txt:2:10: turn rate must be between -720 and 720 deg/s, got '800'\n"},
      {"TurnWordAfterSegment", {{"s.txt", "0 0\n1 1 turn 30 fast\n"}}, {"render", "@/s.txt"}, 2,
       "@/s.txt:2:13: unexpected 'fast' after the keyframe, expected ease, hold, linear or the "
       "end of the line\n"},
      {"TurnTooTight", {{"s.txt", "0 6 turn 90 deg/s\n2 6 turn 90 deg/s\n"}}, {"render", "@/s.txt"}, 2,
       "@/s.txt:1:10: turn 90 deg/s at 6 m/s is a radius of 3.82 m (at 0 s, gallop), tighter "
       "than the 5.24 m the dog can turn at that speed ([turn] of its dog file), expected at "
       "most 65.58 deg/s\n"},
      {"TurnTooTightForTheGait",
       {{"s.txt", "duration 6\n0 0\n2 2.4 turn 4.8 rad/s ease\n6 2.4 turn 4.8 rad/s\n"}},
       {"render", "@/s.txt"}, 2,
       "@/s.txt:3:12: turn 160.9 deg/s at 1.404 m/s is a radius of 0.5 m (at 1.17 s, trot), "
       "tighter than the 0.8 m the dog can turn at that speed ([turn] of its dog file), "
       "expected at most 100.6 deg/s\n"},
      {"TurnOnTheSpotTooFast", {{"s.txt", "duration 4\n0 0\n1 0 turn 300 deg/s\n3 0\n"}},
       {"render", "@/s.txt"}, 2,
       "@/s.txt:3:10: turn 186 deg/s on the spot (at 0.62 s, speed 0) is faster than the dog can "
       "step round: its fore paws, 0.434 m from the pivot at its hindquarters, would have to walk "
       "1.41 m/s, above the 1.39 m/s its walk reaches (walk_to_trot_froude of its dog file), "
       "expected at most 183.8 deg/s\n"},
      {"TurnOnTheSpotFromACurve",
       {{"s.txt", "duration 8\n0 0\n1 0.8 turn 60\n2 0\n3 0 turn 60\n5 0\n"}},
       {"render", "@/s.txt"}, 2,
       "@/s.txt:4:3: turn on the spot from 2 s: the path turns 60 deg within 1.33 m of it (before "
       "it, the dog's length), expected it to stop and set off again straight (turn 0 on the keys "
       "around)\n"},
      {"TurnOnTheSpotReverses", {{"s.txt", "duration 8\n0 0\n1 0 turn 60\n2 0 turn -60\n3 0\n"}},
       {"render", "@/s.txt"}, 2,
       "@/s.txt:4:10: turn on the spot reverses inside a segment (60 to -60 deg/s between 1 and 2 "
       "s), expected a key with turn 0 between\n"},
      {"WordAfterSegment", {{"s.txt", "0 0 ease extra\n1 1\n"}}, {"render", "@/s.txt"}, 2,
       "@/s.txt:1:10: unexpected 'extra' after the keyframe, expected the end of the line or a "
       "'#' comment\n"},
      {"LineTooLong", {{"s.txt", "0 0 " + std::string(100000, 'a') + "\n"}}, {"render", "@/s.txt"}, 2,
       "@/s.txt:1:4097: line is longer than the 4096-byte limit\n"},
      // --- the script file itself ---------------------------------------
      {"BinaryScript", {{"s.txt", std::string("0 0\n\0\x01", 6)}}, {"render", "@/s.txt"}, 2,
       "@/s.txt:2:1: this is a binary file (it contains a NUL byte), expected a text file\n"},
      {"NonUtf8Script", {{"s.txt", "0 0\n1 \xff\n"}}, {"render", "@/s.txt"}, 2,
       "@/s.txt:2:3: invalid UTF-8 byte 0xFF, expected a UTF-8 text file\n"},
      {"FolderAsScript", {{"s.txt/keep", ""}}, {"render", "@/s.txt"}, 2,
       "@/s.txt: is a folder, expected a text file\n"},
      {"MissingScript", {}, {"render", "@/nope.txt"}, 2, "@/nope.txt: no such file\n"},
      // --- options --------------------------------------------------------
      {"FpsZeroOption", {{"s.txt", kOk}}, {"render", "@/s.txt", "--fps", "0"}, 2,
       "--fps: 0 is not a frame rate; expected a number from 0.01 to 1000\n"},
      {"FpsNanOption", {{"s.txt", kOk}}, {"render", "@/s.txt", "--fps", "nan"}, 2,
       "--fps: nan is not a frame rate; expected a number from 0.01 to 1000\n"},
      {"SizeZeroOption", {{"s.txt", kOk}}, {"render", "@/s.txt", "--size", "0x0"}, 2,
       "--size: '0x0" + size_msg},
      {"SizeMalformedOption", {{"s.txt", kOk}}, {"render", "@/s.txt", "--size", "12xx"}, 2,
       "--size: '12xx" + size_msg},
      {"SizeHugeOption", {{"s.txt", kOk}}, {"render", "@/s.txt", "--size", "100000x100000"}, 2,
       "--size: '100000x100000" + size_msg},
      {"FramesReversed", {{"s.txt", kOk}}, {"render", "@/s.txt", "--frames", "20-10"}, 2,
       "--frames:1:1: range 20-10 is reversed, expected FIRST-LAST with FIRST <= LAST\n"},
      {"FramesEmpty", {{"s.txt", kOk}}, {"render", "@/s.txt", "--frames", ""}, 2,
       "--frames:1:1: expected frames such as '0-99', '0-99x10' or '0,5,9', got nothing\n"},
      {"FramesUnfinished", {{"s.txt", kOk}}, {"render", "@/s.txt", "--frames", "5-"}, 2,
       "--frames:1:3: expected a frame number (0 or more), got the end\n"},
      {"FrameOutsideTheScript", {{"s.txt", kOk}}, {"render", "@/s.txt", "--frames", "40"}, 2,
       "--frames:1:1: frame 40 is past the last frame 29 (the script has 30 frames, numbered "
       "from 0)\n"},
      {"RangeOutsideTheScript", {{"s.txt", kOk}}, {"render", "@/s.txt", "--frames", "3,40-50"}, 2,
       "--frames:1:3: range 40-50 starts past the last frame 29 (the script has 30 frames, "
       "numbered from 0)\n"},
      {"TraceFramesReversed", {{"s.txt", kOk}}, {"trace", "@/s.txt", "-o", "@/t.csv", "--frames", "9-3"}, 2,
       "--frames:1:1: range 9-3 is reversed, expected FIRST-LAST with FIRST <= LAST\n"},
      {"OverwriteAndSkipExisting", {{"s.txt", kOk}},
       {"render", "@/s.txt", "--overwrite", "--skip-existing"}, 1,
       "--skip-existing excludes --overwrite" + usage},
      {"ThreadsZero", {{"s.txt", kOk}}, {"render", "@/s.txt", "--threads", "0"}, 1,
       "--threads: Value 0 not in range 1 to 1024" + usage},
      {"UnknownOption", {{"s.txt", kOk}}, {"render", "@/s.txt", "--bogus"}, 1,
       "The following argument was not expected: --bogus" + usage},
      {"RenderProgressUnknown", {{"s.txt", kOk}}, {"render", "@/s.txt", "--progress", "fast"}, 1,
       "--progress: fast not in {auto,bar,lines,openjd,none}" + usage},
      {"RenderExrCompressionUnknown", {{"s.txt", kOk}}, {"render", "@/s.txt", "--exr-compression", "lzw"}, 1,
       "--exr-compression: lzw not in {none,rle,zips,zip,piz,pxr24,b44,b44a,dwaa,dwab}" + usage},
      {"BackgroundOptionMalformed", {{"s.txt", kOk}}, {"render", "@/s.txt", "--background", "#fff"}, 2,
       "--background: '#fff' is not a background; expected #rrggbb (an sRGB colour in hex, e.g. "
       "'#336699'), transparent or default\n"},
      {"ExportFormatUnknown", {{"s.txt", kOk}}, {"export", "@/s.txt", "--format", "obj", "-o", "@/m.obj"}, 1,
       "--format: obj not in {bvh,gltf,glb}" + usage},
      {"PatternWithoutFrameNumber", {{"s.txt", kOk}},
       {"render", "@/s.txt", "--output", "@/out/f.png", "--quiet"}, 2,
       "--output: output pattern '@/out/f.png' has no frame number but 30 frames are selected; "
       "expected #### or %04d in the file name\n"},
      {"PatternExtensionAgainstFormat", {{"s.txt", kOk}},
       {"render", "@/s.txt", "--output", "@/out/f.####.exr", "--format", "png", "--quiet"}, 2,
       "--output: output pattern '@/out/f.####.exr' ends in .exr but the format is png; "
       "expected a pattern ending in .png\n"},
      {"PatternExtensionNotAnImageFormat", {{"s.txt", kOk}},
       {"render", "@/s.txt", "--output", "@/out/f.####.jpg", "--quiet"}, 2,
       "--output: output pattern '@/out/f.####.jpg' ends in .jpg; expected a pattern ending in "
       ".png (dogwalk writes .png and .exr frames)\n"},
      {"PatternWithoutExtension", {{"s.txt", kOk}},
       {"render", "@/s.txt", "--output", "@/out/f.####", "--format", "exr", "--quiet"}, 2,
       "--output: output pattern '@/out/f.####' has no extension; expected a pattern ending in "
       ".exr (dogwalk writes .png and .exr frames)\n"},
      // --- the dog definition ---------------------------------------------
      {"DogValueNotANumber", {{"s.txt", dog_script("d.dog")}, {"d.dog", bad_number}, {"leg-cycles.txt", cycles}},
       {"render", "@/s.txt"}, 2,
       "@/d.dog:" + PositionOf(bad_number, "swing_s fast", 8) + ": 'swing_s' must be a number, got 'fast'\n"},
      {"DogValueOutOfRange", {{"s.txt", dog_script("d.dog")}, {"d.dog", bad_range}, {"leg-cycles.txt", cycles}},
       {"render", "@/s.txt"}, 2,
       "@/d.dog:" + PositionOf(bad_range, "\nhumerus_m -0.1", 11) + ": 'humerus_m' must be between 0.001 and 5, got -0.1\n"},
      {"DogUnknownKey", {{"s.txt", dog_script("d.dog")}, {"d.dog", unknown_key}, {"leg-cycles.txt", cycles}},
       {"render", "@/s.txt"}, 2,
       "@/d.dog:" + PositionOf(unknown_key, "\nwings", 1) + ": unknown key 'wings' in section '[body]'\n"},
      {"DogHullSectionWithoutSize", {{"s.txt", dog_script("d.dog")}, {"d.dog", flat_chest}, {"leg-cycles.txt", cycles}},
       {"render", "@/s.txt"}, 2,
       "@/d.dog:" + PositionOf(flat_chest, "\nchest_m 0 0.1 0", 1) +
           ": 'chest_m' needs a positive half width and half height, got 0 0.1\n"},
      {"DogElbowLimitOutOfRange", {{"s.txt", dog_script("d.dog")}, {"d.dog", elbow_range}, {"leg-cycles.txt", cycles}},
       {"render", "@/s.txt"}, 2,
       "@/d.dog:" + PositionOf(elbow_range, "\nmax_elbow_deg 190", 15) +
           ": 'max_elbow_deg' must be between 100 and 179, got 190\n"},
      {"DogOldBodyKey", {{"s.txt", dog_script("d.dog")}, {"d.dog", old_body_key}, {"leg-cycles.txt", cycles}},
       {"render", "@/s.txt"}, 2,
       "@/d.dog:" + PositionOf(old_body_key, "\nrest_weight", 1) + ": unknown key 'rest_weight' in section '[body]'\n"},
      {"DogNeckCarriageNeedsThreeGaits", {{"s.txt", dog_script("d.dog")}, {"d.dog", one_neck}, {"leg-cycles.txt", cycles}},
       {"render", "@/s.txt"}, 2,
       "@/d.dog:" + PositionOf(one_neck, "\nneck_deg 40", 1) + ": 'neck_deg' takes 3 number(s), got 1\n"},
      {"DogClearanceNeedsThreeGaits", {{"s.txt", dog_script("d.dog")}, {"d.dog", one_clearance}, {"leg-cycles.txt", cycles}},
       {"render", "@/s.txt"}, 2,
       "@/d.dog:" + PositionOf(one_clearance, "\nfore_clearance_m 0.08", 1) +
           ": 'fore_clearance_m' takes 3 number(s), got 1\n"},
      {"DogScapulaPivotOutOfRange", {{"s.txt", dog_script("d.dog")}, {"d.dog", scapula_pivot}, {"leg-cycles.txt", cycles}},
       {"render", "@/s.txt"}, 2,
       "@/d.dog:" + PositionOf(scapula_pivot, "\nscapula_pivot 0.95", 15) +
           ": 'scapula_pivot' must be between 0 and 0.9, got 0.95\n"},
      {"DogTurnFrictionOutOfRange", {{"s.txt", dog_script("d.dog")}, {"d.dog", no_grip}, {"leg-cycles.txt", cycles}},
       {"render", "@/s.txt"}, 2,
       "@/d.dog:" + PositionOf(no_grip, "\nfriction 0", 10) +
           ": 'friction' must be between 0.05 and 3, got 0\n"},
      {"DogTurnRadiusNeedsThreeGaits", {{"s.txt", dog_script("d.dog")}, {"d.dog", one_radius}, {"leg-cycles.txt", cycles}},
       {"render", "@/s.txt"}, 2,
       "@/d.dog:" + PositionOf(one_radius, "\nmin_radius_m 0.4", 1) +
           ": 'min_radius_m' takes 3 number(s), got 1\n"},
      {"DogMissingKey", {{"s.txt", dog_script("d.dog")}, {"d.dog", missing_key}, {"leg-cycles.txt", cycles}},
       {"render", "@/s.txt"}, 2,
       "@/d.dog: section '[gait choice]' needs 'top_speed_mps'\n"},
      {"DogFileMissing", {{"s.txt", dog_script("d.dog")}}, {"render", "@/s.txt"}, 2,
       "@/s.txt:1:5: cannot read the dog definition: @/d.dog: no such file\n"},
      {"DogFileBinary", {{"s.txt", dog_script("d.dog")}, {"d.dog", std::string("[body]\n\0", 8)}},
       {"render", "@/s.txt"}, 2,
       "@/d.dog:2:1: this is a binary file (it contains a NUL byte), expected a text file\n"},
      {"DogCurvesFileMissing", {{"s.txt", dog_script("d.dog")}, {"d.dog", missing_cycles}},
       {"render", "@/s.txt"}, 2, "@/nope.txt: no such file\n"},
      // --- the output place -------------------------------------------------
      {"OutputFolderIsAFile", {{"s.txt", kOk}, {"out", "a file"}}, {"render", "@/s.txt"}, 3,
       "dogwalk: output folder @/out is not a folder\n"},
      {"OutputFolderCannotBeCreated", {{"s.txt", kOk}},
       {"render", "@/s.txt", "--output", "/proc/dogwalk-test/f.####.png", "--quiet"}, 3,
       "dogwalk: cannot create output folder /proc/dogwalk-test: No such file or directory\n"},
      {"ExistingFrameRefused", {{"s.txt", kOk}, {"out/f.0004.png", "old"}, {"out/f.0007.png", "old"}},
       {"render", "@/s.txt", "--frames", "0-9"}, 3,
       "dogwalk: @/out/f.0004.png already exists (and 1 more of the selected frames); pass "
       "--overwrite to replace existing frames or --skip-existing to keep them\n"},
      // --- trace, export and diagram outputs (docs/robustness.md, "Outputs") ---
      {"TraceOverItsOwnScript", {{"s.txt", kOk}}, {"trace", "@/s.txt", "-o", "@/s.txt", "--overwrite"}, 3,
       "dogwalk: cannot write @/s.txt: it is the input @/s.txt; choose another output file\n"},
      {"ExportOverTheDogFile", {{"s.txt", dog_script("d.dog")}, {"d.dog", dog}, {"leg-cycles.txt", cycles}},
       {"export", "@/s.txt", "-o", "@/leg-cycles.txt", "--overwrite"}, 3,
       "dogwalk: cannot write @/leg-cycles.txt: it is the input @/leg-cycles.txt; choose another "
       "output file\n"},
      {"TraceExistingOutput", {{"s.txt", kOk}, {"t.csv", "mine"}}, {"trace", "@/s.txt", "-o", "@/t.csv"}, 3,
       "dogwalk: @/t.csv already exists; pass --overwrite to replace it\n"},
      {"ExportExistingOutput", {{"s.txt", kOk}, {"m.bvh", "mine"}}, {"export", "@/s.txt", "-o", "@/m.bvh"}, 3,
       "dogwalk: @/m.bvh already exists; pass --overwrite to replace it\n"},
      {"DiagramExistingOutput", {{"s.txt", kOk}, {"d.png", "mine"}}, {"diagram", "@/s.txt", "-o", "@/d.png"}, 3,
       "dogwalk: @/d.png already exists; pass --overwrite to replace it\n"},
      {"TraceEmptyOutputPath", {{"s.txt", kOk}}, {"trace", "@/s.txt", "-o", ""}, 2,
       "--output: the path is empty; expected a file name, or '-' for standard output\n"},
      {"TraceOutputIsAFolder", {{"s.txt", kOk}, {"sub/x", "x"}}, {"trace", "@/s.txt", "-o", "@/sub", "--overwrite"}, 3,
       "dogwalk: cannot write @/sub: it is a folder, expected a regular file\n"},
      {"TraceToAFullDevice", {{"s.txt", kOk}}, {"trace", "@/s.txt", "-o", "/dev/full"}, 3,
       "dogwalk: cannot write /dev/full: No space left on device\n"},
      {"RenderFrameIsAFolder", {{"s.txt", kOk}, {"out/f.0003.png/x", "x"}},
       {"render", "@/s.txt", "--overwrite"}, 3,
       "dogwalk: cannot write @/out/f.0003.png: it is a folder, expected a regular file\n"},
      {"RenderSkipOverAFolder", {{"s.txt", kOk}, {"out/f.0003.png/x", "x"}},
       {"render", "@/s.txt", "--skip-existing"}, 3,
       "dogwalk: cannot write @/out/f.0003.png: it is a folder, expected a regular file\n"},
      {"RenderFrameNumberInAFolder", {{"s.txt", kOk}}, {"render", "@/s.txt", "--output", "o1/####/f.png"}, 2,
       "--output: output pattern 'o1/####/f.png' has its frame number in a folder name (column 4); "
       "expected the frame number in the file name, such as out/walk/walk.####.png\n"},
      {"RenderFileNameTooLong", {{"s.txt", kOk}},
       {"render", "@/s.txt", "--output", "o1/" + std::string(250, 'a') + ".####.png"}, 2,
       "--output: output pattern makes file names of 259 bytes; expected at most 255 (the file "
       "system's limit)\n"},
  };
}

class BadInputTest : public ::testing::TestWithParam<BadInput> {};

TEST_P(BadInputTest, IsRefusedWithItsMessageAndWritesNothing) { ExpectRefused(GetParam()); }

INSTANTIATE_TEST_SUITE_P(Catalogue, BadInputTest, ::testing::ValuesIn(Catalogue()),
                         [](const auto& info) { return info.param.name; });

// Permission cases. Root passes permission checks by its capabilities, so as
// root the binary runs without CAP_DAC_OVERRIDE and CAP_DAC_READ_SEARCH
// (RunDogwalkUnderFileModes): the same chmod, the same refusal, for every user.
TEST(BadInputPermissionsTest, UnreadableScript) {
  if (const std::string why = FileModesUnenforceable(); !why.empty()) GTEST_SKIP() << why;
  TempDir dir;
  const std::string script = dir.Write("s.txt", kOk);
  ASSERT_EQ(chmod(script.c_str(), 0), 0);
  const RunResult r =
      RunDogwalkUnderFileModes({"render", script, "--output", dir.path().string() + "/out/f.####.png"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, script + ": cannot read the file: Permission denied\n");
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(Listing(dir.path()), std::vector<std::string>{"s.txt"});
}

TEST(BadInputPermissionsTest, UnwritableOutputFolder) {
  if (const std::string why = FileModesUnenforceable(); !why.empty()) GTEST_SKIP() << why;
  TempDir dir;
  const std::string script = dir.Write("s.txt", kOk);
  fs::create_directories(dir.path() / "out");
  ASSERT_EQ(chmod((dir.path() / "out").c_str(), 0555), 0);
  const RunResult r =
      RunDogwalkUnderFileModes({"render", script, "--output", dir.path().string() + "/out/f.####.png"});
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_EQ(r.err, "dogwalk: output folder " + dir.path().string() +
                       "/out is not writable: Permission denied\n");
  EXPECT_EQ(r.out, "");
  EXPECT_TRUE(fs::is_empty(dir.path() / "out"));
}

// A read-only file system refuses every user, root included: the output folder
// is bind-mounted read-only in a private mount namespace (RunInPrivateMounts).
TEST(BadInputPermissionsTest, ReadOnlyOutputFolder) {
  if (const std::string why = PrivateMountsUnavailable(); !why.empty()) GTEST_SKIP() << why;
  TempDir dir;
  const std::string script = dir.Write("s.txt", kOk);
  const fs::path out = dir.path() / "out";
  fs::create_directories(out);
  const RunResult r = RunInPrivateMounts(
      "mount --bind \"$1\" \"$1\" && mount -o remount,bind,ro \"$1\" \"$1\" || exit 99; shift; exec \"$@\"",
      {out.string(), DOGWALK_BINARY, "render", script, "--output", (out / "f.####.png").string()});
  ASSERT_NE(r.exit_code, 99) << "the read-only bind mount failed: " << r.err;
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_EQ(r.err, "dogwalk: output folder " + out.string() + " is not writable: Read-only file system\n");
  EXPECT_EQ(r.out, "");
  EXPECT_TRUE(fs::is_empty(out));
}

// A full disk: frames that fit are kept whole, the one that does not fit is
// not left behind under its name or as a temporary, and the exit code is 3.
void ExpectOnlyCompleteFrames(const fs::path& folder, const std::string& ext) {
  for (const auto& e : fs::directory_iterator(folder)) {
    const std::string name = e.path().filename().string();
    EXPECT_NE(name[0], '.') << "temporary left behind: " << name;
    EXPECT_EQ(e.path().extension(), ext) << name;
    const std::string bytes = ReadAll(e.path());
    if (ext == ".png") {
      ASSERT_GE(bytes.size(), 12u) << name;
      EXPECT_EQ(bytes.substr(bytes.size() - 8, 4), "IEND") << name << " is truncated";
    }
  }
}

// The 256 KB tmpfs (a few frames of either format fit, then the disk is full) is mounted in a private mount namespace (as root, or as
// anyone where user namespaces are allowed); what the render left on it is
// copied out, hidden temporaries included, before the namespace ends.
TEST(BadInputDiskTest, FullTmpfsFailsWithExit3AndKeepsNoPartialFrame) {
  if (const std::string why = PrivateMountsUnavailable(); !why.empty()) {
    GTEST_SKIP() << why << "; FileSizeLimitFailsWithExit3AndLeavesNothing covers a full disk";
  }
  TempDir dir;
  const fs::path mnt = dir.path() / "small";
  for (const std::string ext : {".png", ".exr"}) {
    const std::string script = dir.Write("s.txt", kOk);
    const fs::path out = mnt / ext.substr(1);
    const fs::path left = dir.path() / ("left-" + ext.substr(1));
    fs::create_directories(mnt);
    fs::create_directories(left);
    const RunResult r = RunInPrivateMounts(
        "mount -t tmpfs -o size=256k tmpfs \"$1\" || exit 99; m=$1; left=$2; shift 2; \"$@\"; rc=$?; "
        "cp -a \"$m\"/. \"$left\" || exit 98; exit $rc",
        {mnt.string(), left.string(), DOGWALK_BINARY, "render", script, "--size", "640x360", "--threads", "1",
         "--quiet", "--output", (out / ("f.####" + ext)).string()});
    ASSERT_NE(r.exit_code, 99) << "the tmpfs mount failed: " << r.err;
    ASSERT_NE(r.exit_code, 98) << "copying the tmpfs out failed: " << r.err;
    EXPECT_EQ(r.exit_code, 3) << ext << r.err;
    // The reason is the write's own error, not a guess.
    EXPECT_TRUE(std::regex_match(r.err, std::regex("dogwalk: cannot write " + out.string() +
                                                   "/f\\.[0-9]{4}\\" + ext +
                                                   ": No space left on device\n")))
        << r.err;
    EXPECT_EQ(r.out, "");
    ASSERT_TRUE(fs::is_directory(left / ext.substr(1))) << ext;
    EXPECT_FALSE(fs::is_empty(left / ext.substr(1))) << ext << ": no frame fitted, so the test proves little";
    ExpectOnlyCompleteFrames(left / ext.substr(1), ext);
    EXPECT_TRUE(fs::is_empty(mnt)) << "the tmpfs was mounted outside the namespace";
  }
}

TEST(BadInputDiskTest, FileSizeLimitFailsWithExit3AndLeavesNothing) {
  // RLIMIT_FSIZE set in the child by the shell's ulimit, SIGXFSZ left as it
  // is (dogwalk ignores it itself, so write() fails with EFBIG): every frame
  // is larger than the limit.
  TempDir dir;
  const std::string script = dir.Write("s.txt", kOk);
  for (const std::string ext : {".png", ".exr"}) {
    const fs::path out = dir.path() / ext.substr(1);
    const RunResult r = RunProgram(
        "/bin/sh", {"-c", "ulimit -f 2 && exec \"$@\"", "sh", DOGWALK_BINARY,
                    "render", script, "--size", "640x360", "--threads", "2", "--quiet",
                    "--frames", "0-3", "--output", (out / ("f.####" + ext)).string()});
    EXPECT_EQ(r.exit_code, 3) << ext << r.err;
    EXPECT_TRUE(std::regex_match(r.err, std::regex("dogwalk: cannot write " + out.string() +
                                                   "/f\\.000[0-3]\\" + ext +
                                                   ": File too large\n")))
        << r.err;
    EXPECT_TRUE(fs::is_empty(out)) << ext;
  }
}

}  // namespace
}  // namespace dogwalk::testing
