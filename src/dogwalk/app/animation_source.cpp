// AnimationSource lives apart from the job so that the job (and its tests) do
// not need the gait and body stages linked in.
#include "dogwalk/app/animation.h"
#include "dogwalk/app/render_job.h"
#include "dogwalk/script/speed_curve.h"

namespace dogwalk {

long long AnimationSource::FrameCount() const { return animation_.FrameCount(); }
double AnimationSource::Fps() const { return animation_.script().fps.value; }
const Skeleton& AnimationSource::skeleton() const { return animation_.skeleton(); }
Pose AnimationSource::PoseAt(long long frame) const { return animation_.PoseAt(frame); }
GaitSample AnimationSource::GaitAt(long long frame) const { return animation_.GaitAt(frame); }
double AnimationSource::TravelM(long long frame) const {
  return animation_.speed().DistanceAt(animation_.FrameTimeS(frame));
}

}  // namespace dogwalk
