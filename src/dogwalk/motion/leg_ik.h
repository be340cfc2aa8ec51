// Sagittal inverse kinematics of one three-segment leg (upper, middle, lower
// segment; j0 -> j1 -> j2 -> paw). Keeps the curves' angles where it can: the
// lower segment keeps its curve angle and the upper two are solved exactly
// (two-link, bending the way the curve bends, the middle joint no straighter
// than max_included_rad); only when that cannot reach is the lower segment
// turned, by the least angle that makes the target reachable. Allocates nothing.
#pragma once

#include <array>

namespace dogwalk {

struct LegIkInput {
  double j0_x = 0, j0_y = 0;          // hip or shoulder joint, world sagittal plane (m)
  double target_x = 0, target_y = 0;  // where the paw should be
  std::array<double, 3> length_m{};   // segment lengths
  std::array<double, 3> curve_rad{};  // segment angles from the curves
  // +1 when the middle segment's angle exceeds the upper's (fore leg: elbow
  // points back), -1 otherwise (hind leg: stifle points forward).
  double bend = 1;
  // Largest included angle between the upper and middle segments (elbow,
  // stifle): the IK never straightens the leg past it.
  double max_included_rad = 3.14159265358979323846;
};

struct LegIkResult {
  std::array<double, 3> angle_rad{};  // segment angles from the downward vertical, + forward
  bool reached = true;                // false: target out of reach, leg stretched toward it
  double short_m = 0;                 // then how far the paw is from the target
  // sin and cos of angle_rad[k] where the solve had them already (the same
  // bits as std::sin and std::cos of it), for a caller that places the
  // joints: known[k] says which.
  std::array<double, 3> sin_angle{}, cos_angle{};
  std::array<bool, 3> known{};
};

LegIkResult SolveLegIk(const LegIkInput& in);

// Paw position relative to j0 for segment angles (x forward, y up).
inline void LegEnd(const std::array<double, 3>& length_m, const std::array<double, 3>& angle_rad,
                   double& x, double& y);

}  // namespace dogwalk

#include <cmath>

inline void dogwalk::LegEnd(const std::array<double, 3>& length_m,
                            const std::array<double, 3>& angle_rad, double& x, double& y) {
  x = 0;
  y = 0;
  for (int k = 0; k < 3; ++k) {
    x += length_m[k] * std::sin(angle_rad[k]);
    y -= length_m[k] * std::cos(angle_rad[k]);
  }
}
