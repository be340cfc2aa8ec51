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
// A turning script's file (WriteTurningBvh) has the same hierarchy with full
// rotations, and position channels on the joints hung from helpers.
#pragma once

#include <functional>
#include <ostream>

#include "dogwalk/motion/dog_model.h"
#include "dogwalk/motion/joint_frames.h"
#include "dogwalk/skeleton/skeleton.h"

namespace dogwalk {

// Fills `frame` for frame index k (0 .. frame_count - 1).
using BvhFrameSource = std::function<void(long long frame_index, MotionFrame& frame)>;

// Writes the whole file. `frame_time_s` is written with 9 decimals. Throws
// OutputError if the stream fails.
void WriteBvh(const Skeleton& skeleton, long long frame_count, double frame_time_s,
              const BvhFrameSource& source, std::ostream& out);

// A turning script's frames (docs/interchange.md, "Turning scripts"): every
// joint's world position and orientation (Animation::EvaluateJointFrames).
using BvhJointSource = std::function<void(long long frame_index, JointFrames& frame)>;

// The same file for a turning script: every joint's Zrotation Xrotation
// Yrotation is its full rotation from its parent (Rz * Rx * Ry), the root's
// from the world (heading, bank and pitch); a child hung from a helper also
// has Xposition Yposition Zposition, its place from the helper in the
// helper's frame, standing for its OFFSET (as Blender's importer reads
// position channels). The hierarchy is the same as WriteBvh's.
void WriteTurningBvh(const Skeleton& skeleton, long long frame_count, double frame_time_s,
                     const BvhJointSource& source, std::ostream& out);

}  // namespace dogwalk
