#include "dogwalk/motion/dog_model.h"

#include <algorithm>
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
// Planted paws are kept within this fraction of the leg's full length.
constexpr double kReachFraction = kLegReachFraction;
// A swing leg's height limit rises this far above its plants' limits mid-swing.
constexpr double kLimitEaseM = 0.3;
// Least fraction of the curve's swing bulge kept on a long stride.
constexpr double kMinBulge = 0.3;
// Width of the smooth minimum between the legs' height and the reach limit.
constexpr double kSoftMinM = 0.01;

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
  double rx = 0, ry = 0;                     // paw relative to j0 from them, m
  double weight = 0;                         // how much this leg carries the trunk
  LegState prev;                             // the previous segment
};

struct DogModel::Trunk {
  double hip_y = 0, shoulder_y = 0, arch_rad = 0;
};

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
  return m;
}

double DogModel::TrunkPitch(double rise_m, double arch_rad) const {
  // Shoulder joint relative to the pelvis is Rz(pitch) v, v from the trunk's
  // offsets with the spine arched (pelvis turned +arch/2, spine -arch/2).
  const Vec3& sp = skeleton_.joints[joints_.spine].offset_m;
  const Vec3& wi = skeleton_.joints[joints_.withers].offset_m;
  const Vec3& sh = skeleton_.joints[joints_.leg[0][0]].offset_m;
  const double ch = std::cos(0.5 * arch_rad), sh_ = std::sin(0.5 * arch_rad);
  const double vx = ch * sp.x - sh_ * sp.y + ch * wi.x + sh_ * wi.y + sh.x;
  const double vy = sh_ * sp.x + ch * sp.y - sh_ * wi.x + ch * wi.y + sh.y;
  const double len = std::hypot(vx, vy);
  return std::asin(std::clamp(rise_m / len, -0.8, 0.8)) - std::atan2(vy, vx);
}

DogModel::LegCurvePose DogModel::CurvePose(const GaitSampler& gait, int leg, const LegState& s,
                                           double time_s) const {
  const bool fore = IsFore(static_cast<Leg>(leg));
  LegCurvePose p;
  p.prev = Previous(gait, leg, s);
  p.angle = curves_.AnglesRad(s.curve_gait, fore, s.stance, s.u);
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
  }
  LegEnd(proportions_.leg_m[fore ? 0 : 1], p.angle, p.rx, p.ry);
  if (s.stance && s.curve_gait != Gait::kStand) {
    const double sn = std::sin(std::numbers::pi * s.u);
    p.weight = sn * sn;
  } else if (s.stance) {
    // A stand carries the trunk fully, easing in after the stance it follows
    // and out before the lift-off that ends it.
    const double in = has_prev ? std::clamp((time_s - s.segment_start_s) / body_.stand_blend_s, 0.0, 1.0) : 1.0;
    const double out = finite ? std::clamp((s.segment_end_s - time_s) / body_.stand_blend_s, 0.0, 1.0) : 1.0;
    const double sn = std::sin(0.5 * std::numbers::pi * std::min(in, out));
    p.weight = sn * sn;
  }
  return p;
}

double DogModel::PawX(const GaitSampler& gait, const SpeedCurve& speed, int leg,
                      const LegState& stance) const {
  // A stance that follows a stance (a stop cutting a step short) keeps the paw
  // where the first of them planted it.
  LegState first, last;
  StanceChain(gait, leg, stance, first, last);
  const double d0 = ClampedDistance(speed, first.segment_start_s);
  const double travel = ClampedDistance(speed, ChainEndS(speed, first, last)) - d0;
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

DogModel::Trunk DogModel::TrunkAt(const GaitSampler&, const GaitSample&, double,
                                  const std::array<LegCurvePose, kLegCount>& legs) const {
  Trunk t;
  const double rest_fore = rest_shoulder_y_m_, rest_hind = rest_hip_y_m_;
  double fn = body_.rest_weight * rest_fore, fd = body_.rest_weight;
  double hn = body_.rest_weight * rest_hind, hd = body_.rest_weight;
  double fore_x = 0, hind_x = 0;
  for (int leg = 0; leg < kLegCount; ++leg) {
    const LegCurvePose& p = legs[leg];
    if (IsFore(static_cast<Leg>(leg))) {
      fn += p.weight * -p.ry;
      fd += p.weight;
      fore_x += 0.5 * p.rx;
    } else {
      hn += p.weight * -p.ry;
      hd += p.weight;
      hind_x += 0.5 * p.rx;
    }
  }
  t.shoulder_y = rest_fore + body_.bob_gain * (fn / fd - rest_fore);
  t.hip_y = rest_hind + body_.bob_gain * (hn / hd - rest_hind);
  const double stand_gather = 0.5 * (stand_paw_x_m_[2] + stand_paw_x_m_[3]) -
                              0.5 * (stand_paw_x_m_[0] + stand_paw_x_m_[1]);
  const double gather = hind_x - fore_x - stand_gather;
  const double max_arch = body_.max_arch_deg * kDeg;
  t.arch_rad = std::clamp(body_.arch_per_gather_deg_per_m * kDeg * gather, -max_arch, max_arch);
  return t;
}

void DogModel::Evaluate(const GaitSampler& gait, const SpeedCurve& speed, double time_s,
                        MotionFrame& out) const {
  GaitSample sample;
  sample.time_s = time_s;
  for (int leg = 0; leg < kLegCount; ++leg) sample.legs[leg] = gait.LegAt(leg, time_s);
  const double dist = speed.DistanceAt(time_s);
  std::array<LegCurvePose, kLegCount> legs;
  for (int leg = 0; leg < kLegCount; ++leg) legs[leg] = CurvePose(gait, leg, sample.legs[leg], time_s);
  Trunk trunk = TrunkAt(gait, sample, time_s, legs);

  // Paw targets: planted for stance, carried from plant to plant in swing.
  std::array<double, kLegCount> target_x{}, target_y{};
  std::array<double, kLegCount> swing_start_x{}, swing_end_x{};
  for (int leg = 0; leg < kLegCount; ++leg) {
    const LegState& s = sample.legs[leg];
    const LegCurvePose& p = legs[leg];
    const bool fore = IsFore(static_cast<Leg>(leg));
    const double j0x = j0_rest_m_[leg].x;
    if (s.stance) {
      target_x[leg] = PawX(gait, speed, leg, s);
      target_y[leg] = 0;
      out.paw_planted[leg] = true;
      continue;
    }
    out.paw_planted[leg] = false;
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
    const double end_x = next.stance ? PawX(gait, speed, leg, next) : d_end + j0x + r1x;
    swing_start_x[leg] = start_x;
    swing_end_x[leg] = end_x;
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
    target_x[leg] = dist + j0x + start_rel + (end_rel - start_rel) * sg + bulge_scale * bulge;
    target_y[leg] = std::max(0.0, p.ry - (1 - sg) * r0y - sg * r1y);
  }

  // Lower the trunk where a planted paw would be out of reach: each leg
  // limits the height of its j0 over the ground; a swing leg eases from the
  // limit of the plant it left to the limit of the plant it is heading for.
  double shoulder_limit = 1e3, hip_limit = 1e3;
  for (int leg = 0; leg < kLegCount; ++leg) {
    const bool fore = IsFore(static_cast<Leg>(leg));
    const auto& len = proportions_.leg_m[fore ? 0 : 1];
    const double reach = kReachFraction * (len[0] + len[1] + len[2]);
    auto limit = [&](double dx) { return std::sqrt(std::max(0.0, reach * reach - dx * dx)); };
    const double j0x = j0_rest_m_[leg].x;
    double lim = 0;
    if (sample.legs[leg].stance) {
      lim = limit(target_x[leg] - (dist + j0x));
    } else {
      const LegState& s = sample.legs[leg];
      const double sg = Smoother(s.u);
      const double lim_lo = limit(swing_start_x[leg] - (ClampedDistance(speed, s.segment_start_s) + j0x));
      const double lim_td = limit(swing_end_x[leg] - (speed.DistanceAt(s.segment_end_s) + j0x));
      lim = std::min(lim_lo + sg * kLimitEaseM, lim_td + (1 - sg) * kLimitEaseM);
    }
    double& l = fore ? shoulder_limit : hip_limit;
    l = std::min(l, lim);
  }
  trunk.shoulder_y = SoftMin(trunk.shoulder_y, shoulder_limit);
  trunk.hip_y = SoftMin(trunk.hip_y, hip_limit);

  // Trunk pose: pitch from the heights at the hip and shoulder joints.
  const DogJoints& J = joints_;
  const double pitch = TrunkPitch(trunk.shoulder_y - trunk.hip_y, trunk.arch_rad);
  auto& local = out.local_angle_rad;
  local.fill(0);
  local[J.pelvis] = pitch + 0.5 * trunk.arch_rad;
  local[J.spine] = -trunk.arch_rad;
  local[J.withers] = 0.5 * trunk.arch_rad;
  out.root_m = {dist, trunk.hip_y, 0};
  ForwardKinematics(skeleton_, out.root_m, local, out.world_m, out.world_angle_rad);

  // Legs.
  for (int leg = 0; leg < kLegCount; ++leg) {
    const bool fore = IsFore(static_cast<Leg>(leg));
    const auto& idx = J.leg[leg];
    const Vec3& j0 = out.world_m[idx[0]];
    LegIkInput in;
    in.j0_x = j0.x;
    in.j0_y = j0.y;
    in.target_x = target_x[leg];
    in.target_y = target_y[leg];
    in.length_m = proportions_.leg_m[fore ? 0 : 1];
    in.curve_rad = legs[leg].angle;
    in.bend = fore ? 1 : -1;
    const LegIkResult r = SolveLegIk(in);
    out.ik_reached[leg] = r.reached;
    const int parent = skeleton_.joints[idx[0]].parent;
    local[idx[0]] = r.angle_rad[0] - out.world_angle_rad[parent];
    local[idx[1]] = r.angle_rad[1] - r.angle_rad[0];
    local[idx[2]] = r.angle_rad[2] - r.angle_rad[1];
  }

  // Neck and head: the poll is held steadier than the withers.
  {
    const double neck_base_y = out.world_m[J.neck].y;
    const double rest_y = rest_neck_y_m_;
    const double want = rest_y + proportions_.neck_m * std::sin(body_.neck_deg * kDeg) +
                        (1 - body_.head_steadiness) * (neck_base_y - rest_y);
    const double sn = std::clamp((want - neck_base_y) / proportions_.neck_m, -0.95, 0.95);
    const double neck_world = std::asin(sn);
    local[J.neck] = neck_world - out.world_angle_rad[J.withers];
    local[J.head] = body_.skull_deg * kDeg - neck_world;
  }

  // Tail: each segment follows the pelvis as it was a little earlier.
  {
    double prev_world = out.world_angle_rad[J.pelvis];
    for (int k = 0; k < 3; ++k) {
      const double t_k = time_s - k * body_.tail_lag_s;
      double pelvis_angle = 0, hip_y = 0;
      if (k == 0) {
        pelvis_angle = local[J.pelvis];
        hip_y = trunk.hip_y;
      } else {
        GaitSample ls;
        for (int leg = 0; leg < kLegCount; ++leg) ls.legs[leg] = gait.LegAt(leg, t_k);
        std::array<LegCurvePose, kLegCount> lp;
        for (int leg = 0; leg < kLegCount; ++leg) lp[leg] = CurvePose(gait, leg, ls.legs[leg], t_k);
        const Trunk lt = TrunkAt(gait, ls, t_k, lp);
        pelvis_angle = TrunkPitch(lt.shoulder_y - lt.hip_y, lt.arch_rad) + 0.5 * lt.arch_rad;
        hip_y = lt.hip_y;
      }
      // Droop = rotation of the backward-pointing segment toward -y (+ angle).
      const double world = body_.tail_deg[k] * kDeg + rest_pitch_rad_ +
                           body_.tail_pitch_gain * (pelvis_angle - rest_pitch_rad_) +
                           body_.tail_bob_deg_per_m * kDeg * (trunk.hip_y - hip_y);
      local[J.tail[k]] = world - prev_world;
      prev_world = world;
    }
  }
  ForwardKinematics(skeleton_, out.root_m, local, out.world_m, out.world_angle_rad);
}

GaitSample TimelineSampler::At(double time_s) const { return timeline_.At(time_s); }

LegState TimelineSampler::LegAt(int leg, double time_s) const {
  // GaitTimeline::At for one leg without its phase: the last segment that
  // starts at or before the time (times clamp to >= 0 as in At).
  const double t = std::max(time_s, 0.0);
  const std::vector<LegSegment>& segs = timeline_.segments(static_cast<Leg>(leg));
  auto it = std::upper_bound(segs.begin(), segs.end(), t,
                             [](double v, const LegSegment& g) { return v < g.start_s; });
  const LegSegment& seg = it == segs.begin() ? segs.front() : *(it - 1);
  LegState l;
  l.stance = seg.stance;
  l.segment_start_s = seg.start_s;
  l.segment_end_s = seg.end_s;
  l.u = std::isinf(seg.end_s) ? 0.0 : std::clamp((t - seg.start_s) / (seg.end_s - seg.start_s), 0.0, 1.0);
  l.curve_gait = seg.curve_gait;
  return l;
}

Pose DogModel::PoseAt(const GaitTimeline& gait, const SpeedCurve& speed, double time_s) const {
  return PoseAt(TimelineSampler(gait), speed, time_s);
}

void DogModel::Evaluate(const GaitTimeline& gait, const SpeedCurve& speed, double time_s,
                        MotionFrame& out) const {
  Evaluate(TimelineSampler(gait), speed, time_s, out);
}

Pose DogModel::PoseAt(const GaitSampler& gait, const SpeedCurve& speed, double time_s) const {
  MotionFrame frame;
  Evaluate(gait, speed, time_s, frame);
  Pose pose;
  pose.world_m.assign(frame.world_m.begin(), frame.world_m.begin() + skeleton_.joints.size());
  return pose;
}

}  // namespace dogwalk
