// Gait engine output types: which gait the dog is in and where each leg is in
// its cycle, at any time. The engine itself (GaitTimeline) lives in
// gait/gait_timeline.h; these types are what later stages consume. Gait and
// Leg themselves are vocabulary (common/vocabulary.h).
#pragma once

#include <array>

#include "dogwalk/common/vocabulary.h"

namespace dogwalk {

struct LegState {
  double phase = 0;       // 0..1 in the leg's current cycle; 0 at lift-off (swing start)
  bool stance = true;     // paw on the ground
  double u = 0;           // 0..1 progress through the current swing or stance
  double segment_start_s = 0;  // when the current swing or stance began
  double segment_end_s = 0;    // when it ends (infinity for a stand with no end)
  Gait curve_gait = Gait::kStand;  // whose joint-angle curves the leg follows now
};

struct GaitSample {
  double time_s = 0;
  double speed_mps = 0;
  Gait gait = Gait::kStand;  // gait moved in; during a connecting state, the one being entered
  bool connecting = false;   // inside a connecting state (paper 5.3)
  std::array<LegState, kLegCount> legs{};
};

}  // namespace dogwalk
