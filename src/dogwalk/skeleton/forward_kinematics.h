// Forward kinematics over the flat parent array: one loop, parents first.
// dogwalk's skeleton moves in sagittal planes, so every joint's local rotation
// is one angle about the world z axis (to the dog's left; positive turns +x
// toward +y, i.e. nose up for the trunk, distal end forward for a leg bone
// hanging down). Allocates nothing.
#pragma once

#include <span>

#include "dogwalk/common/vec3.h"
#include "dogwalk/skeleton/skeleton.h"

namespace dogwalk {

// world_m[i] = world_m[parent] + Rz(world_angle[parent]) * offset_m[i];
// world_angle[i] = world_angle[parent] + local_angle_rad[i]. The root sits at
// root_m (its offset is ignored) turned by local_angle_rad[0].
// Spans must hold skeleton.joints.size() entries; world_angle_rad is scratch
// that receives the world angles.
void ForwardKinematics(const Skeleton& skeleton, const Vec3& root_m,
                       std::span<const double> local_angle_rad, std::span<Vec3> world_m,
                       std::span<double> world_angle_rad);

}  // namespace dogwalk
