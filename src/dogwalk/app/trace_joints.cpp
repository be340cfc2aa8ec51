// The trace's joint-position columns (body stage).
#include "dogwalk/app/animation.h"
#include "dogwalk/app/trace.h"
#include "dogwalk/skeleton/dog_skeleton.h"

namespace dogwalk {

TraceColumnGroup JointColumns(const Animation& animation) {
  TraceColumnGroup group;
  const Skeleton& skeleton = animation.skeleton();
  std::vector<int> order = TraceJointOrder(skeleton);
  for (int j : order) {
    for (const char* axis : {"_x", "_y", "_z"}) group.names.push_back(skeleton.joints[j].name + axis);
  }
  group.write = [order = std::move(order)](const TraceFrame& f, TraceCells& cells) {
    const Pose pose = f.animation.PoseAt(f.frame);
    for (int j : order) {
      const Vec3& p = pose.world_m[j];
      cells.Number(p.x);
      cells.Number(p.y);
      cells.Number(p.z);
    }
  };
  return group;
}

}  // namespace dogwalk
