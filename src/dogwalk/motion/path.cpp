#include "dogwalk/motion/path.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "dogwalk/common/check.h"
#include "dogwalk/motion/dog_model.h"
#include "dogwalk/motion/leg_ik.h"

namespace dogwalk {
namespace {

constexpr double kPi = 3.14159265358979323846;

// sin(x) / x, with its series near 0 so a straight step stays exact.
double Sinc(double x) {
  if (std::abs(x) < 1e-4) return 1 - x * x / 6;
  return std::sin(x) / x;
}

// The displacement along an arc of length l starting at heading h with
// curvature c: l sinc(c l / 2) in the direction h + c l / 2 (exact).
void Arc(double h, double c, double l, double& dx, double& dz) {
  const double chord = l * Sinc(0.5 * c * l);
  const double mid = h + 0.5 * c * l;
  dx = chord * std::cos(mid);
  dz = chord * std::sin(mid);
}

double BankTarget(double speed_mps, double turn_radps) {
  return std::atan(speed_mps * turn_radps / GroundPath::kGravityMps2);
}

}  // namespace

GroundPath::GroundPath(const SpeedCurve& speed, const SpeedCurve& turn_radps, double end_s)
    : GroundPath(speed, speed, turn_radps, end_s, {}) {}

GroundPath::GroundPath(const SpeedCurve& speed, const SpeedCurve& stepping,
                       const SpeedCurve& turn_radps, double end_s,
                       const std::vector<std::pair<double, double>>& spins)
    : speed_(speed), turn_(turn_radps), stepping_(stepping), end_s_(end_s) {
  // Turns on the spot: their stretches of stepping distance, joined where
  // one ends as the next begins.
  for (const auto& [from, to] : spins) {
    const double a = stepping_.DistanceAt(from);
    const double b = std::isinf(to) ? std::numeric_limits<double>::infinity()
                                    : stepping_.DistanceAt(to);
    if (!spin_u_.empty() && a <= spin_u_.back().second) {
      spin_u_.back().second = std::max(spin_u_.back().second, b);
    } else {
      spin_u_.emplace_back(a, b);
    }
  }
  const long long n = static_cast<long long>(std::ceil(end_s / kSampleS)) + 2;
  s_.resize(n), x_.resize(n), z_.resize(n), heading_.resize(n), bank_.resize(n);
  bank_rate_.resize(n), cos_.resize(n), sin_.resize(n), turn_rate_.resize(n);
  const double w = 2 * kPi * kBankHz, h = kSampleS / kSubsteps;
  if (!spin_u_.empty()) travel_.resize(n);
  double x = 0, z = 0, bank = BankTarget(speed_.SpeedAt(0), turn_.SpeedAt(0)), bank_v = 0;
  double travel = 0, travel_before = 0;
  for (long long k = 0; k < n; ++k) {
    const double t = k * kSampleS;
    // The path is keyed by the stepping distance; the root moves by the
    // travel (the same numbers for a script that does not turn on the spot).
    travel_before = travel;
    travel = speed_.DistanceAt(t);
    s_[k] = spin_u_.empty() ? travel : stepping_.DistanceAt(t);
    if (!travel_.empty()) travel_[k] = travel;
    heading_[k] = turn_.DistanceAt(t);
    if (k > 0) {
      const double ds = travel - travel_before;
      const double c = ds > 0 ? (heading_[k] - heading_[k - 1]) / ds : 0;
      double dx = 0, dz = 0;
      Arc(heading_[k - 1], c, ds, dx, dz);
      x += dx, z += dz;
      // The bank follower, semi-implicit Euler on the sample's substeps
      // (the gait engine's step), so its state is the same whatever is asked.
      for (int j = 1; j <= kSubsteps; ++j) {
        const double tj = t - kSampleS + j * h;
        const double target = BankTarget(speed_.SpeedAt(tj), turn_.SpeedAt(tj));
        bank_v += h * (w * w * (target - bank) - 2 * w * bank_v);
        bank += h * bank_v;
      }
    }
    x_[k] = x, z_[k] = z, bank_[k] = bank, bank_rate_[k] = bank_v;
    cos_[k] = std::cos(heading_[k]), sin_[k] = std::sin(heading_[k]);
    // The heading's rate per metre of u over the sample before, At's c.
    if (k > 0) turn_rate_[k - 1] = (heading_[k] - heading_[k - 1]) / (s_[k] - s_[k - 1]);
  }
}

PathPlace GroundPath::PlaceAt(double time_s) const {
  PathPlace p;
  p.travel_m = speed_.DistanceAt(time_s);
  Vec3 point;
  double heading = 0;
  At(spin_u_.empty() ? p.travel_m : stepping_.DistanceAt(time_s), point, heading);
  p.x_m = point.x, p.z_m = point.z;
  p.heading_rad = HeadingAt(time_s);
  return p;
}

void GroundPath::At(double s_m, Vec3& point, double& heading_rad, double* curvature) const {
  size_t hint = 0;
  AtFrom(s_m, point, heading_rad, hint, curvature);
}

void GroundPath::At(double s_m, Vec3& point, double& heading_rad, size_t& hint) const {
  AtFrom(s_m, point, heading_rad, hint, nullptr);
}

void GroundPath::AtFrom(double s_m, Vec3& point, double& heading_rad, size_t& hint,
                        double* curvature) const {
  DOGWALK_CHECK(turns());
  if (curvature != nullptr) *curvature = 0;
  if (!(s_m > s_.front())) {  // before the start: straight back along +x
    point = {s_m, 0, 0};
    heading_rad = heading_.front();
    return;
  }
  // The last sample at or before s; the next one is past it.
  const size_t k = hint = SampleBefore(s_m, hint);
  const double l = s_m - s_[k];
  double c = 0;
  double dx = 0, dz = 0;
  if (!travel_.empty() && k + 1 < s_.size() &&
      travel_[k + 1] - travel_[k] != s_[k + 1] - s_[k]) {
    // A step that turns on the spot (for all or part of it): the root moves
    // by the step's travel, its share of l, on the arc the step's integration
    // took; the heading turns with u.
    const double du = s_[k + 1] - s_[k], dt = travel_[k + 1] - travel_[k];
    const double turn = heading_[k + 1] - heading_[k];
    Arc(heading_[k], dt > 0 ? turn / dt : 0, l * (dt / du), dx, dz);
    point = {x_[k] + dx, 0, z_[k] + dz};
    heading_rad = heading_[k] + turn / du * l;
    if (curvature != nullptr) *curvature = dt > 0 ? turn / dt : 0;
    return;
  }
  if (k + 1 < s_.size()) c = (heading_[k + 1] - heading_[k]) / (s_[k + 1] - s_[k]);
  Arc(heading_[k], c, l, dx, dz);
  point = {x_[k] + dx, 0, z_[k] + dz};
  heading_rad = heading_[k] + c * l;
  if (curvature != nullptr) *curvature = c;
}

double GroundPath::HeadingAtS(double s_m) const {
  size_t hint = 0;
  return HeadingAtS(s_m, hint);
}

GroundPath::Span GroundPath::SpanAt(double u_m) const {
  Span span;
  if (spin_u_.empty()) return span;
  // The first spin that ends at or after u.
  const auto it = std::lower_bound(spin_u_.begin(), spin_u_.end(), u_m,
                                   [](const std::pair<double, double>& spin, double u) {
                                     return spin.second < u;
                                   });
  if (it != spin_u_.end() && it->first <= u_m) return {u_m, u_m};
  if (it != spin_u_.begin()) span.lo = std::prev(it)->second;
  if (it != spin_u_.end()) span.hi = it->first;
  return span;
}

namespace {

// sin(x) / x and cos(x) for |x| <= 0.065 by their series, within an ulp or
// so (the next terms are below 4e-19): half the turn inside one path sample,
// which is at most 720 deg/s for 0.01 s, 0.126 rad.
constexpr double kSmallTurn = 0.065;
void SincCosSmall(double x, double& sinc, double& cos) {
  const double y = x * x;
  sinc = 1 + y * (-1.0 / 6 + y * (1.0 / 120 + y * (-1.0 / 5040 + y * (1.0 / 362880))));
  cos = 1 + y * (-1.0 / 2 + y * (1.0 / 24 + y * (-1.0 / 720 + y * (1.0 / 40320))));
}
// The same for |x| <= 2 kSmallTurn, two terms longer (the next below 4e-21).
void SinCosSmall(double x, double& sin, double& cos) {
  const double y = x * x;
  sin = x * (1 + y * (-1.0 / 6 + y * (1.0 / 120 + y * (-1.0 / 5040 + y * (1.0 / 362880 +
             y * (-1.0 / 39916800))))));
  cos = 1 + y * (-1.0 / 2 + y * (1.0 / 24 + y * (-1.0 / 720 + y * (1.0 / 40320 +
            y * (-1.0 / 3628800 + y * (1.0 / 479001600))))));
}

}  // namespace

void GroundPath::Direction(double s_m, const Span& span, Vec3& point, bool with_point,
                           double& cos_h, double& sin_h, size_t& hint) const {
  DOGWALK_CHECK(turns());
  const double end = s_m > span.hi ? span.hi : s_m < span.lo ? span.lo : s_m;
  if (!(end > s_.front())) {  // before the start: straight back along +x
    point = {end, 0, 0};
    cos_h = cos_.front(), sin_h = sin_.front();
  } else {
    const size_t k = hint = SampleBefore(end, hint);
    const double l = end - s_[k];
    // The turn x over l inside the sample, and the arc's length L (the
    // travel: l, or on a turn on the spot its share of l).
    double x = 0, arc = l;
    if (k + 1 < s_.size()) {
      x = turn_rate_[k] * l;
      const double du = s_[k + 1] - s_[k];
      if (!travel_.empty() && travel_[k + 1] - travel_[k] != du) {
        arc = l * ((travel_[k + 1] - travel_[k]) / du);
      }
    }
    if (!with_point && std::abs(x) <= 2 * kSmallTurn) {  // the heading alone: turn by x
      double s = 0, c = 1;
      SinCosSmall(x, s, c);
      cos_h = cos_[k] * c - sin_[k] * s, sin_h = sin_[k] * c + cos_[k] * s;
      return;
    }
    double sinc = 1, c = 1, s = 0;
    if (std::abs(0.5 * x) <= kSmallTurn) {
      SincCosSmall(0.5 * x, sinc, c);
      s = 0.5 * x * sinc;
    } else {  // not reached (see SincCosSmall); exact all the same
      c = std::cos(0.5 * x), s = std::sin(0.5 * x), sinc = s / (0.5 * x);
    }
    // The chord arc sinc(x / 2) along the heading at the middle; the heading
    // at the end turned by x (twice the half turn).
    const double mc = cos_[k] * c - sin_[k] * s, ms = sin_[k] * c + cos_[k] * s;
    if (with_point) {
      const double chord = arc * sinc;
      point = {x_[k] + chord * mc, 0, z_[k] + chord * ms};
    }
    cos_h = mc * c - ms * s, sin_h = ms * c + mc * s;
  }
  if (with_point && end != s_m) {  // straight on from the span's end
    point.x += (s_m - end) * cos_h;
    point.z += (s_m - end) * sin_h;
  }
}

void GroundPath::At(double s_m, const Span& span, Vec3& point, double& heading_rad,
                    size_t& hint) const {
  const double end = s_m > span.hi ? span.hi : s_m < span.lo ? span.lo : s_m;
  AtFrom(end, point, heading_rad, hint, nullptr);
  if (end != s_m) {  // straight on from the span's end
    point.x += (s_m - end) * std::cos(heading_rad);
    point.z += (s_m - end) * std::sin(heading_rad);
  }
}

double GroundPath::HeadingAtS(double s_m, const Span& span, size_t& hint) const {
  return HeadingAtS(s_m > span.hi ? span.hi : s_m < span.lo ? span.lo : s_m, hint);
}

double GroundPath::HeadingAtS(double s_m, size_t& hint) const {
  DOGWALK_CHECK(turns());
  if (!(s_m > s_.front())) return heading_.front();
  const size_t k = hint = SampleBefore(s_m, hint);
  if (k + 1 >= s_.size()) return heading_[k];
  return heading_[k] + (heading_[k + 1] - heading_[k]) / (s_[k + 1] - s_[k]) * (s_m - s_[k]);
}

size_t GroundPath::SampleBefore(double s_m, size_t hint) const {
  // Bracket s_m by galloping from the hint, [lo, hi) with s_[lo] <= s_m and
  // s_[hi] > s_m (or hi = the end), then upper_bound inside it: the same
  // index as upper_bound over everything, s_ being non-decreasing.
  const size_t n = s_.size();
  size_t lo = std::min(hint, n - 1), hi = lo;
  if (s_[lo] <= s_m) {
    for (size_t step = 1;; step *= 2) {
      hi = lo + step;
      if (hi >= n) {
        hi = n;
        break;
      }
      if (s_[hi] > s_m) break;
      lo = hi;
    }
  } else {
    for (size_t step = 1;; step *= 2) {
      if (hi <= step) {
        lo = 0;  // s_[0] < s_m: the callers' precondition
        break;
      }
      lo = hi - step;
      if (s_[lo] <= s_m) break;
      hi = lo;
    }
  }
  return static_cast<size_t>(std::upper_bound(s_.begin() + lo, s_.begin() + hi, s_m) - s_.begin()) - 1;
}

double GroundPath::BankTargetAt(double time_s) const {
  return BankTarget(speed_.SpeedAt(time_s), turn_.SpeedAt(time_s));
}

double GroundPath::BankAt(double time_s) const {
  DOGWALK_CHECK(turns());
  const double u = std::max(0.0, time_s) / kSampleS;
  const size_t last = bank_.size() - 1;
  size_t k = static_cast<size_t>(std::min(u, static_cast<double>(last)));
  if (k >= last) return bank_[last];
  // Cubic Hermite between the two samples, with the follower's rates.
  const double t = u - k, t2 = t * t, t3 = t2 * t;
  return (2 * t3 - 3 * t2 + 1) * bank_[k] + (t3 - 2 * t2 + t) * kSampleS * bank_rate_[k] +
         (3 * t2 - 2 * t3) * bank_[k + 1] + (t3 - t2) * kSampleS * bank_rate_[k + 1];
}

std::vector<Vec3> GroundPath::Track(double step_m, size_t max_points) const {
  std::vector<Vec3> out;
  if (!turns() || max_points < 2) return out;
  const double length = s_.back();
  const double step = std::max(step_m, length / static_cast<double>(max_points - 1));
  const size_t n = static_cast<size_t>(std::floor(length / step)) + 1;
  for (size_t i = 0; i < n; ++i) {
    Vec3 p;
    double h = 0;
    At(i * step, p, h);
    out.push_back(p);
  }
  Vec3 p;
  double h = 0;
  At(length, p, h);
  out.push_back(p);
  return out;
}

namespace {

// Maps a point of path coordinates (s, y, z) to the world; hint as GroundPath::At's.
// forward, if given, receives the path's direction there.
Vec3 Map(const GroundPath& path, const GroundPath::Span& span, double s, double y, double z,
         size_t& hint, Vec3* forward = nullptr) {
  Vec3 p;
  double c = 1, sn = 0;
  path.Direction(s, span, p, true, c, sn, hint);
  if (forward != nullptr) *forward = {c, 0, sn};
  return {p.x - z * sn, y, p.z + z * c};
}

// The span a leg's paw at path x maps in: the one the root has at the
// stepping distance where this paw would stand, x less its stand place ahead
// of the root. Planted, the paw's x is constant and so is its place; on a
// turn on the spot that turns the paw's travel about the root (the pivot).
GroundPath::Span PawSpan(const GroundPath& path, const DogModel& model, int leg, double paw_x) {
  return path.SpanAt(paw_x - model.StandPawAheadM(leg));
}

}  // namespace

void MapFrameToPath(const GroundPath& path, const DogModel& model, double time_s,
                    MotionFrame& frame) {
  const DogJoints& j = model.joints();
  const size_t n = model.skeleton().joints.size();
  DOGWALK_CHECK_LE(n, static_cast<size_t>(kMaxDogJoints));
  // Which joints the leg solve places: elbows / stifles, carpi / hocks, paws.
  std::array<bool, kMaxDogJoints> leg_joint{};
  for (int leg = 0; leg < kLegCount; ++leg) {
    for (int k = 1; k < 4; ++k) leg_joint[j.leg[leg][k]] = true;
  }
  const std::array<Vec3, kMaxDogJoints> posed = frame.world_m;  // path coordinates

  const double bank = path.BankAt(time_s);
  const double cb = std::cos(bank), sb = std::sin(bank);
  // Every lookup on the path starts from the previous one's sample: a
  // frame's joints lie within a body length of each other.
  size_t hint = 0;
  // The trunk lies along the path of its root's span (all of it unless the
  // script turns on the spot).
  const GroundPath::Span span = path.SpanAt(posed[j.pelvis].x);

  // The trunk, head, tail, scapulae, hips and shoulders, one bone at a time
  // down the parent array (FK on the path): each bone's posed offset turned
  // to the path's heading at the bone's middle (the chord's direction on an
  // arc) and rolled into the turn, so every bone keeps its length and the
  // spine bends with the path. The root is rolled about the ground line.
  const Skeleton& skeleton = model.skeleton();
  // The last two bones' middles and their headings' cosines and sines: a
  // left and a right bone off one parent (hips, scapulae, ears) share them.
  constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
  std::array<double, 2> memo_mid{kNone, kNone}, memo_c{1, 1}, memo_s{0, 0};
  int memo_next = 0;
  for (size_t i = 0; i < n; ++i) {
    if (leg_joint[i]) continue;
    const int parent = skeleton.joints[i].parent;
    const Vec3& p = posed[i];
    if (parent < 0) {
      frame.world_m[i] = Map(path, span, p.x, p.y * cb - p.z * sb, p.z * cb + p.y * sb, hint);
      continue;
    }
    const Vec3& q = posed[parent];
    const double mid = 0.5 * (p.x + q.x);
    double ch = 1, sh = 0;
    if (mid == memo_mid[0]) {
      ch = memo_c[0], sh = memo_s[0];
    } else if (mid == memo_mid[1]) {
      ch = memo_c[1], sh = memo_s[1];
    } else {
      Vec3 unused;
      path.Direction(mid, span, unused, false, ch, sh, hint);
      memo_mid[memo_next] = mid, memo_c[memo_next] = ch, memo_s[memo_next] = sh;
      memo_next ^= 1;
    }
    const Vec3 d = p - q;
    const double dy = d.y * cb - d.z * sb, dz = d.z * cb + d.y * sb;
    frame.world_m[i] = frame.world_m[parent] + Vec3{ch, 0, sh} * d.x + Vec3{0, dy, 0} +
                       Vec3{-sh, 0, ch} * dz;
  }
  // The paws, unbanked: a planted paw keeps its (s, z) and so its place.
  std::array<Vec3, kLegCount> paw{};
  std::array<double, kLegCount> reach{};
  std::array<Vec3, kLegCount> paw_forward{};  // the path's direction at each paw
  double drop = 0;
  for (int leg = 0; leg < kLegCount; ++leg) {
    const Vec3& p3 = posed[j.leg[leg][3]];
    paw[leg] = Map(path, PawSpan(path, model, leg, p3.x), p3.x, p3.y, p3.z, hint,
                   &paw_forward[leg]);
    reach[leg] = Length(posed[j.leg[leg][0]] - p3);
    // The drop that keeps this leg no longer than it was posed.
    const Vec3 d = frame.world_m[j.leg[leg][0]] - paw[leg];
    const double horizontal2 = d.x * d.x + d.z * d.z;
    const double rise = reach[leg] * reach[leg] > horizontal2
                            ? std::sqrt(reach[leg] * reach[leg] - horizontal2)
                            : 0.0;
    drop = std::max(drop, d.y - rise);
  }
  if (drop > 0) {
    for (size_t i = 0; i < n; ++i) {
      if (!leg_joint[i]) frame.world_m[i].y -= drop;
    }
  }

  // Each leg again, from its banked root to its paw.
  const BodyParams& body = model.body();
  for (int leg = 0; leg < kLegCount; ++leg) {
    const auto& idx = j.leg[leg];
    const bool fore = IsFore(static_cast<Leg>(leg));
    LegIkInput in;
    // The sagittal pose's segments: each joint's child hangs its bone's
    // length below it turned by the joint's world angle (forward kinematics).
    for (int k = 0; k < 3; ++k) {
      in.length_m[k] = -skeleton.joints[idx[k + 1]].offset_m.y;
      in.curve_rad[k] = frame.world_angle_rad[idx[k]];
    }
    in.bend = fore ? 1 : -1;
    in.max_included_rad = (fore ? body.max_elbow_deg : body.max_stifle_deg) * kPi / 180;
    const Vec3 f = paw_forward[leg];
    const Vec3 root = frame.world_m[idx[0]];
    const Vec3 d = root - paw[leg];
    Vec3 u = d - f * Dot(d, f);
    const double up = Length(u);
    u = up > 0 ? u * (1 / up) : Vec3{0, 1, 0};
    in.j0_x = Dot(d, f);
    in.j0_y = up;
    const LegIkResult r = SolveLegIk(in);
    double x = in.j0_x, y = in.j0_y;
    for (int k = 0; k < 3; ++k) {
      const double sin_a = r.known[k] ? r.sin_angle[k] : std::sin(r.angle_rad[k]);
      const double cos_a = r.known[k] ? r.cos_angle[k] : std::cos(r.angle_rad[k]);
      x += in.length_m[k] * sin_a;
      y -= in.length_m[k] * cos_a;
      frame.world_m[idx[k + 1]] = paw[leg] + f * x + u * y;
    }
  }
  frame.root_m = frame.world_m[j.pelvis];
}

void TurnedJointFrames(const GroundPath& path, const DogModel& model, double time_s,
                       const MotionFrame& posed, const MotionFrame& mapped,
                       std::span<const int> main_child, JointFrames& out) {
  const Skeleton& skeleton = model.skeleton();
  const DogJoints& j = model.joints();
  const size_t n = skeleton.joints.size();
  DOGWALK_CHECK_LE(n, static_cast<size_t>(kMaxDogJoints));
  DOGWALK_CHECK_EQ(main_child.size(), n);
  out.world_m = mapped.world_m;
  const std::array<Vec3, kMaxDogJoints>& w = mapped.world_m;
  const std::array<Vec3, kMaxDogJoints>& p = posed.world_m;
  std::array<bool, kMaxDogJoints> leg_joint{};
  size_t hint = 0;
  // The legs: each joint in its leg's plane, as MapFrameToPath solved it.
  for (int leg = 0; leg < kLegCount; ++leg) {
    const auto& idx = j.leg[leg];
    const double heading =
        path.HeadingAtS(p[idx[3]].x, PawSpan(path, model, leg, p[idx[3]].x), hint);
    const Vec3 f{std::cos(heading), 0, std::sin(heading)};
    const Vec3 d = w[idx[0]] - w[idx[3]];
    Vec3 u = d - f * Dot(d, f);
    const double up = Length(u);
    u = up > 0 ? u * (1 / up) : Vec3{0, 1, 0};
    const Basis plane{f, u, Cross(f, u)};
    double segment_rad = 0;
    for (int k = 0; k < 4; ++k) {
      if (k < 3) {
        const Vec3 s = w[idx[k + 1]] - w[idx[k]];
        segment_rad = std::atan2(Dot(s, f), -Dot(s, u));
      } else {
        segment_rad += posed.world_angle_rad[idx[3]] - posed.world_angle_rad[idx[2]];
      }
      out.rotation[idx[k]] = plane * RotationZ(segment_rad);
      leg_joint[idx[k]] = true;
    }
  }
  // The trunk, head and tail: heading at the middle of the bone to the main
  // child (the joint itself for a leaf), the bank, the sagittal angle.
  const Basis bank = RotationX(path.BankAt(time_s));
  const GroundPath::Span span = path.SpanAt(p[j.pelvis].x);
  for (size_t i = 0; i < n; ++i) {
    if (leg_joint[i]) continue;
    const int m = main_child[i];
    const double s = m < 0 ? p[i].x : 0.5 * (p[i].x + p[m].x);
    out.rotation[i] =
        RotationY(-path.HeadingAtS(s, span, hint)) * bank * RotationZ(posed.world_angle_rad[i]);
  }
  for (size_t i = 0; i < n; ++i) {
    const int m = main_child[i];
    if (m < 0) continue;
    out.rotation[i] = TurnOnto(out.rotation[i] * skeleton.joints[m].offset_m, w[m] - w[i],
                               out.rotation[i]);
  }
}

}  // namespace dogwalk
