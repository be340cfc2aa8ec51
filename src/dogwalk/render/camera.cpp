#include "dogwalk/render/camera.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace dogwalk {
namespace {

Vec3 Normalized(Vec3 v) {
  const double len = Length(v);
  return len > 0 ? v * (1 / len) : v;
}

double Radians(double deg) { return deg * std::numbers::pi / 180; }

// A perspective camera distance_m from target, az radians round from the
// dog's left side (+z) towards its front (+x) and el radians above the ground.
Camera Orbiting(const Vec3& target, double az, double el, double distance_m, double vfov,
                int width_px, int height_px) {
  const Vec3 dir{std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az)};
  return Camera::Perspective(target + dir * distance_m, target, vfov, width_px, height_px);
}

// The front camera's distance from its target: the dog seen from ahead is
// its height by its width, and its front (the head) is half a length nearer
// than the target. At that depth the front view's bounding circle spans
// front_fill of the height (or of the width, on tall narrow images, `fit`),
// so the head never leaves the frame and the hind legs, a length farther,
// still read.
double FrontDistanceM(const Framing& framing, const CameraSettings& settings, double fit) {
  const double radius_m = 0.5 * std::hypot(framing.width_m, framing.height_m);
  return 0.5 * framing.length_m +
         radius_m / (std::tan(Radians(settings.front_vfov_deg) / 2) * settings.front_fill * fit);
}

}  // namespace

Framing FramingOf(const Pose& pose) {
  Framing f;
  if (pose.world_m.empty()) return f;
  Vec3 lo = pose.world_m[0], hi = lo;
  for (const Vec3& p : pose.world_m) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  f.length_m = std::max(hi.x - lo.x, 0.1);
  f.height_m = std::max(hi.y, 0.1);
  f.center_x_m = (lo.x + hi.x) / 2;
  f.center_z_m = (lo.z + hi.z) / 2;
  f.width_m = std::max(hi.z - lo.z, 0.1);
  return f;
}

Camera Camera::Orthographic(Vec3 target_m, Vec2 target_px, double pixels_per_m,
                            double eye_distance_m) {
  Camera c;
  c.orthographic_ = true;
  c.forward_ = {0, 0, -1};
  c.right_ = {1, 0, 0};
  c.up_ = {0, 1, 0};
  c.eye_ = target_m + Vec3{0, 0, eye_distance_m};
  // Shift so that target lands on target_px.
  c.center_px_ = target_px;
  c.eye_.x = target_m.x;
  c.eye_.y = target_m.y;
  c.scale_ = pixels_per_m;
  return c;
}

Camera Camera::Perspective(Vec3 eye_m, Vec3 target_m, double vfov_rad, int width_px,
                           int height_px) {
  Camera c;
  c.orthographic_ = false;
  c.eye_ = eye_m;
  c.forward_ = Normalized(target_m - eye_m);
  c.right_ = Normalized(Cross(c.forward_, {0, 1, 0}));
  c.up_ = Cross(c.right_, c.forward_);
  c.center_px_ = {width_px / 2.0, height_px / 2.0};
  c.scale_ = (height_px / 2.0) / std::tan(vfov_rad / 2);
  return c;
}

Vec2 Camera::ToPixel(Vec3 p_m) const {
  const Vec3 v = p_m - eye_;
  const double x = Dot(v, right_), y = Dot(v, up_);
  const double s = orthographic_ ? scale_ : scale_ / Dot(v, forward_);
  return {center_px_.x + x * s, center_px_.y - y * s};
}

double Camera::DepthM(Vec3 p_m) const { return Dot(p_m - eye_, forward_); }

double Camera::PixelsPerMetreAt(double depth_m) const {
  return orthographic_ ? scale_ : scale_ / depth_m;
}

BodySide Camera::NearSide(Vec3 dog_center_m) const {
  return Dot(eye_ - dog_center_m, dog_left_) >= 0 ? BodySide::kLeft : BodySide::kRight;
}

Camera Camera::OrthographicFrom(Vec3 left, Vec3 target_m, Vec2 target_px, double pixels_per_m,
                                double eye_distance_m) {
  Camera c;
  c.orthographic_ = true;
  c.forward_ = left * -1;
  c.right_ = {left.z, 0, -left.x};  // the heading: left turned a right angle clockwise
  c.up_ = {0, 1, 0};
  c.eye_ = target_m + left * eye_distance_m;
  c.center_px_ = target_px;
  c.scale_ = pixels_per_m;
  c.dog_left_ = left;
  return c;
}

Camera MakeCamera(CameraKind kind, const Framing& framing, double track_x_m, double fixed_x_m,
                  int width_px, int height_px, const CameraSettings& settings) {
  const double w = width_px, h = height_px;
  // Side views: the dog fills 1/margin of the width and at most ~60 % of the
  // height above the ground line, whichever is tighter.
  const double side_scale =
      std::min(w / (settings.margin * framing.length_m),
               h * settings.ground_from_top * 0.75 / framing.height_m);
  const double eye_distance_m = 10 * std::max(framing.length_m, framing.height_m);
  // The perspective cameras look at a point a little below the dog's middle
  // and fit its bounding circle to the height (the width on tall images).
  const Vec3 target{track_x_m, framing.height_m * 0.45, framing.center_z_m};
  const double fit = std::min(1.0, w / h);
  switch (kind) {
    case CameraKind::kFollow:
    case CameraKind::kFixed: {
      const bool fixed = kind == CameraKind::kFixed;
      const Vec3 centre{fixed ? fixed_x_m : track_x_m, 0, framing.center_z_m};
      return Camera::Orthographic(centre, {w / 2, h * settings.ground_from_top},
                                  fixed ? side_scale / 2 : side_scale, eye_distance_m);
    }
    case CameraKind::kThreeQuarter: {
      const double az = Radians(settings.three_quarter_azimuth_deg);
      const double el = Radians(settings.three_quarter_elevation_deg);
      const double vfov = Radians(settings.three_quarter_vfov_deg);
      // Distance at which the dog's bounding circle spans the whole
      // height (or the width, on tall narrow images); seen from 40 deg off the side
      // the dog itself then fills about half of it.
      const double radius_m = 0.5 * std::hypot(framing.length_m, framing.height_m);
      const double distance_m = radius_m / (std::tan(vfov / 2) * fit);
      return Orbiting(target, az, el, distance_m, vfov, width_px, height_px);
    }
    case CameraKind::kFront: {
      const double az = Radians(settings.front_azimuth_deg);
      const double el = Radians(settings.front_elevation_deg);
      const double vfov = Radians(settings.front_vfov_deg);
      return Orbiting(target, az, el, FrontDistanceM(framing, settings, fit), vfov, width_px,
                      height_px);
    }
  }
  return Camera::Orthographic({}, {w / 2, h / 2}, side_scale, eye_distance_m);
}

Camera MakePathCamera(CameraKind kind, const Framing& framing, const PathCameraPlace& place,
                      int width_px, int height_px, const CameraSettings& settings) {
  const double w = width_px, h = height_px;
  const Vec3 heading{std::cos(place.heading_rad), 0, std::sin(place.heading_rad)};
  const Vec3 left{-heading.z, 0, heading.x};
  const Vec3 root{place.x_m, 0, place.z_m};
  const Vec3 centre = root + heading * place.along_m + left * framing.center_z_m;
  const double eye_distance_m = 10 * std::max(framing.length_m, framing.height_m);
  const double fit = std::min(1.0, w / h);
  const double extent_x = place.max_x_m - place.min_x_m, extent_z = place.max_z_m - place.min_z_m;
  const Vec3 box_centre{(place.min_x_m + place.max_x_m) / 2, 0,
                        (place.min_z_m + place.max_z_m) / 2};
  Camera c = Camera::Orthographic({}, {w / 2, h / 2}, 1, eye_distance_m);
  switch (kind) {
    case CameraKind::kFollow: {
      const double scale = std::min(w / (settings.margin * framing.length_m),
                                    h * settings.ground_from_top * 0.75 / framing.height_m);
      c = Camera::OrthographicFrom(left, centre, {w / 2, h * settings.ground_from_top}, scale,
                                   eye_distance_m);
      break;
    }
    case CameraKind::kFixed: {
      // The side view of the whole track, the dog's length spare at each end.
      const double scale = std::min(w / (1.1 * (extent_x + 2 * framing.length_m)),
                                    h * settings.ground_from_top * 0.75 / framing.height_m);
      c = Camera::OrthographicFrom({0, 0, 1}, box_centre, {w / 2, h * settings.ground_from_top},
                                   scale, eye_distance_m + extent_z / 2);
      break;
    }
    case CameraKind::kThreeQuarter: {
      const double az = Radians(settings.three_quarter_azimuth_deg);
      const double el = Radians(settings.three_quarter_elevation_deg);
      const double vfov = Radians(settings.three_quarter_vfov_deg);
      // The track's bounding circle across the width, seen from el above
      // it (its depth foreshortened by sin el) with the dog's height.
      const double radius_m = 0.5 * std::hypot(extent_x, extent_z) + 0.5 * framing.length_m;
      const double tan_half = std::tan(vfov / 2);
      const double distance_m =
          1.1 * std::max(radius_m / (tan_half * (w / h)),
                         (radius_m * std::sin(el) + framing.height_m) / tan_half);
      c = Orbiting(box_centre + Vec3{0, framing.height_m * 0.45, 0}, az, el, distance_m, vfov,
                   width_px, height_px);
      break;
    }
    case CameraKind::kFront: {
      const double az = Radians(settings.front_azimuth_deg);
      const double el = Radians(settings.front_elevation_deg);
      const double vfov = Radians(settings.front_vfov_deg);
      const double distance_m = FrontDistanceM(framing, settings, fit);
      const Vec3 target = centre + Vec3{0, framing.height_m * 0.45, 0};
      const Vec3 dir = heading * (std::cos(el) * std::sin(az)) + left * (std::cos(el) * std::cos(az)) +
                       Vec3{0, std::sin(el), 0};
      c = Camera::Perspective(target + dir * distance_m, target, vfov, width_px, height_px);
      break;
    }
  }
  c.SetDogLeft(left);
  return c;
}

}  // namespace dogwalk
