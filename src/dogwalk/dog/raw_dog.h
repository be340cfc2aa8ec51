// The dog definition as plain data: what the loader (dog/dog_loader.h) reads
// from a dog file and its leg cycles, before anything is checked across keys
// or derived. raw (this) -> validated (Validate, motion/dog.h) -> built (Dog).
// Every field's unit is in its name; defaults are the mocap dog's
// (dog-locomotion.md) for the keys a dog file may leave out
// (docs/dog-format.md). Depends on common/ only, so each stage reads its part
// without knowing the file format.
#pragma once

#include <array>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "dogwalk/common/diagnostic.h"
#include "dogwalk/common/vocabulary.h"

namespace dogwalk {

// Where each section and key of a dog file was written, so validation reports
// a problem at the value to fix (pbrt's FileLoc).
struct DogSourceMap {
  struct Key {
    FileLoc loc;                  // of the key
    std::vector<FileLoc> values;  // of each value after it
  };
  std::string path;                                          // the dog file
  std::map<std::string, FileLoc> sections;                   // name -> its header
  std::map<std::pair<std::string, std::string>, Key> keys;   // (section, key)

  const Key* Find(const std::string& section, const std::string& key) const;
  // The section's header, or the file without a line when it is absent.
  FileLoc SectionLoc(const std::string& section) const;
  // Where the key was written, or its section's header when it is absent.
  FileLoc KeyLoc(const std::string& section, const std::string& key) const;
};

// Planted paws are kept within this fraction of the leg's length: the slack
// the motion's leg IK keeps (motion/dog_model.cpp), the height check of the
// skeleton and the derived stance-travel cap (docs/gait.md, "Stance travel").
inline constexpr double kLegReachFraction = 0.98;

// One steady gait's timing as written in `[gait walk|trot|gallop]`; the
// model is in gait/gait_params.h (GaitTiming) and docs/gait.md.
struct RawGaitTiming {
  double swing_s = 0;                // paw in the air, s; the same at every speed
  double stance_ref_s = 0;           // key stance_s: paw on the ground at reference_speed_mps, s
  double reference_speed_mps = 0;    // where Table 1's timing is measured
  double stance_speed_exponent = 1;  // 0 = stance independent of speed, 1 = stance ∝ 1/v
  double band_min_mps = 0;           // speed_band_mps: slowest speed the gait is used at
  double band_max_mps = 0;           // and fastest
  // Lift-off phase of each leg (LF, RF, LH, RH) as a fraction of the cycle,
  // LF = 0. All legs share swing and stance, so these equal the touch-down
  // offsets of dog-locomotion.md's footfall table.
  std::array<double, kLegCount> lift_off_phase{};
};

// `[gait choice]` as written: thresholds and limits (docs/gait.md).
struct RawGaitChoice {
  double walk_to_trot_froude = 0;    // accelerating walk -> trot above this
  double trot_to_walk_froude = 0;    // slowing trot -> walk below this (< walk_to_trot)
  double trot_to_gallop_froude = 0;  // accelerating trot -> gallop above this
  double gallop_to_trot_froude = 0;  // slowing gallop -> trot below this (< trot_to_gallop)
  double start_speed_mps = 0;        // a standing dog starts moving above this speed
  double stop_speed_mps = 0;         // a moving dog stops below this (< start_speed_mps)
  double top_speed_mps = 0;          // fastest speed a script may ask for
  double min_stance_s = 0;           // shortest stance in a connecting state, s
};

// The gait sections: timing per gait and `[gait choice]`.
struct RawGait {
  std::array<RawGaitTiming, kGaitCount> timing{};  // indexed by Gait; kStand's unused
  RawGaitChoice choice;
  // Fraction of the stance-travel cap a steady stance may use (0..1].
  double steady_travel_fraction = 0;
  // Lowest the joint a planted leg hangs from may be, as a fraction of its
  // standing height, when the stance-travel cap is derived (docs/gait.md).
  double travel_height_fraction = 0;
};

// Skeleton proportions (`[skeleton]`). Every length in metres; heights above
// the ground in the rest pose. Keys left out keep these defaults.
struct SkeletonProportions {
  // Legs, body outward: [0] = fore (humerus, radius/ulna, metacarpus+paw),
  // [1] = hind (femur, tibia, metatarsus+paw).
  std::array<std::array<double, 3>, 2> leg_m{{{0.152, 0.178, 0.072}, {0.160, 0.180, 0.108}}};
  // The scapula (shoulder blade): its length from the dorsal border, where it
  // turns on the thorax (`LF_scapula`, `RF_scapula`, above the withers), to
  // the shoulder joint, and its rest slope from the vertical (the top behind
  // the joint). It turns keeping the curves' shoulder angle against the
  // humerus (RawLegCycle::swing_shoulder_deg).
  double scapula_m = 0.13;
  double scapula_deg = 20;
  // Where along the blade, as a share of scapula_m from its top, it turns on
  // the thorax (`LF_scapula`, `RF_scapula` sit there; above it the top swings
  // back as the joint swings forward). 0: at the top, the longest radius, as
  // the filmed joint's travel against the trunk asks (docs/motion.md,
  // "Scapula").
  double scapula_pivot = 0;
  double pelvis_to_spine_m = 0.19;    // hip joints to mid-back
  double spine_to_withers_m = 0.225;  // mid-back to withers (base of the neck)
  double neck_m = 0.14;               // base of the neck to the poll (`head`)
  double muzzle_m = 0.17;             // poll to the nose tip (`muzzle`)
  double withers_height_m = 0.37;
  double shoulder_height_m = 0.32;    // shoulder joints (LF_j0, RF_j0)
  double hip_height_m = 0.36;         // hip joints (LH_j0, RH_j0) and `pelvis`; also the
                                      // Froude numbers' leg length (docs/gait.md)
  double shoulder_half_width_m = 0.05;  // z of the fore legs' plane from the midline
  double hip_half_width_m = 0.075;      // hind track outside the fore track
  double tail_base_back_m = 0.05;     // tail root behind the hip joints
  double tail_base_up_m = 0.03;       // and above them
  double tail_segment_m = 0.055;      // each of the kTailSegments tail segments
  // Anatomical landmarks (rigid on their bones): the pelvis bone from the
  // crest of the ilium to the ischial tuberosity, through the hip joints, its
  // slope (crest up) below the trunk line; the sternum below the thorax; the
  // lower jaw's tip behind the nose and below it; the ears' tips above the poll.
  double pelvis_length_m = 0.12;
  double pelvis_deg = 25;
  double sternum_depth_m = 0.17;
  std::array<double, 2> jaw_m{{0.14, 0.045}};  // along the poll -> nose line, below it
  double ear_m = 0.07;
};

inline constexpr int kLegSegments = 3;
    // upper (humerus/femur), middle, lower (to the paw)
inline constexpr int kTailSegments = 5;  // tail_base -> tail_1 .. tail_4 -> tail_tip

// Body-motion parameters: [stand] and [body] sections (docs/dog-format.md,
// the models in docs/motion.md).
struct BodyParams {
  // Stand pose segment angles, degrees: [fore/hind][upper, middle, lower].
  std::array<std::array<double, kLegSegments>, 2> stand_deg{{{-50, 15, 35}, {45, -40, 5}}};
  double stand_blend_s = 0.3;      // time to settle into the stand pose's angles
  // Trunk: a rigid body carried by four compliant, actuated legs.
  double weight_on_fore = 0.6;     // share of the weight the fore legs carry standing
  double leg_stiffness = 6;        // k L / (m g) of a fore + hind pair of legs
  double leg_damping = 0.2;        // damping ratio of the trunk on its legs
  double pitch_gyration_m = 0.22;  // trunk's radius of gyration about its centre of mass
  double pivot_above_com_m = 0.1;  // ground forces point at this point above the centre of mass
  double pitch_hold_hz = 2.5;      // the legs' posture servo on the pitch, critically damped
  double height_hold_hz = 1.0;     // and on the height
  // Each girdle rides on its stance legs: the share of the filmed stance
  // leg's compression (its shortening from the chord of its touch-down and
  // lift-off lengths) by which the shoulder joints (fore) and the hips
  // (hind) sink below the rigid trunk, per gait (walk, trot, gallop); the
  // mid-back stays on the rigid trunk (docs/motion.md, "Girdles").
  std::array<double, 3> fore_girdle_ride{{0.9, 0.6, 0.0}};
  std::array<double, 3> hind_girdle_ride{{1.0, 1.0, 1.0}};
  // Legs: largest included elbow / stifle angle, degrees (never fully straight).
  double max_elbow_deg = 150;
  double max_stifle_deg = 140;
  // Swing: the paw's highest point above the ground in a swing, per gait
  // (walk, trot, gallop), metres, fore and hind. The fitted swing's lift above
  // its plant-to-plant chord is scaled to it; the leg IK flexes the joints to
  // carry the paw there (docs/motion.md, "Swing").
  std::array<double, 3> fore_clearance_m{{0.08, 0.104, 0.195}};
  std::array<double, 3> hind_clearance_m{{0.063, 0.079, 0.17}};
  // Spine: arch per metre the paws gather under the body, its limit, and how
  // the bend is shared by the lumbar, mid-back and thoracic joints.
  double arch_per_gather_deg_per_m = 60;
  double max_arch_deg = 18;
  std::array<double, 3> spine_bend_share{{0.45, 0.35, 0.2}};
  // Head and neck: neck carriage above horizontal per gait (stand and walk,
  // trot, gallop), skull's world angle, how much of the withers' rise the
  // head follows, and the skull's nod (a damped pendulum on the neck driven
  // by the withers' vertical acceleration).
  std::array<double, 3> neck_deg{{40, 34, 22}};
  double skull_deg = -25;          // poll-to-nose line, world, below horizontal
  double head_steadiness = 0.7;    // 0: head bobs with the withers, 1: head height fixed
  double nod_hz = 3.0;             // natural frequency of the skull's nod
  double nod_damping = 0.35;       // its damping ratio
  double nod_gain = 0.15;          // share of a free head's inertial nod kept (0..1)
  // Tail: a chain of damped segments driven by the pelvis; carriage of the
  // root segment below the trunk line per gait (stand and walk, trot, gallop)
  // and the droop each further segment adds, degrees.
  std::array<double, 3> tail_carriage_deg{{35, 20, 5}};
  double tail_curl_deg = 6;
  double tail_hz = 2.2;            // natural frequency of each segment
  double tail_damping = 0.25;      // damping ratio of each segment
  // Time constant of the critically damped followers that move the neck and
  // tail carriage between gaits, s.
  double carriage_s = 0.25;
};

// The body hull (`[hull]`): the shape lofted along the skeleton as rings of
// cross-sections (render/hull.h, docs/render.md "Styles"). A trunk or head
// section is {half width, half height, top}: top is how far the section's top
// lies above the spine line (the hip-joint -> withers line; for the head, the
// poll -> nose line). Leg and tail sections are round, radius in metres.
// Defaults: a medium dog of the mocap dog's size (withers 37 cm).
struct HullSection {
  double half_width_m = 0, half_height_m = 0, top_m = 0;
};
struct HullParams {
  // The trunk, tail to head: behind the hip joints, at them (the croup), the
  // loin (lumbar), the ribs (mid-back), the chest (thorax, deepest), at the
  // withers, and the breast ahead of the withers.
  HullSection rump{0.045, 0.055, 0.0};
  HullSection croup{0.065, 0.075, 0.015};
  HullSection loin{0.055, 0.055, 0.0};
  HullSection ribs{0.07, 0.085, 0.0};
  // The chest and withers rise over the scapulae's tops, which stand above
  // the spine line (SkeletonProportions::scapula_m).
  HullSection chest{0.075, 0.115, 0.03};
  HullSection withers{0.062, 0.135, 0.07};
  HullSection breast{0.05, 0.07, -0.035};
  double rump_behind_m = 0.06;   // the rump section behind the hip joints
  double breast_ahead_m = 0.08;  // the breast section ahead of the withers
  // Neck radius at its base (withers) and at the poll (head).
  std::array<double, 2> neck_radius_m{{0.065, 0.045}};
  // Head sections: the back of the skull (behind the poll), the poll, the
  // stop (eyes) and the nose.
  HullSection occiput{0.04, 0.045, 0.01};
  HullSection skull{0.05, 0.055, 0.025};
  HullSection stop{0.033, 0.035, 0.0};
  HullSection nose{0.014, 0.018, -0.005};
  double occiput_behind_m = 0.035;
  double stop_along = 0.45;      // the stop's place from the poll (0) to the nose (1)
  // Leg radius at the shoulder/hip, elbow/stifle, carpus/hock and paw.
  std::array<double, 4> fore_leg_radius_m{{0.042, 0.027, 0.016, 0.015}};
  std::array<double, 4> hind_leg_radius_m{{0.055, 0.033, 0.016, 0.015}};
  std::array<double, 2> tail_radius_m{{0.02, 0.006}};  // root, tip
  int ring_segments = 16;        // points around each section (4 to 64, a multiple of 4)
};

inline constexpr int kCycleSamples = 11;  // u = 0, 0.1, ..., 1
inline constexpr int kMovingGaits = 3;    // walk, trot, gallop

// One gait's digitized cycle for one leg type (paper 5.1). Angles are sagittal
// segment angles in degrees from the downward vertical, + = distal end forward.
struct RawLegCycle {
  double swing_s = 0;   // filmed swing duration, places the samples in time
  double stance_s = 0;  // filmed stance duration
  std::array<std::array<double, kCycleSamples>, kLegSegments> swing_deg{};
  std::array<std::array<double, kCycleSamples>, kLegSegments> stance_deg{};
  // Fore legs only: the shoulder joint's included angle, scapula against
  // humerus (the mocap's "shoulder 3D", 0-180 deg), over the same samples.
  std::array<double, kCycleSamples> swing_shoulder_deg{}, stance_shoulder_deg{};
};

struct RawLegCycles {
  std::string path;  // where they were read from
  // [gait: walk, trot, gallop][0 = fore, 1 = hind]
  std::array<std::array<RawLegCycle, 2>, kMovingGaits> cycles{};
};

// A whole dog definition.
// How tightly the dog can turn (`[turn]`, optional; docs/dog-format.md,
// docs/motion.md "Turning"). At speed v in gait g the smallest radius is
// max(min_radius_m[g], v^2 / (friction * g0)): a fixed floor per gait and the
// centripetal limit of paws that grip with `friction`. A script's turn
// tighter than that is refused (app/animation.h).
struct TurnLimits {
  double friction = 0.7;  // paw-ground friction coefficient mu, 0.05 .. 3
  // walk, trot, gallop (the stand uses the walk's), metres, 0.05 .. 100
  std::array<double, kMovingGaits> min_radius_m{{0.4, 0.8, 1.5}};
  FileLoc loc;  // `[turn]` (or the file) for messages
  // Smallest radius at speed_mps in `gait`, metres.
  double MinRadiusM(Gait gait, double speed_mps) const;
};

struct RawDog {
  RawGait gait;
  TurnLimits turn;
  SkeletonProportions skeleton;
  BodyParams body;
  HullParams hull;
  RawLegCycles cycles;  // from the file `[curves] file` names
  DogSourceMap source;  // of the dog file (the cycles' problems are reported while reading)
};

}  // namespace dogwalk
