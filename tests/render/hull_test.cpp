#include "dogwalk/render/hull.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "dogwalk/render/frame_painter.h"
#include "dogwalk/skeleton/dog_skeleton.h"
#include "render/stick_dog.h"

namespace dogwalk {
namespace {

constexpr Rgba kWhite{1, 1, 1, 1};
constexpr Rgba kBlack{0, 0, 0, 1};

// World positions of a skeleton's rest pose: its offsets summed down the tree.
std::vector<Vec3> RestPose(const Skeleton& skeleton) {
  std::vector<Vec3> world(skeleton.joints.size());
  for (size_t i = 0; i < skeleton.joints.size(); ++i) {
    const Joint& j = skeleton.joints[i];
    world[i] = j.parent < 0 ? j.offset_m : world[j.parent] + j.offset_m;
  }
  return world;
}

// A side view: 800 px a metre, x = 0 at pixel 320, the ground at pixel 400.
Camera SideCamera() { return Camera::Orthographic({0, 0, 0}, {320, 400}, 800, 10); }

TEST(DepthTest, HidesALineWhereASurfaceIsInFrontAndOnlyThere) {
  // A square surface at depth 1 over the left half of the image.
  const int w = 100, h = 40;
  std::vector<float> depth(w * h, kNoDepth), slope(w * h, 0);
  FillDepthTriangle({0, 0}, {50, 0}, {50, 40}, 1, 1, 1, 0, 0, w, h, depth.data(), slope.data());
  FillDepthTriangle({0, 0}, {50, 40}, {0, 40}, 1, 1, 1, 0, 0, w, h, depth.data(), slope.data());
  EXPECT_EQ(depth[20 * w + 10], 1.0f);
  EXPECT_EQ(depth[20 * w + 60], kNoDepth);
  DepthTest test;
  test.width = w, test.height = h, test.depth = depth.data(), test.slope = slope.data();

  Image image(w, h);
  image.Clear(kBlack);
  DrawLine(image, {5, 20.5}, {95, 20.5}, 3, kWhite, 2, 2, &test);  // behind the surface
  EXPECT_EQ(image.Pixel(20, 20).r, 0) << "a line behind the surface was drawn over it";
  EXPECT_EQ(image.Pixel(70, 20).r, 1) << "the line beside the surface was hidden";

  image.Clear(kBlack);
  DrawLine(image, {5, 20.5}, {95, 20.5}, 3, kWhite, 0.5f, 0.5f, &test);  // in front of it
  EXPECT_EQ(image.Pixel(20, 20).r, 1);
  EXPECT_EQ(image.Pixel(70, 20).r, 1);

  test.hidden_opacity = 0.25f;  // dimmed instead of hidden
  image.Clear(kBlack);
  DrawLine(image, {5, 20.5}, {95, 20.5}, 3, kWhite, 2, 2, &test);
  EXPECT_FLOAT_EQ(image.Pixel(20, 20).r, 0.25f);
  EXPECT_EQ(image.Pixel(70, 20).r, 1);
}

TEST(DepthTest, FillsASlopedTriangleWithItsPlaneAndKeepsTheNearest) {
  const int w = 20, h = 20;
  std::vector<float> depth(w * h, kNoDepth), slope(w * h, 0);
  // Depth 1 + x / 10 (pixel x), over the whole window.
  FillDepthTriangle({0, 0}, {20, 0}, {0, 20}, 1, 3, 1, 0, 0, w, h, depth.data(), slope.data());
  FillDepthTriangle({20, 0}, {20, 20}, {0, 20}, 3, 3, 1, 0, 0, w, h, depth.data(), slope.data());
  EXPECT_NEAR(depth[5 * w + 4], 1 + 4.5 / 10, 1e-6);
  EXPECT_NEAR(slope[5 * w + 4], 0.1, 1e-6);
  // A nearer triangle wins, a farther one does not.
  FillDepthTriangle({0, 0}, {20, 0}, {0, 20}, 0.5f, 0.5f, 0.5f, 0, 0, w, h, depth.data(),
                    slope.data());
  FillDepthTriangle({0, 0}, {20, 0}, {0, 20}, 9, 9, 9, 0, 0, w, h, depth.data(), slope.data());
  EXPECT_EQ(depth[2 * w + 2], 0.5f);
  EXPECT_NEAR(depth[18 * w + 18], 1 + 18.5 / 10, 1e-6);
}

TEST(HullLayout, DogGetsTrunkNeckHeadLegsAndTailAndAStickFigureNone) {
  const Skeleton dog = BuildDogSkeleton(SkeletonProportions{});
  const HullLayout layout = BuildHullLayout(dog, HullParams{});
  ASSERT_EQ(layout.tubes.size(), 8u);  // trunk, neck, head, 4 legs, tail
  int legs = 0;
  for (const HullTube& t : layout.tubes) legs += t.side != BodySide::kCenter;
  EXPECT_EQ(legs, 4);
  EXPECT_TRUE(BuildHullLayout(testing::StickSkeleton(), HullParams{}).empty());
}

TEST(HullFrame, RingsFollowTheSectionsOfTheDogFile) {
  const Skeleton dog = BuildDogSkeleton(SkeletonProportions{});
  const std::vector<Vec3> world = RestPose(dog);
  HullParams params;
  const HullLayout layout = BuildHullLayout(dog, params);
  HullFrame frame;
  frame.Build(layout, world, SideCamera(), 640, 480, 4);
  // The croup ring (the trunk's second): at the hip joints, half width and
  // height from [hull] croup_m, its top croup.top_m above the spine line.
  const int n = layout.ring_segments;
  const Vec3 pelvis = world[dog.Find("pelvis")];
  const auto ring = frame.world().subspan(n, n);
  double top = -1e9, bottom = 1e9, left = -1e9, right = 1e9;
  for (const Vec3& p : ring) {
    top = std::max(top, p.y), bottom = std::min(bottom, p.y);
    left = std::max(left, p.z), right = std::min(right, p.z);
    EXPECT_NEAR(p.x, pelvis.x, 1e-9);  // across the level trunk
  }
  EXPECT_NEAR(top - pelvis.y, params.croup.top_m, 1e-9);
  EXPECT_NEAR(top - bottom, 2 * params.croup.half_height_m, 1e-9);
  EXPECT_NEAR(left - right, 2 * params.croup.half_width_m, 1e-9);
}

// The oracle: in a known pose, a line behind the body is not drawn
// where the hull covers it, and is drawn where it does not.
TEST(HullFrame, ALineBehindTheBodyIsHiddenWhereTheHullCoversItOnly) {
  const Skeleton dog = BuildDogSkeleton(SkeletonProportions{});
  const std::vector<Vec3> world = RestPose(dog);
  const HullLayout layout = BuildHullLayout(dog, HullParams{});
  const Camera camera = SideCamera();
  HullFrame frame;
  frame.Build(layout, world, camera, 640, 480, 4);
  ASSERT_NE(frame.depth_test().depth, nullptr);

  // A vertical line through the middle of the back, from above the back to
  // the ground: 0.5 m behind the dog, then 0.5 m in front of it.
  const Vec3 mid = (world[dog.Find("spine")] + world[dog.Find("thorax")]) * 0.5;
  const Vec3 top{mid.x, mid.y + 0.1, 0}, foot{mid.x, 0.02, 0};
  const Vec2 a = camera.ToPixel(top), b = camera.ToPixel(foot);
  const int x = static_cast<int>(std::floor(a.x));
  const int y_trunk = static_cast<int>(camera.ToPixel({mid.x, mid.y - 0.05, 0}).y);
  const int y_above = static_cast<int>(camera.ToPixel({mid.x, mid.y + 0.07, 0}).y);
  const int y_below = static_cast<int>(camera.ToPixel({mid.x, 0.06, 0}).y);  // under the belly
  for (double z : {-0.5, 0.5}) {
    const float d = static_cast<float>(camera.DepthM({mid.x, mid.y, z}));
    Image image(640, 480);
    image.Clear(kBlack);
    DrawLine(image, a, b, 3, kWhite, d, d, &frame.depth_test());
    EXPECT_EQ(image.Pixel(x, y_above).r, 1) << "z " << z << ": above the back";
    EXPECT_EQ(image.Pixel(x, y_below).r, 1) << "z " << z << ": under the belly";
    EXPECT_EQ(image.Pixel(x, y_trunk).r, z > 0 ? 1 : 0) << "z " << z << ": across the trunk";
  }
}

// Painted through the frame painter: the hull style draws the body's outline
// where the skeleton style draws nothing.
TEST(FramePainter, HullStyleDrawsTheChestsOutlineTheSkeletonStyleDoesNot) {
  const Skeleton dog = BuildDogSkeleton(SkeletonProportions{});
  std::vector<Vec3> world = RestPose(dog);
  FramePainter painter(dog, HullParams{});
  const Camera camera = SideCamera();
  FrameStyle style = DefaultStyle(480);
  Image hull(640, 480), skeleton(640, 480);
  painter.Paint(world, camera, style, hull);
  style.draw = DrawStyle::kSkeleton;
  painter.Paint(world, camera, style, skeleton);
  // The chest's underside: the hull's outline, below every bone.
  const Vec3 thorax = world[dog.Find("thorax")];
  const HullParams p;
  const Vec2 chest = camera.ToPixel({thorax.x, thorax.y + p.chest.top_m - 2 * p.chest.half_height_m, 0});
  const int cx = static_cast<int>(chest.x), cy = static_cast<int>(chest.y);
  auto drawn = [&](const Image& im, int x0, int y0) {
    for (int y = y0 - 2; y <= y0 + 2; ++y)
      if (im.Pixel(x0, y) != style.background) return true;
    return false;
  };
  EXPECT_TRUE(drawn(hull, cx, cy));
  EXPECT_FALSE(drawn(skeleton, cx, cy));
}

}  // namespace
}  // namespace dogwalk
