#include "dogwalk/motion/leg_ik.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace dogwalk {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

LegIkInput ForeLeg(double tx, double ty) {
  LegIkInput in;
  in.j0_x = 0;
  in.j0_y = 0.32;
  in.target_x = tx;
  in.target_y = ty;
  in.length_m = {0.152, 0.178, 0.072};
  in.curve_rad = {-40 * kDeg, 15 * kDeg, 40 * kDeg};
  in.bend = 1;
  return in;
}

void ExpectReaches(const LegIkInput& in, const LegIkResult& r) {
  double x = 0, y = 0;
  LegEnd(in.length_m, r.angle_rad, x, y);
  EXPECT_NEAR(in.j0_x + x, in.target_x, 1e-12);
  EXPECT_NEAR(in.j0_y + y, in.target_y, 1e-12);
}

TEST(LegIkTest, ReachesTheCurvesOwnPawPositionWithTheCurvesAngles) {
  LegIkInput in = ForeLeg(0, 0);
  double x = 0, y = 0;
  LegEnd(in.length_m, in.curve_rad, x, y);
  in.target_x = x;
  in.target_y = in.j0_y + y;
  const LegIkResult r = SolveLegIk(in);
  EXPECT_TRUE(r.reached);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(r.angle_rad[k], in.curve_rad[k], 1e-9);
}

TEST(LegIkTest, ReachableTargetKeepsTheLowerAngleAndTheBend) {
  const LegIkInput in = ForeLeg(0.05, 0.0);
  const LegIkResult r = SolveLegIk(in);
  EXPECT_TRUE(r.reached);
  ExpectReaches(in, r);
  EXPECT_DOUBLE_EQ(r.angle_rad[2], in.curve_rad[2]);
  EXPECT_GT(r.angle_rad[1], r.angle_rad[0]);  // elbow points back
  LegIkInput hind = in;
  hind.length_m = {0.16, 0.18, 0.108};
  hind.curve_rad = {40 * kDeg, -40 * kDeg, 10 * kDeg};
  hind.bend = -1;
  hind.j0_y = 0.36;
  const LegIkResult h = SolveLegIk(hind);
  ExpectReaches(hind, h);
  EXPECT_LT(h.angle_rad[1], h.angle_rad[0]);  // stifle points forward
}

TEST(LegIkTest, FarTargetTurnsTheLowerSegmentJustEnough) {
  // 0.24 m ahead at the ground: out of reach with the lower segment pointing
  // back 40 deg, in reach (0.400 of 0.402 m) when it turns forward.
  LegIkInput in = ForeLeg(0.24, 0.0);
  in.curve_rad[2] = -40 * kDeg;
  const LegIkResult r = SolveLegIk(in);
  EXPECT_TRUE(r.reached);
  ExpectReaches(in, r);
  EXPECT_NE(r.angle_rad[2], in.curve_rad[2]);
  // Upper two segments nearly stretched (the soft reach limit keeps a little bend).
  EXPECT_NEAR(r.angle_rad[0], r.angle_rad[1], 0.02);
  EXPECT_LT(r.angle_rad[0], r.angle_rad[1]);
}

TEST(LegIkTest, UnreachableTargetStretchesTowardItAndSaysSo) {
  const LegIkInput in = ForeLeg(0.6, 0.0);
  const LegIkResult r = SolveLegIk(in);
  EXPECT_FALSE(r.reached);
  double x = 0, y = 0;
  LegEnd(in.length_m, r.angle_rad, x, y);
  // Points at the target: the paw lies on the j0 -> target line.
  EXPECT_NEAR(std::atan2(x, -y), std::atan2(0.6, 0.32), 1e-6);
  // And says how far short of it the paw stops.
  EXPECT_NEAR(r.short_m, std::hypot(in.target_x - in.j0_x - x, in.target_y - in.j0_y - y), 1e-12);
  EXPECT_GT(r.short_m, 0.1);
  EXPECT_EQ(SolveLegIk(ForeLeg(0.1, 0.0)).short_m, 0.0);
}

}  // namespace
}  // namespace dogwalk
