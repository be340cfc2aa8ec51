// The dog's body in motion: from the gait engine's per-leg phases to a posed
// skeleton (paper 5.2 plus what it leaves open; docs/motion.md). Per frame, in
// stages: leg curves -> paw targets -> trunk -> leg IK -> head and tail ->
// forward kinematics.
//   legs:  fitted joint-angle curves of the leg's current gait, blended from
//          the previous segment's end when the curves change; stance paws
//          planted where they touched down and swing paws carried from lift-off
//          to the next touch-down, both held by leg IK (motion/leg_ik.h) that
//          never straightens an elbow or stifle past the dog's limit;
//   trunk: a rigid body with mass on four compliant, actuated legs, ballistic
//          when no paw is down; its height and pitch are integrated once from
//          t = 0 on the gait engine's fixed step (Simulate -> BodyTrack);
//          the spine bends over three joints with how gathered the legs are;
//   head:  held steadier than the withers, the skull nodding as a damped
//          pendulum; tail: a chain of damped segments driven by the pelvis.
// Every pose is a pure function of the time and the BodyTrack, which depends
// only on the script: frames can be evaluated in any order on any thread and
// give identical results.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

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

inline constexpr int kMaxDogJoints = 40;

// The integrated part of the body at one time (docs/motion.md, "Trunk",
// "Head", "Tail"): angles in radians, heights in metres.
struct BodyState {
  double com_y_m = 0;      // trunk's centre of mass above the ground
  double pitch_rad = 0;    // world angle of the chord from the hip to the shoulder joints
  double nod_rad = 0;      // skull's nod about skull_deg (+ = nose up)
  std::array<double, kTailSegments> tail_rad{};  // each tail segment's bend from its carriage
  double neck_carriage_rad = 0;  // neck above horizontal, following the gait's carriage
  double tail_carriage_rad = 0;  // root tail segment below the trunk line, likewise
};

// The body's state over a whole script, integrated from t = 0 with the gait
// engine's step (GaitTimeline::kStepS) and sampled every kStepsPerSample steps
// with its rates, so a frame's state is a cubic Hermite lookup. The track
// keeps only the integrator's whole state at the start of every window of
// kSamplesPerWindow samples (a checkpoint, about 0.4 MB per script hour);
// DogModel::Evaluate integrates a window's samples again from its checkpoint
// when it needs them, into a small cache per thread. The same code from the
// same state gives the same bits, so a frame does not depend on which windows
// were integrated before, nor on the thread.
class BodyTrack {
 public:
  static constexpr int kStepsPerSample = 20;  // 1/100 s
  static constexpr int kChannels = 5 + kTailSegments;
  static constexpr int kSamplesPerWindow = 500;  // 5 s
  double end_s() const;
  size_t MemoryBytes() const { return checkpoints_.capacity() * sizeof(Checkpoint); }

 private:
  friend class DogModel;
  // One leg's support as the integrator tracks it (the segment it is in and
  // what its stance's force needs).
  struct Support {
    LegState s;
    bool valid = false, finite = false, stand = false, has_prev = false;
    // The paw was already down before this stance (a stop or start chaining
    // stances) / stays down after it: the leg keeps its load across the join.
    bool down_before = false, down_after = false;
    double paw_x = 0, duty = 1;
    // A moving stance's per-step terms, set when it begins: 1 / its length,
    // its peak-to-mean thrust (weight / duty) and its filmed joint height's
    // table (DogModel::stance_height_m_[side][height_gait]).
    double inv_len = 0, thrust_gain = 0;
    int side = 0, height_gait = 0;
  };
  // The integrator's whole state before step `step`.
  struct Checkpoint {
    long long step = 0;
    double y = 0, vy = 0, th = 0, w = 0, nod = 0, nod_v = 0;
    std::array<double, kTailSegments> tail{}, tail_v{};
    double neck_c = 0, neck_cv = 0, tail_c = 0, tail_cv = 0;
    // The pitch's and tail carriage's sines and cosines, turned step by step.
    double pitch_sin = 0, pitch_cos = 1, tail_c_sin = 0, tail_c_cos = 1;
    std::array<Support, kLegCount> support{};
  };
  double sample_s_ = 0;
  long long samples_ = 0;
  uint64_t id_ = 0;  // which Simulate() made it: the per-thread cache's key
  std::vector<Checkpoint> checkpoints_;  // at samples 0, kSamplesPerWindow, ...
};

// One evaluated frame: root position and every joint's local angle (the BVH
// channels) and the world positions FK gives from them.
struct MotionFrame {
  Vec3 root_m{};
  std::array<double, kMaxDogJoints> local_angle_rad{};
  std::array<double, kMaxDogJoints> world_angle_rad{};
  std::array<Vec3, kMaxDogJoints> world_m{};
  std::array<bool, kLegCount> paw_planted{};  // stance paw held at its touch-down point
  std::array<bool, kLegCount> ik_reached{};
  std::array<double, kLegCount> ik_short_m{};  // where not reached: the paw's distance from its target
};

// A smooth function of u in [0, 1] sampled with its slope at kSteps + 1
// evenly spaced points; At() is a cubic Hermite lookup, within 1e-9 of the
// function for the curves Simulate tabulates (tests/motion check it).
class UnitTable {
 public:
  static constexpr int kSteps = 2048;
  UnitTable() = default;
  // value_and_slope(u, value, slope) fills f(u) and df/du.
  template <class F>
  static UnitTable Of(F value_and_slope) {
    UnitTable t;
    t.values_.resize(2 * (kSteps + 1));
    for (int i = 0; i <= kSteps; ++i) {
      value_and_slope(static_cast<double>(i) / kSteps, t.values_[2 * i], t.values_[2 * i + 1]);
    }
    return t;
  }
  // u is clamped into [0, 1]. Inline: Simulate reads two tables at the same
  // u a leg a step, and the compiler shares the lookup's weights between them.
  double At(double u) const {
    const double x = std::clamp(u, 0.0, 1.0) * kSteps;
    const int i = std::min(static_cast<int>(x), kSteps - 1);
    const double t = x - i, t2 = t * t, t3 = t2 * t;
    const double* p = &values_[2 * i];
    const double h = 1.0 / kSteps;
    return (2 * t3 - 3 * t2 + 1) * p[0] + (t3 - 2 * t2 + t) * h * p[1] + (3 * t2 - 2 * t3) * p[2] +
           (t3 - t2) * h * p[3];
  }

 private:
  std::vector<double> values_;  // per point: value, slope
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
  // A paw's place ahead of the root (the pelvis) in the stand pose, metres
  // along x, and its side offset (+ = left) along z: where turning on the
  // spot pivots the paws about the root (motion/path.h).
  double StandPawAheadM(int leg) const { return j0_rest_m_[leg].x + stand_paw_x_m_[leg]; }
  double StandPawSideM(int leg) const { return j0_rest_m_[leg].z; }

  // Integrates the trunk, head and tail from t = 0 to end_s (then holds).
  BodyTrack Simulate(const GaitSampler& gait, const SpeedCurve& speed, double end_s) const;
  BodyTrack Simulate(const GaitTimeline& gait, const SpeedCurve& speed, double end_s) const;

  // The posed skeleton at time_s. Pure and thread-safe; allocates only the
  // returned Pose. `track` is Simulate()'s for the same gait and speed.
  Pose PoseAt(const GaitSampler& gait, const SpeedCurve& speed, const BodyTrack& track,
              double time_s) const;
  Pose PoseAt(const GaitTimeline& gait, const SpeedCurve& speed, const BodyTrack& track,
              double time_s) const;
  // The same frame with its channels. Allocates nothing.
  void Evaluate(const GaitSampler& gait, const SpeedCurve& speed, const BodyTrack& track,
                double time_s, MotionFrame& out) const;
  void Evaluate(const GaitTimeline& gait, const SpeedCurve& speed, const BodyTrack& track,
                double time_s, MotionFrame& out) const;

  // World x (m) of a leg's paw during `stance`: where it was planted at
  // touch-down, half the stance's travel ahead of the curve's mid-stance
  // point. The gait engine keeps every stance's travel within the leg's
  // reach (max_stance_travel_m), so the paw never has to move.
  // chain_end_s, if given, receives when the paw lifts off again (ChainEndS).
  double PawX(const GaitSampler& gait, const SpeedCurve& speed, int leg,
              const LegState& stance, double* chain_end_s = nullptr) const;

 private:
  struct LegCurvePose;
  // The first and last of the stances without a swing between them around `stance`.
  void StanceChain(const GaitSampler& gait, int leg, const LegState& stance, LegState& first,
                   LegState& last) const;
  // When the chain's paw stops being carried: its last lift-off, or for a stand
  // without end the script's last key.
  static double ChainEndS(const SpeedCurve& speed, const LegState& first, const LegState& last);
  struct Trunk;
  struct LegTargets;
  LegCurvePose CurvePose(const GaitSampler& gait, int leg, const LegState& s, double time_s) const;
  // Stages of Evaluate, each writing its part of the frame.
  void PawTargets(const GaitSampler& gait, const SpeedCurve& speed, const GaitSample& sample,
                  double dist, double time_s, const std::array<LegCurvePose, kLegCount>& legs,
                  LegTargets& out) const;
  Trunk TrunkPose(const GaitSampler& gait, const SpeedCurve& speed, const GaitSample& sample,
                  double dist, const BodyState& state,
                  const std::array<LegCurvePose, kLegCount>& legs,
                  const LegTargets& targets) const;
  void LegsIk(const std::array<LegCurvePose, kLegCount>& legs, const LegTargets& targets,
              MotionFrame& out) const;
  // The fore leg's shoulder angle (scapula against humerus, included) that
  // the curves give for a gait at progress u (the stand's for the stand).
  double ShoulderAt(Gait gait, bool stance, double u) const;
  // The largest shoulder angle of a gait's curve (the stand's for the stand).
  double MostShoulder(Gait gait) const {
    return gait == Gait::kStand ? stand_shoulder_rad_ : most_shoulder_rad_[static_cast<int>(gait) - 1];
  }
  // The blade's turn from its rest slope (its local angle) that puts the
  // shoulder angle `shoulder_rad` against a humerus at humerus_rad (world
  // segment angle) on a thorax at withers_rad.
  double BladeTurn(double humerus_rad, double shoulder_rad, double withers_rad) const;
  // With the shoulder angle held, blade and humerus are one rigid link from
  // the blade's pivot to the elbow: its length, and how far its angle lies
  // ahead of the humerus's (docs/motion.md, "Scapula").
  struct PivotLink {
    double length_m = 0, ahead_rad = 0;
  };
  PivotLink PivotLinkFor(double shoulder_rad) const;
  // The link and the radius's span from the pivot to the carpus, the elbow
  // at its limit.
  double LinkSpan(const PivotLink& link) const;
  double LinkSpan(double shoulder_rad) const;
  void HeadAndTail(const BodyState& state, MotionFrame& out) const;
  // Chord pitch of the hip -> shoulder joints and the spine's bends ->
  // the pelvis's world angle that puts the shoulder joints rise_m above the hips.
  double PelvisAngle(double rise_m, const std::array<double, 3>& bend_rad) const;
  // The back's local angles (pelvis and spine bends) for the rigid trunk's
  // hip and shoulder joint heights with the girdles riding their legs;
  // returns the hips' height.
  double PoseBack(const Trunk& trunk, double hip_y, double shoulder_y,
                  std::array<double, kMaxDogJoints>& local) const;
  // Integrates the body from `state` until sample last_sample has been taken:
  // samples first_sample.. go to `out` (kChannels values then their rates
  // each) when it is given; with `checkpoints`, the state at the start of
  // every window is appended.
  void Integrate(const GaitSampler& gait, const SpeedCurve& speed, BodyTrack::Checkpoint& state,
                 long long first_sample, long long last_sample, float* out,
                 std::vector<BodyTrack::Checkpoint>* checkpoints) const;
  // The integrated state at time_s (clamped into the track's span), from the
  // calling thread's cache of windows.
  BodyState TrackAt(const GaitSampler& gait, const SpeedCurve& speed, const BodyTrack& track,
                    double time_s) const;
  // Spine bend of each of its three joints for an arch.
  std::array<double, 3> SpineBends(double arch_rad) const;

  SkeletonProportions proportions_;
  Skeleton skeleton_;
  DogJoints joints_;
  LegCurves curves_;
  BodyParams body_;
  double rest_pitch_rad_ = 0;
  double rest_neck_y_m_ = 0;  // height of the neck joint at rest
  // Heights of the shoulder and hip joints over the stand pose's paws.
  double rest_shoulder_y_m_ = 0, rest_hip_y_m_ = 0;
  // The trunk as a rigid body: the chord from the hip joints to the shoulder
  // joints at rest (length, angle), and the centre of mass along it.
  double chord_m_ = 0, chord_rest_rad_ = 0, com_from_hip_m_ = 0;
  std::array<double, 2> max_middle_rad_{};       // elbow, stifle limits
  // The scapula: its rest slope from the trunk's vertical, the stand's
  // shoulder angle, the blade's length below its pivot, and the pivot over
  // and ahead of the shoulder joint at rest.
  double blade_rest_rad_ = 0, stand_shoulder_rad_ = 0, blade_below_pivot_m_ = 0;
  // Per gait: the fitted shoulder curve's largest angle, as far as the
  // shoulder opens where a paw nears the reach (LegsIk).
  std::array<double, kMovingGaits> most_shoulder_rad_{};
  double pivot_above_j0_m_ = 0, pivot_ahead_of_j0_m_ = 0;
  std::array<Vec3, kLegCount> j0_rest_m_{};  // j0 relative to the pelvis at rest
  std::array<double, kLegCount> stand_paw_x_m_{};  // paw ahead of j0 in the stand pose
  std::array<std::array<double, kMovingGaits>, kLegCount> mid_stance_paw_x_m_{};
  std::array<std::array<double, kMovingGaits>, kLegCount> stance_sweep_m_{};  // filmed paw travel
  // Per fore/hind and gait: the filmed stance leg's length, joint to paw, at
  // touch-down and lift-off: the ends of the girdle ride's chord (TrunkPose).
  std::array<std::array<std::array<double, 2>, kMovingGaits>, 2> stance_leg_m_{};
  // Per fore/hind and gait: the extra mid-swing lift that raises the fitted
  // swing's highest point to the dog's clearance (SwingLift in dog_model.cpp).
  std::array<std::array<double, kMovingGaits>, 2> swing_extra_lift_{};
  // Per fore/hind and gait: the fitted stance curve's joint height over its
  // paw (-y of LegEnd) against stance progress u, for Simulate's legs.
  std::array<std::array<UnitTable, kMovingGaits>, 2> stance_height_m_{};
  // A moving stance's thrust against u: 2 sin^2(pi u), mean 1 over the stance.
  UnitTable thrust_shape_;
};

}  // namespace dogwalk
