// BuildHullMesh (render/hull.h): the hull's bind-pose mesh for glTF export.
// Its positions are HullFrame::Build's, its surface is closed and turned
// outward, its weights are a partition of unity, and linear blend skinning
// with the animation's joint matrices follows HullFrame::Build's posed hull.
#include "dogwalk/render/hull.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "dogwalk/app/animation.h"
#include "dogwalk/skeleton/dog_skeleton.h"
#include "dogwalk/skeleton/forward_kinematics.h"
#include "render/stick_dog.h"
#include "dogwalk/script/script.h"
#include "test_util.h"

namespace dogwalk {
namespace {

// The bind pose: forward kinematics with every angle 0, the root at its offset.
std::vector<Vec3> RestPose(const Skeleton& skeleton) {
  const size_t n = skeleton.joints.size();
  std::vector<Vec3> world(n);
  std::vector<double> zero(n, 0.0), angles(n);
  ForwardKinematics(skeleton, skeleton.joints[0].offset_m, zero, world, angles);
  return world;
}

Camera AnyCamera() {
  return Camera::Perspective({2, 1, 3}, {0, 0.5, 0}, 0.7, 640, 360);
}

// Nearest point to p on segment a-b.
Vec3 Nearest(Vec3 a, Vec3 b, Vec3 p) {
  const Vec3 d = b - a;
  const double dd = Dot(d, d);
  const double t = dd > 0 ? std::clamp(Dot(p - a, d) / dd, 0.0, 1.0) : 0.0;
  return a + d * t;
}

TEST(HullMesh, PositionsAreHullFrameBuildsAtTheRestPose) {
  const Skeleton dog = BuildDogSkeleton(SkeletonProportions{});
  const HullLayout layout = BuildHullLayout(dog, HullParams{});
  const HullMesh mesh = BuildHullMesh(layout, dog);
  HullFrame frame;
  frame.Build(layout, RestPose(dog), AnyCamera(), 640, 360, 2);
  ASSERT_EQ(mesh.positions_m.size(), frame.world().size());
  for (size_t i = 0; i < mesh.positions_m.size(); ++i) {
    EXPECT_LE(Length(mesh.positions_m[i] - frame.world()[i]), 1e-9) << "vertex " << i;
  }
  size_t faces = 0;
  // Two triangles a quad between rings, one a cap spoke at each end.
  for (const HullTube& t : layout.tubes) faces += 2 * t.stations.size() * layout.ring_segments;
  EXPECT_EQ(mesh.triangles.size(), faces);
  EXPECT_EQ(mesh.normals.size(), mesh.positions_m.size());
  EXPECT_EQ(mesh.joints.size(), mesh.positions_m.size());
  EXPECT_EQ(mesh.weights.size(), mesh.positions_m.size());
}

TEST(HullMesh, StickFigureHasNoMesh) {
  const Skeleton stick = testing::StickSkeleton();
  EXPECT_TRUE(BuildHullMesh(BuildHullLayout(stick, HullParams{}), stick).empty());
}

TEST(HullMesh, SurfaceIsClosedConsistentlyWoundAndFacesOutward) {
  const Skeleton dog = BuildDogSkeleton(SkeletonProportions{});
  for (int segments : {4, 16, 24}) {
    HullParams params;
    params.ring_segments = segments;
    const HullLayout layout = BuildHullLayout(dog, params);
    const HullMesh mesh = BuildHullMesh(layout, dog);
    // Closed and consistent: every directed edge once, and its reverse once.
    std::map<std::pair<int, int>, int> edges;
    for (const auto& t : mesh.triangles) {
      for (int e = 0; e < 3; ++e) ++edges[{t[e], t[(e + 1) % 3]}];
    }
    for (const auto& [e, count] : edges) {
      ASSERT_EQ(count, 1) << e.first << "-" << e.second;
      ASSERT_EQ(edges.count({e.second, e.first}), 1u) << e.first << "-" << e.second;
    }
    // Outward: each face's normal points away from its tube's axis, the
    // polyline tip0, ring centres, tip1 (rings sit off the joint line).
    const int n = layout.ring_segments;
    size_t face = 0;
    int first = 0;
    for (const HullTube& tube : layout.tubes) {
      const int stations = static_cast<int>(tube.stations.size());
      std::vector<Vec3> axis{mesh.positions_m[first + stations * n]};
      for (int s = 0; s < stations; ++s) {
        Vec3 c{};
        for (int k = 0; k < n; ++k) c = c + mesh.positions_m[first + s * n + k];
        axis.push_back(c * (1.0 / n));
      }
      axis.push_back(mesh.positions_m[first + stations * n + 1]);
      const size_t tube_faces = 2 * stations * n;
      for (size_t f = 0; f < tube_faces; ++f, ++face) {
        const auto& t = mesh.triangles[face];
        const Vec3 a = mesh.positions_m[t[0]], b = mesh.positions_m[t[1]], c = mesh.positions_m[t[2]];
        const Vec3 normal = Cross(b - a, c - a);
        const Vec3 centroid = (a + b + c) * (1.0 / 3);
        Vec3 best = axis[0];
        for (size_t i = 0; i + 1 < axis.size(); ++i) {
          const Vec3 q = Nearest(axis[i], axis[i + 1], centroid);
          if (Length(q - centroid) < Length(best - centroid)) best = q;
        }
        ASSERT_GT(Dot(normal, centroid - best), 0)
            << "segments " << segments << " face " << face << " turns inward";
      }
      first += stations * n + 2;
    }
    ASSERT_EQ(face, mesh.triangles.size());
    for (size_t i = 0; i < mesh.normals.size(); ++i) {
      ASSERT_NEAR(Length(mesh.normals[i]), 1, 1e-12);
    }
  }
}

TEST(HullMesh, WeightsAreAPartitionOfUnityOnTheTubesJoints) {
  const Skeleton dog = BuildDogSkeleton(SkeletonProportions{});
  const HullLayout layout = BuildHullLayout(dog, HullParams{});
  const HullMesh mesh = BuildHullMesh(layout, dog);
  const int n = layout.ring_segments;
  size_t v = 0;
  for (const HullTube& tube : layout.tubes) {
    // The joints that carry the tube's bones.
    std::vector<int> carriers;
    for (size_t b = 0; b + 1 < tube.chain.size(); ++b) {
      carriers.push_back(dog.joints[tube.chain[b + 1]].parent);
    }
    for (size_t i = 0; i < tube.stations.size() * n + 2; ++i, ++v) {
      const auto& w = mesh.weights[v];
      const auto& j = mesh.joints[v];
      EXPECT_NEAR(w[0] + w[1] + w[2] + w[3], 1.0, 1e-15) << "vertex " << v;
      for (int k = 0; k < 4; ++k) {
        EXPECT_GE(w[k], 0);
        if (k > 0) {
          EXPECT_GE(w[k - 1], w[k]);
        }
        if (w[k] == 0) {
          EXPECT_EQ(j[k], 0);
        } else {
          EXPECT_NE(std::find(carriers.begin(), carriers.end(), j[k]), carriers.end())
              << "vertex " << v << " weighs joint " << dog.joints[j[k]].name;
        }
      }
    }
  }
  EXPECT_EQ(v, mesh.positions_m.size());
  // A leg's paw ring (station 4, along the lower bone) moves with the lower bone only.
  const int lf3 = dog.Find("LF_j2");
  bool found = false;
  for (size_t i = 0; i < mesh.joints.size(); ++i) found |= mesh.joints[i][0] == lf3 && mesh.weights[i][0] == 1;
  EXPECT_TRUE(found);
}

// Linear blend skinning of the bind-pose mesh with glTF's joint matrices
// (joint world transform times inverse bind, the translation by minus the
// rest position) follows HullFrame::Build on the posed joints: exactly where a
// ring moves with one bone, approximately where Build leans a ring between
// two bones' directions (a ring between joints leans toward the next bone; a
// ring at a joint LBS blends in centre as well as turn). Measured over every
// frame of this script through every gait: largest error 28.7 mm, in a
// gallop frame (frame 89) whose hind legs fold to the dog file's swing
// clearance (23.5 mm before they tucked, at the hind leg's thigh ring with the
// stifle bent). The bound is a little above it.
constexpr double kSkinningBoundM = 0.03;

TEST(HullMesh, SkinnedMeshFollowsTheHullOfEveryFrame) {
  const Script script = ParseScript("duration 6\n0 0\n0.5 0\n1.5 1.0\n2.5 2.4\n4 6\n5.5 6\n6 0\n",
                                    "skin.txt");
  const Animation a = Animation::Load(script);
  const Skeleton& sk = a.skeleton();
  const HullLayout layout = BuildHullLayout(sk, a.hull());
  const HullMesh mesh = BuildHullMesh(layout, sk);
  ASSERT_FALSE(mesh.empty());
  const std::vector<Vec3> rest = RestPose(sk);
  const size_t joints = sk.joints.size();
  MotionFrame motion;
  HullFrame frame;
  double worst_m = 0;
  long long worst_frame = -1;
  size_t worst_vertex = 0;
  for (long long k = 0; k < a.FrameCount(); ++k) {
    a.Evaluate(a.FrameTimeS(k), motion);
    frame.Build(layout, std::span<const Vec3>(motion.world_m.data(), joints), AnyCamera(), 64,
                36, 0);
    ASSERT_EQ(frame.world().size(), mesh.positions_m.size());
    for (size_t v = 0; v < mesh.positions_m.size(); ++v) {
      Vec3 p{};
      for (int i = 0; i < 4; ++i) {
        const int j = mesh.joints[v][i];
        const double c = std::cos(motion.world_angle_rad[j]), s = std::sin(motion.world_angle_rad[j]);
        const Vec3 local = mesh.positions_m[v] - rest[j];  // inverse bind
        const Vec3 turned{c * local.x - s * local.y, s * local.x + c * local.y, local.z};
        p = p + (motion.world_m[j] + turned) * mesh.weights[v][i];
      }
      const double e = Length(p - frame.world()[v]);
      if (e > worst_m) worst_m = e, worst_frame = k, worst_vertex = v;
    }
  }
  std::printf("hull skinning: largest error %.3f mm (frame %lld, vertex %zu)\n", worst_m * 1e3,
              worst_frame, worst_vertex);
  EXPECT_LT(worst_m, kSkinningBoundM);
  EXPECT_GT(worst_m, 0) << "LBS cannot follow every bend exactly: is the pose moving?";
}

}  // namespace
}  // namespace dogwalk
