// Shared helpers for the gait tests: the default dog's parameters and
// timelines built from speed keys written in code.
#pragma once

#include <initializer_list>
#include <utility>
#include <vector>

#include "dogwalk/app/animation.h"
#include "dogwalk/gait/gait_params.h"
#include "dogwalk/gait/gait_timeline.h"
#include "dogwalk/motion/dog.h"
#include "dogwalk/script/speed_curve.h"

namespace dogwalk::testing {

inline constexpr Leg kLegs[] = {Leg::kLF, Leg::kRF, Leg::kLH, Leg::kRH};

inline const GaitParams& DefaultParams() {
  static const GaitParams params = LoadDog(DefaultDogPath()).gait;
  return params;
}

// Keys as {time_s, speed_mps}, linear between them unless `segment` says otherwise.
inline SpeedCurve Curve(std::initializer_list<std::pair<double, double>> keys,
                        Segment segment = Segment::kLinear) {
  std::vector<SpeedKey> out;
  for (const auto& [t, v] : keys) out.push_back({t, v, segment, {}});
  return SpeedCurve(std::move(out));
}

inline GaitTimeline Timeline(const SpeedCurve& curve, double duration_s) {
  return GaitTimeline(DefaultParams(), curve, duration_s);
}

}  // namespace dogwalk::testing
