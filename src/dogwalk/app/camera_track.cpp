#include "dogwalk/app/camera_track.h"

namespace dogwalk {

CameraTrack::CameraTrack(const FrameSource& source, CameraKind kind, int width_px, int height_px)
    : kind_(kind), width_px_(width_px), height_px_(height_px) {
  framing_ = FramingOf(source.PoseAt(0));
  offset_x_m_ = framing_.center_x_m - source.TravelM(0);
  fixed_x_m_ = source.TravelM(source.FrameCount() / 2) + offset_x_m_;
}

Camera CameraTrack::At(double travel_m) const {
  return MakeCamera(kind_, framing_, travel_m + offset_x_m_, fixed_x_m_, width_px_, height_px_);
}

}  // namespace dogwalk
