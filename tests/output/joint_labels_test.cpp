#include "dogwalk/output/joint_labels.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "dogwalk/output/text.h"
#include "render/stick_dog.h"

namespace dogwalk {
namespace {

constexpr int kW = 640, kH = 360, kSize = 12;

// An orthographic side view, 64 px a metre (a power of two: world shifts of
// 1/64 m are whole pixels exactly), world (0, 0) at pixel (200, 250).
Camera SideCamera() { return Camera::Orthographic({0, 0, 0}, {200, 250}, 64, 10); }

Skeleton OneJoint(const std::string& name) {
  Skeleton s;
  s.joints.push_back({name, -1, BodySide::kCenter});
  return s;
}

// Pixels drawn (alpha > 0) over a transparent image.
struct Drawn {
  int x0 = kW, x1 = 0, y0 = kH, y1 = 0, count = 0;
};
Drawn DrawnPixels(const Image& image) {
  Drawn d;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      if (image.Pixel(x, y).a <= 0) continue;
      d.x0 = std::min(d.x0, x), d.x1 = std::max(d.x1, x + 1);
      d.y0 = std::min(d.y0, y), d.y1 = std::max(d.y1, y + 1);
      ++d.count;
    }
  }
  return d;
}

Image Labelled(const Skeleton& skeleton, const std::vector<Vec3>& world_m,
               std::vector<JointLabel>* labels_out = nullptr) {
  Image image(kW, kH);
  image.Clear({0, 0, 0, 0});
  const std::vector<JointLabel> labels =
      PlaceJointLabels(skeleton, world_m, SideCamera(), kW, kH, kSize);
  DrawJointLabels(image, labels, kSize, {0, 0, 0, 1}, 1);
  if (labels_out) *labels_out = labels;
  return image;
}

double BoxDistance(const JointLabel& l) {
  const double nx = std::clamp(l.anchor_px.x, double(l.box_x0), double(l.box_x1));
  const double ny = std::clamp(l.anchor_px.y, double(l.box_y0), double(l.box_y1));
  return std::hypot(nx - l.anchor_px.x, ny - l.anchor_px.y);
}

TEST(JointLabels, ALabelIsDrawnBesideItsProjectedJoint) {
  const Skeleton sk = OneJoint("withers");
  std::vector<JointLabel> labels;
  const Image image = Labelled(sk, {{0.5, 1.0, 0}}, &labels);
  ASSERT_EQ(labels.size(), 1u);
  const JointLabel& l = labels[0];
  EXPECT_EQ(l.text, "withers");
  // The anchor is the joint's pixel: (200 + 0.5 * 64, 250 - 1.0 * 64).
  EXPECT_DOUBLE_EQ(l.anchor_px.x, 232);
  EXPECT_DOUBLE_EQ(l.anchor_px.y, 186);
  // Nothing in the way: to the right of the joint, a small gap away, no leader.
  EXPECT_FALSE(l.leader);
  EXPECT_GT(l.box_x0, l.anchor_px.x);
  EXPECT_LT(BoxDistance(l), kSize);
  // The text is drawn, all of it inside the label's box, which is the text's size.
  const TextBox text = MeasureText("withers", kSize);
  EXPECT_EQ(l.box_x1 - l.box_x0, text.width());
  EXPECT_EQ(l.box_y1 - l.box_y0, text.height());
  const Drawn d = DrawnPixels(image);
  EXPECT_GT(d.count, 40);
  EXPECT_GE(d.x0, l.box_x0);
  EXPECT_LE(d.x1, l.box_x1);
  EXPECT_GE(d.y0, l.box_y0);
  EXPECT_LE(d.y1, l.box_y1);
  // It spans the box: the text's first and last columns are inked.
  EXPECT_LE(d.x0, l.box_x0 + 2);
  EXPECT_GE(d.x1, l.box_x1 - 2);
}

TEST(JointLabels, TheLabelMovesWithTheJoint) {
  const Skeleton sk = OneJoint("LF_j2");
  const Image a = Labelled(sk, {{0.5, 1.0, 0}});
  // 37/64 m right and 11/64 m down: 37 and 11 pixels.
  const Image b = Labelled(sk, {{0.5 + 37 / 64.0, 1.0 - 11 / 64.0, 0}});
  const Drawn da = DrawnPixels(a);
  ASSERT_GT(da.count, 0);
  for (int y = 0; y + 11 < kH; ++y) {
    for (int x = 0; x + 37 < kW; ++x) {
      ASSERT_EQ(a.Pixel(x, y), b.Pixel(x + 37, y + 11)) << x << "," << y;
    }
  }
  EXPECT_EQ(DrawnPixels(b).count, da.count);
}

TEST(JointLabels, TheNamesAreTheSkeletonsOwn) {
  Skeleton sk = testing::StickSkeleton();
  const Pose pose = testing::StickDog(30, 2.4).PoseAt(0);
  std::vector<JointLabel> before;
  const Image with_head = Labelled(sk, pose.world_m, &before);
  ASSERT_EQ(before.size(), sk.joints.size());
  for (size_t i = 0; i < sk.joints.size(); ++i) {
    EXPECT_EQ(before[i].joint, static_cast<int>(i));
    EXPECT_EQ(before[i].text, sk.joints[i].name);
  }
  // A renamed joint is labelled with its new name, and drawn differently.
  sk.joints[sk.Find("head")].name = "skull";
  std::vector<JointLabel> after;
  const Image with_skull = Labelled(sk, pose.world_m, &after);
  EXPECT_EQ(after[sk.Find("skull")].text, "skull");
  EXPECT_NE(with_head.DenseRgba(), with_skull.DenseRgba());
  // A joint added to the skeleton gets a label too.
  sk.joints.push_back({"scapula", sk.Find("withers"), BodySide::kLeft});
  std::vector<Vec3> more = pose.world_m;
  more.push_back(more[sk.Find("withers")] + Vec3{-0.05, -0.08, 0.1});
  std::vector<JointLabel> added;
  Labelled(sk, more, &added);
  ASSERT_EQ(added.size(), sk.joints.size());
  EXPECT_EQ(added.back().text, "scapula");
}

TEST(JointLabels, CrowdedJointsGetSeparateLabelsAndLeaders) {
  // A whole stick dog, its left and right legs on top of each other in the
  // side view, and five joints at one point.
  Skeleton sk = testing::StickSkeleton();
  std::vector<Vec3> world = testing::StickDog(30, 2.4).PoseAt(7).world_m;
  for (int k = 0; k < 5; ++k) {
    sk.joints.push_back({"extra_" + std::to_string(k), 0, BodySide::kCenter});
    world.push_back(world[0]);
  }
  std::vector<JointLabel> labels;
  const Image image = Labelled(sk, world, &labels);
  ASSERT_EQ(labels.size(), sk.joints.size());
  int leaders = 0;
  for (size_t i = 0; i < labels.size(); ++i) {
    const JointLabel& a = labels[i];
    SCOPED_TRACE(a.text);
    EXPECT_GE(a.box_x0, 0);
    EXPECT_LE(a.box_x1, kW);
    EXPECT_GE(a.box_y0, 0);
    EXPECT_LE(a.box_y1, kH);
    // No label covers a bone (points every half pixel along it)...
    for (size_t j = 0; j < sk.joints.size(); ++j) {
      const int parent = sk.joints[j].parent;
      if (parent < 0) continue;
      const Vec2 p = labels[parent].anchor_px, q = labels[j].anchor_px;
      const int steps = 1 + static_cast<int>(2 * std::hypot(q.x - p.x, q.y - p.y));
      for (int k = 0; k <= steps; ++k) {
        const double x = p.x + (q.x - p.x) * k / steps, y = p.y + (q.y - p.y) * k / steps;
        EXPECT_FALSE(x > a.box_x0 && x < a.box_x1 && y > a.box_y0 && y < a.box_y1)
            << "bone to " << sk.joints[j].name;
      }
    }
    // ... nor a joint, nor another label.
    for (const JointLabel& j : labels) {
      const bool inside = j.anchor_px.x > a.box_x0 && j.anchor_px.x < a.box_x1 &&
                          j.anchor_px.y > a.box_y0 && j.anchor_px.y < a.box_y1;
      EXPECT_FALSE(inside) << j.text;
    }
    for (size_t k = i + 1; k < labels.size(); ++k) {
      const JointLabel& b = labels[k];
      const bool overlap = a.box_x0 < b.box_x1 && b.box_x0 < a.box_x1 && a.box_y0 < b.box_y1 &&
                           b.box_y0 < a.box_y1;
      EXPECT_FALSE(overlap) << b.text;
    }
    // Set off from its joint exactly when it has a leader.
    EXPECT_EQ(a.leader, BoxDistance(a) > std::max(2.0, kSize * 0.35) * 1.5);
    if (a.leader) {
      ++leaders;
      // The leader is drawn: ink halfway from the joint to the label.
      const double nx = std::clamp(a.anchor_px.x, double(a.box_x0), double(a.box_x1));
      const double ny = std::clamp(a.anchor_px.y, double(a.box_y0), double(a.box_y1));
      const int mx = static_cast<int>((a.anchor_px.x + nx) / 2);
      const int my = static_cast<int>((a.anchor_px.y + ny) / 2);
      float ink = 0;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) ink = std::max(ink, image.Pixel(mx + dx, my + dy).a);
      EXPECT_GT(ink, 0.3f);
    }
  }
  // The five labels at one point cannot all sit beside it.
  EXPECT_GE(leaders, 1);
}

TEST(JointLabels, JointsBehindAPerspectiveCameraGetNone) {
  Skeleton sk = OneJoint("front");
  sk.joints.push_back({"behind", 0, BodySide::kCenter});
  const Camera c = Camera::Perspective({0, 0.5, 5}, {0, 0.5, 0}, 0.5, kW, kH);
  const std::vector<JointLabel> labels =
      PlaceJointLabels(sk, std::vector<Vec3>{{0, 0.5, 0}, {0, 0.5, 6}}, c, kW, kH, kSize);
  ASSERT_EQ(labels.size(), 1u);
  EXPECT_EQ(labels[0].text, "front");
}

}  // namespace
}  // namespace dogwalk
