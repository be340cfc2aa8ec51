#include "dogwalk/skeleton/forward_kinematics.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "dogwalk/skeleton/dog_skeleton.h"

namespace dogwalk {
namespace {

constexpr double kPi = std::numbers::pi;

void ExpectNear(const Vec3& a, const Vec3& b, double tol = 1e-12) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

TEST(ForwardKinematicsTest, ChainOfThreeMatchesAHandComputedPose) {
  // Root at (1, 2, 0.5); a 1 m bone along +x, then 0.5 m down, a branch in z.
  Skeleton sk;
  sk.joints = {{"root", -1, BodySide::kCenter, {}},
               {"a", 0, BodySide::kCenter, {1, 0, 0}},
               {"b", 1, BodySide::kCenter, {0, -0.5, 0}},
               {"side", 0, BodySide::kLeft, {0, 0, 0.2}}};
  const std::array<double, 4> local = {kPi / 2, -kPi / 2, 0.3, 0};
  std::array<Vec3, 4> world{};
  std::array<double, 4> world_angle{};
  ForwardKinematics(sk, {1, 2, 0.5}, local, world, world_angle);
  // Root turned 90 deg: its +x offset points up.
  ExpectNear(world[0], {1, 2, 0.5});
  ExpectNear(world[1], {1, 3, 0.5});
  // 'a' turns back by 90 deg: world angle 0, so (0, -0.5) stays (0, -0.5).
  ExpectNear(world[2], {1, 2.5, 0.5});
  ExpectNear(world[3], {1, 2, 0.7});
  EXPECT_NEAR(world_angle[2], 0.3, 1e-15);
}

TEST(ForwardKinematicsTest, DogRestPoseHasTheDefinedHeightsAndLengths) {
  const SkeletonProportions p;
  DogJoints j;
  const Skeleton sk = BuildDogSkeleton(p, &j);
  ASSERT_EQ(sk.joints.size(), 39u);
  for (size_t i = 0; i < sk.joints.size(); ++i) EXPECT_LT(sk.joints[i].parent, static_cast<int>(i));
  std::vector<double> local(sk.joints.size(), 0.0), angle(sk.joints.size());
  std::vector<Vec3> world(sk.joints.size());
  // Trunk on the hip-to-withers line: root pitched by asin(rise / length).
  local[j.pelvis] = std::asin((p.withers_height_m - p.hip_height_m) / (p.pelvis_to_spine_m + p.spine_to_withers_m));
  ForwardKinematics(sk, {0, p.hip_height_m, 0}, local, world, angle);
  EXPECT_NEAR(world[j.withers].y, p.withers_height_m, 1e-12);
  EXPECT_NEAR(world[j.leg[0][0]].y, p.shoulder_height_m, 2e-3);  // scapula turns with the trunk
  EXPECT_NEAR(world[j.leg[2][0]].y, p.hip_height_m, 1e-12);
  EXPECT_NEAR(world[j.leg[1][0]].z, -p.shoulder_half_width_m, 1e-12);
  // Random leg angles keep bone lengths.
  for (size_t k = 0; k < sk.joints.size(); ++k) local[k] += 0.37 * std::sin(3.1 * static_cast<double>(k));
  ForwardKinematics(sk, {5, 0.3, 0}, local, world, angle);
  const auto& fore = j.leg[0];
  EXPECT_NEAR(Length(world[fore[1]] - world[fore[0]]), p.leg_m[0][0], 1e-12);
  EXPECT_NEAR(Length(world[fore[2]] - world[fore[1]]), p.leg_m[0][1], 1e-12);
  EXPECT_NEAR(Length(world[fore[3]] - world[fore[2]]), p.leg_m[0][2], 1e-12);
  const auto& hind = j.leg[3];
  EXPECT_NEAR(Length(world[hind[3]] - world[hind[2]]), p.leg_m[1][2], 1e-12);
}

TEST(DogSkeletonTest, TraceOrderListsLegsThenNamedTrunkJointsThenTheRest) {
  const Skeleton sk = BuildDogSkeleton(SkeletonProportions{});
  std::vector<std::string> names;
  for (int i : TraceJointOrder(sk)) names.push_back(sk.joints[i].name);
  ASSERT_EQ(names.size(), sk.joints.size());
  const std::vector<std::string> first = {"LF_j0", "LF_j1", "LF_j2", "LF_j3", "RF_j0", "RF_j1",
                                          "RF_j2", "RF_j3", "LH_j0", "LH_j1", "LH_j2", "LH_j3",
                                          "RH_j0", "RH_j1", "RH_j2", "RH_j3", "pelvis", "withers",
                                          "head", "tail_tip"};
  EXPECT_EQ(std::vector<std::string>(names.begin(), names.begin() + 20), first);
  EXPECT_EQ(std::vector<std::string>(names.begin() + 20, names.end()),
            (std::vector<std::string>{"tail_base", "tail_1", "tail_2", "tail_3", "tail_4", "lumbar",
                                      "spine", "thorax", "neck", "neck_mid", "muzzle", "ilium",
                                      "ischium", "sternum", "jaw", "ear_l", "ear_r", "LF_scapula",
                                      "RF_scapula"}));
}

// The blade stands on the thorax above the withers, scapula_m long at
// scapula_deg from the vertical, and ends at the shoulder joint's height; its
// local angle turns the whole leg about the blade's top.
TEST(DogSkeletonTest, TheScapulaStandsAboveTheWithersAndTurnsTheLegAboutItsTop) {
  SkeletonProportions p;
  p.scapula_m = 0.14;
  p.scapula_deg = 30;
  DogJoints j;
  const Skeleton sk = BuildDogSkeleton(p, &j);
  ASSERT_EQ(sk.joints[j.leg[0][0]].parent, j.scapula[0]);
  ASSERT_EQ(sk.joints[j.leg[1][0]].parent, j.scapula[1]);
  EXPECT_EQ(sk.joints[j.scapula[0]].name, "LF_scapula");
  EXPECT_EQ(sk.joints[j.scapula[1]].parent, j.withers);
  std::vector<double> local(sk.joints.size(), 0.0), angle(sk.joints.size());
  std::vector<Vec3> world(sk.joints.size());
  const double y0 = 0.5;  // trunk level: the withers at the root's height
  ForwardKinematics(sk, {0, y0, 0}, local, world, angle);
  const Vec3 top = world[j.scapula[0]], joint = world[j.leg[0][0]];
  const double slope = 30 * kPi / 180;
  EXPECT_NEAR(top.x, world[j.withers].x, 1e-12);
  EXPECT_NEAR(top.y - world[j.withers].y,
              0.14 * std::cos(slope) - (p.withers_height_m - p.shoulder_height_m), 1e-12);
  EXPECT_NEAR(top.z, p.shoulder_half_width_m, 1e-12);
  EXPECT_NEAR(world[j.withers].y - joint.y, p.withers_height_m - p.shoulder_height_m, 1e-12);
  EXPECT_NEAR(Length(joint - top), 0.14, 1e-12);
  EXPECT_NEAR(std::atan2(joint.x - top.x, -(joint.y - top.y)), slope, 1e-12);
  // Turn the left blade 0.4 rad forward: the shoulder joint swings on the
  // circle about the top, the leg below turns with it, the right leg stays.
  const Vec3 right = world[j.leg[1][0]], elbow = world[j.leg[0][1]];
  local[j.scapula[0]] = 0.4;
  ForwardKinematics(sk, {0, y0, 0}, local, world, angle);
  const Vec3 moved = world[j.leg[0][0]];
  EXPECT_NEAR(Length(moved - top), 0.14, 1e-12);
  EXPECT_NEAR(std::atan2(moved.x - top.x, -(moved.y - top.y)), slope + 0.4, 1e-12);
  EXPECT_NEAR(moved.x - joint.x, 0.14 * (std::sin(slope + 0.4) - std::sin(slope)), 1e-12);  // forward
  EXPECT_NEAR(angle[j.leg[0][0]], 0.4, 1e-12);  // the humerus turned with the blade
  EXPECT_NEAR(Length(world[j.leg[0][1]] - moved), Length(elbow - joint), 1e-12);
  ExpectNear(world[j.leg[1][0]], right);
}

TEST(DogSkeletonTest, LandmarksSitWhereTheProportionsPutThem) {
  SkeletonProportions p;
  p.pelvis_length_m = 0.2;
  p.pelvis_deg = 30;
  p.sternum_depth_m = 0.15;
  p.jaw_m = {0.12, 0.05};
  DogJoints j;
  const Skeleton sk = BuildDogSkeleton(p, &j);
  std::vector<double> local(sk.joints.size(), 0.0), angle(sk.joints.size());
  std::vector<Vec3> world(sk.joints.size());
  ForwardKinematics(sk, {0, 0.4, 0}, local, world, angle);  // trunk level, head straight ahead
  const Vec3 crest = world[j.ilium] - world[j.pelvis], seat = world[j.ischium] - world[j.pelvis];
  EXPECT_NEAR(Length(world[j.ilium] - world[j.ischium]), 0.2, 1e-12);
  EXPECT_NEAR(std::atan2(crest.y, crest.x), 30 * std::numbers::pi / 180, 1e-12);
  EXPECT_LT(seat.x, 0);
  EXPECT_LT(seat.y, 0);
  EXPECT_NEAR(world[j.thorax].y - world[j.sternum].y, 0.15, 1e-12);
  EXPECT_NEAR(world[j.jaw].x - world[j.head].x, 0.12, 1e-12);
  EXPECT_NEAR(world[j.head].y - world[j.jaw].y, 0.05, 1e-12);
  EXPECT_NEAR(Length(world[j.ear_l] - world[j.head]), Length(world[j.ear_r] - world[j.head]), 1e-12);
  EXPECT_GT(world[j.ear_l].z, 0);  // each ear on its own side
  EXPECT_LT(world[j.ear_r].z, 0);
}

// scapula_pivot k: the `*_scapula` joint sits k of the blade down from its
// top, the top stays where it stood (above the withers), and the blade turns
// about the pivot: turned 0.7 rad forward the shoulder joint rises (1 - k) as
// much as it does turning about the top, and the top swings back.
TEST(DogSkeletonTest, TheScapulaTurnsAboutItsPivotAThirdOfTheWayDown) {
  SkeletonProportions top_p, pivot_p;
  pivot_p.scapula_pivot = 0.38;
  DogJoints jt, jp;
  const Skeleton top_sk = BuildDogSkeleton(top_p, &jt), pivot_sk = BuildDogSkeleton(pivot_p, &jp);
  ASSERT_EQ(top_sk.joints.size(), pivot_sk.joints.size());  // no joint added
  std::vector<double> local(top_sk.joints.size(), 0.0), angle(top_sk.joints.size());
  std::vector<Vec3> wt(top_sk.joints.size()), wp(top_sk.joints.size());
  ForwardKinematics(top_sk, {0, 0.5, 0}, local, wt, angle);
  ForwardKinematics(pivot_sk, {0, 0.5, 0}, local, wp, angle);
  const Vec3 top = wt[jt.scapula[0]], pivot = wp[jp.scapula[0]], joint = wp[jp.leg[0][0]];
  ExpectNear(joint, wt[jt.leg[0][0]]);  // the shoulder joint at rest is where it was
  EXPECT_NEAR(Length(pivot - top), 0.38 * top_p.scapula_m, 1e-12);
  EXPECT_NEAR(Length(joint - pivot), 0.62 * top_p.scapula_m, 1e-12);
  EXPECT_NEAR(Dot(pivot - top, joint - pivot), Length(pivot - top) * Length(joint - pivot), 1e-12);  // in line
  const double turn = 0.7;
  local[jt.scapula[0]] = turn;
  ForwardKinematics(top_sk, {0, 0.5, 0}, local, wt, angle);
  local[jp.scapula[0]] = turn;
  ForwardKinematics(pivot_sk, {0, 0.5, 0}, local, wp, angle);
  const double rise_top = wt[jt.leg[0][0]].y - joint.y, rise_pivot = wp[jp.leg[0][0]].y - joint.y;
  const double slope = top_p.scapula_deg * kPi / 180;
  EXPECT_NEAR(rise_top, top_p.scapula_m * (std::cos(slope) - std::cos(slope + turn)), 1e-12);
  EXPECT_NEAR(rise_pivot, 0.62 * rise_top, 1e-12);
  EXPECT_GT(rise_top, 0.04);
  ExpectNear(wp[jp.scapula[0]], pivot);  // the pivot stays on the thorax
  // The blade's top, k / (1 - k) of the joint's offset back past the pivot,
  // moved back and down.
  const Vec3 moved_top = pivot - (wp[jp.leg[0][0]] - pivot) * (0.38 / 0.62);
  EXPECT_LT(moved_top.x, top.x - 0.02);
  EXPECT_LT(moved_top.y, top.y);
}

}  // namespace
}  // namespace dogwalk
