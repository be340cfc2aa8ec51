// The renderer's camera at every frame of an animation: framed once from
// frame 0, the fixed camera placed at the middle of the script, so a frame's
// camera depends only on its index (split renders match whole ones). The
// render job and the camera exports (glTF, camera files) use this one
// definition, so an exported camera sees what the frames show.
#pragma once

#include "dogwalk/app/render_job.h"
#include "dogwalk/common/vocabulary.h"
#include "dogwalk/render/camera.h"

namespace dogwalk {

class CameraTrack {
 public:
  // Evaluates the source's frame 0 and middle frame; keeps no reference to it.
  CameraTrack(const FrameSource& source, CameraKind kind, int width_px, int height_px);
  // The camera of `frame`, given its travel (FrameSource::TravelM(frame)).
  // A turning source's cameras need its place: At(source.PlaceAt(frame)).
  Camera At(double travel_m) const;
  Camera At(const PathPlace& place) const;
  bool turns() const { return turns_; }
  int width_px() const { return width_px_; }
  int height_px() const { return height_px_; }
  CameraKind kind() const { return kind_; }

 private:
  CameraKind kind_;
  int width_px_, height_px_;
  Framing framing_;
  double offset_x_m_;  // the framing's centre minus the travel at frame 0
  double fixed_x_m_;   // where the fixed camera looks
  bool turns_ = false;       // the source turns: MakePathCamera
  PathCameraPlace bounds_;   // its whole ground track's box
};

}  // namespace dogwalk
