#include "dogwalk/render/camera.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace dogwalk {
namespace {

Framing DogFraming() { return {1.0, 0.6, 0.0, 0.0, 0.3}; }

// The corners of the box x 2.5-3.5 m, y 0-0.6 m, z +-0.12 m (a dog at x = 3 m)
// all project inside the 320x180 image.
void ExpectTheWholeDogInA320x180Frame(const Camera& c) {
  for (double x : {2.5, 3.5})
    for (double y : {0.0, 0.6})
      for (double z : {-0.12, 0.12}) {
        const Vec2 p = c.ToPixel({x, y, z});
        EXPECT_GT(p.x, 0);
        EXPECT_LT(p.x, 320);
        EXPECT_GT(p.y, 0);
        EXPECT_LT(p.y, 180);
      }
}

TEST(Camera, FollowPutsTheTrackedPointAtTheCentreOnTheGroundLine) {
  CameraSettings s;
  const Camera c = MakeCamera(CameraKind::kFollow, DogFraming(), 12.5, 0, 1280, 720, s);
  const Vec2 p = c.ToPixel({12.5, 0, 0});
  EXPECT_DOUBLE_EQ(p.x, 640);
  EXPECT_DOUBLE_EQ(p.y, 720 * s.ground_from_top);
  // x forward is to the right, y up is up the image; scale from the framing.
  const double ppm = std::min(1280 / s.margin, 720 * s.ground_from_top * 0.75 / 0.6);
  EXPECT_NEAR(c.ToPixel({13.5, 0, 0}).x - p.x, ppm, 1e-9);
  EXPECT_NEAR(p.y - c.ToPixel({12.5, 1, 0}).y, ppm, 1e-9);
  // z does not move an orthographic side view, only its depth.
  EXPECT_NEAR(c.ToPixel({12.5, 0, 0.3}).x, p.x, 1e-9);
  EXPECT_LT(c.DepthM({0, 0, 0.3}), c.DepthM({0, 0, -0.3}));
  EXPECT_EQ(c.NearSide(Vec3{}), BodySide::kLeft);
}

TEST(Camera, FixedDoesNotMoveAndShowsTwiceAsMuch) {
  const Camera a = MakeCamera(CameraKind::kFixed, DogFraming(), 0, 5, 640, 360);
  const Camera b = MakeCamera(CameraKind::kFixed, DogFraming(), 100, 5, 640, 360);
  const Camera follow = MakeCamera(CameraKind::kFollow, DogFraming(), 5, 5, 640, 360);
  EXPECT_DOUBLE_EQ(a.ToPixel({6, 0.3, 0}).x, b.ToPixel({6, 0.3, 0}).x);
  EXPECT_DOUBLE_EQ(a.ToPixel({5, 0, 0}).x, 320);
  EXPECT_NEAR(a.PixelsPerMetreAt(1) * 2, follow.PixelsPerMetreAt(1), 1e-9);
}

TEST(Camera, ThreeQuarterLooksAtTheDogFromFrontLeftAbove) {
  const Camera c = MakeCamera(CameraKind::kThreeQuarter, DogFraming(), 3, 0, 320, 180);
  EXPECT_FALSE(c.orthographic());
  EXPECT_GT(c.eye().x, 3);   // in front of the dog
  EXPECT_GT(c.eye().y, 0.3); // above it
  EXPECT_GT(c.eye().z, 0);   // on its left
  EXPECT_EQ(c.NearSide(Vec3{}), BodySide::kLeft);
  const Vec2 target = c.ToPixel({3, 0.6 * 0.45, 0});
  EXPECT_NEAR(target.x, 160, 1e-9);
  EXPECT_NEAR(target.y, 90, 1e-9);
  // The whole dog is in the frame.
  ExpectTheWholeDogInA320x180Frame(c);
  // Perspective: nearer things are bigger.
  EXPECT_GT(c.PixelsPerMetreAt(1), c.PixelsPerMetreAt(2));
}

TEST(Camera, FrontLooksAtTheDogFromAheadSlightlyLeftAndAbove) {
  CameraSettings s;
  Framing f = DogFraming();
  f.width_m = 0.24;
  const Camera c = MakeCamera(CameraKind::kFront, f, 3, 0, 320, 180, s);
  EXPECT_FALSE(c.orthographic());
  const double target_y = 0.6 * 0.45;
  const Vec3 to_eye = c.eye() - Vec3{3, target_y, 0};
  // Ahead of the dog, 15 deg towards its left from head-on, 12 deg above.
  EXPECT_GT(to_eye.x, 0.5 + 1);
  EXPECT_NEAR(std::atan2(to_eye.x, to_eye.z) * 180 / std::numbers::pi, s.front_azimuth_deg, 1e-9);
  EXPECT_NEAR(std::asin(to_eye.y / Length(to_eye)) * 180 / std::numbers::pi,
              s.front_elevation_deg, 1e-9);
  EXPECT_EQ(c.NearSide(Vec3{}), BodySide::kLeft);
  const Vec2 target = c.ToPixel({3, target_y, 0});
  EXPECT_NEAR(target.x, 160, 1e-9);
  EXPECT_NEAR(target.y, 90, 1e-9);
  // The whole dog is in the frame, and its front (height by width, half a
  // length nearer) spans about front_fill of the height.
  ExpectTheWholeDogInA320x180Frame(c);
  const double front_px = c.ToPixel({3.5, 0, 0}).y - c.ToPixel({3.5, 0.6, 0}).y;
  EXPECT_GT(front_px, 0.6 * 180);
  EXPECT_LT(front_px, 0.85 * 180);
  // The track width reads: paws 0.24 m apart side to side land far apart,
  // the left ones to the image's left (z is the dog's left, seen from ahead).
  const Vec2 left = c.ToPixel({3.4, 0, 0.12}), right = c.ToPixel({3.4, 0, -0.12});
  EXPECT_LT(left.x + 20, right.x);
  // The hind paws, a length behind, are farther: smaller and higher in the image.
  EXPECT_LT(c.ToPixel({2.6, 0, 0}).y, c.ToPixel({3.4, 0, 0}).y);
}

TEST(Camera, FrontTracksTheTravel) {
  // Two metres on, the camera has moved two metres on: the same picture.
  const Camera a = MakeCamera(CameraKind::kFront, DogFraming(), 3, 0, 640, 360);
  const Camera b = MakeCamera(CameraKind::kFront, DogFraming(), 5, 0, 640, 360);
  for (const Vec3& p : {Vec3{3.4, 0.5, 0.1}, Vec3{2.6, 0, -0.1}}) {
    EXPECT_NEAR(a.ToPixel(p).x, b.ToPixel(p + Vec3{2, 0, 0}).x, 1e-9);
    EXPECT_NEAR(a.ToPixel(p).y, b.ToPixel(p + Vec3{2, 0, 0}).y, 1e-9);
    EXPECT_NEAR(a.DepthM(p), b.DepthM(p + Vec3{2, 0, 0}), 1e-9);
  }
}

TEST(Camera, EveryKindHasAName) {
  for (int k = 0; k < kCameraKindCount; ++k) {
    const auto kind = static_cast<CameraKind>(k);
    CameraKind back;
    ASSERT_TRUE(CameraKindFromName(CameraName(kind), &back)) << CameraName(kind);
    EXPECT_EQ(back, kind);
  }
  EXPECT_EQ(CameraName(CameraKind::kFront), "front");
  CameraKind unused;
  EXPECT_FALSE(CameraKindFromName("top", &unused));
  EXPECT_FALSE(CameraKindFromName("Front", &unused));
}

TEST(Camera, PerspectiveProjectsLikeAPinhole) {
  const Camera c = Camera::Perspective({0, 0, 10}, {0, 0, 0}, 2 * std::atan(0.5), 200, 100);
  // Focal length: 50 px / tan(half fov) = 100 px.
  const Vec2 p = c.ToPixel({1, 1, 0});
  EXPECT_NEAR(p.x, 100 + 100 * 1 / 10.0, 1e-9);
  EXPECT_NEAR(p.y, 50 - 100 * 1 / 10.0, 1e-9);
  EXPECT_NEAR(c.DepthM({5, -3, 2}), 8, 1e-9);
}

TEST(Camera, FramingIsTheJointExtent) {
  Pose pose{{{1, 0, -0.1}, {2.2, 0.7, 0.1}, {1.5, 0.3, 0.1}}};
  const Framing f = FramingOf(pose);
  EXPECT_DOUBLE_EQ(f.length_m, 1.2);
  EXPECT_DOUBLE_EQ(f.height_m, 0.7);
  EXPECT_DOUBLE_EQ(f.center_x_m, 1.6);
  EXPECT_NEAR(f.center_z_m, 0, 1e-12);
  EXPECT_DOUBLE_EQ(f.width_m, 0.2);
}

}  // namespace
}  // namespace dogwalk
