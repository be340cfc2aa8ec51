// The dog's skeleton built from the proportions in the dog definition's
// [skeleton] section (docs/dog-format.md, "## Skeleton"). Defaults: the
// mocap dog of dog-locomotion.md. raw proportions -> built Skeleton.
#pragma once

#include <array>
#include <vector>

#include "dogwalk/common/diagnostic.h"
#include "dogwalk/common/vocabulary.h"
#include "dogwalk/skeleton/skeleton.h"

namespace dogwalk {

class DogFile;

// Planted paws are kept within this fraction of the leg's length (motion).
inline constexpr double kLegReachFraction = 0.98;

// Every length in metres; heights above the ground in the rest pose.
struct SkeletonProportions {
  // Legs, body outward: [0] = fore (humerus, radius/ulna, metacarpus+paw),
  // [1] = hind (femur, tibia, metatarsus+paw).
  std::array<std::array<double, 3>, 2> leg_m{{{0.152, 0.178, 0.072}, {0.160, 0.180, 0.108}}};
  double scapula_m = 0.080;           // withers (top of scapula) to shoulder joint
  double pelvis_to_spine_m = 0.19;    // hip joints to mid-back
  double spine_to_withers_m = 0.225;  // mid-back to withers (base of the neck)
  double neck_m = 0.14;               // base of the neck to the poll (`head`)
  double muzzle_m = 0.17;             // poll to the nose tip (`muzzle`)
  double withers_height_m = 0.37;
  double shoulder_height_m = 0.32;    // shoulder joints (LF_j0, RF_j0)
  double hip_height_m = 0.36;         // hip joints (LH_j0, RH_j0) and `pelvis`
  double shoulder_half_width_m = 0.06;  // z of the fore legs' plane from the midline
  double hip_half_width_m = 0.055;
  double tail_base_back_m = 0.05;     // tail root behind the hip joints
  double tail_base_up_m = 0.03;       // and above them
  double tail_segment_m = 0.09;       // three tail segments to tail_tip

  // Reads [skeleton]; missing keys keep the defaults above. Bones are 0.001
  // to 5 m; the shoulder and hip heights must be within kLegReachFraction of
  // their legs' length (the paws reach the ground), errors at the height key.
  static SkeletonProportions Read(const DogFile& file, DiagnosticList& errors);
};

// Joint indices of the built skeleton, for the motion model.
struct DogJoints {
  int pelvis = -1, spine = -1, withers = -1, neck = -1, head = -1, muzzle = -1;
  std::array<int, 4> tail{};  // tail_base, tail_1, tail_2, tail_tip
  // [leg in Leg order][0..3] = j0 shoulder/hip, j1 elbow/stifle, j2 carpus/hock, j3 paw
  std::array<std::array<int, 4>, kLegCount> leg{};
};

// The skeleton: pelvis (root) - hind legs - tail - spine - withers - fore legs -
// neck - head - muzzle, depth-first. Rest pose: trunk on the line from the hip
// joints to the withers, legs hanging straight down, neck level forward, tail
// straight back. Joint names are the trace's and the BVH's.
Skeleton BuildDogSkeleton(const SkeletonProportions& p, DogJoints* joints = nullptr);

// Trace/BVH reporting order: LF_j0..j3, RF, LH, RH, then pelvis, withers, head,
// tail_tip, then every other joint in skeleton order.
std::vector<int> TraceJointOrder(const Skeleton& skeleton);

}  // namespace dogwalk
