#include "dogwalk/app/render_job.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <numeric>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "dogwalk/common/diagnostic.h"
#include "dogwalk/output/frame_check.h"
#include "render/stick_dog.h"
#include "test_util.h"

namespace dogwalk {
namespace {
namespace fs = std::filesystem;

class RenderJobTest : public ::testing::Test {
 protected:
  RenderJobOptions Options(const std::string& sub, ImageFormat format = ImageFormat::kPng) {
    RenderJobOptions o;
    o.frames.resize(6);
    std::iota(o.frames.begin(), o.frames.end(), 0);
    o.width_px = 160;
    o.height_px = 90;
    o.encode.format = format;
    o.pattern = (dir_ / sub / (format == ImageFormat::kPng ? "f.####.png" : "f.####.exr")).string();
    return o;
  }
  testing::TempDir tmp_;
  const fs::path dir_ = tmp_.path() / "job";  // not made: a failed job must not make it
  testing::StickDog dog_{40, 2.0};
};

TEST_F(RenderJobTest, WritesEveryFrameUnderItsNumberAndReportsProgress) {
  RenderJobOptions o = Options("a");
  o.frames = {0, 3, 17};
  std::vector<long long> seen;
  const RenderJobResult r = RunRenderJob(dog_, o, [&](long long done, long long total) {
    EXPECT_EQ(total, 3);
    seen.push_back(done);
  });
  EXPECT_EQ(r.rendered, 3);
  EXPECT_EQ(r.skipped, 0);
  EXPECT_EQ(seen, (std::vector<long long>{0, 1, 2, 3}));  // 0: nothing kept, before the first frame
  for (const char* name : {"f.0000.png", "f.0003.png", "f.0017.png"})
    EXPECT_TRUE(fs::exists(dir_ / "a" / name)) << name;
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_ / "a"), fs::directory_iterator()), 3);
}

TEST_F(RenderJobTest, SameBytesForAnyThreadCountAndSplit) {
  for (ImageFormat format : {ImageFormat::kPng, ImageFormat::kExr}) {
    for (CameraKind camera : {CameraKind::kFollow, CameraKind::kThreeQuarter}) {
      RenderJobOptions one = Options("one", format), two = Options("two", format),
                       split = Options("split", format);
      one.camera = two.camera = split.camera = camera;
      // The HUD goes through a shared FreeType cache: check it too.
      one.hud = two.hud = split.hud = camera == CameraKind::kThreeQuarter;
      one.threads = 1;
      two.threads = 2;
      one.existing = two.existing = split.existing = ExistingFrames::kOverwrite;
      RunRenderJob(dog_, one);
      RunRenderJob(dog_, two);
      split.frames = {4, 5};
      RunRenderJob(dog_, split);
      split.frames = {0, 1, 2, 3};
      RunRenderJob(dog_, split);
      for (int f = 0; f < 6; ++f) {
        const std::string name = fs::path(PathPattern::Parse(one.pattern, {}).Format(f)).filename();
        const std::string bytes = testing::ReadAll(dir_ / "one" / name);
        EXPECT_FALSE(bytes.empty());
        EXPECT_EQ(bytes, testing::ReadAll(dir_ / "two" / name)) << name;
        EXPECT_EQ(bytes, testing::ReadAll(dir_ / "split" / name)) << name;
      }
    }
  }
}

TEST_F(RenderJobTest, RefusesExistingFramesUnlessToldWhatToDo) {
  RenderJobOptions o = Options("a");
  RunRenderJob(dog_, o);
  const fs::path first = dir_ / "a" / "f.0000.png";
  const auto stamp = fs::last_write_time(first);
  try {
    RunRenderJob(dog_, o);
    FAIL() << "no error";
  } catch (const OutputError& e) {
    EXPECT_EQ(std::string(e.what()),
              first.string() +
                  " already exists (and 5 more of the selected frames); pass --overwrite to "
                  "replace existing frames or --skip-existing to keep them");
  }
  EXPECT_EQ(fs::last_write_time(first), stamp);

  fs::remove(dir_ / "a" / "f.0002.png");
  o.existing = ExistingFrames::kSkip;
  RenderJobResult r = RunRenderJob(dog_, o);
  EXPECT_EQ(r.rendered, 1);
  EXPECT_EQ(r.skipped, 5);
  EXPECT_TRUE(fs::exists(dir_ / "a" / "f.0002.png"));
  EXPECT_EQ(fs::last_write_time(first), stamp);

  o.existing = ExistingFrames::kOverwrite;
  r = RunRenderJob(dog_, o);
  EXPECT_EQ(r.rendered, 6);
}

TEST_F(RenderJobTest, SkipExistingKeepsOnlyWholeFramesAndRefusesWhatIsNoFile) {
  RenderJobOptions o = Options("a");
  RunRenderJob(dog_, o);
  const auto path = [&](int f) { return dir_ / "a" / fmt::format("f.{:04d}.png", f); };
  const std::string whole = testing::ReadAll(path(0));
  std::ofstream(path(1), std::ios::trunc).flush();                        // 0 bytes
  std::ofstream(path(2), std::ios::trunc) << whole.substr(0, whole.size() / 2);  // cut short
  std::ofstream(path(3), std::ios::trunc) << "not a frame\n";
  const auto kept_stamp = fs::last_write_time(path(4));
  o.existing = ExistingFrames::kSkip;
  RenderJobResult r = RunRenderJob(dog_, o);
  EXPECT_EQ(r.skipped, 3);     // 0, 4, 5
  EXPECT_EQ(r.incomplete, 3);  // 1, 2, 3: rendered again
  EXPECT_EQ(r.rendered, 3);
  EXPECT_EQ(r.first_incomplete, path(1).string() + ": it is empty");
  for (int f : {1, 2, 3}) {
    EXPECT_EQ(FrameFileProblem(path(f).string(), ImageFormat::kPng, 160, 90), "") << f;
  }
  EXPECT_EQ(fs::last_write_time(path(4)), kept_stamp);

  // Another size is not this render's frame either.
  o.width_px = 100;
  r = RunRenderJob(dog_, o);
  EXPECT_EQ(r.incomplete, 6);
  EXPECT_EQ(r.first_incomplete, path(0).string() + ": it is 160x90, expected 100x90");

  // A folder at a frame's path: refused before anything is drawn, whatever
  // the choice for existing frames.
  fs::remove(path(5));
  fs::create_directory(path(5));
  const auto stamp = fs::last_write_time(path(0));
  for (ExistingFrames e : {ExistingFrames::kSkip, ExistingFrames::kOverwrite}) {
    o.existing = e;
    try {
      RunRenderJob(dog_, o);
      FAIL() << "no error";
    } catch (const OutputError& err) {
      EXPECT_EQ(std::string(err.what()),
                "cannot write " + path(5).string() + ": it is a folder, expected a regular file");
    }
    EXPECT_EQ(fs::last_write_time(path(0)), stamp);
  }
}

TEST_F(RenderJobTest, PatternWithoutFrameNumberOnlyForOneFrame) {
  RenderJobOptions o = Options("a");
  o.pattern = (dir_ / "poster.png").string();
  try {
    RunRenderJob(dog_, o);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "--output: output pattern '" + o.pattern +
                  "' has no frame number but 6 frames are selected; expected #### or %04d in "
                  "the file name");
  }
  EXPECT_FALSE(fs::exists(dir_));
  o.frames = {12};
  RunRenderJob(dog_, o);
  EXPECT_TRUE(fs::exists(o.pattern));
}

TEST_F(RenderJobTest, HudDrawsTextAndCancelStopsEarly) {
  RenderJobOptions plain = Options("plain"), hud = Options("hud");
  plain.frames = hud.frames = {5};
  hud.hud = true;
  RunRenderJob(dog_, plain);
  RunRenderJob(dog_, hud);
  EXPECT_NE(testing::ReadAll(dir_ / "plain" / "f.0005.png"), testing::ReadAll(dir_ / "hud" / "f.0005.png"));

  std::atomic<bool> cancel{true};
  RenderJobOptions o = Options("cancelled");
  o.cancel = &cancel;
  const RenderJobResult r = RunRenderJob(dog_, o);
  EXPECT_TRUE(r.cancelled);
  EXPECT_EQ(r.rendered, 0);
}

TEST(RenderThreads, AtMostOnePerFrameAndNoMoreThanMemoryHolds) {
  // A frame buffer drawn everywhere (RGBA float, plus depth for EXR), the
  // hull's depth window (8 bytes a pixel) and the
  // writer's buffers: for PNG the whole frame as 8-bit rows and a file buffer
  // of at least as much (libdeflate compresses in one call), and the
  // compressor; for EXR six 256-row blocks of half RGBA + float Z (here the
  // frame's 10 rows), the background row and OpenEXR's state.
  const uint64_t rows = 720u * (1 + 1280 * 3);
  EXPECT_EQ(FrameBufferBytes(1280, 720, ImageFormat::kPng),
            1280u * 720 * (16 + 8) + WriterBufferBytes(1280, 720, ImageFormat::kPng));
  EXPECT_GE(WriterBufferBytes(1280, 720, ImageFormat::kPng), 2 * rows + (1u << 20));
  EXPECT_LE(WriterBufferBytes(1280, 720, ImageFormat::kPng), 2 * rows + (2u << 20));
  EXPECT_EQ(FrameBufferBytes(100, 10, ImageFormat::kExr),
            100u * 10 * (20 + 8) + 6 * 10 * 100 * 12 + 100 * 8 + (1u << 20));
  bool capped = true;
  EXPECT_EQ(RenderThreads(8, 1000, 100, 10000, &capped), 8);
  EXPECT_FALSE(capped);
  EXPECT_EQ(RenderThreads(8, 3, 100, 10000, &capped), 3);  // three frames, three threads
  EXPECT_FALSE(capped);
  EXPECT_EQ(RenderThreads(8, 1000, 100, 350, &capped), 3);  // 350 bytes hold three buffers
  EXPECT_TRUE(capped);
  EXPECT_EQ(RenderThreads(8, 1000, 100, 10, &capped), 1);   // always one
  EXPECT_TRUE(capped);
  EXPECT_GT(AvailableMemoryBytes(), 0u);  // Linux has /proc/meminfo
}

TEST(HudText, SaysTimeSpeedAndGait) {
  GaitSample s;
  s.time_s = 3.4666;
  s.speed_mps = 2.4;
  s.gait = Gait::kTrot;
  EXPECT_EQ(HudText(s), "t 3.47 s   2.40 m/s   trot");
  s.connecting = true;
  s.gait = Gait::kGallop;
  EXPECT_EQ(HudText(s), "t 3.47 s   2.40 m/s   to gallop");
}

}  // namespace
}  // namespace dogwalk
