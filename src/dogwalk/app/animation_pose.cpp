// Skeleton and pose of the Animation facade: the body stage (DogModel).
#include "dogwalk/app/animation_impl.h"

namespace dogwalk {

const Skeleton& Animation::skeleton() const { return impl_->body.skeleton(); }

Pose Animation::PoseAt(long long frame) const {
  return impl_->body.PoseAt(impl_->timeline, impl_->speed, FrameTimeS(frame));
}

const DogModel& Animation::body() const { return impl_->body; }

}  // namespace dogwalk
