// The whole evaluated animation of one script: the script, the dog (gait
// parameters, skeleton, motion model) and the gait timeline, with per-frame
// queries. Immutable once loaded, so frames can be evaluated on any thread in
// any order and give the same result.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "dogwalk/gait/gait.h"
#include "dogwalk/script/script.h"
#include "dogwalk/skeleton/skeleton.h"

namespace dogwalk {

class GaitTimeline;
class SpeedCurve;
class DogModel;

class Animation {
 public:
  // Loads the dog definition the script names (default: DefaultDogPath()), checks the script against the dog (top
  // speed) and builds the gait timeline. Throws InputError.
  static Animation Load(Script script);
  ~Animation();
  Animation(Animation&&) noexcept;
  Animation& operator=(Animation&&) noexcept;

  const Script& script() const;
  // Every file the animation was read from (script, dog definition, leg
  // cycles): outputs never write over them (common/atomic_file.h).
  const std::vector<std::string>& InputPaths() const;
  long long FrameCount() const;          // script().FrameCount()
  double FrameTimeS(long long frame) const;  // frame / fps

  GaitSample GaitAt(long long frame) const;
  const GaitTimeline& timeline() const;
  const SpeedCurve& speed() const;

  // Posed skeleton at a frame (world metres).
  const Skeleton& skeleton() const;
  Pose PoseAt(long long frame) const;
  // The body model (skeleton, curves, body motion) for channel-level output (BVH).
  const DogModel& body() const;

 private:
  struct Impl;
  explicit Animation(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// Path of the default dog definition, scenes/dogs/default.dog in the data
// folder FindDataDir() finds for this process (data_dir.h): the source tree
// when run from the build tree, <prefix>/share/dogwalk when installed.
// Throws InputError if there is none.
std::string DefaultDogPath();

}  // namespace dogwalk
