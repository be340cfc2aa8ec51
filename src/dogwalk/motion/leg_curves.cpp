#include "dogwalk/motion/leg_curves.h"

#include <cmath>
#include <numbers>


#include "dogwalk/common/check.h"

namespace dogwalk {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

int GaitIndex(Gait gait) {
  DOGWALK_CHECK(gait != Gait::kStand);
  return static_cast<int>(gait) - 1;
}

void Accumulate(double err, double& sum_sq, double& max_abs) {
  sum_sq += err * err;
  max_abs = std::max(max_abs, std::fabs(err));
}

}  // namespace

const char* SegmentName(bool fore, int segment) {
  static constexpr const char* kFore[] = {"humerus", "radius", "metacarpus"};
  static constexpr const char* kHind[] = {"femur", "tibia", "metatarsus"};
  return fore ? kFore[segment] : kHind[segment];
}

namespace {

void Knots(const RawLegCycle& cycle, const std::array<double, kCycleSamples>& sw,
           const std::array<double, kCycleSamples>& st, std::vector<double>& phase,
           std::vector<double>& value_deg) {
  const double f = cycle.swing_s / (cycle.swing_s + cycle.stance_s);
  phase.clear();
  value_deg.clear();
  // Swing u = 1 and stance u = 0 are the same filmed frame: keep stance's.
  for (int i = 0; i < kCycleSamples - 1; ++i) {
    phase.push_back(f * i / (kCycleSamples - 1.0));
    value_deg.push_back(i == 0 ? 0.5 * (sw[0] + st[kCycleSamples - 1]) : sw[i]);
  }
  for (int i = 0; i < kCycleSamples - 1; ++i) {
    phase.push_back(f + (1 - f) * i / (kCycleSamples - 1.0));
    value_deg.push_back(st[i]);
  }
}

}  // namespace

void CycleKnots(const RawLegCycle& cycle, int segment, std::vector<double>& phase,
                std::vector<double>& value_deg) {
  Knots(cycle, cycle.swing_deg[segment], cycle.stance_deg[segment], phase, value_deg);
}

void ShoulderKnots(const RawLegCycle& cycle, std::vector<double>& phase, std::vector<double>& value_deg) {
  Knots(cycle, cycle.swing_shoulder_deg, cycle.stance_shoulder_deg, phase, value_deg);
}

LegCurves LegCurves::Fit(const RawLegCycles& raw,
                         const std::array<std::array<double, kLegSegments>, 2>& stand_deg) {
  LegCurves curves;
  std::vector<double> x, y;
  for (int g = 0; g < kMovingGaits; ++g) {
    for (int l = 0; l < 2; ++l) {
      const RawLegCycle& c = raw.cycles[g][l];
      curves.swing_fraction_[g][l] = c.swing_s / (c.swing_s + c.stance_s);
      for (int s = 0; s < kLegSegments; ++s) {
        CycleKnots(c, s, x, y);
        for (double& v : y) v *= kDegToRad;
        curves.curves_[g][l][s] = PiecewiseQuintic::FitPeriodic(x, y, 1.0);
      }
      if (l == 0) {
        ShoulderKnots(c, x, y);
        for (double& v : y) v *= kDegToRad;
        curves.shoulder_[g] = PiecewiseQuintic::FitPeriodic(x, y, 1.0);
      }
    }
  }
  for (int l = 0; l < 2; ++l) {
    for (int s = 0; s < kLegSegments; ++s) curves.stand_rad_[l][s] = stand_deg[l][s] * kDegToRad;
  }
  return curves;
}

std::array<double, kLegSegments> LegCurves::AnglesRad(Gait gait, bool fore, bool stance,
                                                      double u) const {
  const int l = fore ? 0 : 1;
  if (gait == Gait::kStand) return stand_rad_[l];
  const int g = GaitIndex(gait);
  const double f = swing_fraction_[g][l];
  const double phase = stance ? f + (1 - f) * u : f * u;
  const auto& c = curves_[g][l];
  // The three segments' curves share their knots.
  double x = phase;
  const int piece = c[0].Locate(x);
  return {c[0].ValueInPiece(piece, x), c[1].ValueInPiece(piece, x), c[2].ValueInPiece(piece, x)};
}

double LegCurves::ShoulderRad(Gait gait, bool stance, double u) const {
  const int g = GaitIndex(gait);
  const double f = swing_fraction_[g][0];
  return shoulder_[g].Value(stance ? f + (1 - f) * u : f * u);
}

const PiecewiseQuintic& LegCurves::Curve(Gait gait, bool fore, int segment) const {
  return curves_[GaitIndex(gait)][fore ? 0 : 1][segment];
}

double LegCurves::SwingFraction(Gait gait, bool fore) const {
  return swing_fraction_[GaitIndex(gait)][fore ? 0 : 1];
}

std::vector<CurveFitError> MeasureCurveFit(const RawLegCycles& raw) {
  std::vector<CurveFitError> out;
  std::vector<double> x, y, xl, yl;
  for (int g = 0; g < kMovingGaits; ++g) {
    for (int l = 0; l < 2; ++l) {
      const RawLegCycle& c = raw.cycles[g][l];
      for (int s = 0; s < kLegSegments; ++s) {
        CurveFitError e;
        e.gait = static_cast<Gait>(g + 1);
        e.fore = l == 0;
        e.segment = s;
        e.wrap_mismatch_deg = c.stance_deg[s][kCycleSamples - 1] - c.swing_deg[s][0];
        CycleKnots(c, s, x, y);
        const int n = static_cast<int>(x.size());
        {
          const PiecewiseQuintic full = PiecewiseQuintic::FitPeriodic(x, y, 1.0);
          const double f = c.swing_s / (c.swing_s + c.stance_s);
          double sq = 0;
          for (int i = 0; i < kCycleSamples; ++i) {
            const double u = i / (kCycleSamples - 1.0);
            Accumulate(full.Value(f * u) - c.swing_deg[s][i], sq, e.sample_max_deg);
            Accumulate(full.Value(f + (1 - f) * u) - c.stance_deg[s][i], sq, e.sample_max_deg);
          }
          e.sample_rms_deg = std::sqrt(sq / (2 * kCycleSamples));
        }
        double sw_sq = 0, st_sq = 0;
        int sw_n = 0, st_n = 0;
        for (int k = 0; k < n; ++k) {
          xl.clear();
          yl.clear();
          for (int i = 0; i < n; ++i) {
            if (i == k) continue;
            xl.push_back(x[i]);
            yl.push_back(y[i]);
          }
          const PiecewiseQuintic fit = PiecewiseQuintic::FitPeriodic(xl, yl, 1.0);
          // The lift-off knot is an average; judge it against both filmed values.
          const double err = fit.Value(x[k]) - y[k];
          if (k < n / 2) {
            Accumulate(err, sw_sq, e.swing_max_deg);
            ++sw_n;
          } else {
            Accumulate(err, st_sq, e.stance_max_deg);
            ++st_n;
          }
        }
        e.swing_rms_deg = std::sqrt(sw_sq / sw_n);
        e.stance_rms_deg = std::sqrt(st_sq / st_n);
        // Single pinned quintic per phase, in u.
        std::array<double, kCycleSamples> u{};
        for (int i = 0; i < kCycleSamples; ++i) u[i] = i / (kCycleSamples - 1.0);
        for (int phase = 0; phase < 2; ++phase) {
          const auto& v = phase == 0 ? c.swing_deg[s] : c.stance_deg[s];
          const std::array<double, 6> q = FitPinnedQuintic(u, v);
          double sq = 0, mx = 0;
          for (int i = 0; i < kCycleSamples; ++i) Accumulate(EvalPolynomial(q, u[i]) - v[i], sq, mx);
          (phase == 0 ? e.single_swing_rms_deg : e.single_stance_rms_deg) = std::sqrt(sq / kCycleSamples);
          (phase == 0 ? e.single_swing_max_deg : e.single_stance_max_deg) = mx;
        }
        out.push_back(e);
      }
    }
  }
  return out;
}

}  // namespace dogwalk
