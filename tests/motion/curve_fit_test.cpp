// The curve fit on synthetic data with known answers, and the fit report of
// the shipped leg-cycle data (docs/motion.md's table comes from this test).
#include "dogwalk/motion/curve_fit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "dogwalk/dog/dog_file.h"
#include "dogwalk/dog/dog_loader.h"
#include "dogwalk/motion/leg_curves.h"

namespace dogwalk {
namespace {

double Quintic(double x) { return 0.3 - 1.2 * x + 0.7 * x * x + 2.1 * std::pow(x, 3) - 1.4 * std::pow(x, 4) + 0.25 * std::pow(x, 5); }

TEST(CurveFitTest, OpenFitReproducesAQuinticExactly) {
  std::vector<double> x, y;
  // Uneven spacing on purpose.
  for (double v : {-1.0, -0.7, -0.2, 0.0, 0.15, 0.5, 0.9, 1.3, 1.35, 2.0}) {
    x.push_back(v);
    y.push_back(Quintic(v));
  }
  const PiecewiseQuintic c = PiecewiseQuintic::FitOpen(x, y);
  for (double v = -1.0; v <= 2.0; v += 0.01) EXPECT_NEAR(c.Value(v), Quintic(v), 1e-9) << v;
  EXPECT_NEAR(c.Slope(0.42), -1.2 + 1.4 * 0.42 + 6.3 * 0.42 * 0.42 - 5.6 * std::pow(0.42, 3) + 1.25 * std::pow(0.42, 4), 1e-8);
}

TEST(CurveFitTest, PeriodicFitIsPeriodicAndC2AtEveryKnotAndTheWrap) {
  // Swing-like and stance-like spacing: 10 knots in [0, 0.35), 10 in [0.35, 1).
  std::vector<double> x, y;
  for (int i = 0; i < 10; ++i) x.push_back(0.35 * i / 10);
  for (int i = 0; i < 10; ++i) x.push_back(0.35 + 0.65 * i / 10);
  for (double v : x) y.push_back(std::sin(2 * std::numbers::pi * v) + 0.5 * std::cos(6 * std::numbers::pi * v));
  const PiecewiseQuintic c = PiecewiseQuintic::FitPeriodic(x, y, 1.0);
  for (size_t i = 0; i < x.size(); ++i) EXPECT_NEAR(c.Value(x[i]), y[i], 1e-12);
  const double e = 1e-9;
  std::vector<double> joins = x;
  joins.push_back(1.0);  // the wrap
  for (double k : joins) {
    EXPECT_NEAR(c.Value(k - e), c.Value(k + e), 1e-7) << k;
    EXPECT_NEAR(c.Slope(k - e), c.Slope(k + e), 1e-5) << k;
    EXPECT_NEAR(c.Curvature(k - e), c.Curvature(k + e), 1e-3) << k;
  }
  for (double v = -2.0; v < 2.0; v += 0.037) {
    EXPECT_NEAR(c.Value(v), c.Value(v + 1.0), 1e-12);
    EXPECT_NEAR(c.Value(v), c.Value(v - 3.0), 1e-12);
  }
  // A smooth periodic function is followed between the knots too.
  for (double v = 0; v < 1; v += 0.01) {
    EXPECT_NEAR(c.Value(v), std::sin(2 * std::numbers::pi * v) + 0.5 * std::cos(6 * std::numbers::pi * v), 0.02) << v;
  }
}

TEST(CurveFitTest, PinnedQuinticHitsItsEndsAndReproducesAQuintic) {
  std::vector<double> x, y;
  for (int i = 0; i <= 10; ++i) {
    x.push_back(i / 10.0);
    y.push_back(Quintic(i / 10.0));
  }
  const std::array<double, 6> c = FitPinnedQuintic(x, y);
  for (int i = 0; i <= 10; ++i) EXPECT_NEAR(EvalPolynomial(c, x[i]), y[i], 1e-9);
  y[5] += 1;  // no longer a quintic: the ends stay pinned
  const std::array<double, 6> d = FitPinnedQuintic(x, y);
  EXPECT_NEAR(EvalPolynomial(d, 0), y[0], 1e-9);
  EXPECT_NEAR(EvalPolynomial(d, 1), y[10], 1e-9);
}

TEST(LegCurvesTest, FittedCurvesPassTheSamplesAndJoinSwingToStanceSmoothly) {
  DiagnosticList errors;
  const DogFile file = DogFile::Load("scenes/dogs/leg-cycles.txt");
  const RawLegCycles raw = ReadLegCycles(file, errors);  // and reports unknown keys
  ASSERT_TRUE(errors.empty()) << errors.items().front().Format();
  const LegCurves curves = LegCurves::Fit(raw, {});
  constexpr double kDeg = std::numbers::pi / 180;
  for (Gait g : {Gait::kWalk, Gait::kTrot, Gait::kGallop}) {
    for (bool fore : {true, false}) {
      const RawLegCycle& c = raw.cycles[static_cast<int>(g) - 1][fore ? 0 : 1];
      for (int i = 1; i < kCycleSamples; ++i) {
        const auto sw = curves.AnglesRad(g, fore, false, i / 10.0);
        const auto st = curves.AnglesRad(g, fore, true, (i - 1) / 10.0);
        for (int s = 0; s < kLegSegments; ++s) {
          if (i < kCycleSamples - 1) {
            EXPECT_NEAR(sw[s], c.swing_deg[s][i] * kDeg, 1e-9);
          }
          EXPECT_NEAR(st[s], c.stance_deg[s][i - 1] * kDeg, 1e-9);
        }
      }
      // Touch-down: the end of swing is the start of stance, slope continuous in phase.
      const double f = curves.SwingFraction(g, fore);
      for (int s = 0; s < kLegSegments; ++s) {
        const PiecewiseQuintic& q = curves.Curve(g, fore, s);
        EXPECT_NEAR(q.Slope(f - 1e-9), q.Slope(f + 1e-9), 1e-4);
        EXPECT_NEAR(q.Slope(-1e-9), q.Slope(1e-9), 1e-4);
      }
    }
  }
}

TEST(LegCurvesTest, FitReportFollowsTheFlickAndBeatsOneQuinticPerPhase) {
  DiagnosticList errors;
  const RawLegCycles raw = ReadLegCycles(DogFile::Load("scenes/dogs/leg-cycles.txt"), errors);
  ASSERT_TRUE(errors.empty());
  const std::vector<CurveFitError> report = MeasureCurveFit(raw);
  ASSERT_EQ(report.size(), 18u);
  fmt::print("| gait | leg | segment | wrap mismatch | at samples rms / max | swing LOO rms / max | stance LOO rms / max | "
             "one quintic swing rms / max | one quintic stance rms / max |\n");
  fmt::print("|---|---|---|---|---|---|---|---|---|\n");
  double worst_swing_rms = 0;
  for (const CurveFitError& e : report) {
    fmt::print("| {} | {} | {} | {:+.1f} | {:.2f} / {:.2f} | {:.2f} / {:.2f} | {:.2f} / {:.2f} | "
               "{:.2f} / {:.2f} | {:.2f} / {:.2f} |\n",
               GaitName(e.gait), e.fore ? "fore" : "hind", SegmentName(e.fore, e.segment),
               e.wrap_mismatch_deg, e.sample_rms_deg, e.sample_max_deg, e.swing_rms_deg, e.swing_max_deg, e.stance_rms_deg,
               e.stance_max_deg, e.single_swing_rms_deg, e.single_swing_max_deg,
               e.single_stance_rms_deg, e.single_stance_max_deg);
    worst_swing_rms = std::max(worst_swing_rms, e.swing_rms_deg);
    EXPECT_LT(e.stance_rms_deg, 1.5);
    EXPECT_NEAR(e.sample_max_deg, std::fabs(e.wrap_mismatch_deg) / 2, 0.051);
  }
  // Against one quintic per phase, numerically. (1) Everywhere: apart from
  // the lift-off knot, where it takes the mean of the two filmed values, the
  // piecewise fit passes every sample exactly (its rms over the 22 values is
  // that of the two half-wrap errors, |wrap| / (2 sqrt 11)), while one quintic
  // leaves an error at its own samples in every curve. (2) Where one quintic
  // fails, the fore paw's flick in trot and gallop swing (4.8 and 8.0 deg rms),
  // even the piecewise fit's pessimistic leave-one-out error is at most 0.7
  // of the quintic's error at the samples it was fitted to.
  int flicks = 0;
  for (const CurveFitError& e : report) {
    const std::string name = fmt::format("{} {} {}", GaitName(e.gait), e.fore ? "fore" : "hind",
                                         SegmentName(e.fore, e.segment));
    EXPECT_NEAR(e.sample_rms_deg, std::fabs(e.wrap_mismatch_deg) / (2 * std::sqrt(11.0)), 0.002) << name;
    EXPECT_GT(e.single_swing_rms_deg + e.single_stance_rms_deg, 0.05) << name;
    if (e.fore && e.segment == 2 && e.gait != Gait::kWalk) {
      ++flicks;
      fmt::print("{} swing: one quintic {:.2f} deg rms at its samples; piecewise {:.2f} deg rms left "
                 "out one at a time ({:.2f} of it), 0 at the samples\n",
                 name, e.single_swing_rms_deg, e.swing_rms_deg, e.swing_rms_deg / e.single_swing_rms_deg);
      EXPECT_GT(e.single_swing_rms_deg, 4.0) << name;
      EXPECT_LT(e.swing_rms_deg, 0.7 * e.single_swing_rms_deg) << name;
    }
  }
  EXPECT_EQ(flicks, 2);
  fmt::print("worst swing leave-one-out rms {:.2f} deg\n", worst_swing_rms);
}

}  // namespace
}  // namespace dogwalk
