// A dogwalk camera as 3D packages describe one (docs/interchange.md): an eye
// position and orientation plus a projection, in the glTF convention (the
// camera looks along its local -z, +y up, +x to the right of the image), and
// the per-frame camera files `dogwalk export --camera-file` writes for BVH
// users: a CSV of those values, or a Python script that builds the camera
// in Blender.
#pragma once

#include <array>
#include <functional>
#include <ostream>

#include "dogwalk/common/vec3.h"
#include "dogwalk/render/camera.h"

namespace dogwalk {

// Clipping planes written for every camera, metres: the dog is 2 to 60 m away.
inline constexpr double kCameraZNearM = 0.01;
inline constexpr double kCameraZFarM = 1000;

struct CameraPose {
  bool orthographic = true;
  // The eye, world metres. Orthographic views are symmetric about their axis
  // in glTF and Blender, so for them this is the eye moved (within the image
  // plane) to the point that lands on the image centre.
  Vec3 position_m{};
  // Camera-to-world rotation as a unit quaternion (x, y, z, w).
  std::array<double, 4> rotation_xyzw{0, 0, 0, 1};
  double yfov_rad = 0;   // perspective: vertical field of view
  double xmag_m = 0;     // orthographic: half the view's width, metres
  double ymag_m = 0;     // orthographic: half the view's height, metres
  double aspect = 1;     // image width / height
};

// The pose and projection that put every point where camera.ToPixel() does
// on a width_px x height_px image. Read only through Camera's public
// projection, so it holds for any camera it can express. Checks (aborts)
// that a perspective camera's principal point is the image centre.
CameraPose PoseOfCamera(const Camera& camera, int width_px, int height_px);

// Where `pose` puts a world point, pixels (x right, y down, as Vec2), by the
// glTF projection: the oracle the export tests compare with Camera::ToPixel.
Vec2 ProjectWithPose(const CameraPose& pose, int width_px, int height_px, Vec3 p_m);

// OpenEXR's standard camera attributes (ImfStandardAttributes.h;
// docs/render.md, "Camera matrices"), for row vectors as Imath multiplies
// them: p' = [x y z 1] * M, m[row][column], the translation in row 3.
using Mat4 = std::array<std::array<double, 4>, 4>;
struct ExrCameraMatrices {
  // worldToCamera: into OpenEXR's (RenderMan's) camera space, left-handed,
  // +x right and +y up in the image, +z the view direction, so a point's z is
  // its depth, the EXR Z channel. Metres.
  Mat4 world_to_camera{};
  // worldToNDC: (x, y) / w is (0, 0) at the image's top-left corner and
  // (1, 1) at its bottom-right one, so pixel = (x / w * width, y / w * height)
  // in Vec2's coordinates; z / w runs 0 to 1 from kCameraZNearM to kCameraZFarM.
  Mat4 world_to_ndc{};
};
ExrCameraMatrices ExrCameraMatricesOf(const CameraPose& pose);

// Per-frame camera files. `pose_at(k)` gives frame k's camera.
struct CameraFileInfo {
  long long frame_count = 0;
  double fps = 30;
  int width_px = 1280;
  int height_px = 720;
  std::function<CameraPose(long long frame)> pose_at;
};
// Columns: frame,time_s,projection,x_m,y_m,z_m,qx,qy,qz,qw,yfov_deg,view_height_m,
// width_px,height_px (docs/interchange.md). Throws OutputError if the stream fails.
void WriteCameraCsv(const CameraFileInfo& info, std::ostream& out);
// A Python script for Blender (run with `blender --python FILE` or from the
// Text Editor) that sets the scene's size and fps and adds the camera
// `dogwalk_camera`, keyed at every frame, in Blender's Z-up axes (as the BVH
// and glTF importers map them), frame k at Blender frame k + 1 as the BVH
// importer places it. Throws OutputError if the stream fails.
void WriteCameraBlenderScript(const CameraFileInfo& info, std::ostream& out);

}  // namespace dogwalk
