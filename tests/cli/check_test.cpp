// `dogwalk check` on real files: exit codes, stdout only on success, every
// message verbatim on stderr.
#include <gtest/gtest.h>

#include "cli/run_binary.h"

#include <sstream>

namespace dogwalk::testing {
namespace {

// The steady gaits of check's "gaits" rows, in order, space separated
// (connecting-state rows left out).
std::string SteadyGaits(const std::string& out) {
  std::istringstream in(out.substr(out.find("gaits")));
  std::string line;
  std::string gaits;
  while (std::getline(in, line)) {
    if (line.find("connecting") != std::string::npos) continue;
    const size_t s = line.rfind("s  ");
    if (s == std::string::npos) continue;
    if (!gaits.empty()) gaits += ' ';
    gaits.append(line, s + 3);
  }
  return gaits;
}

TEST(CheckCliTest, DemoSummary) {
  const RunResult r = RunDogwalk({"check", "scenes/demo.txt"});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.err, "");
  EXPECT_EQ("script     scenes/demo.txt\n"
            "duration   16 s  (line 2)\n"
            "frames     480 (0-479, frame k at t = k / fps)\n"
            "fps        30  (default)\n"
            "size       1280x720  (default)\n"
            "camera     follow  (default)\n"
            "format     png  (default)\n"
            "output     (default)\n"
            "dog        (default)\n"
            "hud        off  (default)\n"
            "speed      0-6.5 m/s (0-23.4 km/h)\n"
            "keyframes  11\n"
            "memory     at most 27.4 MiB a render thread (1280x720 PNG frames)\n",
            r.out.substr(0, r.out.find("gaits")));
  // The gait timeline follows: the demo's steady gaits in order, each a row
  // "START - END s  GAIT", with connecting states between them.
  EXPECT_EQ(SteadyGaits(r.out), "stand walk trot gallop walk stand");
  EXPECT_NE(r.out.find("s  stand -> walk (connecting)\n"), std::string::npos);
}

TEST(CheckCliTest, EveryExampleSceneIsValid) {
  for (const char* name : {"demo", "walk", "trot", "gallop", "transitions", "all-forms",
                           "circle-trot", "figure-eight", "circle-gallop", "slalom",
                           "turn-on-spot"}) {
    const RunResult r = RunDogwalk({"check", std::string("scenes/") + name + ".txt"});
    EXPECT_EQ(r.exit_code, 0) << name << ": " << r.err;
    EXPECT_EQ(r.err, "") << name;
  }
}

TEST(CheckCliTest, AllFormsSummary) {
  const RunResult r = RunDogwalk({"check", "scenes/all-forms.txt"});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ("script     scenes/all-forms.txt\n"
            "duration   15 s  (line 5)\n"
            "frames     450 (0-449, frame k at t = k / fps)\n"
            "fps        30  (line 6)\n"
            "size       960x540  (line 7)\n"
            "camera     three-quarter  (line 8)\n"
            "format     png  (line 9)\n"
            "output     out/all-forms/all-forms.####.png  (line 10)\n"
            "dog        scenes/dogs/default.dog  (line 11)\n"
            "hud        off  (line 12)\n"
            "speed      0-2.235 m/s (0-8.047 km/h)\n"
            "keyframes  9\n"
            "memory     at most 15.8 MiB a render thread (960x540 PNG frames)\n",
            r.out.substr(0, r.out.find("gaits")));
  // The script ends on its last key at 0 m/s; the dog has stopped just before
  // and stands to the end (with the default dog's timing it stops straight out
  // of its last walking step, every paw already where it can stay planted).
  EXPECT_EQ(SteadyGaits(r.out), "stand walk trot walk stand");
  EXPECT_NE(r.out.find(" -   15.000 s  stand\n"), std::string::npos) << r.out;
}

TEST(CheckCliTest, SeveralErrorsAllOnStderrNothingOnStdout) {
  TempDir dir;
  const std::string path = dir.Write("bad.txt",
                                     "duration 12\n"
                                     "fps 30\n"
                                     "0 0\n"
                                     "1 fast\n"
                                     "fps 24\n"
                                     "0.5 1\n"
                                     "2 90km/h\n");
  const RunResult r = RunDogwalk({"check", path});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, path + ":4:3: speed must be a number in m/s, got 'fast'\n" +
                       path + ":5:1: duplicate setting 'fps', first set at line 2\n" +
                       path + ":6:1: time must be later than the previous keyframe's 1 s (line 4), "
                              "got '0.5'\n" +
                       path + ":7:3: speed must be at most 20 m/s, got '90km/h' (25 m/s)\n");
}

TEST(CheckCliTest, MissingFileAndFolder) {
  RunResult r = RunDogwalk({"check", "scenes/no-such-script.txt"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, "scenes/no-such-script.txt: no such file\n");
  r = RunDogwalk({"check", "scenes"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, "scenes: is a folder, expected a text file\n");
  r = RunDogwalk({"check", ""});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "the file name is empty, expected the path of a text file\n");
}

TEST(CheckCliTest, BinaryAndNonUtf8Files) {
  TempDir dir;
  const std::string binary = dir.Write("a.png", std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16));
  RunResult r = RunDogwalk({"check", binary});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, binary + ":3:1: this is a binary file (it contains a NUL byte), expected a text file\n");
  const std::string nul = dir.Write("nul.txt", std::string("duration 1\n0 \0", 14));
  r = RunDogwalk({"check", nul});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err,
            nul + ":2:3: this is a binary file (it contains a NUL byte), expected a text file\n");
  const std::string latin1 = dir.Write("latin1.txt", "# caf\xE9\nduration 1\n");
  r = RunDogwalk({"check", latin1});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, latin1 + ":1:6: invalid UTF-8 byte 0xE9, expected a UTF-8 text file\n");
}

TEST(CheckCliTest, CrlfAndByteOrderMarkAreAccepted) {
  TempDir dir;
  const std::string path =
      dir.Write("crlf.txt", "\xEF\xBB\xBF# windows\r\nduration 2\r\n0 0\r\n1.5s 1.0m/s\r\n");
  const RunResult r = RunDogwalk({"check", path});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_NE(r.out.find("frames     60 (0-59"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("speed      0-1 m/s (0-3.6 km/h)\n"), std::string::npos) << r.out;
}

TEST(CheckCliTest, EmptyFile) {
  TempDir dir;
  const std::string path = dir.Write("empty.txt", "");
  const RunResult r = RunDogwalk({"check", path});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, path + ": the script is empty, expected 'duration SECONDS' and/or keyframe "
                          "lines 'TIME SPEED'\n");
}

TEST(CheckCliTest, UnwritableStdoutIsAnOutputFailure) {
  const RunResult r = RunProgram(
      "/bin/sh", {"-c", std::string("exec '") + DOGWALK_BINARY + "' check scenes/demo.txt > /dev/full"});
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_EQ(r.err, "dogwalk: cannot write the summary to standard output: No space left on device\n");
}

}  // namespace
}  // namespace dogwalk::testing
