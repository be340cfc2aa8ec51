// The dog's body in motion: from the gait engine's per-leg phases to a posed
// skeleton (paper 5.2 plus what it leaves open; docs/motion.md).
//   legs:  fitted joint-angle curves of the leg's current gait, blended from
//          the previous segment's end when the curves change; stance paws
//          planted where they touched down and swing paws carried from lift-off
//          to the next touch-down, both held by leg IK (motion/leg_ik.h);
//   trunk: height and pitch from the stance legs' curve geometry, spine arch
//          from how gathered the legs are, lowered when a planted paw would
//          be out of reach;
//   head:  held steadier than the withers; tail: follows the pelvis with a lag.
// Every pose is a pure function of the time: no state, so frames can be
// evaluated in any order on any thread and give identical results.
#pragma once

#include <array>
#include <string>

#include "dogwalk/common/vec3.h"
#include "dogwalk/dog/raw_dog.h"
#include "dogwalk/gait/gait.h"
#include "dogwalk/motion/leg_curves.h"
#include "dogwalk/skeleton/dog_skeleton.h"
#include "dogwalk/skeleton/skeleton.h"

namespace dogwalk {

class SpeedCurve;
class GaitTimeline;

// Where each leg is in its cycle at any time: the gait timeline, or a
// synthetic one in tests. Must be a pure function of time.
class GaitSampler {
 public:
  virtual ~GaitSampler() = default;
  virtual GaitSample At(double time_s) const = 0;
  // One leg's state; the model reads only stance, u, segment times and
  // curve_gait, so an override may leave phase unset.
  virtual LegState LegAt(int leg, double time_s) const { return At(time_s).legs[leg]; }
};

// The gait engine's timeline as a GaitSampler.
class TimelineSampler final : public GaitSampler {
 public:
  explicit TimelineSampler(const GaitTimeline& timeline) : timeline_(timeline) {}
  GaitSample At(double time_s) const override;
  LegState LegAt(int leg, double time_s) const override;

 private:
  const GaitTimeline& timeline_;
};

inline constexpr int kMaxDogJoints = 32;

// One evaluated frame: root position and every joint's local angle (the BVH
// channels) and the world positions FK gives from them.
struct MotionFrame {
  Vec3 root_m{};
  std::array<double, kMaxDogJoints> local_angle_rad{};
  std::array<double, kMaxDogJoints> world_angle_rad{};
  std::array<Vec3, kMaxDogJoints> world_m{};
  std::array<bool, kLegCount> paw_planted{};  // stance paw held at its touch-down point
  std::array<bool, kLegCount> ik_reached{};
};

class DogModel {
 public:
  // From the dog definition's raw parts (dog/raw_dog.h), validated
  // (motion/dog.h): builds the skeleton and fits the curves.
  static DogModel Build(const SkeletonProportions& proportions, const RawLegCycles& cycles,
                        const BodyParams& body);

  const Skeleton& skeleton() const { return skeleton_; }
  const DogJoints& joints() const { return joints_; }
  const LegCurves& curves() const { return curves_; }
  const SkeletonProportions& proportions() const { return proportions_; }
  const BodyParams& body() const { return body_; }

  // The posed skeleton at time_s. Pure and thread-safe; allocates only the
  // returned Pose.
  Pose PoseAt(const GaitSampler& gait, const SpeedCurve& speed, double time_s) const;
  Pose PoseAt(const GaitTimeline& gait, const SpeedCurve& speed, double time_s) const;
  // The same frame with its channels. Allocates nothing.
  void Evaluate(const GaitSampler& gait, const SpeedCurve& speed, double time_s,
                MotionFrame& out) const;
  void Evaluate(const GaitTimeline& gait, const SpeedCurve& speed, double time_s,
                MotionFrame& out) const;

  // World x (m) of a leg's paw during `stance`: where it was planted at
  // touch-down, half the stance's travel ahead of the curve's mid-stance
  // point. The gait engine keeps every stance's travel within the leg's
  // reach (max_stance_travel_m), so the paw never has to move.
  double PawX(const GaitSampler& gait, const SpeedCurve& speed, int leg,
              const LegState& stance) const;

 private:
  struct LegCurvePose;
  // The first and last of the stances without a swing between them around `stance`.
  void StanceChain(const GaitSampler& gait, int leg, const LegState& stance, LegState& first,
                   LegState& last) const;
  // When the chain's paw stops being carried: its last lift-off, or for a stand
  // without end the script's last key.
  static double ChainEndS(const SpeedCurve& speed, const LegState& first, const LegState& last);
  struct Trunk;
  LegCurvePose CurvePose(const GaitSampler& gait, int leg, const LegState& s, double time_s) const;
  // Pelvis-to-withers pitch that puts the shoulder joints rise_m above the hips.
  double TrunkPitch(double rise_m, double arch_rad) const;
  Trunk TrunkAt(const GaitSampler& gait, const GaitSample& sample, double time_s,
                const std::array<LegCurvePose, kLegCount>& legs) const;

  SkeletonProportions proportions_;
  Skeleton skeleton_;
  DogJoints joints_;
  LegCurves curves_;
  BodyParams body_;
  double rest_pitch_rad_ = 0;
  double rest_neck_y_m_ = 0;  // height of the neck joint at rest
  // Heights of the shoulder and hip joints over the stand pose's paws: where
  // the trunk rests when no leg carries it.
  double rest_shoulder_y_m_ = 0, rest_hip_y_m_ = 0;
  std::array<Vec3, kLegCount> j0_rest_m_{};  // j0 relative to the pelvis at rest
  std::array<double, kLegCount> stand_paw_x_m_{};  // paw ahead of j0 in the stand pose
  std::array<std::array<double, kMovingGaits>, kLegCount> mid_stance_paw_x_m_{};
  std::array<std::array<double, kMovingGaits>, kLegCount> stance_sweep_m_{};  // filmed paw travel
};

}  // namespace dogwalk
