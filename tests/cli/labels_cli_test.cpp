// dogwalk render --labels through the binary: every joint of the real dog is
// named beside its projected pixel, and the labels are all that changes.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <OpenImageIO/imagebuf.h>
#include <gtest/gtest.h>

#include "cli/run_binary.h"
#include "dogwalk/app/animation.h"
#include "dogwalk/app/camera_track.h"
#include "dogwalk/common/text_file.h"
#include "dogwalk/output/joint_labels.h"
#include "dogwalk/script/script.h"

namespace dogwalk::testing {
namespace {
namespace fs = std::filesystem;

constexpr int kW = 960, kH = 540;

std::vector<float> ReadRgb(const std::string& path) {
  OIIO::ImageBuf buf(path);
  EXPECT_TRUE(buf.read(0, 0, true, OIIO::TypeDesc::FLOAT)) << buf.geterror();
  EXPECT_EQ(buf.spec().width, kW);
  EXPECT_EQ(buf.spec().height, kH);
  std::vector<float> px(static_cast<size_t>(kW) * kH * 3);
  buf.get_pixels(OIIO::ROI(0, kW, 0, kH, 0, 1, 0, 3), OIIO::TypeDesc::FLOAT, px.data());
  return px;
}

// Distance from p to segment a-b.
double SegmentDistance(Vec2 p, Vec2 a, Vec2 b) {
  const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
  const double t = len2 > 0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / len2, 0.0, 1.0) : 0;
  return std::hypot(p.x - a.x - t * dx, p.y - a.y - t * dy);
}

TEST(LabelsCli, EveryJointIsNamedBesideItsPixelAndNothingElseChanges) {
  TempDir dir;
  for (const char* camera : {"follow", "front"}) {
    SCOPED_TRACE(camera);
    const std::string plain = (dir.path() / (std::string(camera) + "-plain.png")).string();
    const std::string labelled = (dir.path() / (std::string(camera) + "-labels.png")).string();
    for (const auto& [out, labels] : {std::pair{plain, false}, std::pair{labelled, true}}) {
      std::vector<std::string> args = {"render", "scenes/demo.txt", "--frames", "225",
                                       "--size", "960x540", "--camera", camera,
                                       "--style", "skeleton", "--output", out, "--quiet"};
      if (labels) args.push_back("--labels");
      const RunResult r = RunDogwalk(args);
      ASSERT_EQ(r.exit_code, 0) << r.err;
    }
    // Where the renderer put each label, from the same skeleton, pose and camera.
    const Animation a = Animation::Load(ParseScript(ReadTextFile("scenes/demo.txt"), "scenes/demo.txt"));
    CameraKind kind;
    ASSERT_TRUE(CameraKindFromName(camera, &kind));
    const CameraTrack track(a, kind, kW, kH);
    const Camera cam = track.At(a.TravelM(225));
    const Pose pose = a.PoseAt(225);
    const std::vector<JointLabel> labels =
        PlaceJointLabels(a.skeleton(), pose.world_m, cam, kW, kH, JointLabelSizePx(kH));
    ASSERT_EQ(labels.size(), a.skeleton().joints.size());
    for (size_t i = 0; i < labels.size(); ++i) {
      EXPECT_EQ(labels[i].text, a.skeleton().joints[i].name);
      const Vec2 joint = cam.ToPixel(pose.world_m[i]);
      EXPECT_EQ(labels[i].anchor_px.x, joint.x);
      EXPECT_EQ(labels[i].anchor_px.y, joint.y);
    }
    const std::vector<float> p = ReadRgb(plain), l = ReadRgb(labelled);
    std::vector<int> ink(labels.size(), 0);
    int stray = 0;
    for (int y = 0; y < kH; ++y) {
      for (int x = 0; x < kW; ++x) {
        const size_t k = (static_cast<size_t>(y) * kW + x) * 3;
        if (p[k] == l[k] && p[k + 1] == l[k + 1] && p[k + 2] == l[k + 2]) continue;
        bool explained = false;
        for (size_t j = 0; j < labels.size(); ++j) {
          const JointLabel& b = labels[j];
          if (x >= b.box_x0 && x < b.box_x1 && y >= b.box_y0 && y < b.box_y1) {
            ++ink[j];
            explained = true;
          } else if (b.leader) {
            const Vec2 near{std::clamp(b.anchor_px.x, double(b.box_x0), double(b.box_x1)),
                            std::clamp(b.anchor_px.y, double(b.box_y0), double(b.box_y1))};
            explained = explained || SegmentDistance({x + 0.5, y + 0.5}, b.anchor_px, near) < 2;
          }
        }
        stray += !explained;
      }
    }
    EXPECT_EQ(stray, 0);  // every changed pixel is a label's text or leader
    for (size_t j = 0; j < labels.size(); ++j) {
      EXPECT_GT(ink[j], 10) << labels[j].text;  // and every label is drawn
    }
  }
}

}  // namespace
}  // namespace dogwalk::testing
