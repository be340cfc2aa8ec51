// Skeleton and pose of the Animation facade: owned by the body (skeleton and
// motion) stage. Until that stage lands these refuse loudly rather than
// pretend to pose a dog.
#include <stdexcept>

#include "dogwalk/app/animation_impl.h"

namespace dogwalk {

const Skeleton& Animation::skeleton() const {
  throw std::logic_error("pose evaluation not built yet");
}

Pose Animation::PoseAt(long long /*frame*/) const {
  throw std::logic_error("pose evaluation not built yet");
}

}  // namespace dogwalk
