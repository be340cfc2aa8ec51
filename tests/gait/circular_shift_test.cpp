#include <gtest/gtest.h>

#include <random>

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
}

}  // namespace
}  // namespace dogwalk
