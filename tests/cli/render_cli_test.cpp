// dogwalk render on the command line: option errors (each with its message
// and exit code, nothing written) and scripts/make-video.sh.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>

#include "cli/run_binary.h"
#include "dogwalk/output/frame_writer.h"

namespace dogwalk::testing {
namespace {
namespace fs = std::filesystem;

struct ErrorCase {
  std::vector<std::string> args;  // after "render <script>"
  int exit_code;
  std::string err;
};

TEST(RenderCliTest, OptionErrorsSayWhatIsExpectedAndWriteNothing) {
  TempDir dir;
  const std::string script = dir.Write("w.txt", "duration 2\n0 0\n1 0.9\n");
  const std::string out = (dir.path() / "out" / "w.####.png").string();
  const ErrorCase cases[] = {
      {{"--size", "12xx"}, 2,
       "--size: '12xx' is not an image size; expected WIDTHxHEIGHT such as 1280x720, each side "
       "1 to 16384 pixels\n"},
      {{"--size", "0x0"}, 2,
       "--size: '0x0' is not an image size; expected WIDTHxHEIGHT such as 1280x720, each side "
       "1 to 16384 pixels\n"},
      {{"--size", "100000x100000"}, 2,
       "--size: '100000x100000' is not an image size; expected WIDTHxHEIGHT such as 1280x720, "
       "each side 1 to 16384 pixels\n"},
      {{"--size", "16384x16384"}, 2,
       "--size: 16384x16384 is 268435456 pixels; expected at most 33177600 (7680x4320)\n"},
      {{"--fps", "0"}, 2, "--fps: 0 is not a frame rate; expected a number from 0.01 to 1000\n"},
      {{"--output", (dir.path() / "a.##.b.#.png").string()}, 2,
       "--output: output pattern '" + (dir.path() / "a.##.b.#.png").string() +
           "' has a second frame number at column " +
           std::to_string((dir.path() / "a.##.b.").string().size() + 1) +
           "; expected one frame number written as #### or %04d\n"},
      {{"--format", "exr"}, 2,
       "--output: output pattern '" + out + "' ends in .png but the format is exr; expected a "
       "pattern ending in .exr\n"},
      {{"--frames", "70-80"}, 2,
       "--frames:1:1: range 70-80 starts past the last frame 59 (the script has 60 frames, "
       "numbered from 0)\n"},
      {{"--overwrite", "--skip-existing"}, 1,
       "--skip-existing excludes --overwrite\nRun with --help for more information.\n"},
      {{"--camera", "top"}, 1,
       "--camera: top not in {follow,fixed,three-quarter,front}\nRun with --help for more "
       "information.\n"},
      {{"--png-compression", "12"}, 1,
       "--png-compression: Value 12 not in range 0 to 9\nRun with --help for more "
       "information.\n"},
      {{"--exr-compression", "zip2"}, 1,
       "--exr-compression: zip2 not in {none,rle,zips,zip,piz,pxr24,b44,b44a,dwaa,dwab}\nRun "
       "with --help for more information.\n"},
  };
  for (const ErrorCase& c : cases) {
    std::vector<std::string> args = {"render", script};
    if (c.args[0] != "--output") args.insert(args.end(), {"--output", out});
    args.insert(args.end(), c.args.begin(), c.args.end());
    const RunResult r = RunDogwalk(args);
    std::string joined;
    for (const auto& a : c.args) joined += a + " ";
    EXPECT_EQ(r.exit_code, c.exit_code) << joined << r.err;
    EXPECT_EQ(r.err, c.err) << joined;
    EXPECT_EQ(r.out, "") << joined;
    EXPECT_FALSE(fs::exists(dir.path() / "out")) << joined;
  }
}

TEST(RenderCliTest, ExistingFramesAreRefusedWithoutOverwriteOrSkip) {
  TempDir dir;
  const std::string script = dir.Write("w.txt", "duration 2\n0 0\n1 0.9\n");
  const std::string frame = dir.Write("out/w.0003.png", "not really a png");
  const RunResult r = RunDogwalk(
      {"render", script, "--output", (dir.path() / "out" / "w.####.png").string(), "--frames", "0-5"});
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_EQ(r.err, "dogwalk: " + frame +
                       " already exists; pass --overwrite to replace existing frames or "
                       "--skip-existing to keep them\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path() / "out"), fs::directory_iterator()), 1);
}

bool HaveFfmpeg() { return std::system("command -v ffmpeg > /dev/null 2>&1") == 0; }

TEST(MakeVideoTest, AssemblesAnOddSizedSequenceFromItsFirstFrame) {
  if (!HaveFfmpeg()) GTEST_SKIP() << "ffmpeg not installed";
  TempDir dir;
  Image image(33, 17);
  FrameWriter writer({ImageFormat::kPng, 1});
  fs::create_directories(dir.path() / "frames");
  for (int f = 12; f < 18; ++f) {
    image.Clear({f / 20.0f, 0.5f, 0.2f, 1});
    writer.Write(image, {}, (dir.path() / "frames" / ("w." + std::to_string(1000 + f).substr(1) + ".png")).string());
  }
  const std::string video = (dir.path() / "w.mp4").string();
  RunResult r = RunProgram("scripts/make-video.sh", {(dir.path() / "frames").string(), video, "--fps", "24"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "make-video.sh: " + video + ": 6 frames from 12 at 24 fps\n");
  r = RunProgram("/usr/bin/env", {"ffprobe", "-v", "error", "-count_frames", "-show_entries",
                                  "stream=codec_name,width,height,pix_fmt,r_frame_rate,nb_read_frames",
                                  "-of", "compact=p=0", video});
  EXPECT_EQ(r.out, "codec_name=h264|width=34|height=18|pix_fmt=yuv420p|r_frame_rate=24/1|nb_read_frames=6\n");
  // A second run refuses to replace the video; a gap is named.
  r = RunProgram("scripts/make-video.sh", {(dir.path() / "frames").string(), video});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "make-video.sh: " + video + " exists; pass --overwrite to replace it\n");
  fs::remove(dir.path() / "frames" / "w.014.png");
  r = RunProgram("scripts/make-video.sh", {(dir.path() / "frames").string(), video, "--overwrite"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "make-video.sh: frame " + (dir.path() / "frames" / "w.014.png").string() +
                       " is missing (5 frames for 12..17); render it first\n");
}

}  // namespace
}  // namespace dogwalk::testing

namespace dogwalk::testing {
namespace {

TEST(RenderCliTest, RendersTheSameBytesOnAnyThreadCountWithProgressLines) {
  TempDir dir;
  const std::string a = (dir.path() / "a" / "demo.####.png").string();
  const std::string b = (dir.path() / "b" / "demo.%04d.png").string();
  RunResult r = RunDogwalk({"render", "scenes/demo.txt", "--frames", "200-209", "--size", "96x54",
                            "--threads", "1", "--output", a});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "");
  // Not a terminal: a line at every 10 %, then the summary.
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 11) << r.err;
  EXPECT_EQ(r.err.rfind("dogwalk: 1/10 frames (10 %), ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find("\ndogwalk: 10/10 frames (100 %), "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("\ndogwalk: wrote 10 frames to " + a + " in "), std::string::npos) << r.err;
  r = RunDogwalk({"render", "scenes/demo.txt", "--frames", "200-209", "--size", "96x54",
                  "--threads", "2", "--output", b, "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  for (int f = 200; f < 210; ++f) {
    const std::string name = "demo.0" + std::to_string(f) + ".png";
    EXPECT_EQ(ReadAll(dir.path() / "a" / name), ReadAll(dir.path() / "b" / name)) << name;
  }
  // Resume: delete two frames, --skip-existing renders exactly those again.
  fs::remove(dir.path() / "a" / "demo.0203.png");
  fs::remove(dir.path() / "a" / "demo.0207.png");
  r = RunDogwalk({"render", "scenes/demo.txt", "--frames", "200-209", "--size", "96x54",
                  "--output", a, "--skip-existing"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("wrote 2 frames"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("; kept 8 existing\n"), std::string::npos) << r.err;
  EXPECT_EQ(ReadAll(dir.path() / "a" / "demo.0207.png"), ReadAll(dir.path() / "b" / "demo.0207.png"));
}

TEST(RenderCliTest, ExrFromTheExtensionAndDefaultPattern) {
  TempDir dir;
  fs::copy_file("scenes/walk.txt", dir.path() / "my walk.txt");
  // The default pattern is relative to the current folder: out/<name>/<name>.####.png.
  RunOptions in_dir;
  in_dir.cwd = dir.path().string();
  RunResult r = RunDogwalk({"render", "my walk.txt", "--frames", "3", "--size", "32x18", "--quiet"}, in_dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir.path() / "out" / "my walk" / "my walk.0003.png"));
  r = RunDogwalk({"render", "my walk.txt", "--frames", "3", "--size", "32x18", "--quiet",
                  "--output", "e/w.#.exr"}, in_dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(ReadAll(dir.path() / "e" / "w.3.exr").substr(0, 4), std::string("\x76\x2f\x31\x01", 4));
}

// --exr-compression reaches the file: the compression byte of the header
// (OpenEXR's numbering, zip = 3, piz = 4), zip when not given.
TEST(RenderCliTest, ExrCompressionOption) {
  TempDir dir;
  const auto compression = [](const std::string& bytes) {
    const size_t at = bytes.find(std::string("compression\0compression\0", 24));
    return at == std::string::npos ? -1 : static_cast<int>(bytes[at + 24 + 4]);
  };
  for (const auto& [option, expected] : {std::pair<std::string, int>{"", 3}, {"piz", 4},
                                         {"none", 0}, {"dwaa", 8}}) {
    std::vector<std::string> args = {"render", "scenes/walk.txt", "--frames", "3", "--size",
                                     "32x18", "--quiet", "--output",
                                     (dir.path() / ("e-" + option + ".#.exr")).string()};
    if (!option.empty()) args.insert(args.end(), {"--exr-compression", option});
    const RunResult r = RunDogwalk(args);
    ASSERT_EQ(r.exit_code, 0) << option << ": " << r.err;
    EXPECT_EQ(compression(ReadAll(dir.path() / ("e-" + option + ".3.exr"))), expected) << option;
  }
}

}  // namespace
}  // namespace dogwalk::testing
