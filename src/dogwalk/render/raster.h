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

// A surface's depth over a window of the image, for hidden lines: a line
// pixel farther than the surface there (by more than the bias) is hidden, or
// drawn at hidden_opacity. The bias grows with the surface's depth slope, so
// lines lying on a steep part of the surface itself are not hidden by it.
struct DepthTest {
  int x0 = 0, y0 = 0, width = 0, height = 0;  // the window, pixels
  const float* depth = nullptr;  // width * height, row-major; kNoDepth where no surface
  const float* slope = nullptr;  // the surface's depth change per pixel there, metres
  float bias_m = 0.004f;         // how far behind the surface a line still shows
  float hidden_opacity = 0;      // 0: hidden lines are not drawn
  // Opacity 0..1 of a line at depth depth_m whose centre passes pixel (x, y).
  float Visibility(int x, int y, float depth_m) const {
    x -= x0, y -= y0;
    if (x < 0 || y < 0 || x >= width || y >= height) return 1;
    const size_t i = static_cast<size_t>(y) * width + x;
    // A pixel's centre is up to 0.7 px from the line's centre: allow the slope over that.
    const float allowed = depth[i] + bias_m + slope[i];
    return depth_m <= allowed ? 1.0f : hidden_opacity;
  }
};

// A line of width_px with round caps; depth is interpolated from depth_a_m to
// depth_b_m along it. Parts outside the image are clipped; with a depth test,
// parts behind its surface are hidden (or dimmed).
void DrawLine(Image& image, Vec2 a, Vec2 b, double width_px, Rgba color, float depth_a_m,
              float depth_b_m, const DepthTest* test = nullptr);

// Fills a triangle's depth into a DepthTest's buffers (nearest wins): every
// pixel whose centre lies inside or on its edges gets the depth interpolated
// linearly in the image from the corners', and the triangle's depth slope.
void FillDepthTriangle(Vec2 a, Vec2 b, Vec2 c, float depth_a_m, float depth_b_m,
                       float depth_c_m, int x0, int y0, int width, int height, float* depth,
                       float* slope);

// A filled disc of radius_px.
void DrawDot(Image& image, Vec2 center, double radius_px, Rgba color, float depth_m);

// An axis-aligned box [x0, x1) x [y0, y1) in pixel coordinates, edges
// anywhere: a pixel's coverage is the area of it the box covers, so a box on
// pixel boundaries fills its pixels exactly and a fractional edge blends its
// column or row. No depth.
void FillBox(Image& image, double x0, double y0, double x1, double y1, Rgba color);

// A soft elliptical shadow: opacity * (1 - q)^2 inside the ellipse, q the
// squared normalised radius; it never writes depth.
void DrawSoftEllipse(Image& image, Vec2 center, double radius_x_px, double radius_y_px,
                     Rgba color, float opacity);

}  // namespace dogwalk
