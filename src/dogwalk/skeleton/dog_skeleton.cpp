#include "dogwalk/skeleton/dog_skeleton.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>

#include <fmt/format.h>

#include "dogwalk/common/check.h"

namespace dogwalk {

void ValidateSkeleton(const SkeletonProportions& p, const DogSourceMap& source,
                      DiagnosticList& errors) {
  const std::string s = "skeleton";
  const double drop = p.withers_height_m - p.shoulder_height_m;
  const double blade_m = p.scapula_m * std::cos(p.scapula_deg * std::numbers::pi / 180);
  if (errors.empty() && !(drop > 0 && drop < blade_m)) {
    // Point at whichever of the keys the file sets.
    const DogSourceMap::Key* e = source.Find(s, "shoulder_height_m");
    if (e == nullptr) e = source.Find(s, "scapula_m");
    if (e == nullptr) e = source.Find(s, "scapula_deg");
    if (e == nullptr) e = source.Find(s, "withers_height_m");
    errors.Add(e ? e->loc : FileLoc{source.path, 0, 0},
               fmt::format("the shoulder joints must lie below the withers by less than the "
                           "scapula's height (scapula_m x cos scapula_deg, {:.3f} m), got "
                           "{:.3f} m below",
                           blade_m, drop));
  }
  // A leg must reach the ground from the joint it hangs from, with the slack
  // the motion keeps (planted paws stay within kLegReachFraction of the leg: dog_model.cpp).
  const struct {
    const char* height_key;
    double height_m;
    const char* bones;
    const std::array<double, 3>& leg;
    const char* name;
  } legs[] = {{"shoulder_height_m", p.shoulder_height_m, "humerus_m + radius_m + metacarpus_m",
               p.leg_m[0], "fore"},
              {"hip_height_m", p.hip_height_m, "femur_m + tibia_m + metatarsus_m", p.leg_m[1],
               "hind"}};
  const bool read_ok = errors.empty();  // else the values may be stand-ins
  for (const auto& leg : legs) {
    if (!read_ok) break;
    const double reach_m = kLegReachFraction * (leg.leg[0] + leg.leg[1] + leg.leg[2]);
    if (leg.height_m > reach_m) {
      errors.Add(source.KeyLoc(s, leg.height_key),
                 fmt::format("'{}' {:.3g} m is out of the {} legs' reach, expected at most 98 % "
                             "of {} ({:.3g} m)",
                             leg.height_key, leg.height_m, leg.name, leg.bones, reach_m));
    }
  }
}

Skeleton BuildDogSkeleton(const SkeletonProportions& p, DogJoints* out) {
  Skeleton sk;
  DogJoints j;
  auto add = [&](std::string name, int parent, BodySide side, Vec3 offset) {
    sk.joints.push_back({std::move(name), parent, side, offset});
    return static_cast<int>(sk.joints.size()) - 1;
  };
  // Trunk frame: x along the line from the hip joints to the withers.
  j.pelvis = add("pelvis", -1, BodySide::kCenter, {0, p.hip_height_m, 0});
  auto add_leg = [&](Leg leg, int parent, Vec3 offset) {
    const BodySide side = IsLeft(leg) ? BodySide::kLeft : BodySide::kRight;
    const auto& len = p.leg_m[IsFore(leg) ? 0 : 1];
    const std::string n(LegName(leg));
    auto& idx = j.leg[static_cast<int>(leg)];
    idx[0] = add(n + "_j0", parent, side, offset);
    idx[1] = add(n + "_j1", idx[0], side, {0, -len[0], 0});
    idx[2] = add(n + "_j2", idx[1], side, {0, -len[1], 0});
    idx[3] = add(n + "_j3", idx[2], side, {0, -len[2], 0});
  };
  add_leg(Leg::kLH, j.pelvis, {0, 0, p.hip_half_width_m});
  add_leg(Leg::kRH, j.pelvis, {0, 0, -p.hip_half_width_m});
  j.tail[0] = add("tail_base", j.pelvis, BodySide::kCenter, {-p.tail_base_back_m, p.tail_base_up_m, 0});
  for (int k = 1; k <= kTailSegments; ++k) {
    j.tail[k] = add(k == kTailSegments ? std::string("tail_tip") : fmt::format("tail_{}", k),
                    j.tail[k - 1], BodySide::kCenter, {-p.tail_segment_m, 0, 0});
  }
  // The pelvis bone through the hip joints: the ilium's crest ahead and up,
  // the ischium behind and down, pelvis_deg below the trunk line.
  const double pel = p.pelvis_deg * std::numbers::pi / 180;
  const Vec3 pelvis_dir{std::cos(pel), std::sin(pel), 0};
  j.ilium = add("ilium", j.pelvis, BodySide::kCenter, pelvis_dir * (0.55 * p.pelvis_length_m));
  j.ischium = add("ischium", j.pelvis, BodySide::kCenter, pelvis_dir * (-0.45 * p.pelvis_length_m));
  j.lumbar = add("lumbar", j.pelvis, BodySide::kCenter, {0.5 * p.pelvis_to_spine_m, 0, 0});
  j.spine = add("spine", j.lumbar, BodySide::kCenter, {0.5 * p.pelvis_to_spine_m, 0, 0});
  j.thorax = add("thorax", j.spine, BodySide::kCenter, {0.5 * p.spine_to_withers_m, 0, 0});
  // The sternum hangs from the mid-back, under the thorax joint. (Not from
  // `thorax` itself: Blender's BVH importer takes a bone with several children
  // for zero-length when its offset equals their mean offset, as thorax's
  // would with `withers`, both half of spine_to_withers_m.)
  j.sternum = add("sternum", j.spine, BodySide::kCenter,
                  {0.5 * p.spine_to_withers_m, -p.sternum_depth_m, 0});
  j.withers = add("withers", j.thorax, BodySide::kCenter, {0.5 * p.spine_to_withers_m, 0, 0});
  // The scapulae: each blade's dorsal border (its top) stands straight above
  // the withers in its leg's plane, high enough that the blade, sloping down
  // and forward scapula_deg from the vertical, ends at the shoulder joint
  // shoulder_height_m above the ground. The blade turns on the thorax at its
  // pivot, scapula_pivot of the way down from the top: the `*_scapula` joint
  // sits there, and the shoulder joint hangs the rest of the blade below it
  // (the motion turns it: DogModel::LegsIk).
  const double slope = p.scapula_deg * std::numbers::pi / 180;
  const Vec3 blade{p.scapula_m * std::sin(slope), -p.scapula_m * std::cos(slope), 0};
  const double top = -blade.y - (p.withers_height_m - p.shoulder_height_m);
  const double k = p.scapula_pivot;
  for (Leg leg : {Leg::kLF, Leg::kRF}) {
    const bool left = IsLeft(leg);
    const int i = add(std::string(LegName(leg)) + "_scapula", j.withers,
                      left ? BodySide::kLeft : BodySide::kRight,
                      {k * blade.x, top + k * blade.y,
                       left ? p.shoulder_half_width_m : -p.shoulder_half_width_m});
    j.scapula[left ? 0 : 1] = i;
    add_leg(leg, i, blade * (1 - k));
  }
  j.neck = add("neck", j.withers, BodySide::kCenter, {0.02, 0, 0});
  j.neck_mid = add("neck_mid", j.neck, BodySide::kCenter, {0.5 * p.neck_m, 0, 0});
  j.head = add("head", j.neck_mid, BodySide::kCenter, {0.5 * p.neck_m, 0, 0});
  j.muzzle = add("muzzle", j.head, BodySide::kCenter, {p.muzzle_m, 0, 0});
  j.jaw = add("jaw", j.head, BodySide::kCenter, {p.jaw_m[0], -p.jaw_m[1], 0});
  // Pricked ears leaning back from the top of the skull, a little outward.
  const Vec3 ear{-0.55 * p.ear_m, 0.85 * p.ear_m, 0.5 * p.ear_m};
  j.ear_l = add("ear_l", j.head, BodySide::kLeft, ear);
  j.ear_r = add("ear_r", j.head, BodySide::kRight, {ear.x, ear.y, -ear.z});
  if (out) *out = j;
  return sk;
}

std::vector<int> TraceJointOrder(const Skeleton& skeleton) {
  std::vector<int> order;
  std::vector<bool> used(skeleton.joints.size(), false);
  auto take = [&](const std::string& name) {
    const int i = skeleton.Find(name);
    if (i >= 0 && !used[i]) {
      order.push_back(i);
      used[i] = true;
    }
  };
  for (Leg leg : {Leg::kLF, Leg::kRF, Leg::kLH, Leg::kRH}) {
    for (int k = 0; k < 4; ++k) take(fmt::format("{}_j{}", LegName(leg), k));
  }
  for (const char* n : {"pelvis", "withers", "head", "tail_tip"}) take(n);
  const char* const landmarks[] = {"ilium",   "ischium",    "sternum",   "jaw",
                                   "ear_l",   "ear_r",      "LF_scapula", "RF_scapula"};
  for (const char* n : landmarks) {
    const int i = skeleton.Find(n);
    if (i >= 0) used[i] = true;  // taken below, last
  }
  for (size_t i = 0; i < skeleton.joints.size(); ++i) {
    if (!used[i]) order.push_back(static_cast<int>(i)), used[i] = true;
  }
  for (const char* n : landmarks) {
    const int i = skeleton.Find(n);
    if (i >= 0) order.push_back(i);
  }
  return order;
}

}  // namespace dogwalk
