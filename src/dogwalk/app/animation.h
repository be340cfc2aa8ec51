// The whole evaluated animation of one script: the script, the dog (gait
// parameters and body model) and the gait timeline, with per-frame queries.
// Immutable once loaded, so frames can be evaluated on any thread in any order
// and give the same result. It is the renderer's FrameSource (render_job.h).
#pragma once

#include <span>
#include <string>
#include <vector>

#include "dogwalk/app/render_job.h"
#include "dogwalk/gait/gait.h"
#include "dogwalk/gait/gait_timeline.h"
#include "dogwalk/motion/dog_model.h"
#include "dogwalk/motion/path.h"
#include "dogwalk/script/script.h"
#include "dogwalk/script/speed_curve.h"
#include "dogwalk/skeleton/skeleton.h"

namespace dogwalk {

class Animation final : public FrameSource {
 public:
  // Loads the dog definition the script names (default: DefaultDogPath()),
  // checks the script against the dog (top speed) and builds the gait
  // timeline. Throws InputError.
  static Animation Load(Script script);

  const Script& script() const { return script_; }
  // Every file the animation was read from (script, dog definition, leg
  // cycles): outputs never write over them (common/atomic_file.h).
  const std::vector<std::string>& InputPaths() const { return inputs_; }
  double FrameTimeS(long long frame) const { return script_.FrameTimeS(frame); }  // frame / fps
  const GaitTimeline& timeline() const { return timeline_; }
  // The speed the legs walk at: the script's, or on a turn on the spot its
  // stepping speed (SpotTurn).
  const SpeedCurve& speed() const { return timeline_.speed(); }
  // The body model (skeleton, curves, body motion) for channel-level output (BVH).
  const DogModel& body() const { return body_; }

  // FrameSource: what the renderer (and the trace) read per frame.
  long long FrameCount() const override { return script_.FrameCount(); }
  double Fps() const override { return script_.fps.value; }
  const Skeleton& skeleton() const override { return body_.skeleton(); }
  // The trunk, head and tail integrated over the script (motion/dog_model.h).
  const BodyTrack& track() const { return track_; }
  // Posed skeleton at a frame (world metres).
  // Posed skeleton at a frame (world metres). A turning script's frame is
  // posed in path coordinates and mapped onto its path (motion/path.h).
  Pose PoseAt(long long frame) const override {
    if (!path_.turns()) return body_.PoseAt(timeline_, speed(), track_, FrameTimeS(frame));
    MotionFrame f;
    Evaluate(FrameTimeS(frame), f);
    Pose pose;
    pose.world_m.assign(f.world_m.begin(), f.world_m.begin() + body_.skeleton().joints.size());
    return pose;
  }
  // The frame with its channels (BVH, motion report). Allocates nothing. On
  // a turning script world_m and root_m are the world's, the angles the
  // path coordinates' (the sagittal model's).
  void Evaluate(double time_s, MotionFrame& out) const {
    body_.Evaluate(timeline_, speed(), track_, time_s, out);
    if (path_.turns()) MapFrameToPath(path_, body_, time_s, out);
  }
  // A turning script's frame as every joint's world position and orientation
  // (motion/path.h, TurnedJointFrames), for BVH and glTF. main_child is
  // MainChildren(skeleton()). Allocates nothing.
  void EvaluateJointFrames(double time_s, std::span<const int> main_child,
                           JointFrames& out) const {
    MotionFrame posed;
    body_.Evaluate(timeline_, speed(), track_, time_s, posed);
    MotionFrame mapped = posed;
    MapFrameToPath(path_, body_, time_s, mapped);
    TurnedJointFrames(path_, body_, time_s, posed, mapped, main_child, out);
  }
  // The root's path; turns() is false for a script without turn keys.
  const GroundPath& path() const { return path_; }
  bool Turns() const override { return path_.turns(); }
  PathPlace PlaceAt(long long frame) const override {
    if (!path_.turns()) return FrameSource::PlaceAt(frame);
    return path_.PlaceAt(FrameTimeS(frame));
  }
  std::vector<Vec3> GroundTrackM() const override { return path_.Track(0.05, 20000); }
  GaitSample GaitAt(long long frame) const override { return timeline_.At(FrameTimeS(frame)); }
  // The root's travel: a turn on the spot steps (speed()) without travelling.
  double TravelM(long long frame) const override {
    return path_.turns() ? path_.TravelAt(FrameTimeS(frame)) : speed().DistanceAt(FrameTimeS(frame));
  }
  const HullParams& hull() const override { return hull_; }

 private:
  Animation(Script script, std::vector<std::string> inputs, GaitTimeline timeline, DogModel body,
            BodyTrack track, HullParams hull, GroundPath path)
      : script_(std::move(script)),
        inputs_(std::move(inputs)),
        timeline_(std::move(timeline)),
        body_(std::move(body)),
        track_(std::move(track)),
        hull_(hull),
        path_(std::move(path)) {}

  Script script_;
  std::vector<std::string> inputs_;  // script, dog definition, leg cycles
  GaitTimeline timeline_;            // holds the dog's GaitParams and the speed curve
  DogModel body_;
  BodyTrack track_;  // integrated from t = 0 over the whole script
  HullParams hull_;
  GroundPath path_;  // empty unless the script turns
};

// Turning on the spot (docs/motion.md, "Turning on the spot"): the dog pivots
// about its root (the pelvis, over the hind paws) and its fore paws, radius_m
// from it, walk round at radius_m x |rate|, at most the speed its walk
// reaches (walk_to_trot): max_rate_radps; and at least min_stepping_mps
// (twice the walk's start speed), so a slow turn steps too, in smaller steps,
// rather than turning the body over planted paws. The path must be straight
// for straight_m (the body's reach from the root and a stride) either side.
struct SpotTurn {
  double radius_m = 0;
  double max_rate_radps = 0;
  double min_stepping_mps = 0;
  double straight_m = 0;
};
SpotTurn SpotTurnOf(const DogModel& body, const GaitParams& gait);

// The heading rate of every key as a curve (rad/s in SpeedCurve's speeds):
// the key's `turn`, 0 for keys without, with the keys' segment words.
SpeedCurve TurnCurve(const Script& script);

// Path of the default dog definition, scenes/dogs/default.dog in the data
// folder FindDataDir() finds for this process (data_dir.h): the source tree
// when run from the build tree, <prefix>/share/dogwalk when installed.
// Throws InputError if there is none.
std::string DefaultDogPath();

}  // namespace dogwalk
