// Joints as positions and orientations in the world, for the exports whose
// joints turn in three dimensions: a turning script's BVH and glTF
// (docs/interchange.md, "Turning scripts"). A straight script's exports keep
// the sagittal channels (one angle about z per joint, motion/dog_model.h).
#pragma once

#include <array>
#include <span>
#include <vector>

#include "dogwalk/common/vec3.h"
#include "dogwalk/motion/dog_model.h"
#include "dogwalk/skeleton/skeleton.h"

namespace dogwalk {

// A rotation as the images of the unit axes: the columns of its matrix, so a
// joint's basis is its local x, y, z axes in the world.
struct Basis {
  Vec3 x{1, 0, 0}, y{0, 1, 0}, z{0, 0, 1};
  Vec3 operator*(const Vec3& v) const { return x * v.x + y * v.y + z * v.z; }
  Basis operator*(const Basis& b) const { return {*this * b.x, *this * b.y, *this * b.z}; }
  // The inverse (transpose) applied to v.
  Vec3 Inverse(const Vec3& v) const { return {Dot(x, v), Dot(y, v), Dot(z, v)}; }
  Basis Inverse(const Basis& b) const { return {Inverse(b.x), Inverse(b.y), Inverse(b.z)}; }
};

// Rotations about one axis by an angle in radians (right-handed).
Basis RotationX(double angle_rad);
Basis RotationY(double angle_rad);
Basis RotationZ(double angle_rad);
// The smallest rotation that turns direction a into direction b (neither
// zero, not opposite) applied to `basis`.
Basis TurnOnto(const Vec3& a, const Vec3& b, const Basis& basis);
// Unit quaternion (x, y, z, w) of a rotation, w >= 0.
std::array<double, 4> QuaternionOf(const Basis& r);
// Angles (z, x, y), radians, with r = Rz(z) Rx(x) Ry(y): BVH's
// "Zrotation Xrotation Yrotation". x is in [-pi/2, pi/2].
std::array<double, 3> EulerZxyOf(const Basis& r);

// One frame of a skeleton: every joint's world position and orientation.
struct JointFrames {
  std::array<Vec3, kMaxDogJoints> world_m{};
  std::array<Basis, kMaxDogJoints> rotation{};
};

// The child each joint's rotation aims at (-1 for a leaf): its only child,
// or of several a centre-line child before a leg, then the one with the most
// joints below it, then the first. The BVH hangs the other children from
// helper joints; in a turning script's exports they carry a translation
// (their offset bends slightly with the path).
std::vector<int> MainChildren(const Skeleton& skeleton);

}  // namespace dogwalk
