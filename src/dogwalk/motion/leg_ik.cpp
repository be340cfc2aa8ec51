#include "dogwalk/motion/leg_ik.h"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cmath>
#include <numbers>

namespace dogwalk {
namespace {

// Segment angle of a vector: from the downward vertical, + toward +x.
double SegmentAngle(double dx, double dy) { return std::atan2(dx, -dy); }

// Fraction of the upper two segments' length where the soft reach limit begins.
constexpr double kSoftReach = 0.96;

double WrapPi(double a) {
  return a - 2 * std::numbers::pi * std::floor((a + std::numbers::pi) / (2 * std::numbers::pi));
}

// cos of a leg's elbow or stifle limit: a dog has two, and every solve asks
// for one of them, so each thread keeps the last two it computed.
double CosOfLimit(double rad) {
  thread_local double arg[2] = {0, 0}, value[2] = {1, 1};
  thread_local int next = 0;
  if (rad == arg[0]) return value[0];
  if (rad == arg[1]) return value[1];
  arg[next] = rad, value[next] = std::cos(rad);
  const double c = value[next];
  next ^= 1;
  return c;
}

}  // namespace

LegIkResult SolveLegIk(const LegIkInput& in) {
  const double l1 = in.length_m[0], l2 = in.length_m[1], l3 = in.length_m[2];
  // The farthest j2 may be from j0: the middle joint at its limit.
  const double d_max =
      std::sqrt(l1 * l1 + l2 * l2 - 2 * l1 * l2 * CosOfLimit(in.max_included_rad)) * (1 - 1e-9);
  const double d_min = std::fabs(l1 - l2) + 0.05 * std::min(l1, l2);
  LegIkResult out;
  double a3 = in.curve_rad[2];
  double sin3 = std::sin(a3), cos3 = std::cos(a3);
  bool known3 = true;  // sin3, cos3 are a3's
  double wx = in.target_x - l3 * sin3 - in.j0_x;  // j2 relative to j0
  double wy = in.target_y + l3 * cos3 - in.j0_y;
  double d = std::hypot(wx, wy);
  // Near the limit the elbow/stifle would stop hard (and near full stretch
  // whip: d alpha / d d is infinite there), so beyond d_soft the upper two
  // segments approach d_max smoothly and the lower segment turns to make up
  // the rest.
  const double d_soft = kSoftReach * d_max;
  if (d > d_soft || d < d_min) {
    known3 = false;  // a3 may turn below
    // Turn the lower segment about the paw so that j2 lands at distance r from
    // j0: intersect the circle (paw, l3) with the circle (j0, r).
    const double r = d < d_min ? d_min
                               : d_soft + (d_max - d_soft) * std::tanh((d - d_soft) / (d_max - d_soft));
    const double px = in.target_x - in.j0_x, py = in.target_y - in.j0_y;
    const double dp = std::hypot(px, py);
    if (dp > r + l3 || dp < std::fabs(r - l3) || dp == 0) {
      // Unreachable: point the whole leg at the target, as straight as allowed.
      out.reached = false;
      const double dir = SegmentAngle(px, py);
      a3 = dir;
      wx = (dp - l3) * std::sin(dir);
      wy = -(dp - l3) * std::cos(dir);
      if (dp - l3 > d_max) {
        wx *= d_max / (dp - l3);
        wy *= d_max / (dp - l3);
      }
      d = std::hypot(wx, wy);
      if (d < d_min) {  // target inside the folded leg: keep the curve's lower angle
        a3 = in.curve_rad[2];
        wx = d_min * std::sin(dir);
        wy = -d_min * std::cos(dir);
        d = d_min;
      }
    } else {
      // Points j2 = j0 + r * e(phi): along the j0->paw line at distance a, offset h.
      const double a = (r * r - l3 * l3 + dp * dp) / (2 * dp);
      const double h = std::sqrt(std::max(0.0, r * r - a * a));
      const double ux = px / dp, uy = py / dp;
      double best = 1e9;
      for (double sgn : {1.0, -1.0}) {
        const double cx = a * ux - sgn * h * uy, cy = a * uy + sgn * h * ux;
        const double cand = SegmentAngle(px - cx, py - cy);
        const double change = std::fabs(WrapPi(cand - in.curve_rad[2]));
        if (change < best) {
          best = change;
          a3 = cand;
          wx = cx;
          wy = cy;
        }
      }
      d = r;
    }
  }
  // Two links j0 -> j1 -> j2 reaching w.
  const double cos_alpha = std::clamp((l1 * l1 + d * d - l2 * l2) / (2 * l1 * d), -1.0, 1.0);
  const double alpha = std::acos(cos_alpha);
  const double a1 = SegmentAngle(wx, wy) - in.bend * alpha;
  const double sin1 = std::sin(a1), cos1 = std::cos(a1);
  const double j1x = l1 * sin1, j1y = -l1 * cos1;
  const double a2 = SegmentAngle(wx - j1x, wy - j1y);
  // Keep the solution on the curve's branch of the angle (no 2*pi jumps).
  out.angle_rad = {in.curve_rad[0] + WrapPi(a1 - in.curve_rad[0]),
                   in.curve_rad[1] + WrapPi(a2 - in.curve_rad[1]),
                   in.curve_rad[2] + WrapPi(a3 - in.curve_rad[2])};
  // The sines and cosines computed above, where the angle kept its bits.
  const auto same = [](double a, double b) {
    return std::bit_cast<uint64_t>(a) == std::bit_cast<uint64_t>(b);
  };
  if (same(out.angle_rad[0], a1)) {
    out.sin_angle[0] = sin1, out.cos_angle[0] = cos1, out.known[0] = true;
  }
  if (known3 && same(out.angle_rad[2], a3)) {
    out.sin_angle[2] = sin3, out.cos_angle[2] = cos3, out.known[2] = true;
  }
  if (!out.reached) {
    double x, y;
    LegEnd(in.length_m, out.angle_rad, x, y);
    out.short_m = std::hypot(in.target_x - in.j0_x - x, in.target_y - in.j0_y - y);
  }
  return out;
}

}  // namespace dogwalk
