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

#include "dogwalk/common/diagnostic.h"
#include "dogwalk/common/vec3.h"
#include "dogwalk/gait/gait.h"
#include "dogwalk/motion/leg_curves.h"
#include "dogwalk/skeleton/dog_skeleton.h"
#include "dogwalk/skeleton/skeleton.h"

namespace dogwalk {

class DogFile;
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

// Body-motion parameters: [stand] and [body] sections (docs/dog-format.md).
struct BodyParams {
  // Stand pose segment angles, degrees: [fore/hind][upper, middle, lower].
  std::array<std::array<double, kLegSegments>, 2> stand_deg{{{-50, 15, 35}, {45, -40, 5}}};
  double stand_blend_s = 0.3;      // time to settle into the stand pose's angles
  double rest_weight = 0.15;       // pull of the rest height against the stance legs
  double min_height_fraction = 0.75;  // lowest the trunk crouches to keep paws planted
  double bob_gain = 1.0;           // scale of the trunk's rise and fall from the legs
  double arch_per_gather_deg_per_m = 60;  // spine arch per metre of leg gathering
  double max_arch_deg = 18;
  double neck_deg = 40;            // neck above horizontal at rest
  double skull_deg = -25;          // poll-to-nose line, world, below horizontal
  double head_steadiness = 0.7;    // 0: head bobs with the withers, 1: head height fixed
  std::array<double, 3> tail_deg{{35, 15, 10}};  // rest droop of each tail segment
  double tail_lag_s = 0.08;        // each tail segment lags the one before by this
  double tail_pitch_gain = 1.5;    // tail droop per unit of pelvis pitch (deg/deg)
  double tail_bob_deg_per_m = 300; // tail droop per metre the pelvis rises

  static BodyParams Read(const DogFile& file, DiagnosticList& errors);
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
  // Reads [skeleton], [curves] (file = the leg-cycle data, relative to the
  // dog file), [stand] and [body] from a parsed dog definition. Problems go to
  // `errors`; the result is only meaningful when none were added.
  static DogModel Load(const DogFile& file, DiagnosticList& errors);
  // From parts already read (tests).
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

// The leg-cycle file a dog definition names in [curves] file, resolved
// against the dog file's folder; "" when it names none (DogModel::Load reports that).
std::string LegCyclesPath(const DogFile& file);

}  // namespace dogwalk
