#include "dogwalk/motion/joint_frames.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "dogwalk/common/check.h"

namespace dogwalk {

Basis RotationX(double a) {
  const double c = std::cos(a), s = std::sin(a);
  return {{1, 0, 0}, {0, c, s}, {0, -s, c}};
}

Basis RotationY(double a) {
  const double c = std::cos(a), s = std::sin(a);
  return {{c, 0, -s}, {0, 1, 0}, {s, 0, c}};
}

Basis RotationZ(double a) {
  const double c = std::cos(a), s = std::sin(a);
  return {{c, s, 0}, {-s, c, 0}, {0, 0, 1}};
}

Basis TurnOnto(const Vec3& a, const Vec3& b, const Basis& basis) {
  const double la = Length(a), lb = Length(b);
  DOGWALK_CHECK(la > 0 && lb > 0);
  const Vec3 u = a * (1 / la), v = b * (1 / lb);
  // Rodrigues with k = u x v = e sin(angle), c = cos(angle):
  // R w = c w + k x w + k (k . w) / (1 + c), exact and stable near identity.
  const Vec3 k = Cross(u, v);
  const double c = Dot(u, v);
  DOGWALK_CHECK_GE(c, -0.999);
  const auto turn = [&](const Vec3& w) { return w * c + Cross(k, w) + k * (Dot(k, w) / (1 + c)); };
  return {turn(basis.x), turn(basis.y), turn(basis.z)};
}

std::array<double, 4> QuaternionOf(const Basis& r) {
  // m[row][col]: column j is the image of axis j.
  const double m00 = r.x.x, m10 = r.x.y, m20 = r.x.z;
  const double m01 = r.y.x, m11 = r.y.y, m21 = r.y.z;
  const double m02 = r.z.x, m12 = r.z.y, m22 = r.z.z;
  std::array<double, 4> q{};
  const double trace = m00 + m11 + m22;
  if (trace > 0) {
    const double s = 2 * std::sqrt(1 + trace);
    q = {(m21 - m12) / s, (m02 - m20) / s, (m10 - m01) / s, s / 4};
  } else if (m00 > m11 && m00 > m22) {
    const double s = 2 * std::sqrt(1 + m00 - m11 - m22);
    q = {s / 4, (m01 + m10) / s, (m02 + m20) / s, (m21 - m12) / s};
  } else if (m11 > m22) {
    const double s = 2 * std::sqrt(1 + m11 - m00 - m22);
    q = {(m01 + m10) / s, s / 4, (m12 + m21) / s, (m02 - m20) / s};
  } else {
    const double s = 2 * std::sqrt(1 + m22 - m00 - m11);
    q = {(m02 + m20) / s, (m12 + m21) / s, s / 4, (m10 - m01) / s};
  }
  if (q[3] < 0) {
    for (double& c : q) c = -c;
  }
  const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  for (double& c : q) c /= n;
  return q;
}

std::array<double, 3> EulerZxyOf(const Basis& r) {
  // Rz(a) Rx(b) Ry(c) has m21 = sin b, m01 = -sin a cos b, m11 = cos a cos b,
  // m20 = -cos b sin c, m22 = cos b cos c.
  const double b = std::asin(std::clamp(r.y.z, -1.0, 1.0));
  const double a = std::atan2(-r.y.x, r.y.y);
  const double c = std::atan2(-r.x.z, r.z.z);
  return {a, b, c};
}

namespace {

int SubtreeSize(const std::vector<std::vector<int>>& children, int j) {
  int size = 1;
  for (int c : children[j]) size += SubtreeSize(children, c);
  return size;
}

}  // namespace

std::vector<int> MainChildren(const Skeleton& sk) {
  const size_t n = sk.joints.size();
  std::vector<std::vector<int>> children(n);
  for (size_t j = 0; j < n; ++j) {
    if (sk.joints[j].parent >= 0) children[sk.joints[j].parent].push_back(static_cast<int>(j));
  }
  std::vector<int> main(n, -1);
  for (size_t j = 0; j < n; ++j) {
    const std::vector<int>& kids = children[j];
    if (kids.empty()) continue;
    const auto rank = [&](int c) {
      return std::pair{sk.joints[c].side == BodySide::kCenter, SubtreeSize(children, c)};
    };
    int best = kids[0];
    for (int c : kids) {
      if (rank(c) > rank(best)) best = c;
    }
    main[j] = best;
  }
  return main;
}

}  // namespace dogwalk
