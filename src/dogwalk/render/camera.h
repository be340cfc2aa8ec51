// Cameras: where a world point (metres; x forward along the travel, y up, z to
// the dog's left) lands in the image, and how far it is. Three kinds, framed
// automatically from the dog's size (docs/render.md):
//   follow        orthographic side view from the dog's left, tracking its travel
//   fixed         the same side view, not moving, twice as wide; the dog crosses it
//   three-quarter perspective from front-left and above, tracking the travel
//   front         perspective from ahead of the dog, slightly to its left and
//                 above, tracking the travel: the legs' track widths and the
//                 hull's cross-sections
#pragma once

#include "dogwalk/common/vec3.h"
#include "dogwalk/common/vocabulary.h"
#include "dogwalk/render/raster.h"
#include "dogwalk/skeleton/skeleton.h"

namespace dogwalk {

// The dog's size, from its joints in a reference pose (frame 0).
struct Framing {
  double length_m = 1.0;  // x extent of the joints
  double height_m = 0.6;  // top of the highest joint above the ground
  double center_x_m = 0;  // middle of the x extent, at the reference frame
  double center_z_m = 0;  // middle of the z extent
  double width_m = 0.3;   // z extent of the joints (side to side)
};
// Framing of a pose; a degenerate pose (no joints, zero size) gets at least 0.1 m.
Framing FramingOf(const Pose& pose);

class Camera {
 public:
  // Orthographic: looks along -z at `target`, which lands at pixel
  // (target_px.x, target_px.y); pixels_per_m is the scale.
  static Camera Orthographic(Vec3 target_m, Vec2 target_px, double pixels_per_m,
                             double eye_distance_m);
  // Perspective pinhole at eye looking at target, world y up, vertical field of
  // view vfov_rad, image size in pixels; target lands at the image centre.
  static Camera Perspective(Vec3 eye_m, Vec3 target_m, double vfov_rad, int width_px,
                            int height_px);

  // Pixel coordinates (see Vec2). Only meaningful when DepthM(p) > 0.
  Vec2 ToPixel(Vec3 p_m) const;
  // Distance in front of the camera along its view axis, metres (EXR Z).
  double DepthM(Vec3 p_m) const;
  // Pixels per metre at depth depth_m (constant for orthographic cameras).
  double PixelsPerMetreAt(double depth_m) const;
  bool orthographic() const { return orthographic_; }
  Vec3 eye() const { return eye_; }
  Vec3 right() const { return right_; }  // the image's +x direction in the world
  // The side of the dog nearer the camera: left when the eye is on the dog's
  // left of its centre (+z, or the turning dog's left, SetDogLeft).
  BodySide NearSide(Vec3 dog_center_m) const;
  // The dog's left, a unit horizontal vector (default +z): a turning dog's.
  void SetDogLeft(Vec3 left) { dog_left_ = left; }
  // Orthographic like Orthographic(), looking along -left (left = the dog's
  // left, horizontal unit), the image's right along the dog's heading.
  static Camera OrthographicFrom(Vec3 left, Vec3 target_m, Vec2 target_px, double pixels_per_m,
                                 double eye_distance_m);

 private:
  Camera() = default;
  bool orthographic_ = true;
  Vec3 eye_, right_, up_, forward_;
  Vec3 dog_left_{0, 0, 1};
  Vec2 center_px_;
  double scale_ = 1;  // pixels per metre (ortho) or focal length in pixels
};

// Where the automatic cameras put things; every field documented in docs/render.md.
struct CameraSettings {
  double margin = 2.1;                   // follow: view width in dog lengths
  double ground_from_top = 0.78;         // side views: ground line at this fraction of the height
  double three_quarter_azimuth_deg = 40; // from the dog's left side towards its head
  double three_quarter_elevation_deg = 18;
  double three_quarter_vfov_deg = 30;
  double front_azimuth_deg = 75;         // from the dog's left side towards its head: 90 is head-on
  double front_elevation_deg = 12;
  double front_vfov_deg = 30;
  double front_fill = 0.75;              // the dog's front view spans this much of the height
};

// The camera of `kind` for one frame. track_x_m is how far the dog has
// travelled (follow, three-quarter and front centre on it); fixed_x_m is where the
// fixed camera looks.
Camera MakeCamera(CameraKind kind, const Framing& framing, double track_x_m, double fixed_x_m,
                  int width_px, int height_px, const CameraSettings& settings = {});

// A turning dog's place for its cameras (docs/render.md, "Turning"): the
// root's ground point and heading (+ from +x toward +z), and the box of the
// root's whole ground track.
struct PathCameraPlace {
  double x_m = 0, z_m = 0, heading_rad = 0;
  double along_m = 0;  // the framing's centre ahead of the root along the heading
  double min_x_m = 0, max_x_m = 0, min_z_m = 0, max_z_m = 0;
};
// The camera of `kind` for a turning script: follow and front keep their view
// of the dog (from its left, from ahead) and turn with its heading; fixed
// (side view) and three-quarter (perspective, from the settings' azimuth and
// elevation in the world) stand still and frame the whole track.
Camera MakePathCamera(CameraKind kind, const Framing& framing, const PathCameraPlace& place,
                      int width_px, int height_px, const CameraSettings& settings = {});

}  // namespace dogwalk
