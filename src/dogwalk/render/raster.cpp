#include "dogwalk/render/raster.h"

#include <algorithm>
#include <cmath>

namespace dogwalk {
namespace {

// Distance from p to segment a-b, and the parameter t of the nearest point.
double SegmentDistance(Vec2 p, Vec2 a, Vec2 b, double* t_out) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  const double ex = p.x - (a.x + t * dx), ey = p.y - (a.y + t * dy);
  *t_out = t;
  return std::sqrt(ex * ex + ey * ey);
}

int ClampInt(double v, int lo, int hi) {
  if (!(v > lo)) return lo;  // also catches NaN
  if (v > hi) return hi;
  return static_cast<int>(v);
}

}  // namespace

double CapsuleCoverage(Vec2 p, Vec2 a, Vec2 b, double half_width_px) {
  double t;
  return std::clamp(half_width_px + 0.5 - SegmentDistance(p, a, b, &t), 0.0, 1.0);
}

void DrawLine(Image& image, Vec2 a, Vec2 b, double width_px, Rgba color, float depth_a_m,
              float depth_b_m, const DepthTest* test) {
  const double r = width_px / 2;
  const double reach = r + 0.5;  // beyond this distance coverage is 0
  const int y0 = ClampInt(std::floor(std::min(a.y, b.y) - reach), 0, image.height());
  const int y1 = ClampInt(std::ceil(std::max(a.y, b.y) + reach), 0, image.height());
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  const double inv_len2 = len2 > 0 ? 1 / len2 : 0;
  const double reach2 = reach * reach;
  for (int y = y0; y < y1; ++y) {
    const double cy = y + 0.5;
    // The part of the segment within `reach` of this row bounds the row's span.
    double t0 = 0, t1 = 1;
    if (std::abs(dy) > 1e-12) {
      t0 = std::clamp((cy - reach - a.y) / dy, 0.0, 1.0);
      t1 = std::clamp((cy + reach - a.y) / dy, 0.0, 1.0);
      if (t0 > t1) std::swap(t0, t1);
    } else if (std::abs(cy - a.y) > reach) {
      continue;
    }
    const double xa = a.x + t0 * dx, xb = a.x + t1 * dx;
    const int x0 = ClampInt(std::floor(std::min(xa, xb) - reach), 0, image.width());
    const int x1 = ClampInt(std::ceil(std::max(xa, xb) + reach), 0, image.width());
    // The square root is taken only where the squared distance is within reach.
    const double py = cy - a.y;
    for (int x = x0; x < x1; ++x) {
      const double px = x + 0.5 - a.x;
      const double t = len2 > 0 ? std::clamp((px * dx + py * dy) * inv_len2, 0.0, 1.0) : 0.0;
      const double ex = px - t * dx, ey = py - t * dy;
      const double d2 = ex * ex + ey * ey;
      if (d2 >= reach2) continue;
      const double coverage = reach - std::sqrt(d2);
      if (coverage <= 0) continue;
      const float depth = depth_a_m + static_cast<float>(t) * (depth_b_m - depth_a_m);
      float c = static_cast<float>(std::min(coverage, 1.0));
      // Visibility is decided on the line's centre, so a line is cut cleanly
      // across its width where it passes behind a surface.
      if (test != nullptr) {
        c *= test->Visibility(static_cast<int>(std::floor(a.x + t * dx)),
                              static_cast<int>(std::floor(a.y + t * dy)), depth);
      }
      image.Blend(x, y, color, c, depth);
    }
  }
}

void FillDepthTriangle(Vec2 a, Vec2 b, Vec2 c, float depth_a_m, float depth_b_m,
                       float depth_c_m, int x0, int y0, int width, int height, float* depth,
                       float* slope) {
  const double area = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
  if (!(std::abs(area) > 1e-9)) return;  // edge-on (or NaN): covers no area
  // The depth plane z = za + gx (x - ax) + gy (y - ay).
  const double db = depth_b_m - depth_a_m, dc = depth_c_m - depth_a_m;
  const double gx = (db * (c.y - a.y) - dc * (b.y - a.y)) / area;
  const double gy = (dc * (b.x - a.x) - db * (c.x - a.x)) / area;
  const float s = static_cast<float>(std::abs(gx) + std::abs(gy));
  const int px0 = ClampInt(std::floor(std::min({a.x, b.x, c.x})), x0, x0 + width);
  const int px1 = ClampInt(std::ceil(std::max({a.x, b.x, c.x})) + 1, x0, x0 + width);
  const int py0 = ClampInt(std::floor(std::min({a.y, b.y, c.y})), y0, y0 + height);
  const int py1 = ClampInt(std::ceil(std::max({a.y, b.y, c.y})) + 1, y0, y0 + height);
  const double sign = area > 0 ? 1 : -1;
  const Vec2 corner[3] = {a, b, c};
  for (int y = py0; y < py1; ++y) {
    const double cy = y + 0.5;
    // Each edge p->q keeps the centres with sign * cross(q - p, centre - p) >= 0:
    // along the row that is a half-line in x, so the row's span is their overlap.
    double lo = px0 + 0.5, hi = px1 - 0.5;
    for (int e = 0; e < 3 && lo <= hi; ++e) {
      const Vec2 p = corner[e], q = corner[(e + 1) % 3];
      // sign * ((q.x - p.x) (cy - p.y) - (q.y - p.y) (x - p.x)) >= 0
      const double k = -sign * (q.y - p.y);                // coefficient of x
      const double c0 = sign * (q.x - p.x) * (cy - p.y) - k * p.x;  // the rest
      if (k > 0) {
        lo = std::max(lo, -c0 / k);
      } else if (k < 0) {
        hi = std::min(hi, -c0 / k);
      } else if (c0 < 0) {
        hi = lo - 1;  // the row is wholly outside this edge
      }
    }
    if (!(lo <= hi)) continue;
    // Pixel x has its centre at x + 0.5.
    const int xl = std::max(px0, static_cast<int>(std::ceil(lo - 0.5)));
    const int xr = std::min(px1 - 1, static_cast<int>(std::floor(hi - 0.5)));
    float* __restrict drow = depth + static_cast<size_t>(y - y0) * width - x0;
    float* __restrict srow = slope + static_cast<size_t>(y - y0) * width - x0;
    const double row_z = depth_a_m + gy * (cy - a.y) - gx * a.x;
    // Branch-free, so the compiler vectorises the span.
    for (int x = xl; x <= xr; ++x) {
      const float z = static_cast<float>(row_z + gx * (x + 0.5));
      const bool nearer = z < drow[x];
      drow[x] = nearer ? z : drow[x];
      srow[x] = nearer ? s : srow[x];
    }
  }
}

void DrawDot(Image& image, Vec2 center, double radius_px, Rgba color, float depth_m) {
  const double reach = radius_px + 0.5;
  const int y0 = ClampInt(std::floor(center.y - reach), 0, image.height());
  const int y1 = ClampInt(std::ceil(center.y + reach), 0, image.height());
  const int x0 = ClampInt(std::floor(center.x - reach), 0, image.width());
  const int x1 = ClampInt(std::ceil(center.x + reach), 0, image.width());
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      const double ex = x + 0.5 - center.x, ey = y + 0.5 - center.y;
      const double coverage = reach - std::sqrt(ex * ex + ey * ey);
      if (coverage <= 0) continue;
      image.Blend(x, y, color, static_cast<float>(std::min(coverage, 1.0)), depth_m);
    }
  }
}

void DrawSoftEllipse(Image& image, Vec2 center, double radius_x_px, double radius_y_px,
                     Rgba color, float opacity) {
  if (!(radius_x_px > 0 && radius_y_px > 0)) return;
  const int y0 = ClampInt(std::floor(center.y - radius_y_px), 0, image.height());
  const int y1 = ClampInt(std::ceil(center.y + radius_y_px), 0, image.height());
  const int x0 = ClampInt(std::floor(center.x - radius_x_px), 0, image.width());
  const int x1 = ClampInt(std::ceil(center.x + radius_x_px), 0, image.width());
  for (int y = y0; y < y1; ++y) {
    const double ny = (y + 0.5 - center.y) / radius_y_px;
    for (int x = x0; x < x1; ++x) {
      const double nx = (x + 0.5 - center.x) / radius_x_px;
      const double q = nx * nx + ny * ny;
      if (q >= 1) continue;
      // No depth: a shadow lies on the ground, it is not a surface of the dog.
      image.Blend(x, y, color, static_cast<float>(opacity * (1 - q) * (1 - q)), kNoDepth);
    }
  }
}

void FillBox(Image& image, double x0, double y0, double x1, double y1, Rgba color) {
  const int px0 = ClampInt(std::floor(x0), 0, image.width());
  const int px1 = ClampInt(std::ceil(x1), 0, image.width());
  const int py0 = ClampInt(std::floor(y0), 0, image.height());
  const int py1 = ClampInt(std::ceil(y1), 0, image.height());
  for (int y = py0; y < py1; ++y) {
    const double cover_y = std::min<double>(y + 1, y1) - std::max<double>(y, y0);
    if (cover_y <= 0) continue;
    for (int x = px0; x < px1; ++x) {
      const double cover_x = std::min<double>(x + 1, x1) - std::max<double>(x, x0);
      if (cover_x <= 0) continue;
      const double c = cover_x * cover_y;
      if (c >= 1 && color.a >= 1) {
        image.Store(x, y, color);  // exactly the colour, not p + (colour - p)
      } else {
        image.Blend(x, y, color, static_cast<float>(c), kNoDepth);
      }
    }
  }
}

}  // namespace dogwalk
