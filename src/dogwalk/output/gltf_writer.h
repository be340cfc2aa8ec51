// glTF 2.0 export (docs/interchange.md): the skeleton as a node hierarchy
// (one node per joint, named as in the trace and the BVH, node i = joint i)
// with a skin over those joints, one animation sampled at every frame
// (rotation of every joint, translation of the root, LINEAR), and the
// renderer's camera as an animated camera node, and the body hull as a mesh
// skinned to those joints (render/hull.h's BuildHullMesh). Written with tinygltf;
// .gltf embeds its buffer as a data URI, .glb holds it in the binary chunk.
// The same input gives the same bytes.
#pragma once

#include <cstdint>
#include <functional>
#include <ostream>
#include <string>

#include "dogwalk/motion/dog_model.h"
#include "dogwalk/motion/joint_frames.h"
#include "dogwalk/output/camera_export.h"
#include "dogwalk/render/hull.h"
#include "dogwalk/skeleton/skeleton.h"

namespace dogwalk {

enum class GltfContainer { kGltf, kGlb };

struct GltfExportInput {
  const Skeleton* skeleton = nullptr;
  long long frame_count = 0;
  double fps = 30;
  // Fills frame k's motion (root position, local joint angles about z).
  std::function<void(long long frame, MotionFrame& motion)> motion;
  // A turning script's frames instead (docs/interchange.md, "Turning
  // scripts"): every joint's world position and orientation. When set,
  // `motion` is not read; each joint's rotation is its full rotation from its
  // parent, and the children that are not their parent's main child
  // (MainChildren) have their translation animated too.
  std::function<void(long long frame, JointFrames& frames)> joint_frames;
  // Frame k's camera; empty: no camera in the file.
  std::function<CameraPose(long long frame)> camera;
  // The body, bound at the skeleton's rest pose (BuildHullMesh over this
  // skeleton); null or empty: the skeleton only.
  const HullMesh* mesh = nullptr;
};

// The glTF holds the whole animation in memory: its binary buffer is this
// many bytes (float times, root translations, joint and camera rotations,
// camera translations, inverse bind matrices, and the mesh's vertices and triangles).
// moving_joints: joints besides the root whose translation is animated.
uint64_t GltfBufferBytes(int joint_count, long long frame_count, bool with_camera,
                         const HullMesh* mesh = nullptr, int moving_joints = 0);
// Exports refuse an animation whose buffer would pass this (a 4 h script at
// 30 fps fits for up to 36 joints); BVH streams any length.
inline constexpr uint64_t kMaxGltfBufferBytes = 256ull << 20;

// Writes the file. Throws OutputError if the stream fails, InputError (at
// "--output") if the buffer would pass kMaxGltfBufferBytes or the frame
// times do not stay distinct as 32-bit floats.
void WriteGltf(const GltfExportInput& input, GltfContainer container, std::ostream& out);

}  // namespace dogwalk
