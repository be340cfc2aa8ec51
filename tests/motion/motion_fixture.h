// Shared fixture for body-motion tests: the default dog, random speed scripts
// and the paw measures of dog-locomotion.md (slide, penetration, clearance).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "dogwalk/app/animation.h"
#include "dogwalk/gait/gait_params.h"
#include "dogwalk/gait/gait_timeline.h"
#include "dogwalk/motion/dog.h"
#include "dogwalk/motion/dog_model.h"
#include "dogwalk/script/speed_curve.h"

namespace dogwalk::testing {

struct DefaultDog {
  GaitParams gait;
  DogModel model;
  DefaultDog() {
    const Dog dog = LoadDog(DefaultDogPath());
    gait = dog.gait;
    model = dog.body;
  }
};

// Keys every 0.6-2 s with speeds drawn from stand / walk / trot / gallop
// ranges, random segment kinds; starts and ends standing.
inline std::vector<SpeedKey> RandomKeys(unsigned seed, double duration_s, double top_mps) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0, 1);
  std::vector<SpeedKey> keys;
  keys.push_back({0, 0, Segment::kLinear, {}});
  double t = 0.5 + unit(rng);
  keys.push_back({t, 0, Segment::kEase, {}});
  while (t + 2.0 < duration_s - 1.5) {
    t += 0.6 + 1.4 * unit(rng);
    const double pick = unit(rng);
    double v = pick < 0.1 ? 0 : pick < 0.45 ? 0.3 + 1.0 * unit(rng)
             : pick < 0.75 ? 1.3 + 1.6 * unit(rng) : 3.0 + (top_mps - 3.0) * unit(rng);
    const double seg = unit(rng);
    keys.push_back({t, v, seg < 0.5 ? Segment::kLinear : seg < 0.85 ? Segment::kEase : Segment::kHold, {}});
  }
  keys.push_back({duration_s - 1.5, 0, Segment::kLinear, {}});
  return keys;
}

struct PawMeasures {
  double max_slide_m = 0;  // largest horizontal paw travel within one stance
  double min_paw_y_m = std::numeric_limits<double>::infinity();
  double min_swing_peak_m = std::numeric_limits<double>::infinity();  // lowest swing apex
  int stances = 0, slid_stances = 0, swings = 0;  // slid: 1 mm or more
};

// Measures every stance and swing of every leg that starts and ends inside
// [0, duration_s], sampling each at `samples` + 1 evenly spaced times.
inline void MeasurePaws(const DogModel& model, const GaitTimeline& timeline, const SpeedCurve& speed,
                        double duration_s, int samples, PawMeasures& m) {
  MotionFrame f;
  const BodyTrack track = model.Simulate(timeline, speed, duration_s + 1);
  for (int leg = 0; leg < kLegCount; ++leg) {
    const int paw = model.joints().leg[leg][3];
    for (const LegSegment& seg : timeline.segments(static_cast<Leg>(leg))) {
      if (!(seg.end_s <= duration_s) || seg.end_s <= seg.start_s) continue;
      double x0 = 0, z0 = 0, slide = 0, peak = -1;
      for (int i = 0; i <= samples; ++i) {
        // Inset from the ends so each sample falls inside the segment.
        const double t = seg.start_s + (seg.end_s - seg.start_s) * (1e-6 + (1 - 2e-6) * i / samples);
        model.Evaluate(timeline, speed, track, t, f);
        const Vec3 p = f.world_m[paw];
        m.min_paw_y_m = std::min(m.min_paw_y_m, p.y);
        if (i == 0) {
          x0 = p.x;
          z0 = p.z;
        }
        slide = std::max(slide, std::hypot(p.x - x0, p.z - z0));
        peak = std::max(peak, p.y);
      }
      if (seg.stance) {
        m.max_slide_m = std::max(m.max_slide_m, slide);
        if (slide >= 1e-3) ++m.slid_stances;
        ++m.stances;
      } else {
        m.min_swing_peak_m = std::min(m.min_swing_peak_m, peak);
        ++m.swings;
      }
    }
  }
}

}  // namespace dogwalk::testing
