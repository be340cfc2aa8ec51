#include "dogwalk/app/camera_track.h"

#include <algorithm>

namespace dogwalk {

CameraTrack::CameraTrack(const FrameSource& source, CameraKind kind, int width_px, int height_px)
    : kind_(kind), width_px_(width_px), height_px_(height_px) {
  framing_ = FramingOf(source.PoseAt(0));
  offset_x_m_ = framing_.center_x_m - source.TravelM(0);
  fixed_x_m_ = source.TravelM(source.FrameCount() / 2) + offset_x_m_;
  turns_ = source.Turns();
  if (turns_) {
    const std::vector<Vec3> track = source.GroundTrackM();
    if (!track.empty()) {
      bounds_.min_x_m = bounds_.max_x_m = track[0].x;
      bounds_.min_z_m = bounds_.max_z_m = track[0].z;
    }
    for (const Vec3& p : track) {
      bounds_.min_x_m = std::min(bounds_.min_x_m, p.x), bounds_.max_x_m = std::max(bounds_.max_x_m, p.x);
      bounds_.min_z_m = std::min(bounds_.min_z_m, p.z), bounds_.max_z_m = std::max(bounds_.max_z_m, p.z);
    }
  }
}

Camera CameraTrack::At(const PathPlace& place) const {
  if (!turns_) return At(place.travel_m);
  PathCameraPlace p = bounds_;
  p.x_m = place.x_m, p.z_m = place.z_m, p.heading_rad = place.heading_rad;
  p.along_m = offset_x_m_;
  return MakePathCamera(kind_, framing_, p, width_px_, height_px_);
}

Camera CameraTrack::At(double travel_m) const {
  return MakeCamera(kind_, framing_, travel_m + offset_x_m_, fixed_x_m_, width_px_, height_px_);
}

}  // namespace dogwalk
