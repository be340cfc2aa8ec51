// The dog's skeleton built from the proportions in the dog definition's
// [skeleton] section (docs/dog-format.md, "## Skeleton"; read into
// SkeletonProportions by dog/dog_loader.h). raw proportions -> built Skeleton.
#pragma once

#include <array>
#include <vector>

#include "dogwalk/common/diagnostic.h"
#include "dogwalk/common/vocabulary.h"
#include "dogwalk/dog/raw_dog.h"
#include "dogwalk/skeleton/skeleton.h"

namespace dogwalk {

// Checks proportions across keys, each problem at the key to fix: the
// shoulder joints below the withers by less than the scapula's height
// (scapula_m cos scapula_deg, so its top stands above the withers); the shoulder
// and hip heights within kLegReachFraction of their legs' length (the paws
// reach the ground), only when the first passes. Adds nothing when `errors`
// already holds problems (the values may then be stand-ins).
void ValidateSkeleton(const SkeletonProportions& p, const DogSourceMap& source,
                      DiagnosticList& errors);

// Joint indices of the built skeleton, for the motion model.
struct DogJoints {
  int pelvis = -1, lumbar = -1, spine = -1, thorax = -1, withers = -1;
  int neck = -1, neck_mid = -1, head = -1, muzzle = -1;
  // Landmarks, rigid on their parents: ilium crest and ischium (pelvis),
  // sternum (spine: under the thorax joint), lower jaw tip (head), ear tips (head).
  int ilium = -1, ischium = -1, sternum = -1, jaw = -1, ear_l = -1, ear_r = -1;
  // The spine's bending joints between pelvis and withers, tail to head.
  std::array<int, 3> spine_bend() const { return {lumbar, spine, thorax}; }
  // tail_base, tail_1 .. tail_4, tail_tip: kTailSegments segments.
  std::array<int, kTailSegments + 1> tail{};
  // [leg in Leg order][0..3] = j0 shoulder/hip, j1 elbow/stifle, j2 carpus/hock, j3 paw
  std::array<std::array<int, 4>, kLegCount> leg{};
  // The fore legs' scapulae [LF, RF]: the blade's top, where it turns on the
  // thorax; the leg's j0 (shoulder joint) hangs from it.
  std::array<int, 2> scapula{{-1, -1}};
};

// The skeleton: pelvis (root) - hind legs - tail (5 segments) - lumbar - spine
// - thorax - withers - scapula and fore leg each side - neck - neck_mid - head - muzzle,
// depth-first. The spine bends at lumbar, spine (mid-back) and thorax, each
// halfway along its half of the back. Rest pose: trunk on the line from the
// hip joints to the withers, legs hanging straight down, neck level forward,
// tail straight back. Joint names are the trace's and the BVH's.
Skeleton BuildDogSkeleton(const SkeletonProportions& p, DogJoints* joints = nullptr);

// Trace/BVH reporting order: LF_j0..j3, RF, LH, RH, then pelvis, withers, head,
// tail_tip, then every other joint in skeleton order, the landmarks (ilium,
// ischium, sternum, jaw, ear_l, ear_r) and then the scapulae (LF_scapula,
// RF_scapula) last so earlier columns keep their places.
std::vector<int> TraceJointOrder(const Skeleton& skeleton);

}  // namespace dogwalk
