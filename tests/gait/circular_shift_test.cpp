#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "dogwalk/gait/gait_timeline.h"
#include "gait/gait_test_util.h"

namespace dogwalk {
namespace {

double CircularDistance(double a, double b) {
  const double d = std::fmod(std::abs(a - b), 1.0);
  return std::min(d, 1.0 - d);
}

TEST(CircularShift, WrapsAcrossZeroWhereThePlainMeanFails) {
  // The paper's mean of 0.95, 0.05, 0.95, 0.05 is 0.5: the worst answer.
  const CircularShift s = CircularLeastSquaresShift({0.95, 0.05, 0.95, 0.05});
  EXPECT_NEAR(CircularDistance(s.shift, 0.0), 0.0, 1e-12);
  EXPECT_NEAR(s.cost, 4 * 0.05 * 0.05, 1e-12);
  EXPECT_NEAR(s.residual[0], -0.05, 1e-12);
  EXPECT_NEAR(s.residual[1], 0.05, 1e-12);
}

TEST(CircularShift, UnevenWrapGivesTheUnwrappedMean) {
  // Unwrapped: -0.1, 0.0, 0.1, 0.02 -> mean 0.005.
  const CircularShift s = CircularLeastSquaresShift({0.9, 0.0, 0.1, 0.02});
  EXPECT_NEAR(s.shift, 0.005, 1e-12);
  EXPECT_NEAR(s.residual[0], -0.105, 1e-12);
  EXPECT_NEAR(s.residual[3], 0.015, 1e-12);
}

TEST(CircularShift, NoWrapIsThePapersMean) {
  const CircularShift s = CircularLeastSquaresShift({0.2, 0.3, 0.4, 0.5});
  EXPECT_NEAR(s.shift, 0.35, 1e-12);
  EXPECT_NEAR(s.residual[0] + s.residual[1] + s.residual[2] + s.residual[3], 0.0, 1e-12);
}

TEST(CircularShift, IsTheGlobalMinimumAgainstBruteForce) {
  std::mt19937 rng(12345);
  for (int trial = 0; trial < 200; ++trial) {
    std::array<double, kLegCount> v;
    for (double& x : v) x = static_cast<double>(rng()) / 4294967296.0;
    const CircularShift s = CircularLeastSquaresShift(v);
    double best = 1e9;
    for (int k = 0; k < 20000; ++k) {
      const double c = k / 20000.0;
      double cost = 0;
      for (double x : v) cost += CircularDistance(x, c) * CircularDistance(x, c);
      best = std::min(best, cost);
    }
    EXPECT_LE(s.cost, best + 1e-12) << trial;
    EXPECT_GE(s.cost, best - 4 * 2 * 0.5 / 20000.0) << trial;  // grid spacing bound
  }
}

TEST(CircularShift, WalkToTrotStretchesForeAndShrinksHindAsInThePaper) {
  // Paper 5.3 at equal periods: per-leg phase differences trot - walk.
  const GaitParams& p = testing::DefaultParams();
  std::array<double, kLegCount> diff;
  for (int i = 0; i < kLegCount; ++i) {
    diff[i] = p[Gait::kTrot].lift_off_phase[i] - p[Gait::kWalk].lift_off_phase[i];
    diff[i] -= std::floor(diff[i]);
  }
  const CircularShift s = CircularLeastSquaresShift(diff);
  // Positive residual: the leg lifts later in the new gait (stance stretched).
  EXPECT_GT(s.residual[static_cast<int>(Leg::kLF)], 0.1);
  EXPECT_GT(s.residual[static_cast<int>(Leg::kRF)], 0.1);
  EXPECT_LT(s.residual[static_cast<int>(Leg::kLH)], -0.1);
  EXPECT_LT(s.residual[static_cast<int>(Leg::kRH)], -0.1);

  // And in the timeline's stances. The default dog's trot is faster than its
  // walk, so equal periods need a dog whose trot has the walk's timing, with
  // stance independent of speed (period T = 0.91 s at any speed), switching
  // from a 0.3 m/s walk to a 0.4 m/s trot (thresholds moved there; at these
  // speeds no stance comes near its travel cap). Each leg's entry lift-off
  // comes r_i cycles after the walk lift-off it replaces, so the stance that
  // ends at it lasts the walk's stance + r_i T: longer for the fore legs,
  // shorter for the hind ones.
  GaitParams q = p;
  GaitTiming& walk = q.timing[static_cast<int>(Gait::kWalk)];
  GaitTiming& trot = q.timing[static_cast<int>(Gait::kTrot)];
  walk.stance_speed_exponent = 0;
  trot.swing_s = walk.swing_s;
  trot.stance_ref_s = walk.stance_ref_s;
  trot.reference_speed_mps = walk.reference_speed_mps;
  trot.stance_speed_exponent = 0;
  trot.max_stance_travel_m = walk.max_stance_travel_m;
  trot.band_min_mps = walk.band_min_mps;  // the cap takes the speed clamped into the band
  const double g_h = q.FroudeSpeedMps(1.0) * q.FroudeSpeedMps(1.0);  // v^2 / Fr
  q.walk_to_trot_froude = 0.35 * 0.35 / g_h;
  q.trot_to_walk_froude = 0.25 * 0.25 / g_h;
  const double period = walk.PeriodS(0.3), stance = walk.StanceS(0.3);
  ASSERT_DOUBLE_EQ(trot.PeriodS(0.4), period);
  // Switch at clock phase 0.45 after an LF lift-off of the steady walk: no leg
  // is then within |r_i| of its next lift-off, so no lift-off is postponed by
  // a cycle (min_stance_s) and the bare shift shows.
  const GaitTimeline walking(q, testing::Curve({{0, 0.3}}, Segment::kHold), 10);
  double lf_lift_off = 0;
  for (const LegSegment& seg : walking.segments(Leg::kLF)) {
    if (!seg.stance && seg.start_s >= 4) {
      lf_lift_off = seg.start_s;
      break;
    }
  }
  ASSERT_GT(lf_lift_off, 0);
  const double switch_s = lf_lift_off + 0.45 * period;
  const GaitTimeline tl(q, testing::Curve({{0, 0.3}, {switch_s, 0.4}}, Segment::kHold), 14);
  const GaitInterval* connecting = nullptr;
  for (const GaitInterval& in : tl.intervals()) {
    if (in.connecting && in.from_gait == Gait::kWalk && in.gait == Gait::kTrot) connecting = &in;
  }
  ASSERT_NE(connecting, nullptr);
  EXPECT_NEAR(connecting->start_s, switch_s, 1e-3);
  for (Leg leg : testing::kLegs) {
    const LegSegments& segs = tl.segments(leg);
    size_t entry = 0;
    while (entry < segs.size() && !(segs[entry].start_s >= connecting->start_s && !segs[entry].stance &&
                                     segs[entry].curve_gait == Gait::kTrot)) {
      ++entry;
    }
    ASSERT_LT(entry, segs.size()) << LegName(leg);
    ASSERT_GE(entry, 1u);
    const LegSegment& before = segs[entry - 1];
    ASSERT_TRUE(before.stance) << LegName(leg);
    EXPECT_FALSE(segs[entry].extra) << LegName(leg);
    const double r = s.residual[static_cast<int>(leg)];
    const double got = before.end_s - before.start_s;
    std::printf("%s: residual %+.4f, stance into the trot %.4f s = walk stance %.4f s %+.4f s (r T %+.4f s)\n",
                std::string(LegName(leg)).c_str(), r, got, stance, got - stance, r * period);
    EXPECT_NEAR(got, stance + r * period, 1e-3) << LegName(leg);
    if (IsFore(leg)) {
      EXPECT_GT(got, stance + 0.1 * period) << LegName(leg) << " stretched";
    } else {
      EXPECT_LT(got, stance - 0.1 * period) << LegName(leg) << " shrunk";
    }
  }
}

}  // namespace
}  // namespace dogwalk
