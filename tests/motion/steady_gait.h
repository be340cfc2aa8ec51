// A synthetic gait timeline for motion tests: one steady gait at a constant
// period, each leg's lift-off shifted by a fixed fraction of the cycle.
#pragma once

#include <array>
#include <cmath>

#include "dogwalk/motion/dog_model.h"

namespace dogwalk::testing {

class SteadyGait : public GaitSampler {
 public:
  // offsets: lift-off phase of each leg (LF, RF, LH, RH) as a cycle fraction.
  SteadyGait(Gait gait, double period_s, double duty, std::array<double, 4> offsets)
      : gait_(gait), period_s_(period_s), duty_(duty), offsets_(offsets) {}

  GaitSample At(double time_s) const override {
    GaitSample s;
    s.time_s = time_s;
    s.gait = gait_;
    for (int leg = 0; leg < 4; ++leg) {
      LegState& l = s.legs[leg];
      const double cycles = time_s / period_s_ - offsets_[leg];
      const double cycle_start = std::floor(cycles);
      const double phase = cycles - cycle_start;
      const double swing = 1 - duty_;
      l.phase = phase;
      l.curve_gait = gait_;
      l.stance = phase >= swing;
      const double t0 = (cycle_start + offsets_[leg]) * period_s_;
      if (l.stance) {
        l.u = (phase - swing) / duty_;
        l.segment_start_s = t0 + swing * period_s_;
        l.segment_end_s = t0 + period_s_;
      } else {
        l.u = phase / swing;
        l.segment_start_s = t0;
        l.segment_end_s = t0 + swing * period_s_;
      }
    }
    return s;
  }

 private:
  Gait gait_;
  double period_s_, duty_;
  std::array<double, 4> offsets_;
};

// Lift-off offsets from the touch-down pattern of dog-locomotion.md (relative to LF).
inline SteadyGait Walk() { return SteadyGait(Gait::kWalk, 0.9, 0.66, {0, 0.5, 0.82, 0.33}); }
inline SteadyGait Trot() { return SteadyGait(Gait::kTrot, 0.4, 0.46, {0, 0.5, 0.5, 0.0}); }
inline SteadyGait Gallop() { return SteadyGait(Gait::kGallop, 0.4, 0.29, {0, 0.21, 0.82, 0.68}); }

}  // namespace dogwalk::testing
