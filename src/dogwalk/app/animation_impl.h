// Animation's private state, shared by animation.cpp (script, dog file, gait)
// and animation_pose.cpp (skeleton and pose). Not for use outside src/dogwalk/app.
#pragma once

#include "dogwalk/app/animation.h"
#include "dogwalk/gait/gait_params.h"
#include "dogwalk/gait/gait_timeline.h"
#include "dogwalk/motion/dog_model.h"
#include "dogwalk/script/speed_curve.h"

namespace dogwalk {

struct Animation::Impl {
  Impl(Script s, const GaitParams& gait_params, DogModel dog_model)
      : script(std::move(s)),
        gait(gait_params),
        speed(script.keys),
        timeline(gait, speed, script.DurationS()),
        body(std::move(dog_model)) {}

  Script script;
  std::string dog_path;  // the dog definition that was loaded
  std::vector<std::string> inputs;  // every file read: script, dog, leg cycles
  GaitParams gait;
  SpeedCurve speed;
  GaitTimeline timeline;
  DogModel body;  // skeleton, curves and body motion (animation_pose.cpp)
};

}  // namespace dogwalk
