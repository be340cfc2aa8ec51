// Golden frames of the renderer on the hand-made stick dog: each camera, the
// HUD, PNG and EXR. (Golden frames of the real dog are in dog_golden_test.cpp.)
#include <filesystem>

#include <gtest/gtest.h>

#include "dogwalk/app/render_job.h"
#include "golden/golden.h"
#include "render/stick_dog.h"

namespace dogwalk::testing {
namespace {
namespace fs = std::filesystem;

struct Case {
  const char* name;
  CameraKind camera;
  ImageFormat format;
  bool hud;
  long long frame;
};

class StickGolden : public ::testing::TestWithParam<Case> {};

TEST_P(StickGolden, MatchesReference) {
  const Case& c = GetParam();
  const StickDog dog(60, 2.0);
  const std::string ext = c.format == ImageFormat::kPng ? "png" : "exr";
  RenderJobOptions o;
  o.frames = {c.frame};
  o.width_px = 320;
  o.height_px = 180;
  o.camera = c.camera;
  o.encode.format = c.format;
  o.hud = c.hud;
  o.existing = ExistingFrames::kOverwrite;
  o.pattern = (fs::path(GoldenOutputDir()) / (std::string(c.name) + "." + ext)).string();
  RunRenderJob(dog, o);
  EXPECT_EQ(CompareToGolden(o.pattern, std::string(c.name) + "." + ext), "");
}

INSTANTIATE_TEST_SUITE_P(
    Cameras, StickGolden,
    ::testing::Values(Case{"stick_follow", CameraKind::kFollow, ImageFormat::kPng, false, 7},
                      Case{"stick_fixed", CameraKind::kFixed, ImageFormat::kPng, false, 25},
                      Case{"stick_three_quarter", CameraKind::kThreeQuarter, ImageFormat::kPng, false, 7},
                      Case{"stick_hud", CameraKind::kFollow, ImageFormat::kPng, true, 13},
                      Case{"stick_follow_exr", CameraKind::kFollow, ImageFormat::kExr, false, 7}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace dogwalk::testing
