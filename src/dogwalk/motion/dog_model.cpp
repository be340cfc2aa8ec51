#include "dogwalk/motion/dog_model.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <numbers>


#include "dogwalk/common/check.h"
#include "dogwalk/gait/gait_timeline.h"
#include "dogwalk/motion/leg_ik.h"
#include "dogwalk/script/speed_curve.h"
#include "dogwalk/skeleton/forward_kinematics.h"

namespace dogwalk {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
// How far before a segment's start the previous segment is looked up.
constexpr double kLookBackS = 1e-7;
// A swing leg's height limit rises this far above its plants' limits mid-swing.
constexpr double kLimitEaseM = 0.3;
// Least fraction of the curve's swing bulge kept on a long stride.
constexpr double kMinBulge = 0.3;
// Samples of a fitted swing searched for its highest lift.
constexpr int kLiftSamples = 200;
// The extra swing lift is searched between these (1 + e: the mid-swing factor).
constexpr double kMinExtraLift = -0.9, kMaxExtraLift = 20;
// A swing paw stays at least this share of its leg's length below the joint
// the leg hangs from (shoulder, hip): how far a leg folds to lift its paw.
constexpr double kMinSwingDrop = 0.3;
// Width of the smooth minimum between the legs' height and the reach limit.
constexpr double kSoftMinM = 0.01;
constexpr double kGravity = 9.81;  // m/s^2
// Share of a moving stance over which a leg's spring loads and unloads.
constexpr double kLoadShare = 0.1;
// A planted leg shorter than this share of its length stops hard (x10 stiffness).
constexpr double kMinLegShare = 0.6;
// Fraction of a limited leg's reach (elbow/stifle at its limit, lower
// segment in line) the trunk keeps its planted legs within.
constexpr double kReachSlack = 0.99;
// How far short of the held shoulder angle's reach a fore leg starts opening
// its shoulder (LegsIk), m.
constexpr double kShoulderOpenM = 0.005;
// Damping ratio of the height servo: light, so it corrects drift over strides
// without damping the bounce within one.
constexpr double kHeightHoldDamping = 0.3;
// The band the trunk's centre of mass stays in (x its stand height) and the
// most it pitches from its stand angle.
constexpr double kLowest = 0.6, kHighest = 1.3;
constexpr double kMostPitchRad = 35 * std::numbers::pi / 180.0;
// How long the body settles on its legs as they stand at t = 0, s.
constexpr double kSettleS = 6.0;
// Each tail hinge follows this share of the bend of the hinge before it.
constexpr double kTailFollow = 0.6;
// The neck's crest: its first segment rises this much more than the second.
constexpr double kNeckCrestRad = 10 * std::numbers::pi / 180.0;

// A swing's lift above its chord, raised by the extra lift e mid-swing
// (docs/motion.md, section 3, "Swing"): lift * (1 + e sin^4(pi u)), so the paw
// leaves and reaches the ground as the fitted curve does.
double SwingLift(double lift, double u, double e) {
  const double w = std::sin(std::numbers::pi * std::clamp(u, 0.0, 1.0));
  return lift * (1 + e * w * w * w * w);
}

// The sine and cosine of an angle that moves in small steps: each step turns
// them by its own angle (whose sine and cosine come from their series, exact
// to round-off below kMaxTurnRad), a larger step and Set() compute them afresh.
class TurningAngle {
 public:
  explicit TurningAngle(double angle) { Set(angle); }
  TurningAngle(double sin, double cos) : sin_(sin), cos_(cos) {}
  void Set(double angle) {
    sin_ = std::sin(angle);
    cos_ = std::cos(angle);
  }
  // The angle moved from `from` to `to`.
  void Turn(double from, double to) {
    const double d = to - from, d2 = d * d;
    if (!(std::fabs(d) < kMaxTurnRad)) return Set(to);
    // Multiplications by the terms' reciprocals: this sits on the step's
    // critical path, where a division costs as much as the rest.
    const double sd = d * (1 - d2 * (1.0 / 6) * (1 - d2 * (1.0 / 20) * (1 - d2 * (1.0 / 42))));
    const double cd = 1 - d2 * 0.5 * (1 - d2 * (1.0 / 12) * (1 - d2 * (1.0 / 30)));
    const double s = sin_ * cd + cos_ * sd;
    cos_ = cos_ * cd - sin_ * sd;
    sin_ = s;
  }
  double sin() const { return sin_; }
  double cos() const { return cos_; }

 private:
  static constexpr double kMaxTurnRad = 0.01;
  double sin_ = 0, cos_ = 1;
};

double SoftMin(double a, double b) {
  return 0.5 * (a + b - std::sqrt((a - b) * (a - b) + kSoftMinM * kSoftMinM));
}

double Smoother(double u) {
  u = std::clamp(u, 0.0, 1.0);
  return u * u * u * (10 + u * (-15 + 6 * u));
}

bool Finite(double v) { return std::isfinite(v); }

double ClampedDistance(const SpeedCurve& speed, double t) {
  return Finite(t) ? speed.DistanceAt(t) : speed.DistanceAt(0.0);
}

// The segment that ended just before `s` began, or s itself if there is none.
LegState Previous(const GaitSampler& gait, int leg, const LegState& s) {
  if (!Finite(s.segment_start_s)) return s;
  LegState p = gait.LegAt(leg, s.segment_start_s - kLookBackS);
  if (!(p.segment_start_s < s.segment_start_s)) return s;
  return p;
}

}  // namespace

struct DogModel::LegCurvePose {
  std::array<double, kLegSegments> angle{};  // curve angles after blending, rad
  double shoulder = 0;                       // fore legs: the shoulder angle, rad
  double most_shoulder = 0;                  // and the most it opens to (MostShoulder)
  // The most open link's two-segment span (pivot to carpus) and the reach the
  // trunk keeps from the pivot with it (LinkSpan), m.
  double most_span = 0, fore_reach = 0;
  double rx = 0, ry = 0;                     // paw relative to j0 from them, m
  LegState prev;                             // the previous segment
};

struct DogModel::Trunk {
  double hip_y = 0, shoulder_y = 0;
  std::array<double, 3> bend_rad{};  // lumbar, spine, thorax
  // How far each girdle rides with its stance legs' compression below the
  // rigid trunk (TrunkPose): hips and shoulder joints, m, + = up.
  double hip_ride = 0, shoulder_ride = 0;
};

struct DogModel::LegTargets {
  std::array<double, kLegCount> x{}, y{};
  // When the paw planted now (stance) or next (swing) lifts off again.
  std::array<double, kLegCount> end_s{};
  std::array<double, kLegCount> swing_start_x{}, swing_end_x{};
  // A swing paw's height from the fitted curve's own lift, before it is
  // scaled to the dog's clearance: the floor of the fold limit (Evaluate).
  std::array<double, kLegCount> curve_lift{};
};

namespace {

// Two segments l1, l2 whose included angle is at most max_rad: their ends'
// largest distance.
double LimitedSpan(double l1, double l2, double max_rad) {
  return std::sqrt(l1 * l1 + l2 * l2 - 2 * l1 * l2 * std::cos(max_rad));
}

}  // namespace

DogModel DogModel::Build(const SkeletonProportions& proportions, const RawLegCycles& cycles,
                         const BodyParams& body) {
  DogModel m;
  m.proportions_ = proportions;
  m.body_ = body;
  m.skeleton_ = BuildDogSkeleton(proportions, &m.joints_);
  DOGWALK_CHECK_LE(m.skeleton_.joints.size(), static_cast<size_t>(kMaxDogJoints));
  m.curves_ = LegCurves::Fit(cycles, body.stand_deg);
  const double trunk_len = proportions.pelvis_to_spine_m + proportions.spine_to_withers_m;
  m.rest_pitch_rad_ =
      std::asin(std::clamp((proportions.withers_height_m - proportions.hip_height_m) / trunk_len, -0.9, 0.9));
  // Rest pose FK: trunk at its rest pitch, legs straight down.
  std::array<double, kMaxDogJoints> local{}, world_angle{};
  std::array<Vec3, kMaxDogJoints> world{};
  local[m.joints_.pelvis] = m.rest_pitch_rad_;
  ForwardKinematics(m.skeleton_, {0, proportions.hip_height_m, 0}, local, world, world_angle);
  m.rest_neck_y_m_ = world[m.joints_.neck].y;
  for (int leg = 0; leg < kLegCount; ++leg) {
    const bool fore = IsFore(static_cast<Leg>(leg));
    m.j0_rest_m_[leg] = world[m.joints_.leg[leg][0]];
    const auto& len = proportions.leg_m[fore ? 0 : 1];
    double x = 0, y = 0;
    LegEnd(len, m.curves_.AnglesRad(Gait::kStand, fore, true, 0), x, y);
    m.stand_paw_x_m_[leg] = x;
    (fore ? m.rest_shoulder_y_m_ : m.rest_hip_y_m_) = -y;
    for (int g = 0; g < kMovingGaits; ++g) {
      LegEnd(len, m.curves_.AnglesRad(static_cast<Gait>(g + 1), fore, true, 0.5), x, y);
      m.mid_stance_paw_x_m_[leg][g] = x;
      double x0 = 0, x1 = 0;
      LegEnd(len, m.curves_.AnglesRad(static_cast<Gait>(g + 1), fore, true, 0.0), x0, y);
      LegEnd(len, m.curves_.AnglesRad(static_cast<Gait>(g + 1), fore, true, 1.0), x1, y);
      m.stance_sweep_m_[leg][g] = std::max(0.01, x0 - x1);
    }
  }
  // The filmed stance leg's length (joint to paw) at touch-down and lift-off.
  for (int side = 0; side < 2; ++side) {
    const auto& len = proportions.leg_m[side];
    for (int g = 0; g < kMovingGaits; ++g) {
      for (int end = 0; end < 2; ++end) {
        double x = 0, y = 0;
        LegEnd(len, m.curves_.AnglesRad(static_cast<Gait>(g + 1), side == 0, true, end), x, y);
        m.stance_leg_m_[side][g][end] = std::hypot(x, y);
      }
    }
  }
  // Swing clearance: the fitted swing's lift above its own chord (lift-off to
  // touch-down, eased as PawTargets eases it) is raised by SwingLift, the
  // extra lift e chosen (bisection) so the swing's highest point is the
  // dog's clearance for the gait.
  for (int side = 0; side < 2; ++side) {
    const bool fore = side == 0;
    const auto& len = proportions.leg_m[side];
    const auto& want = fore ? body.fore_clearance_m : body.hind_clearance_m;
    for (int g = 0; g < kMovingGaits; ++g) {
      const Gait gait = static_cast<Gait>(g + 1);
      double x = 0, y0 = 0, y1 = 0, y = 0;
      LegEnd(len, m.curves_.AnglesRad(gait, fore, false, 0.0), x, y0);
      LegEnd(len, m.curves_.AnglesRad(gait, fore, false, 1.0), x, y1);
      std::array<double, kLiftSamples> lift{};
      for (int i = 0; i < kLiftSamples; ++i) {
        const double u = (i + 1.0) / (kLiftSamples + 1.0), sg = Smoother(u);
        LegEnd(len, m.curves_.AnglesRad(gait, fore, false, u), x, y);
        lift[i] = y - (1 - sg) * y0 - sg * y1;
      }
      auto highest = [&](double e) {
        double h = 0;
        for (int i = 0; i < kLiftSamples; ++i) h = std::max(h, SwingLift(lift[i], (i + 1.0) / (kLiftSamples + 1.0), e));
        return h;
      };
      double lo = kMinExtraLift, hi = kMaxExtraLift;
      for (int it = 0; it < 60; ++it) {
        const double mid = 0.5 * (lo + hi);
        (highest(mid) < want[g] ? lo : hi) = mid;
      }
      m.swing_extra_lift_[side][g] = 0.5 * (lo + hi);
    }
  }
  // Simulate's per-step leg quantities, tabulated once: the stance curve's
  // joint height h(u) = sum l_k cos(a_k(u)) and the thrust's shape.
  for (int side = 0; side < 2; ++side) {
    const bool fore = side == 0;
    const auto& len = proportions.leg_m[side];
    for (int g = 0; g < kMovingGaits; ++g) {
      const Gait gait = static_cast<Gait>(g + 1);
      const double f = m.curves_.SwingFraction(gait, fore);
      m.stance_height_m_[side][g] = UnitTable::Of([&](double u, double& h, double& dh) {
        const auto angle = m.curves_.AnglesRad(gait, fore, true, u);
        h = dh = 0;
        for (int k = 0; k < kLegSegments; ++k) {
          h += len[k] * std::cos(angle[k]);
          dh -= len[k] * std::sin(angle[k]) * m.curves_.Curve(gait, fore, k).Slope(f + (1 - f) * u) * (1 - f);
        }
      });
    }
  }
  m.thrust_shape_ = UnitTable::Of([](double u, double& s, double& ds) {
    const double sn = std::sin(std::numbers::pi * u);
    s = 2 * sn * sn;
    ds = 2 * std::numbers::pi * std::sin(2 * std::numbers::pi * u);
  });
  m.max_middle_rad_ = {body.max_elbow_deg * kDeg, body.max_stifle_deg * kDeg};
  // The stand's shoulder angle puts the blade at its rest slope on the trunk
  // at its rest pitch, with the humerus at the stand pose's angle.
  m.blade_rest_rad_ = proportions.scapula_deg * kDeg;
  m.stand_shoulder_rad_ = std::numbers::pi - (m.blade_rest_rad_ + m.rest_pitch_rad_ - body.stand_deg[0][0] * kDeg);
  for (int g = 0; g < kMovingGaits; ++g) {
    double most = 0;
    for (int i = 0; i <= kLiftSamples; ++i) {
      for (bool stance : {false, true}) {
        most = std::max(most, m.curves_.ShoulderRad(static_cast<Gait>(g + 1), stance, i / double(kLiftSamples)));
      }
    }
    m.most_shoulder_rad_[g] = most;
  }
  m.blade_below_pivot_m_ = Length(m.skeleton_.joints[m.joints_.leg[0][0]].offset_m);
  m.pivot_above_j0_m_ = world[m.joints_.scapula[0]].y - world[m.joints_.leg[0][0]].y;
  m.pivot_ahead_of_j0_m_ = world[m.joints_.scapula[0]].x - world[m.joints_.leg[0][0]].x;
  // The trunk's chord: hip joints to shoulder joints at the stand heights.
  const double dx = m.j0_rest_m_[0].x - m.j0_rest_m_[2].x;
  m.chord_rest_rad_ = std::atan2(m.rest_shoulder_y_m_ - m.rest_hip_y_m_, dx);
  m.chord_m_ = std::hypot(dx, m.rest_shoulder_y_m_ - m.rest_hip_y_m_);
  m.com_from_hip_m_ = body.weight_on_fore * m.chord_m_;
  return m;
}

std::array<double, 3> DogModel::SpineBends(double arch_rad) const {
  const auto& w = body_.spine_bend_share;
  const double sum = std::max(1e-9, w[0] + w[1] + w[2]);
  return {-arch_rad * w[0] / sum, -arch_rad * w[1] / sum, -arch_rad * w[2] / sum};
}

double DogModel::PelvisAngle(double rise_m, const std::array<double, 3>& bend_rad) const {
  // Shoulder joint relative to the hips with the pelvis level: the spine's
  // four offsets, each turned by the bends before it, then the scapula's
  // (its top, then the blade at its rest slope).
  const DogJoints& J = joints_;
  const int chain[] = {J.lumbar, J.spine, J.thorax, J.withers, J.scapula[0], J.leg[0][0]};
  double angle = 0, vx = 0, vy = 0;
  for (int k = 0; k < 6; ++k) {
    const Vec3& o = skeleton_.joints[chain[k]].offset_m;
    vx += std::cos(angle) * o.x - std::sin(angle) * o.y;
    vy += std::sin(angle) * o.x + std::cos(angle) * o.y;
    if (k < 3) angle += bend_rad[k];
  }
  const double len = std::hypot(vx, vy);
  return std::asin(std::clamp(rise_m / len, -0.8, 0.8)) - std::atan2(vy, vx);
}

double DogModel::PoseBack(const Trunk& trunk, double hip_y, double shoulder_y,
                          std::array<double, kMaxDogJoints>& local) const {
  const DogJoints& J = joints_;
  const auto spine = J.spine_bend();
  const double pelvis = PelvisAngle(shoulder_y - hip_y, trunk.bend_rad);
  for (int k = 0; k < 3; ++k) local[spine[k]] = trunk.bend_rad[k];
  local[J.pelvis] = pelvis;
  if (trunk.hip_ride == 0 && trunk.shoulder_ride == 0) return hip_y;
  // The girdles ride their legs (TrunkPose) while the mid-back (the `spine`
  // joint) stays where the rigid trunk puts it (docs/motion.md, "Girdles"):
  // the pelvis turns by p and the back bends by k more, shared by its three
  // joints as the arch is (spine_bend_share). A turn d at a joint raises a
  // point ahead of it by d times the point's forward distance from it, so
  // (p, k) solve two linear equations: the mid-back rises -hip_ride over the
  // hips, the shoulder joint shoulder_ride - hip_ride.
  auto forward = [&](double angle, int joint) {
    const Vec3& o = skeleton_.joints[joint].offset_m;
    return std::cos(angle) * o.x - std::sin(angle) * o.y;
  };
  const double a0 = pelvis + trunk.bend_rad[0], a1 = a0 + trunk.bend_rad[1], a2 = a1 + trunk.bend_rad[2];
  const double to_lumbar = forward(pelvis, J.lumbar), to_spine = forward(a0, J.spine);
  const double thorax_to_j0 = forward(a2, J.withers) + forward(a2, J.scapula[0]) + forward(a2, J.leg[0][0]);
  const double spine_to_j0 = forward(a1, J.thorax) + thorax_to_j0;
  const double lumbar_to_j0 = to_spine + spine_to_j0;
  const std::array<double, 3> w = SpineBends(-1.0);  // the arch's shares, summing to 1
  const double m11 = to_lumbar + to_spine, m12 = w[0] * to_spine;
  const double m21 = to_lumbar + lumbar_to_j0,
               m22 = w[0] * lumbar_to_j0 + w[1] * spine_to_j0 + w[2] * thorax_to_j0;
  const double det = m11 * m22 - m12 * m21;
  if (!(std::fabs(det) > 1e-6)) return hip_y;
  const double r1 = -trunk.hip_ride, r2 = trunk.shoulder_ride - trunk.hip_ride;
  const double p = (r1 * m22 - m12 * r2) / det, k = (m11 * r2 - m21 * r1) / det;
  local[J.pelvis] = pelvis + p;
  for (int j = 0; j < 3; ++j) local[spine[j]] += k * w[j];
  return hip_y + trunk.hip_ride;
}

DogModel::LegCurvePose DogModel::CurvePose(const GaitSampler& gait, int leg, const LegState& s,
                                           double time_s) const {
  const bool fore = IsFore(static_cast<Leg>(leg));
  LegCurvePose p;
  p.prev = Previous(gait, leg, s);
  p.angle = curves_.AnglesRad(s.curve_gait, fore, s.stance, s.u);
  if (fore) p.shoulder = ShoulderAt(s.curve_gait, s.stance, s.u);
  if (fore) p.most_shoulder = MostShoulder(s.curve_gait);
  const bool finite = Finite(s.segment_end_s) && Finite(s.segment_start_s) &&
                      s.segment_end_s > s.segment_start_s;
  const double b = finite ? s.u
                   : Finite(s.segment_start_s)
                       ? std::clamp((time_s - s.segment_start_s) / body_.stand_blend_s, 0.0, 1.0)
                       : 1.0;
  const bool has_prev = p.prev.segment_start_s < s.segment_start_s;
  if (has_prev && (p.prev.curve_gait != s.curve_gait || p.prev.stance == s.stance)) {
    // The curves changed at this segment's start: ease from where the previous
    // segment ended into this segment's curve.
    const auto from = curves_.AnglesRad(p.prev.curve_gait, fore, p.prev.stance, 1.0);
    const auto to0 = curves_.AnglesRad(s.curve_gait, fore, s.stance, 0.0);
    const double w = 1 - Smoother(b);
    for (int k = 0; k < kLegSegments; ++k) p.angle[k] += w * (from[k] - to0[k]);
    if (fore) {
      p.shoulder += w * (ShoulderAt(p.prev.curve_gait, p.prev.stance, 1.0) -
                         ShoulderAt(s.curve_gait, s.stance, 0.0));
      p.most_shoulder += w * (MostShoulder(p.prev.curve_gait) - MostShoulder(s.curve_gait));
    }
  }
  if (fore) {
    p.most_shoulder = std::max(p.most_shoulder, p.shoulder);
    p.most_span = LinkSpan(p.most_shoulder);
    p.fore_reach = kReachSlack * (p.most_span + proportions_.leg_m[0][2]);
  }
  LegEnd(proportions_.leg_m[fore ? 0 : 1], p.angle, p.rx, p.ry);
  return p;
}

double DogModel::PawX(const GaitSampler& gait, const SpeedCurve& speed, int leg,
                      const LegState& stance, double* chain_end_s) const {
  // A stance that follows a stance (a stop cutting a step short) keeps the paw
  // where the first of them planted it.
  LegState first, last;
  StanceChain(gait, leg, stance, first, last);
  const double end_s = ChainEndS(speed, first, last);
  if (chain_end_s != nullptr) *chain_end_s = end_s;
  const double d0 = ClampedDistance(speed, first.segment_start_s);
  const double travel = ClampedDistance(speed, end_s) - d0;
  double mid = stand_paw_x_m_[leg];
  if (first.curve_gait != Gait::kStand) {
    const int g = static_cast<int>(first.curve_gait) - 1;
    // Centre the sweep where the filmed stance centres it; a sweep longer
    // than the filmed one is centred closer under j0, where the leg reaches
    // furthest both ways.
    mid = mid_stance_paw_x_m_[leg][g] * stance_sweep_m_[leg][g] /
          std::max(stance_sweep_m_[leg][g], std::fabs(travel));
  }
  // The gait engine caps every stance's travel within the leg's reach
  // (GaitParams::max_stance_travel_m, derived from the legs), so the paw
  // stays where it landed.
  return d0 + j0_rest_m_[leg].x + mid + 0.5 * travel;
}

double DogModel::ChainEndS(const SpeedCurve& speed, const LegState& first, const LegState& last) {
  if (Finite(last.segment_end_s)) return last.segment_end_s;
  // A stand that never ends: the body stops moving at the script's last key.
  const double last_key_s = speed.keys().empty() ? 0.0 : speed.keys().back().time_s;
  return std::max(Finite(first.segment_start_s) ? first.segment_start_s : 0.0, last_key_s);
}

void DogModel::StanceChain(const GaitSampler& gait, int leg, const LegState& stance,
                           LegState& first, LegState& last) const {
  first = stance;
  for (int guard = 0; guard < 16; ++guard) {
    const LegState p = Previous(gait, leg, first);
    if (!(p.segment_start_s < first.segment_start_s) || !p.stance) break;
    first = p;
  }
  last = stance;
  for (int guard = 0; guard < 16 && Finite(last.segment_end_s); ++guard) {
    const LegState n = gait.LegAt(leg, last.segment_end_s + kLookBackS);
    if (!n.stance || !(n.segment_start_s > last.segment_start_s)) break;
    last = n;
  }
}

void DogModel::PawTargets(const GaitSampler& gait, const SpeedCurve& speed,
                          const GaitSample& sample, double dist, double time_s,
                          const std::array<LegCurvePose, kLegCount>& legs,
                          LegTargets& out) const {
  // Paw targets: planted for stance, carried from plant to plant in swing.
  for (int leg = 0; leg < kLegCount; ++leg) {
    const LegState& s = sample.legs[leg];
    const LegCurvePose& p = legs[leg];
    const bool fore = IsFore(static_cast<Leg>(leg));
    const double j0x = j0_rest_m_[leg].x;
    if (s.stance) {
      double chain_end_s = 0;
      out.x[leg] = PawX(gait, speed, leg, s, &chain_end_s);
      out.y[leg] = 0;
      out.end_s[leg] = std::max(time_s, chain_end_s);
      continue;
    }
    // Curve paw path at the swing's ends (blend done at u = 1, started at u = 0).
    const auto& len = proportions_.leg_m[fore ? 0 : 1];
    double r0x = 0, r0y = 0, r1x = 0, r1y = 0;
    {
        const auto a0 = p.prev.segment_start_s < s.segment_start_s &&
                              (p.prev.curve_gait != s.curve_gait || p.prev.stance == s.stance)
                          ? curves_.AnglesRad(p.prev.curve_gait, fore, p.prev.stance, 1.0)
                          : curves_.AnglesRad(s.curve_gait, fore, false, 0.0);
      LegEnd(len, a0, r0x, r0y);
      LegEnd(len, curves_.AnglesRad(s.curve_gait, fore, false, 1.0), r1x, r1y);
    }
    const double start_x = p.prev.stance && p.prev.segment_start_s < s.segment_start_s
                               ? PawX(gait, speed, leg, p.prev)
                               : ClampedDistance(speed, s.segment_start_s) + j0x + r0x;
    LegState next = gait.LegAt(leg, s.segment_end_s);
    if (!next.stance) next = gait.LegAt(leg, s.segment_end_s + kLookBackS);
    const double d_end = speed.DistanceAt(s.segment_end_s);
    double next_end_s = s.segment_end_s;
    const double end_x = next.stance ? PawX(gait, speed, leg, next, &next_end_s) : d_end + j0x + r1x;
    out.end_s[leg] = std::max(s.segment_end_s, next_end_s);
    out.swing_start_x[leg] = start_x;
    out.swing_end_x[leg] = end_x;
    // The curve's paw path relative to j0 splits into its chord (lift-off to
    // touch-down) and its bulge about the chord. The chord is replaced by the
    // one between the plants (each relative to j0 at its time); the bulge is
    // kept, and shrunk when the plants are further apart than the filmed
    // chord, so a long stride does not swing the paw out of reach.
    const double start_rel = start_x - ClampedDistance(speed, s.segment_start_s) - j0x;
    const double end_rel = end_x - d_end - j0x;
    const double sg = Smoother(s.u);
    const double curve_chord = std::fabs(r1x - r0x), chord = std::fabs(end_rel - start_rel);
    const double bulge_scale = chord > curve_chord ? std::max(kMinBulge, curve_chord / chord) : 1.0;
    const double bulge = p.rx - (r0x + (r1x - r0x) * sg);
    out.x[leg] = dist + j0x + start_rel + (end_rel - start_rel) * sg + bulge_scale * bulge;
    // Height: the curve's lift above its own chord, scaled so the swing's
    // highest point is the dog's clearance for the gait (BodyParams
    // fore/hind_clearance_m); the IK flexes the leg to carry the paw there.
    const double extra =
        s.curve_gait == Gait::kStand ? 0.0
                                     : swing_extra_lift_[fore ? 0 : 1][static_cast<int>(s.curve_gait) - 1];
    const double lift = p.ry - (1 - sg) * r0y - sg * r1y;
    out.y[leg] = std::max(0.0, SwingLift(lift, s.u, extra));
    out.curve_lift[leg] = std::max(0.0, lift);
  }

}

DogModel::Trunk DogModel::TrunkPose(const GaitSampler&, const SpeedCurve& speed,
                                    const GaitSample& sample, double dist,
                                    const BodyState& state,
                                    const std::array<LegCurvePose, kLegCount>& legs,
                                    const LegTargets& targets) const {
  Trunk trunk;
  // Heights of the hip and shoulder joints from the integrated rigid body.
  const double sp = std::sin(state.pitch_rad);
  trunk.hip_y = state.com_y_m - com_from_hip_m_ * sp;
  trunk.shoulder_y = state.com_y_m + (chord_m_ - com_from_hip_m_) * sp;
  // Spine arch from how far the curves gather the paws under the body.
  double fore_x = 0, hind_x = 0;
  for (int leg = 0; leg < kLegCount; ++leg) {
    (IsFore(static_cast<Leg>(leg)) ? fore_x : hind_x) += 0.5 * legs[leg].rx;
  }
  const double stand_gather = 0.5 * (stand_paw_x_m_[2] + stand_paw_x_m_[3]) -
                              0.5 * (stand_paw_x_m_[0] + stand_paw_x_m_[1]);
  const double max_arch = body_.max_arch_deg * kDeg;
  const double arch = std::clamp(
      body_.arch_per_gather_deg_per_m * kDeg * (hind_x - fore_x - stand_gather), -max_arch, max_arch);
  trunk.bend_rad = SpineBends(arch);

  // Each girdle rides on its stance legs (docs/motion.md, "Girdles"): as a
  // planted leg's curve shortens from the chord between its filmed lengths
  // at touch-down and lift-off (the real leg's compression under load), its
  // joint sinks with it by the dog's share for the gait, windowed by
  // sin^2(pi u) so the ride starts and ends at rest with no kink; a girdle
  // with both legs down takes both.
  for (int leg = 0; leg < kLegCount; ++leg) {
    const LegState& s = sample.legs[leg];
    if (!s.stance || s.curve_gait == Gait::kStand || !Finite(s.segment_end_s)) continue;
    const int side = IsFore(static_cast<Leg>(leg)) ? 0 : 1;
    const auto& ends = stance_leg_m_[side][static_cast<int>(s.curve_gait) - 1];
    const double u = std::clamp(s.u, 0.0, 1.0), w = std::sin(std::numbers::pi * u);
    const double shortening =
        std::hypot(legs[leg].rx, legs[leg].ry) - ((1 - u) * ends[0] + u * ends[1]);
    const int g = static_cast<int>(s.curve_gait) - 1;
    const double share = side == 0 ? body_.fore_girdle_ride[g] : body_.hind_girdle_ride[g];
    (side == 0 ? trunk.shoulder_ride : trunk.hip_ride) += share * w * w * shortening;
  }

  // Lower the trunk where a planted paw would be out of reach: each leg
  // limits the height of its j0 over the ground (a fore leg's from its
  // blade's pivot, fixed on the thorax); a swing leg eases from the limit of
  // the plant it left to the limit of the plant it is heading for.
  double shoulder_limit = 1e3, hip_limit = 1e3;
  for (int leg = 0; leg < kLegCount; ++leg) {
    const bool fore = IsFore(static_cast<Leg>(leg));
    const auto& len = proportions_.leg_m[fore ? 0 : 1];
    const LegState& s = sample.legs[leg];
    const double hind_reach = kReachSlack * (LimitedSpan(len[0], len[1], max_middle_rad_[1]) + len[2]);
    // A fore leg reaches from its blade's pivot, pivot_above_j0_m_ over the
    // shoulder joint at rest, as far as its most open shoulder lets it.
    const double reach = fore ? legs[leg].fore_reach : hind_reach;
    auto limit = [&](double dx) {
      return std::sqrt(std::max(0.0, reach * reach - dx * dx)) - (fore ? pivot_above_j0_m_ : 0.0);
    };
    const double j0x = j0_rest_m_[leg].x + (fore ? pivot_ahead_of_j0_m_ : 0.0);
    const double sg = Smoother(s.u);
    double lim = 0;
    if (s.stance) {
      lim = std::min(limit(targets.x[leg] - (dist + j0x)),
                     limit(targets.x[leg] - (ClampedDistance(speed, targets.end_s[leg]) + j0x)));
    } else {
      const double lim_lo = limit(targets.swing_start_x[leg] - (ClampedDistance(speed, s.segment_start_s) + j0x));
      const double lim_td = std::min(
          limit(targets.swing_end_x[leg] - (speed.DistanceAt(s.segment_end_s) + j0x)),
          limit(targets.swing_end_x[leg] - (ClampedDistance(speed, targets.end_s[leg]) + j0x)));
      lim = std::min(lim_lo + sg * kLimitEaseM, lim_td + (1 - sg) * kLimitEaseM);
    }
    double& l = fore ? shoulder_limit : hip_limit;
    l = std::min(l, lim);
  }
  trunk.shoulder_y = SoftMin(trunk.shoulder_y, shoulder_limit);
  trunk.hip_y = SoftMin(trunk.hip_y, hip_limit);

  return trunk;
}

double DogModel::ShoulderAt(Gait gait, bool stance, double u) const {
  return gait == Gait::kStand ? stand_shoulder_rad_ : curves_.ShoulderRad(gait, stance, u);
}

double DogModel::BladeTurn(double humerus_rad, double shoulder_rad, double withers_rad) const {
  // shoulder = pi - (blade - humerus), the blade's world angle being
  // withers + rest slope + turn.
  return humerus_rad + std::numbers::pi - shoulder_rad - withers_rad - blade_rest_rad_;
}

DogModel::PivotLink DogModel::PivotLinkFor(double shoulder_rad) const {
  // In the humerus's frame the pivot -> elbow vector is r (sin psi, cos psi)
  // + (0, -l1): r the blade below its pivot, l1 the humerus.
  const double r = blade_below_pivot_m_, l1 = proportions_.leg_m[0][0];
  const double x = r * std::sin(shoulder_rad), y = r * std::cos(shoulder_rad) - l1;
  return {std::hypot(x, y), std::atan2(x, -y)};
}

double DogModel::LinkSpan(const PivotLink& link) const {
  return LimitedSpan(link.length_m, proportions_.leg_m[0][1],
                     std::min(std::numbers::pi, max_middle_rad_[0] + link.ahead_rad));
}

double DogModel::LinkSpan(double shoulder_rad) const { return LinkSpan(PivotLinkFor(shoulder_rad)); }

void DogModel::LegsIk(const std::array<LegCurvePose, kLegCount>& legs, const LegTargets& targets,
                      MotionFrame& out) const {
  auto& local = out.local_angle_rad;
  for (int leg = 0; leg < kLegCount; ++leg) {
    const bool fore = IsFore(static_cast<Leg>(leg));
    const auto& idx = joints_.leg[leg];
    LegIkInput in;
    in.j0_x = out.world_m[idx[0]].x;
    in.j0_y = out.world_m[idx[0]].y;
    in.target_x = targets.x[leg];
    in.target_y = targets.y[leg];
    in.length_m = proportions_.leg_m[fore ? 0 : 1];
    in.curve_rad = legs[leg].angle;
    in.bend = fore ? 1 : -1;
    in.max_included_rad = max_middle_rad_[fore ? 0 : 1];
    LegIkResult r;
    if (!fore) r = SolveLegIk(in);
    const int parent = skeleton_.joints[idx[0]].parent;
    double parent_rad = out.world_angle_rad[parent];
    if (fore) {
      // The blade turns on the thorax at its pivot and keeps the curve's
      // shoulder angle against the humerus, so blade and humerus are one
      // rigid link from the pivot to the elbow: the IK solves that link,
      // the radius and the metacarpus from the pivot, and the humerus and
      // blade follow from the link's angle (docs/motion.md, "Scapula").
      const int sc = joints_.scapula[leg];
      const double withers_rad = out.world_angle_rad[skeleton_.joints[sc].parent];
      // Where the paw nears the reach of the held angle, the shoulder opens
      // smoothly toward the gait's largest filmed angle (no further, so it
      // swings no more than the curve does): from 2 cm short of the held
      // link's reach to the reach of the most open one, for the carpus the
      // curve's metacarpus would put under the paw.
      const auto& len = in.length_m;
      const double most = legs[leg].most_shoulder;
      double shoulder = legs[leg].shoulder;
      PivotLink link = PivotLinkFor(shoulder);
      if (most > shoulder) {
        const Vec3& pv = out.world_m[sc];
        const double cx = in.target_x - len[2] * std::sin(in.curve_rad[2]) - pv.x;
        const double cy = in.target_y + len[2] * std::cos(in.curve_rad[2]) - pv.y;
        const double a = LinkSpan(link) - kShoulderOpenM;
        const double b = std::max(a + 1e-3, legs[leg].most_span - 0.25 * kShoulderOpenM);
        const double open = Smoother((std::hypot(cx, cy) - a) / (b - a));
        if (open > 0) {
          shoulder += (most - shoulder) * open;
          link = PivotLinkFor(shoulder);
        }
      }
      in.j0_x = out.world_m[sc].x;
      in.j0_y = out.world_m[sc].y;
      in.length_m[0] = link.length_m;
      in.curve_rad[0] += link.ahead_rad;
      in.max_included_rad = std::min(std::numbers::pi, in.max_included_rad + link.ahead_rad);
      r = SolveLegIk(in);
      r.angle_rad[0] -= link.ahead_rad;
      local[sc] = BladeTurn(r.angle_rad[0], shoulder, withers_rad);
      parent_rad = withers_rad + local[sc];
    }
    out.ik_reached[leg] = r.reached;
    out.ik_short_m[leg] = r.short_m;
    local[idx[0]] = r.angle_rad[0] - parent_rad;
    local[idx[1]] = r.angle_rad[1] - r.angle_rad[0];
    local[idx[2]] = r.angle_rad[2] - r.angle_rad[1];
  }
}

void DogModel::HeadAndTail(const BodyState& state, MotionFrame& out) const {
  const DogJoints& J = joints_;
  auto& local = out.local_angle_rad;
  // Neck: two segments with a crest, turned so the poll rises only
  // (1 - head_steadiness) of what the neck's base rises over its rest height,
  // at the carriage the gait has eased to.
  const double half = 0.5 * proportions_.neck_m;
  const double neck_base_y = out.world_m[J.neck].y;
  const double want = rest_neck_y_m_ + proportions_.neck_m * std::sin(state.neck_carriage_rad) +
                      (1 - body_.head_steadiness) * (neck_base_y - rest_neck_y_m_);
  const double sn = std::clamp((want - neck_base_y) / (2 * half * std::cos(kNeckCrestRad)), -0.95, 0.95);
  const double neck_world = std::asin(sn);
  local[J.neck] = neck_world + kNeckCrestRad - out.world_angle_rad[J.withers];
  local[J.neck_mid] = -2 * kNeckCrestRad;
  local[J.head] = body_.skull_deg * kDeg + state.nod_rad - (neck_world - kNeckCrestRad);
  // Tail: carriage and curl plus each segment's integrated bend (+ = droop).
  for (int k = 0; k < kTailSegments; ++k) {
    const double rest = k == 0 ? state.tail_carriage_rad : body_.tail_curl_deg * kDeg;
    local[J.tail[k]] = rest + state.tail_rad[k];
  }
}

void DogModel::Evaluate(const GaitSampler& gait, const SpeedCurve& speed, const BodyTrack& track,
                        double time_s, MotionFrame& out) const {
  // 1. Leg curves.
  GaitSample sample;
  sample.time_s = time_s;
  for (int leg = 0; leg < kLegCount; ++leg) sample.legs[leg] = gait.LegAt(leg, time_s);
  const double dist = speed.DistanceAt(time_s);
  std::array<LegCurvePose, kLegCount> legs;
  for (int leg = 0; leg < kLegCount; ++leg) legs[leg] = CurvePose(gait, leg, sample.legs[leg], time_s);
  // 2. Paw targets.
  LegTargets targets;
  PawTargets(gait, speed, sample, dist, time_s, legs, targets);
  for (int leg = 0; leg < kLegCount; ++leg) out.paw_planted[leg] = sample.legs[leg].stance;
  // 3. Trunk.
  const BodyState state = TrackAt(gait, speed, track, time_s);
  const Trunk trunk = TrunkPose(gait, speed, sample, dist, state, legs, targets);
  const DogJoints& J = joints_;
  auto& local = out.local_angle_rad;
  local.fill(0);
  out.root_m = {dist, PoseBack(trunk, trunk.hip_y, trunk.shoulder_y, local), 0};
  const auto spine = J.spine_bend();
  double withers_rad = local[J.pelvis];
  for (int k = 0; k < 3; ++k) withers_rad += local[spine[k]];
  // The blades keep the curves' shoulder angle against the curves' humerus
  // until the IK poses it (LegsIk).
  for (int f = 0; f < 2; ++f) local[J.scapula[f]] = BladeTurn(legs[f].angle[0], legs[f].shoulder, withers_rad);
  ForwardKinematics(skeleton_, out.root_m, local, out.world_m, out.world_angle_rad);
  // The reach limit above places the joints at rest; pitch and spine bend move
  // them. Lower each end of the trunk once more where a planted paw is still
  // out of its leg's reach from where its joint (a fore leg's: its blade's
  // pivot) now is.
  {
    double shoulder_drop = 0, hip_drop = 0;
    for (int leg = 0; leg < kLegCount; ++leg) {
      const LegState& s = sample.legs[leg];
      const bool fore = IsFore(static_cast<Leg>(leg));
      const auto& len = proportions_.leg_m[fore ? 0 : 1];
      // A hind leg reaches from its hip; a fore leg from its blade's pivot,
      // fixed on the thorax, as far as its most open shoulder lets it.
      const double reach = fore ? legs[leg].fore_reach
                                : kReachSlack * (LimitedSpan(len[0], len[1], max_middle_rad_[1]) + len[2]);
      const Vec3& j0 = out.world_m[fore ? J.scapula[leg] : joints_.leg[leg][0]];
      auto room = [&](double dx) { return std::sqrt(std::max(0.0, reach * reach - dx * dx)); };
      const double ahead_end = ClampedDistance(speed, targets.end_s[leg]) - dist;
      double allowed = 0;
      if (s.stance) {
        allowed = std::min(room(j0.x - targets.x[leg]), room(j0.x + ahead_end - targets.x[leg]));
      } else {
        // A swing leg eases from the limit of the plant it left to that of
        // the plant it is heading for, as in TrunkPose: no jump at either end.
        const double sg = Smoother(s.u);
        const double dx_lo = j0.x + (ClampedDistance(speed, s.segment_start_s) - dist) - targets.swing_start_x[leg];
        const double dx_td = j0.x + (ClampedDistance(speed, s.segment_end_s) - dist) - targets.swing_end_x[leg];
        allowed = std::min(room(dx_lo) + sg * kLimitEaseM,
                           std::min(room(dx_td), room(j0.x + ahead_end - targets.swing_end_x[leg])) +
                               (1 - sg) * kLimitEaseM);
      }
      double& drop = fore ? shoulder_drop : hip_drop;
      drop = std::max(drop, j0.y - SoftMin(j0.y, allowed));
    }
    if (shoulder_drop > 0 || hip_drop > 0) {
      const double hip_y = trunk.hip_y - hip_drop, shoulder_y = trunk.shoulder_y - shoulder_drop;
      out.root_m = {dist, PoseBack(trunk, hip_y, shoulder_y, local), 0};
      ForwardKinematics(skeleton_, out.root_m, local, out.world_m, out.world_angle_rad);
    }
  }
  // A swing paw is lifted to the clearance by folding its leg, and a leg
  // folds only so far: the paw stays kMinSwingDrop of the leg's length below
  // the joint it hangs from (a smooth minimum), so where the trunk is low (a
  // crouch while changing gait) the paw is lifted less, never less than the
  // fitted curve lifts it.
  for (int leg = 0; leg < kLegCount; ++leg) {
    if (sample.legs[leg].stance) continue;
    const auto& len = proportions_.leg_m[IsFore(static_cast<Leg>(leg)) ? 0 : 1];
    const double ceiling = out.world_m[J.leg[leg][0]].y - kMinSwingDrop * (len[0] + len[1] + len[2]);
    targets.y[leg] = std::max(targets.curve_lift[leg], SoftMin(targets.y[leg], ceiling));
  }
  // 4. Leg IK, 5. head and tail, 6. forward kinematics.
  LegsIk(legs, targets, out);
  HeadAndTail(state, out);
  ForwardKinematics(skeleton_, out.root_m, local, out.world_m, out.world_angle_rad);
}

BodyTrack DogModel::Simulate(const GaitSampler& gait, const SpeedCurve& speed, double end_s) const {
  static std::atomic<uint64_t> next_id{1};
  BodyTrack track;
  track.id_ = next_id.fetch_add(1, std::memory_order_relaxed);
  track.sample_s_ = GaitTimeline::kStepS * BodyTrack::kStepsPerSample;
  track.samples_ = static_cast<long long>(std::ceil(std::max(0.0, end_s) / track.sample_s_)) + 2;
  track.checkpoints_.reserve(
      static_cast<size_t>(track.samples_ / BodyTrack::kSamplesPerWindow + 1));
  // The state at rest before the settling steps (Integrate, kSettleS).
  BodyTrack::Checkpoint state;
  state.step = -static_cast<long long>(kSettleS / GaitTimeline::kStepS);
  state.y = rest_hip_y_m_ + com_from_hip_m_ * std::sin(chord_rest_rad_);
  state.th = chord_rest_rad_;
  state.neck_c = body_.neck_deg[0] * kDeg;
  state.tail_c = body_.tail_carriage_deg[0] * kDeg;
  state.pitch_sin = std::sin(state.th);
  state.pitch_cos = std::cos(state.th);
  state.tail_c_sin = std::sin(state.tail_c);
  state.tail_c_cos = std::cos(state.tail_c);
  Integrate(gait, speed, state, 0, track.samples_ - 1, nullptr, &track.checkpoints_);
  return track;
}

void DogModel::Integrate(const GaitSampler& gait, const SpeedCurve& speed,
                         BodyTrack::Checkpoint& state, long long first_sample,
                         long long last_sample, float* out,
                         std::vector<BodyTrack::Checkpoint>* checkpoints) const {
  // docs/motion.md, "Trunk": per unit mass, a rigid trunk (centre of mass on
  // the hip -> shoulder chord, weight_on_fore of the way forward) on four legs,
  // each a spring about its stand length with a feed-forward thrust that
  // delivers its share of the weight over its stance.
  const double dt = GaitTimeline::kStepS;

  const double a = com_from_hip_m_, b = chord_m_ - a;
  const double inertia = body_.pitch_gyration_m * body_.pitch_gyration_m, inv_inertia = 1 / inertia;
  std::array<double, kLegCount> weight{}, k{}, c{}, min_leg{};
  for (int leg = 0; leg < kLegCount; ++leg) {
    const bool fore = IsFore(static_cast<Leg>(leg));
    const auto& len = proportions_.leg_m[fore ? 0 : 1];
    weight[leg] = 0.5 * kGravity * (fore ? body_.weight_on_fore : 1 - body_.weight_on_fore);
    k[leg] = body_.leg_stiffness * 2 * weight[leg] / (len[0] + len[1] + len[2]);
    c[leg] = 2 * body_.leg_damping * std::sqrt(k[leg] * 2 * weight[leg] / kGravity);
    min_leg[leg] = kMinLegShare * (len[0] + len[1] + len[2]);
  }
  const double wn_pitch = 2 * std::numbers::pi * body_.pitch_hold_hz;
  const double wn_height = 2 * std::numbers::pi * body_.height_hold_hz;
  const double wn_nod = 2 * std::numbers::pi * body_.nod_hz;
  const double wn_tail = 2 * std::numbers::pi * body_.tail_hz;
  const double wc = 1.0 / body_.carriage_s;
  const double head_r = std::max(0.02, 0.5 * proportions_.muzzle_m);
  const double tail_seg = std::max(0.01, proportions_.tail_segment_m);

  using Support = BodyTrack::Support;
  // The state, in locals for the loop (written back at the end).
  std::array<Support, kLegCount> sup = state.support;

  // State: rigid trunk, nod, tail bends, carriage followers (value, rate).
  double y = state.y, vy = state.vy, th = state.th, w = state.w;
  const double y_rest = rest_hip_y_m_ + a * std::sin(chord_rest_rad_);
  double nod = state.nod, nod_v = state.nod_v;
  std::array<double, kTailSegments> tail = state.tail, tail_v = state.tail_v;
  auto carriage_index = [](Gait g) { return g == Gait::kTrot ? 1 : g == Gait::kGallop ? 2 : 0; };
  double neck_c = state.neck_c, neck_cv = state.neck_cv;
  double tail_c = state.tail_c, tail_cv = state.tail_cv;
  // The pitch's and tail carriage's sines and cosines, turned step by step and
  // set afresh every sample's worth of steps, so round-off cannot build up.
  TurningAngle pitch(state.pitch_sin, state.pitch_cos), tail_carriage(state.tail_c_sin, state.tail_c_cos);
  auto save = [&](long long n) {
    state.step = n;
    state.y = y, state.vy = vy, state.th = th, state.w = w, state.nod = nod, state.nod_v = nod_v;
    state.tail = tail, state.tail_v = tail_v;
    state.neck_c = neck_c, state.neck_cv = neck_cv, state.tail_c = tail_c, state.tail_cv = tail_cv;
    state.pitch_sin = pitch.sin(), state.pitch_cos = pitch.cos();
    state.tail_c_sin = tail_carriage.sin(), state.tail_c_cos = tail_carriage.cos();
    state.support = sup;
  };
  // The body settles on its legs as they are at t = 0 for kSettleS first
  // (Simulate starts the state kSettleS before t = 0), so a script that
  // starts standing starts at rest.
  for (long long n = state.step;; ++n) {
    const double t = static_cast<double>(std::max(0LL, n)) * dt;
    if (n % BodyTrack::kStepsPerSample == 0) {
      pitch.Set(th);
      tail_carriage.Set(tail_c);
    }
    if (n >= 0 && n % BodyTrack::kStepsPerSample == 0) {
      const long long sample = n / BodyTrack::kStepsPerSample;
      if (checkpoints != nullptr && sample % BodyTrack::kSamplesPerWindow == 0) {
        save(n);
        checkpoints->push_back(state);
      }
      if (out != nullptr && sample >= first_sample) {
        const float v[BodyTrack::kChannels * 2] = {
            static_cast<float>(y), static_cast<float>(th), static_cast<float>(nod),
            static_cast<float>(tail[0]), static_cast<float>(tail[1]), static_cast<float>(tail[2]),
            static_cast<float>(tail[3]), static_cast<float>(tail[4]), static_cast<float>(neck_c),
            static_cast<float>(tail_c),
            static_cast<float>(vy), static_cast<float>(w), static_cast<float>(nod_v),
            static_cast<float>(tail_v[0]), static_cast<float>(tail_v[1]), static_cast<float>(tail_v[2]),
            static_cast<float>(tail_v[3]), static_cast<float>(tail_v[4]), static_cast<float>(neck_cv),
            static_cast<float>(tail_cv)};
        static_assert(BodyTrack::kChannels == 10, "the sample layout above lists every channel");
        std::copy(v, v + BodyTrack::kChannels * 2,
                  out + (sample - first_sample) * 2 * BodyTrack::kChannels);
      }
      if (sample >= last_sample) {
        save(n);
        return;
      }
    }
    const double dist = speed.DistanceAt(t);
    const double st = pitch.sin(), ct = pitch.cos();
    const double x_hip = dist + j0_rest_m_[2].x;
    const double x_c = x_hip + a * ct;
    const double y_hip = y - a * st, y_sh = y + b * st;
    const double vy_hip = vy - a * ct * w, vy_sh = vy + b * ct * w;
    const double x_pivot = x_c - body_.pivot_above_com_m * st, y_pivot = y + body_.pivot_above_com_m * ct;
    const double inv_gy = 1 / std::max(0.05, y_pivot);  // the pivot's height over the paws
    double fy = 0, tau = 0, support = 0;
    for (int leg = 0; leg < kLegCount; ++leg) {
      Support& p = sup[leg];
      if (!p.valid || (p.finite && t >= p.s.segment_end_s)) {
        p.s = gait.LegAt(leg, t);
        p.valid = true;
        p.finite = Finite(p.s.segment_end_s) && Finite(p.s.segment_start_s);
        p.stand = p.s.curve_gait == Gait::kStand;
        const LegState prev = Previous(gait, leg, p.s);
        p.has_prev = prev.segment_start_s < p.s.segment_start_s;
        p.down_before = p.has_prev && prev.stance;
        p.down_after = p.finite && gait.LegAt(leg, p.s.segment_end_s + kLookBackS).stance;
        if (p.s.stance) {
          p.paw_x = PawX(gait, speed, leg, p.s);
          const double len = p.finite ? p.s.segment_end_s - p.s.segment_start_s : 0;
          const double swing = p.has_prev && !prev.stance ? prev.segment_end_s - prev.segment_start_s : 0;
          p.duty = p.finite && len > 0 ? len / (len + swing) : 1;
          if (!p.stand) {
            p.inv_len = p.finite ? 1 / len : 0;
            p.thrust_gain = weight[leg] / p.duty;
            p.side = IsFore(static_cast<Leg>(leg)) ? 0 : 1;
            p.height_gait = static_cast<int>(p.s.curve_gait) - 1;
          }
        }
      }
      if (!p.s.stance) continue;
      const bool fore = IsFore(static_cast<Leg>(leg));
      const double yj = fore ? y_sh : y_hip, vyj = fore ? vy_sh : vy_hip;
      // The leg servos its joint's height toward the filmed leg's (a stand:
      // the stand pose's) through a spring and damper, on top of a
      // feed-forward thrust that delivers its share of the weight.
      double thrust = 0, load = 1, rest = fore ? rest_shoulder_y_m_ : rest_hip_y_m_;
      if (n < 0) {
        // Settling before t = 0: each paw down carries its share of the weight.
        thrust = weight[leg];
        if (!p.stand) {
          double rx = 0, ry = 0;
          LegEnd(proportions_.leg_m[fore ? 0 : 1], curves_.AnglesRad(p.s.curve_gait, fore, true, p.s.u), rx, ry);
          rest = -ry;
        }
      } else if (p.stand) {
        const double in = p.has_prev && !p.down_before
                              ? Smoother((t - p.s.segment_start_s) / body_.stand_blend_s) : 1.0;
        const double out = p.finite && !p.down_after
                               ? Smoother((p.s.segment_end_s - t) / body_.stand_blend_s) : 1.0;
        load = std::min(in, out);
        thrust = weight[leg] * load;
      } else {
        const double u = p.finite ? std::clamp((t - p.s.segment_start_s) * p.inv_len, 0.0, 1.0) : 0.0;
        load = Smoother(std::min(p.down_before ? 1.0 : u, p.down_after ? 1.0 : 1 - u) / kLoadShare);
        thrust = p.thrust_gain * thrust_shape_.At(u);
        // The filmed joint height is already loaded as the real dog's was.
        rest = stance_height_m_[p.side][p.height_gait].At(u);
      }
      double f = std::max(0.0, thrust + load * (k[leg] * (rest - yj) - c[leg] * vyj));
      if (yj < min_leg[leg]) f += 10 * k[leg] * (min_leg[leg] - yj);
      support += load;
      // The ground force points from the paw at the virtual pivot above the
      // centre of mass (docs/motion.md, "Trunk"), not along the leg.
      // f is the force's vertical part; its horizontal part follows from the direction.
      const double fx_leg = f * std::clamp((x_pivot - p.paw_x) * inv_gy, -1.0, 1.0), fy_leg = f;
      fy += fy_leg;
      tau += (x_pivot - x_c) * fy_leg - (y_pivot - y) * fx_leg;
    }
    // Posture: while paws are down the legs servo the trunk's pitch back to
    // its stand angle (the hips' and shoulders' torques); in flight nothing does.
    // The same servo holds the trunk's height and damps its vertical speed,
    // so the open-loop thrusts cannot drift it away stride by stride.
    const double hold = std::min(1.0, 0.5 * support);
    tau -= hold * inertia * (wn_pitch * wn_pitch * (th - chord_rest_rad_) + 2 * wn_pitch * w);
    fy += hold * (wn_height * wn_height * (y_rest - y) - 2 * kHeightHoldDamping * wn_height * vy);
    // Settling with no paw down (a script that starts mid-flight) holds still.
    if (n < 0 && support == 0) continue;
    const double ay = fy - kGravity, alpha = tau * inv_inertia;
    // Head: the withers' vertical acceleration swings the skull about the poll.
    const double a_withers = ay + b * (alpha * ct - w * w * st);
    const double nod_a = -wn_nod * wn_nod * nod - 2 * body_.nod_damping * wn_nod * nod_v -
                         body_.nod_gain * a_withers / head_r;
    // Tail: the root hinge is driven by the pelvis's turning and the hips'
    // vertical acceleration acting on the tail as a uniform rod; each further
    // hinge follows the bend before it through its own damped response, so
    // the motion travels down the tail, lagging and overshooting.
    const double a_hip = ay - a * (alpha * ct - w * w * st);
    const double tail_len = kTailSegments * tail_seg;
    std::array<double, kTailSegments> tail_a{};
    tail_a[0] = -wn_tail * wn_tail * tail[0] - 2 * body_.tail_damping * wn_tail * tail_v[0] - alpha +
                1.5 * a_hip * (ct * tail_carriage.cos() - st * tail_carriage.sin()) / tail_len;  // cos(th + tail_c)
    for (int j = 1; j < kTailSegments; ++j) {
      tail_a[j] = wn_tail * wn_tail * (kTailFollow * tail[j - 1] - tail[j]) -
                  2 * body_.tail_damping * wn_tail * tail_v[j];
    }
    // Carriage followers: critically damped toward the leading leg's gait.
    const int gi = carriage_index(sup[0].s.curve_gait);
    const double neck_a = wc * wc * (body_.neck_deg[gi] * kDeg - neck_c) - 2 * wc * neck_cv;
    const double tail_ca = wc * wc * (body_.tail_carriage_deg[gi] * kDeg - tail_c) - 2 * wc * tail_cv;
    // Semi-implicit Euler.
    vy += ay * dt;
    y += vy * dt;
    w += alpha * dt;
    const double th_before = th;
    th += w * dt;
    // The trunk stays within the band its legs can carry it in: where a leg
    // would fold or overstretch, the body stops against it.
    if (y < kLowest * y_rest || y > kHighest * y_rest) {
      y = std::clamp(y, kLowest * y_rest, kHighest * y_rest);
      vy = 0;
    }
    if (std::fabs(th - chord_rest_rad_) > kMostPitchRad) {
      th = std::clamp(th, chord_rest_rad_ - kMostPitchRad, chord_rest_rad_ + kMostPitchRad);
      w = 0;
    }
    pitch.Turn(th_before, th);
    nod_v += nod_a * dt;
    nod += nod_v * dt;
    for (int j = 0; j < kTailSegments; ++j) {
      tail_v[j] += tail_a[j] * dt;
      tail[j] += tail_v[j] * dt;
    }
    neck_cv += neck_a * dt;
    neck_c += neck_cv * dt;
    tail_cv += tail_ca * dt;
    const double tail_c_before = tail_c;
    tail_c += tail_cv * dt;
    tail_carriage.Turn(tail_c_before, tail_c);
  }
}

double BodyTrack::end_s() const {
  return samples_ < 2 ? 0.0 : static_cast<double>(samples_ - 1) * sample_s_;
}

namespace {

// A window of samples this thread integrated (DogModel::TrackAt).
struct TrackWindow {
  uint64_t id = 0;  // the BodyTrack's id_; 0: empty
  long long window = -1;
  uint64_t used = 0;  // when it was last read, for replacing the oldest
  std::vector<float> values;  // kSamplesPerWindow + 1 samples
};
// Windows kept per thread: 40 s of script, 320 KB.
constexpr int kCachedWindows = 8;

}  // namespace

BodyState DogModel::TrackAt(const GaitSampler& gait, const SpeedCurve& speed,
                            const BodyTrack& track, double time_s) const {
  constexpr int kW = BodyTrack::kSamplesPerWindow, kC = BodyTrack::kChannels;
  BodyState s;
  const long long n = track.samples_;
  if (n < 2 || track.checkpoints_.empty()) return s;
  const double t = std::clamp(Finite(time_s) ? time_s : 0.0, 0.0, track.end_s());
  long long i = static_cast<long long>(t / track.sample_s_);
  if (i > n - 2) i = n - 2;
  const double u = std::clamp(t / track.sample_s_ - static_cast<double>(i), 0.0, 1.0);
  const long long window = i / kW;
  thread_local std::array<TrackWindow, kCachedWindows> cache;
  thread_local uint64_t clock = 0;
  TrackWindow* hit = nullptr;
  TrackWindow* oldest = &cache[0];
  for (TrackWindow& c : cache) {
    if (c.id == track.id_ && c.window == window) {
      hit = &c;
      break;
    }
    if (c.used < oldest->used) oldest = &c;
  }
  if (hit == nullptr) {
    // Integrate the window again from its checkpoint: the same steps from
    // the same state as Simulate's pass, so the same samples.
    hit = oldest;
    hit->id = 0;
    const long long first = window * kW, last = std::min(first + kW, n - 1);
    hit->values.resize(static_cast<size_t>(kW + 1) * 2 * kC);
    BodyTrack::Checkpoint state = track.checkpoints_[static_cast<size_t>(window)];
    Integrate(gait, speed, state, first, last, hit->values.data(), nullptr);
    hit->id = track.id_;
    hit->window = window;
  }
  hit->used = ++clock;
  const double u2 = u * u, u3 = u2 * u;
  const double h00 = 2 * u3 - 3 * u2 + 1, h10 = u3 - 2 * u2 + u, h01 = -2 * u3 + 3 * u2,
               h11 = u3 - u2;
  const double dt = track.sample_s_;
  const float* p0 = &hit->values[static_cast<size_t>(i - window * kW) * 2 * kC];
  const float* p1 = p0 + 2 * kC;
  std::array<double, kC> v{};
  for (int c = 0; c < kC; ++c) {
    v[c] = h00 * p0[c] + h10 * dt * p0[kC + c] + h01 * p1[c] + h11 * dt * p1[kC + c];
  }
  s.com_y_m = v[0];
  s.pitch_rad = v[1];
  s.nod_rad = v[2];
  for (int k = 0; k < kTailSegments; ++k) s.tail_rad[k] = v[3 + k];
  s.neck_carriage_rad = v[3 + kTailSegments];
  s.tail_carriage_rad = v[4 + kTailSegments];
  return s;
}


GaitSample TimelineSampler::At(double time_s) const { return timeline_.At(time_s); }

LegState TimelineSampler::LegAt(int leg, double time_s) const {
  // GaitTimeline::At for one leg without its phase: the last segment that
  // starts at or before the time (times clamp to >= 0 as in At).
  const double t = std::max(time_s, 0.0);
  const LegSegments& segs = timeline_.segments(static_cast<Leg>(leg));
  const LegSegment seg = segs[segs.IndexAt(t)];
  LegState l;
  l.stance = seg.stance;
  l.segment_start_s = seg.start_s;
  l.segment_end_s = seg.end_s;
  l.u = std::isinf(seg.end_s) ? 0.0 : std::clamp((t - seg.start_s) / (seg.end_s - seg.start_s), 0.0, 1.0);
  l.curve_gait = seg.curve_gait;
  return l;
}

BodyTrack DogModel::Simulate(const GaitTimeline& gait, const SpeedCurve& speed, double end_s) const {
  return Simulate(TimelineSampler(gait), speed, end_s);
}

Pose DogModel::PoseAt(const GaitTimeline& gait, const SpeedCurve& speed, const BodyTrack& track,
                      double time_s) const {
  return PoseAt(TimelineSampler(gait), speed, track, time_s);
}

void DogModel::Evaluate(const GaitTimeline& gait, const SpeedCurve& speed, const BodyTrack& track,
                        double time_s, MotionFrame& out) const {
  Evaluate(TimelineSampler(gait), speed, track, time_s, out);
}

Pose DogModel::PoseAt(const GaitSampler& gait, const SpeedCurve& speed, const BodyTrack& track,
                      double time_s) const {
  MotionFrame frame;
  Evaluate(gait, speed, track, time_s, frame);
  Pose pose;
  pose.world_m.assign(frame.world_m.begin(), frame.world_m.begin() + skeleton_.joints.size());
  return pose;
}

}  // namespace dogwalk
