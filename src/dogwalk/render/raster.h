// Anti-aliased primitives drawn into an Image by analytic coverage: a pixel's
// coverage is clamp(r + 0.5 - d, 0, 1), d the distance from its centre to the
// shape's core (a segment for a line, a point for a dot) and r the half width.
// That is the exact area a 1-px box covers of a straight edge met head-on, so a
// line's coverage sums to its area (length x width, plus round caps) and an edge
// exactly on a pixel boundary gives each side one half. No state, no allocation.
#pragma once

#include "dogwalk/render/image.h"

namespace dogwalk {

// A point in pixel coordinates: x right, y down; pixel (i, j) covers
// [i, i+1] x [j, j+1], so its centre is (i + 0.5, j + 0.5).
struct Vec2 {
  double x = 0, y = 0;
};

// Coverage 0..1 of the pixel centred at p by the capsule of half width
// half_width_px around segment a-b.
double CapsuleCoverage(Vec2 p, Vec2 a, Vec2 b, double half_width_px);

// A line of width_px with round caps; depth is interpolated from depth_a_m to
// depth_b_m along it. Parts outside the image are clipped.
void DrawLine(Image& image, Vec2 a, Vec2 b, double width_px, Rgba color, float depth_a_m,
              float depth_b_m);

// A filled disc of radius_px.
void DrawDot(Image& image, Vec2 center, double radius_px, Rgba color, float depth_m);

// A soft elliptical shadow: opacity * (1 - q)^2 inside the ellipse, q the
// squared normalised radius; it never writes depth.
void DrawSoftEllipse(Image& image, Vec2 center, double radius_x_px, double radius_y_px,
                     Rgba color, float opacity);

}  // namespace dogwalk
