#include "dogwalk/skeleton/forward_kinematics.h"

#include <bit>
#include <cmath>
#include <cstdint>

#include "dogwalk/common/check.h"

namespace dogwalk {

void ForwardKinematics(const Skeleton& skeleton, const Vec3& root_m,
                       std::span<const double> local_angle_rad, std::span<Vec3> world_m,
                       std::span<double> world_angle_rad) {
  const size_t n = skeleton.joints.size();
  DOGWALK_CHECK_GE(local_angle_rad.size(), n);
  DOGWALK_CHECK_GE(world_m.size(), n);
  DOGWALK_CHECK_GE(world_angle_rad.size(), n);
  // cos and sin of each placed joint's world angle, computed once for all its
  // children. Skeletons of up to kMaxCached joints use the stack.
  constexpr size_t kMaxCached = 64;
  DOGWALK_CHECK_LE(n, kMaxCached);
  double cos_w[kMaxCached], sin_w[kMaxCached];
  // A leaf (a paw, the muzzle, an ear...) has no children to turn: its cosine
  // and sine would never be read (12 of the dog's 39 joints).
  bool parent_of[kMaxCached] = {};
  for (size_t i = 0; i < n; ++i) {
    if (skeleton.joints[i].parent >= 0) parent_of[skeleton.joints[i].parent] = true;
  }
  for (size_t i = 0; i < n; ++i) {
    const Joint& j = skeleton.joints[i];
    if (j.parent < 0) {
      world_m[i] = root_m;
      world_angle_rad[i] = local_angle_rad[i];
    } else {
      const double c = cos_w[j.parent], s = sin_w[j.parent];
      const Vec3& o = j.offset_m;
      const Vec3& p = world_m[j.parent];
      world_m[i] = {p.x + c * o.x - s * o.y, p.y + s * o.x + c * o.y, p.z + o.z};
      world_angle_rad[i] = world_angle_rad[j.parent] + local_angle_rad[i];
    }
    if (!parent_of[i]) continue;
    // A joint that does not bend against its parent (the same world angle,
    // bit for bit) turns its children as the parent does.
    if (j.parent >= 0 && std::bit_cast<uint64_t>(world_angle_rad[i]) ==
                             std::bit_cast<uint64_t>(world_angle_rad[j.parent])) {
      cos_w[i] = cos_w[j.parent];
      sin_w[i] = sin_w[j.parent];
      continue;
    }
    cos_w[i] = std::cos(world_angle_rad[i]);
    sin_w[i] = std::sin(world_angle_rad[i]);
  }
}

}  // namespace dogwalk
