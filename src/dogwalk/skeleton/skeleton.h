// The dog's skeleton as a flat parent array in depth-first order, and a pose
// as world positions of its joints. FK lives in skeleton/forward_kinematics.h.
#pragma once

#include <string>
#include <vector>

#include "dogwalk/common/vec3.h"

namespace dogwalk {

// Which side of the body a joint belongs to; the renderer dims the far side.
enum class BodySide { kCenter, kLeft, kRight };

struct Joint {
  std::string name;     // trace/BVH name, e.g. "pelvis", "LF_j0", "tail_tip"
  int parent = -1;      // index of the parent joint (< own index), -1 for the root
  BodySide side = BodySide::kCenter;
  // Rest position relative to the parent, in the parent's frame, metres (the
  // BVH OFFSET). The root's is its rest position in the world.
  Vec3 offset_m{};
};

struct Skeleton {
  std::vector<Joint> joints;  // depth-first: parent index < child index
  int Find(const std::string& name) const;  // -1 if absent
};

// World positions of every joint of a skeleton, metres, same order as joints.
struct Pose {
  std::vector<Vec3> world_m;
};

}  // namespace dogwalk
