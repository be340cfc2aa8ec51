// The motion report (`dogwalk check --motion`, docs/motion.md "Motion
// report"): per steady gait of a script, the figures a real dog's motion
// capture is compared on (trunk and pelvis excursion, pitch, head and tail,
// largest elbow and stifle angles, stance travel, landing, clearance, duty
// factor, stride), each beside the real dog's range.
#pragma once

#include <string>
#include <vector>

#include "dogwalk/gait/gait.h"

namespace dogwalk {

class Animation;

// One figure: its name, unit, the value measured and the real dog's range.
struct MotionFigure {
  std::string name;
  std::string unit;
  double value = 0;
  double low = 0, high = 0;  // the reference range; low > high means "no reference"
  bool HasReference() const { return low <= high; }
  bool InRange() const { return !HasReference() || (value >= low && value <= high); }
};

// Figures of one steady stretch of a gait.
struct GaitMotionReport {
  Gait gait = Gait::kWalk;
  double start_s = 0, end_s = 0;  // the measured span (the stretch less its settling cycles)
  double speed_mps = 0;           // mean over the span
  int cycles = 0;                 // whole LF cycles measured
  std::vector<MotionFigure> figures;
  const MotionFigure* Find(const std::string& name) const;
};

// Every steady (not connecting) stretch of walk, trot or gallop that holds at
// least two whole cycles after its first, measured at 600 samples a second
// of script time, independent of the frame rate.
std::vector<GaitMotionReport> MeasureMotion(const Animation& animation);

// The reports as text: one block per stretch, a row per figure with the
// value, the range and "ok" or "OUT".
std::string FormatMotionReport(const std::vector<GaitMotionReport>& reports);

}  // namespace dogwalk
