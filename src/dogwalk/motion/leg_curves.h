// Joint-angle curves of the legs (paper 5.1): digitized samples of one swing
// and one stance per gait and leg type (scenes/dogs/leg-cycles.txt), fitted
// into periodic functions of the leg's phase. raw (RawLegCycles, read by
// dog/dog_loader.h) -> fitted curves.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "dogwalk/dog/raw_dog.h"
#include "dogwalk/gait/gait.h"
#include "dogwalk/motion/curve_fit.h"

namespace dogwalk {

// The fitted curves. Phase parameter of a cycle: swing occupies [0, f) and
// stance [f, 1), f = swing_s / (swing_s + stance_s) of the filmed cycle, so the
// curve is smooth in filmed time across both joins.
class LegCurves {
 public:
  // stand_deg[fore/hind][segment]: the constant stand pose.
  static LegCurves Fit(const RawLegCycles& raw,
                       const std::array<std::array<double, kLegSegments>, 2>& stand_deg);

  // Segment angles (radians, from the downward vertical, + forward) of a leg
  // type following `gait`'s curves at progress u (0..1) of its swing or stance.
  std::array<double, kLegSegments> AnglesRad(Gait gait, bool fore, bool stance, double u) const;

  // The fore leg's shoulder angle (radians, scapula against humerus, included)
  // following `gait`'s curve (not the stand: DogModel poses that).
  double ShoulderRad(Gait gait, bool stance, double u) const;

  // The curve itself, phase in [0, 1) as described above.
  const PiecewiseQuintic& Curve(Gait gait, bool fore, int segment) const;
  double SwingFraction(Gait gait, bool fore) const;

 private:
  std::array<std::array<std::array<PiecewiseQuintic, kLegSegments>, 2>, kMovingGaits> curves_{};
  std::array<PiecewiseQuintic, kMovingGaits> shoulder_{};  // fore legs
  std::array<std::array<double, 2>, kMovingGaits> swing_fraction_{};
  std::array<std::array<double, kLegSegments>, 2> stand_rad_{};
};

// Phase knots and sample values (degrees) that LegCurves::Fit fits for one
// curve: 20 samples, the lift-off value being the mean of swing u = 0 and
// stance u = 1 (the filmed cycle does not close exactly).
void CycleKnots(const RawLegCycle& cycle, int segment, std::vector<double>& phase,
                std::vector<double>& value_deg);
// The same for a fore cycle's shoulder angle.
void ShoulderKnots(const RawLegCycle& cycle, std::vector<double>& phase, std::vector<double>& value_deg);

// Fit quality of one curve, degrees (docs/motion.md).
struct CurveFitError {
  Gait gait = Gait::kWalk;
  bool fore = true;
  int segment = 0;
  double wrap_mismatch_deg = 0;  // stance u = 1 minus swing u = 0 in the data
  // The fit against all 22 tabulated values (0 except at lift-off, where the
  // curve passes midway between the two filmed values).
  double sample_rms_deg = 0, sample_max_deg = 0;
  // Leave-one-out: each sample left out of the fit in turn and predicted.
  double swing_rms_deg = 0, swing_max_deg = 0;
  double stance_rms_deg = 0, stance_max_deg = 0;
  // The paper's single pinned quintic per phase, for comparison (at the samples).
  double single_swing_rms_deg = 0, single_swing_max_deg = 0;
  double single_stance_rms_deg = 0, single_stance_max_deg = 0;
};
std::vector<CurveFitError> MeasureCurveFit(const RawLegCycles& raw);

// "humerus", "radius", "metacarpus" / "femur", "tibia", "metatarsus".
const char* SegmentName(bool fore, int segment);

}  // namespace dogwalk
