#include "dogwalk/render/frame_painter.h"

#include <algorithm>
#include <cmath>

#include "dogwalk/common/check.h"
#include "dogwalk/render/raster.h"

namespace dogwalk {
namespace {

Rgba Mix(Rgba a, Rgba b, float t) {
  return {a.r + (b.r - a.r) * t, a.g + (b.g - a.g) * t, a.b + (b.b - a.b) * t, 1};
}

// A world segment, clipped to the part in front of a perspective camera.
void DrawWorldLine(Image& image, const Camera& camera, Vec3 a, Vec3 b, double width_px,
                   Rgba color, const DepthTest* test = nullptr) {
  constexpr double kNearM = 0.05;
  double da = camera.DepthM(a), db = camera.DepthM(b);
  if (!camera.orthographic()) {
    if (da < kNearM && db < kNearM) return;
    if (da < kNearM) a = a + (b - a) * ((kNearM - da) / (db - da)), da = kNearM;
    if (db < kNearM) b = b + (a - b) * ((kNearM - db) / (da - db)), db = kNearM;
  }
  DrawLine(image, camera.ToPixel(a), camera.ToPixel(b), width_px, color,
           static_cast<float>(da), static_cast<float>(db), test);
}

// Ground lines the hull stands in front of are hidden by it (test may be null).
void PaintGround(const Camera& camera, const FrameStyle& style, double center_x_m,
                 double center_z_m, const DepthTest* test, Image& image) {
  const double w = image.width();
  const double line_px = std::max(1.0, style.line_width_px * 0.5);
  if (camera.orthographic() && !(camera.right() == Vec3{1, 0, 0})) {
    // A side view turned with a turning dog's heading: the ground line runs
    // along the image through the dog, its ruler marks at whole multiples of
    // the mark spacing along that direction, so they pass as the dog moves.
    const Vec3 right = camera.right();
    const double ppm = camera.PixelsPerMetreAt(1);
    const Vec3 c0{center_x_m, 0, center_z_m};
    const double u0 = Dot(c0, right);
    const double half_m = (w / 2 + 2) / ppm + std::abs(camera.ToPixel(c0).x - w / 2) / ppm;
    auto at = [&](double u) { return c0 + right * (u - u0); };
    DrawWorldLine(image, camera, at(u0 - half_m), at(u0 + half_m), line_px, style.ground, test);
    const long long first = static_cast<long long>(std::floor((u0 - half_m) / style.ground_tick_m));
    const long long last = static_cast<long long>(std::ceil((u0 + half_m) / style.ground_tick_m));
    const long long per_metre = std::max(1LL, std::llround(1.0 / style.ground_tick_m));
    for (long long k = first; k <= last; ++k) {
      const Vec3 p = at(k * style.ground_tick_m);
      const double len_m = (k % per_metre == 0 ? 0.08 : 0.035) * (image.height() / ppm) / 2.0;
      DrawWorldLine(image, camera, p, p + Vec3{0, -len_m, 0}, line_px, style.ground, test);
    }
    return;
  }
  if (camera.orthographic()) {
    // Side view: the ground is edge-on, a line with ruler marks below it.
    const double ppm = camera.PixelsPerMetreAt(1);
    const double z = center_z_m;
    const double origin_px = camera.ToPixel({0, 0, z}).x;  // where x = 0 lands
    const double left_m = (-2 - origin_px) / ppm, right_m = (w + 2 - origin_px) / ppm;
    DrawWorldLine(image, camera, {left_m, 0, z}, {right_m, 0, z}, line_px, style.ground, test);
    const long long first = static_cast<long long>(std::floor(left_m / style.ground_tick_m));
    const long long last = static_cast<long long>(std::ceil(right_m / style.ground_tick_m));
    const long long per_metre = std::max(1LL, std::llround(1.0 / style.ground_tick_m));
    for (long long k = first; k <= last; ++k) {
      const double x = k * style.ground_tick_m;
      const double len_m = (k % per_metre == 0 ? 0.08 : 0.035) * (image.height() / ppm) / 2.0;
      DrawWorldLine(image, camera, {x, 0, z}, {x, -len_m, z}, line_px, style.ground, test);
    }
    return;
  }
  // Perspective: a grid on the ground around the dog, each cell edge fading
  // with its distance from the dog so the grid has no hard border.
  const double step = style.ground_tick_m;
  const int n = 8;
  const double x0 = std::floor(center_x_m / step) * step;
  const double z0 = std::floor(center_z_m / step) * step;
  for (int i = -n; i <= n; ++i) {
    for (int j = -n; j < n; ++j) {
      const double r = std::hypot(i, j + 0.5) / n;
      if (r >= 1) continue;
      Rgba c = style.ground;
      c.a = static_cast<float>(0.35 * (1 - r));
      const double a = i * step, b = j * step;
      DrawWorldLine(image, camera, {x0 + a, 0, z0 + b}, {x0 + a, 0, z0 + b + step}, line_px, c,
                    test);
      DrawWorldLine(image, camera, {x0 + b, 0, z0 + a}, {x0 + b + step, 0, z0 + a}, line_px, c,
                    test);
    }
  }
}

void PaintShadow(const Camera& camera, const FrameStyle& style,
                 std::span<const Vec3> world_m, Image& image) {
  if (world_m.empty()) return;
  double lo = world_m[0].x, hi = lo, z = 0;
  for (const Vec3& p : world_m) {
    lo = std::min(lo, p.x);
    hi = std::max(hi, p.x);
    z += p.z;
  }
  z /= static_cast<double>(world_m.size());
  const Vec3 center{(lo + hi) / 2, 0, z};
  const double half_length_m = std::max((hi - lo) * 0.45, 0.05);
  const Vec2 c = camera.ToPixel(center);
  const double rx = std::abs(camera.ToPixel(center + Vec3{half_length_m, 0, 0}).x -
                             camera.ToPixel(center - Vec3{half_length_m, 0, 0}).x) / 2;
  // Edge-on in a side view; give it a little height so it reads as a shadow.
  double ry = std::abs(camera.ToPixel(center + Vec3{0, 0, half_length_m * 0.4}).y -
                       camera.ToPixel(center - Vec3{0, 0, half_length_m * 0.4}).y) / 2;
  ry = std::max(ry, rx * 0.08);
  DrawSoftEllipse(image, c, rx, ry, {0, 0, 0, 1}, style.shadow_opacity);
}

}  // namespace

FrameStyle DefaultStyle(int height_px) {
  FrameStyle s;
  s.line_width_px = std::max(1.25, height_px / 240.0);
  s.joint_radius_px = s.line_width_px * 0.9;
  return s;
}

FramePainter::FramePainter(const Skeleton& skeleton, const HullParams& hull)
    : skeleton_(&skeleton), layout_(BuildHullLayout(skeleton, hull)) {}

void FramePainter::Paint(std::span<const Vec3> world_m, const Camera& camera,
                         const FrameStyle& style, Image& image) {
  const Skeleton& skeleton = *skeleton_;
  DOGWALK_CHECK_EQ(skeleton.joints.size(), world_m.size());
  image.Clear(style.background);
  double center_x = 0, center_z = 0;
  if (!world_m.empty()) {
    double lo = world_m[0].x, hi = lo;
    for (const Vec3& p : world_m) {
      lo = std::min(lo, p.x), hi = std::max(hi, p.x);
      center_z += p.z;
    }
    center_x = (lo + hi) / 2;
    center_z /= static_cast<double>(world_m.size());
  }
  const bool hull = style.draw != DrawStyle::kSkeleton && !layout_.empty();
  const DepthTest* test = nullptr;
  if (hull) {
    hull_.Build(layout_, world_m, camera, image.width(), image.height(),
                style.line_width_px + 2);
    if (hull_.depth_test().depth != nullptr) test = &hull_.depth_test();
  }
  PaintGround(camera, style, center_x, center_z, test, image);
  if (!camera.orthographic() && track_m_.size() > 1) {
    // The track the root runs along, a faint line on the ground.
    Rgba c = style.ground;
    c.a = 0.45f;
    const double line_px = std::max(1.0, style.line_width_px * 0.5);
    for (size_t i = 1; i < track_m_.size(); ++i) {
      DrawWorldLine(image, camera, track_m_[i - 1], track_m_[i], line_px, c, test);
    }
  }
  PaintShadow(camera, style, world_m, image);

  const BodySide near = camera.NearSide({center_x, 0, center_z});
  const BodySide far = near == BodySide::kLeft ? BodySide::kRight : BodySide::kLeft;
  // Over a transparent background the far side mixes towards the default
  // colour, so the dog's colours are the opaque frame's wherever it is drawn.
  const Rgba far_towards = style.background.a < 1 ? FrameStyle{}.background : style.background;
  const Rgba far_color = Mix(style.near_side, far_towards, style.far_mix);
  if (hull) {
    HullLineStyle lines;
    lines.center = style.center;
    lines.near_side = style.near_side;
    lines.far_side = far_color;
    lines.near = near;
    lines.outline_px = style.line_width_px * 0.8;
    lines.detail_px = std::max(1.0, style.line_width_px * 0.4);
    lines.hidden_opacity = style.hidden_opacity;
    hull_.DrawLines(layout_, lines, image);
  }
  if (style.draw == DrawStyle::kHull && hull) return;
  // The skeleton, in painter's order: far side, centre line, near side.
  for (BodySide side : {far, BodySide::kCenter, near}) {
    const Rgba color = side == BodySide::kCenter ? style.center
                       : side == near            ? style.near_side
                                                 : far_color;
    for (size_t i = 0; i < skeleton.joints.size(); ++i) {
      const Joint& j = skeleton.joints[i];
      if (j.side != side) continue;
      if (j.parent >= 0) {
        DrawWorldLine(image, camera, world_m[j.parent], world_m[i], style.line_width_px, color);
      }
    }
    for (size_t i = 0; i < skeleton.joints.size(); ++i) {
      if (skeleton.joints[i].side != side) continue;
      const double depth = camera.DepthM(world_m[i]);
      if (!camera.orthographic() && depth < 0.05) continue;
      DrawDot(image, camera.ToPixel(world_m[i]), style.joint_radius_px, color,
              static_cast<float>(depth));
    }
  }
}

}  // namespace dogwalk
