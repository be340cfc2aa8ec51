// BVH motion export (docs/motion.md, "BVH export"): HIERARCHY with the
// skeleton's joints under their trace names, MOTION with one line per frame.
// Channels: the root `pelvis` has Xposition Yposition Zposition Zrotation
// Xrotation Yrotation, every other joint Zrotation Xrotation Yrotation
// (degrees; rotation = Rz * Rx * Ry). dogwalk's joints turn about z only, so
// X and Y rotations are written as 0. Lengths are metres. Leaf joints (paws
// X_j3, tail_tip, muzzle) are JOINTs followed by a short End Site. A joint
// with several children keeps its main one (centre line first, then the
// largest subtree) and reaches the others through helper joints
// "<joint>_to_<child>" that start at the main child's head and never turn,
// so Blender, which points a bone at the average of its children's heads,
// imports no stub bones; every skeleton joint keeps its exact position.
#pragma once

#include <functional>
#include <ostream>

#include "dogwalk/motion/dog_model.h"
#include "dogwalk/skeleton/skeleton.h"

namespace dogwalk {

// Fills `frame` for frame index k (0 .. frame_count - 1).
using BvhFrameSource = std::function<void(long long frame_index, MotionFrame& frame)>;

// Writes the whole file. `frame_time_s` is written with 9 decimals. Throws
// OutputError if the stream fails.
void WriteBvh(const Skeleton& skeleton, long long frame_count, double frame_time_s,
              const BvhFrameSource& source, std::ostream& out);

}  // namespace dogwalk
