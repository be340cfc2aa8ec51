#include "dogwalk/output/camera_export.h"

#include <cmath>
#include <numbers>
#include <string>

#include <fmt/format.h>

#include "dogwalk/common/check.h"
#include "dogwalk/common/diagnostic.h"

namespace dogwalk {
namespace {

using Mat3 = std::array<std::array<double, 3>, 3>;  // [row][column]

// Unit quaternion (x, y, z, w) of a rotation matrix, w >= 0.
std::array<double, 4> QuaternionOf(const Mat3& m) {
  const double trace = m[0][0] + m[1][1] + m[2][2];
  double x, y, z, w;
  if (trace > 0) {
    const double s = 2 * std::sqrt(trace + 1);
    w = s / 4;
    x = (m[2][1] - m[1][2]) / s;
    y = (m[0][2] - m[2][0]) / s;
    z = (m[1][0] - m[0][1]) / s;
  } else if (m[0][0] > m[1][1] && m[0][0] > m[2][2]) {
    const double s = 2 * std::sqrt(1 + m[0][0] - m[1][1] - m[2][2]);
    w = (m[2][1] - m[1][2]) / s;
    x = s / 4;
    y = (m[0][1] + m[1][0]) / s;
    z = (m[0][2] + m[2][0]) / s;
  } else if (m[1][1] > m[2][2]) {
    const double s = 2 * std::sqrt(1 + m[1][1] - m[0][0] - m[2][2]);
    w = (m[0][2] - m[2][0]) / s;
    x = (m[0][1] + m[1][0]) / s;
    y = s / 4;
    z = (m[1][2] + m[2][1]) / s;
  } else {
    const double s = 2 * std::sqrt(1 + m[2][2] - m[0][0] - m[1][1]);
    w = (m[1][0] - m[0][1]) / s;
    x = (m[0][2] + m[2][0]) / s;
    y = (m[1][2] + m[2][1]) / s;
    z = s / 4;
  }
  const double n = std::sqrt(x * x + y * y + z * z + w * w);
  const double sign = w < 0 ? -1 : 1;
  return {sign * x / n, sign * y / n, sign * z / n, sign * w / n};
}

Mat3 MatrixOf(const std::array<double, 4>& q) {
  const double x = q[0], y = q[1], z = q[2], w = q[3];
  return {{{1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)},
           {2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)},
           {2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)}}};
}

Vec3 Normalized(Vec3 v) { return v * (1 / Length(v)); }

// Prints -0 (and what rounds to it) as 0, like the trace.
std::string Fixed(double v, int decimals) {
  std::string s = fmt::format("{:.{}f}", v, decimals);
  if (s.find_first_not_of("-0.") == std::string::npos && s[0] == '-') s.erase(0, 1);
  return s;
}

void Check(std::ostream& out, const char* what) {
  if (!out) throw OutputError(fmt::format("could not write the {} (disk full?)", what));
}

}  // namespace

CameraPose PoseOfCamera(const Camera& camera, int width_px, int height_px) {
  // The view axis from DepthM (linear in the point), then the image axes from
  // where points one metre in front of the eye land: at that depth both
  // projections are the same affine map with PixelsPerMetreAt(1) pixels a metre.
  const Vec3 eye = camera.eye();
  const Vec3 forward = Normalized({camera.DepthM(eye + Vec3{1, 0, 0}), camera.DepthM(eye + Vec3{0, 1, 0}),
                                   camera.DepthM(eye + Vec3{0, 0, 1})});
  const Vec3 ahead = eye + forward;
  const Vec2 centre = camera.ToPixel(ahead);
  const double s = camera.PixelsPerMetreAt(1);
  Vec3 right, up;
  const Vec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  double* right_c[3] = {&right.x, &right.y, &right.z};
  double* up_c[3] = {&up.x, &up.y, &up.z};
  for (int i = 0; i < 3; ++i) {
    const double f_i = i == 0 ? forward.x : i == 1 ? forward.y : forward.z;
    const Vec2 p = camera.ToPixel(ahead + (axes[i] - forward * f_i));
    *right_c[i] = (p.x - centre.x) / s;
    *up_c[i] = (centre.y - p.y) / s;
  }
  right = Normalized(right);
  up = Normalized(up);
  const Vec3 back = forward * -1;
  const Mat3 m = {{{right.x, up.x, back.x}, {right.y, up.y, back.y}, {right.z, up.z, back.z}}};

  CameraPose pose;
  pose.orthographic = camera.orthographic();
  pose.rotation_xyzw = QuaternionOf(m);
  pose.aspect = static_cast<double>(width_px) / height_px;
  const double shift_x_m = (width_px / 2.0 - centre.x) / s;
  const double shift_y_m = (centre.y - height_px / 2.0) / s;
  if (pose.orthographic) {
    pose.position_m = eye + right * shift_x_m + up * shift_y_m;
    pose.xmag_m = width_px / (2 * s);
    pose.ymag_m = height_px / (2 * s);
  } else {
    // glTF and Blender perspective cameras have their principal point at the centre.
    DOGWALK_CHECK(std::abs(shift_x_m * s) < 1e-6 && std::abs(shift_y_m * s) < 1e-6);
    pose.position_m = eye;
    pose.yfov_rad = 2 * std::atan(height_px / (2 * s));
  }
  return pose;
}

Vec2 ProjectWithPose(const CameraPose& pose, int width_px, int height_px, Vec3 p_m) {
  const Mat3 r = MatrixOf(pose.rotation_xyzw);
  const Vec3 d = p_m - pose.position_m;
  // Camera coordinates: R^T d.
  const double x = r[0][0] * d.x + r[1][0] * d.y + r[2][0] * d.z;
  const double y = r[0][1] * d.x + r[1][1] * d.y + r[2][1] * d.z;
  const double z = r[0][2] * d.x + r[1][2] * d.y + r[2][2] * d.z;
  double ndc_x, ndc_y;
  if (pose.orthographic) {
    ndc_x = x / pose.xmag_m;
    ndc_y = y / pose.ymag_m;
  } else {
    const double t = std::tan(pose.yfov_rad / 2);
    ndc_x = x / (pose.aspect * t * -z);
    ndc_y = y / (t * -z);
  }
  return {width_px / 2.0 * (1 + ndc_x), height_px / 2.0 * (1 - ndc_y)};
}

ExrCameraMatrices ExrCameraMatricesOf(const CameraPose& pose) {
  // R's columns are the camera's right, up and back axes in world
  // coordinates (glTF: it looks along -z); OpenEXR's camera z is forward.
  const Mat3 r = MatrixOf(pose.rotation_xyzw);
  const Vec3 p = pose.position_m;
  ExrCameraMatrices m;
  Mat4& v = m.world_to_camera;
  for (int i = 0; i < 3; ++i) {
    v[i] = {r[i][0], r[i][1], -r[i][2], 0};
  }
  for (int j = 0; j < 3; ++j) v[3][j] = -(p.x * v[0][j] + p.y * v[1][j] + p.z * v[2][j]);
  v[3][3] = 1;
  // Camera space to NDC, for row vectors.
  constexpr double n = kCameraZNearM, f = kCameraZFarM;
  Mat4 proj{};
  if (pose.orthographic) {
    proj[0][0] = 1 / (2 * pose.xmag_m);
    proj[1][1] = -1 / (2 * pose.ymag_m);
    proj[2][2] = 1 / (f - n);
    proj[3] = {0.5, 0.5, -n / (f - n), 1};
  } else {
    const double t = std::tan(pose.yfov_rad / 2);
    proj[0][0] = 1 / (2 * pose.aspect * t);
    proj[1][1] = -1 / (2 * t);
    proj[2] = {0.5, 0.5, f / (f - n), 1};
    proj[3][2] = -f * n / (f - n);
  }
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      double sum = 0;
      for (int k = 0; k < 4; ++k) sum += v[i][k] * proj[k][j];
      m.world_to_ndc[i][j] = sum;
    }
  }
  return m;
}

void WriteCameraCsv(const CameraFileInfo& info, std::ostream& out) {
  out << "frame,time_s,projection,x_m,y_m,z_m,qx,qy,qz,qw,yfov_deg,view_height_m,width_px,"
         "height_px\n";
  std::string row;
  for (long long k = 0; k < info.frame_count; ++k) {
    const CameraPose p = info.pose_at(k);
    row = fmt::format("{},{},{},{},{},{},{},{},{},{},", k, Fixed(k / info.fps, 6),
                      p.orthographic ? "orthographic" : "perspective", Fixed(p.position_m.x, 6),
                      Fixed(p.position_m.y, 6), Fixed(p.position_m.z, 6),
                      Fixed(p.rotation_xyzw[0], 9), Fixed(p.rotation_xyzw[1], 9),
                      Fixed(p.rotation_xyzw[2], 9), Fixed(p.rotation_xyzw[3], 9));
    row += p.orthographic ? fmt::format(",{}", Fixed(2 * p.ymag_m, 6))
                          : fmt::format("{},", Fixed(p.yfov_rad * 180 / std::numbers::pi, 9));
    row += fmt::format(",{},{}\n", info.width_px, info.height_px);
    out << row;
    Check(out, "camera CSV");
  }
  out.flush();
  Check(out, "camera CSV");
}

void WriteCameraBlenderScript(const CameraFileInfo& info, std::ostream& out) {
  const CameraPose first = info.frame_count > 0 ? info.pose_at(0) : CameraPose{};
  out << fmt::format(
      "# The dogwalk camera for Blender, written by dogwalk {} (docs/interchange.md).\n"
      "# Run it in the scene that holds the imported BVH or glTF:\n"
      "#   blender --python THIS_FILE        or the Text Editor's Run Script.\n"
      "# It sets the render size and fps and adds the camera 'dogwalk_camera', keyed at\n"
      "# every frame. Values below are in dogwalk's axes (x forward, y up, z to the\n"
      "# dog's left; glTF's camera convention: looks along its -z, +y up) and are\n"
      "# turned to Blender's Z-up as its BVH and glTF importers turn the motion.\n"
      "import bpy\n"
      "from mathutils import Matrix, Quaternion, Vector\n"
      "\n"
      "WIDTH_PX = {}\n"
      "HEIGHT_PX = {}\n"
      "FPS = {}\n"
      "PROJECTION = '{}'\n"
      "YFOV_RAD = {}  # perspective: vertical field of view\n"
      "VIEW_HEIGHT_M = {}  # orthographic: the view's height\n"
      "CLIP_M = ({}, {})\n"
      "# dogwalk frame k -> Blender frame k + FRAME_OFFSET. 1 matches Blender's BVH\n"
      "# importer (BVH frame 0 at Blender frame 1); use 0 with a glTF import (time 0 at frame 0).\n"
      "FRAME_OFFSET = 1\n"
      "# frame, x_m, y_m, z_m, qx, qy, qz, qw\n"
      "FRAMES = [\n",
      DOGWALK_VERSION, info.width_px, info.height_px, fmt::format("{:.9g}", info.fps),
      first.orthographic ? "orthographic" : "perspective", Fixed(first.yfov_rad, 12),
      Fixed(2 * first.ymag_m, 9), Fixed(kCameraZNearM, 3), Fixed(kCameraZFarM, 3));
  std::string row;
  for (long long k = 0; k < info.frame_count; ++k) {
    const CameraPose p = info.pose_at(k);
    row = fmt::format("    ({}, {}, {}, {}, {}, {}, {}, {}),\n", k, Fixed(p.position_m.x, 6),
                      Fixed(p.position_m.y, 6), Fixed(p.position_m.z, 6),
                      Fixed(p.rotation_xyzw[0], 9), Fixed(p.rotation_xyzw[1], 9),
                      Fixed(p.rotation_xyzw[2], 9), Fixed(p.rotation_xyzw[3], 9));
    out << row;
    Check(out, "camera script");
  }
  out << "]\n"
         "\n"
         "\n"
         "def build(scene):\n"
         "    y_up_to_z_up = Matrix(((1, 0, 0), (0, 0, -1), (0, 1, 0)))\n"
         "    turn = y_up_to_z_up.to_quaternion()\n"
         "    scene.render.resolution_x = WIDTH_PX\n"
         "    scene.render.resolution_y = HEIGHT_PX\n"
         "    scene.render.resolution_percentage = 100\n"
         "    scene.render.pixel_aspect_x = scene.render.pixel_aspect_y = 1\n"
         "    scene.render.fps = max(1, round(FPS))\n"
         "    scene.render.fps_base = scene.render.fps / FPS\n"
         "    data = bpy.data.cameras.new('dogwalk_camera')\n"
         "    data.sensor_fit = 'VERTICAL'\n"
         "    if PROJECTION == 'orthographic':\n"
         "        data.type = 'ORTHO'\n"
         "        data.ortho_scale = VIEW_HEIGHT_M\n"
         "    else:\n"
         "        data.type = 'PERSP'\n"
         "        data.angle_y = YFOV_RAD\n"
         "    data.clip_start, data.clip_end = CLIP_M\n"
         "    cam = bpy.data.objects.new('dogwalk_camera', data)\n"
         "    scene.collection.objects.link(cam)\n"
         "    cam.rotation_mode = 'QUATERNION'\n"
         "    previous = None\n"
         "    for k, x, y, z, qx, qy, qz, qw in FRAMES:\n"
         "        q = turn @ Quaternion((qw, qx, qy, qz))\n"
         "        if previous is not None:\n"
         "            q.make_compatible(previous)\n"
         "        previous = q\n"
         "        cam.location = y_up_to_z_up @ Vector((x, y, z))\n"
         "        cam.rotation_quaternion = q\n"
         "        cam.keyframe_insert('location', frame=k + FRAME_OFFSET)\n"
         "        cam.keyframe_insert('rotation_quaternion', frame=k + FRAME_OFFSET)\n"
         "    if FRAMES:\n"
         "        scene.frame_start = FRAMES[0][0] + FRAME_OFFSET\n"
         "        scene.frame_end = FRAMES[-1][0] + FRAME_OFFSET\n"
         "    scene.camera = cam\n"
         "    return cam\n"
         "\n"
         "\n"
         "build(bpy.context.scene)\n";
  out.flush();
  Check(out, "camera script");
}

}  // namespace dogwalk
