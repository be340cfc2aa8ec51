// Turning (docs/motion.md, "Turning"): the ground path a turning script's
// root follows, and the stage after forward kinematics that carries a frame
// posed in path coordinates onto it.
//
// The body model poses the dog in *path coordinates*: x = arc length s along
// the root's path (the script's distance), y up, z to the dog's left. The
// path maps them to the world, W(s, y, z) = P(s) + z N(s) + y up, with P the
// integrated root path and N its left normal. A planted paw has constant
// (s, z), so it stays exactly planted; a stride at lateral offset z is
// scaled by (1 - kappa z), the inner and outer legs' ratio. MapFrameToPath
// also banks the trunk into the turn and re-solves each leg, in the world,
// from its banked hip or shoulder to its mapped paw, so bones keep their
// lengths. A script without turns has no path and is not mapped at all.
#pragma once

#include <limits>
#include <span>
#include <utility>
#include <vector>

#include "dogwalk/common/vec3.h"
#include "dogwalk/motion/joint_frames.h"
#include "dogwalk/script/speed_curve.h"

namespace dogwalk {

class DogModel;
struct MotionFrame;

// Where the root is on the path at a time: what cameras and traces read.
struct PathPlace {
  double travel_m = 0;     // arc length from t = 0 (the script's distance)
  double x_m = 0, z_m = 0;  // the root's ground point, world metres
  double heading_rad = 0;  // direction of travel from +x, + toward +z (the dog's left)
};

// The root's path, a pure function of the script: heading theta(t) = integral
// of the turn rate (exact, SpeedCurve::DistanceAt of the rate curve), arc
// length s(t) = the speed's exact distance, and the ground point integrated
// on a fixed step from t = 0 (kSampleS), each step an arc of the curvature
// that turns the step's heading change over its length (exact on a circle).
// Stored per step: about 26 MB per script hour, only for scripts that turn.
class GroundPath {
 public:
  static constexpr double kSampleS = 0.01;   // 20 gait-engine steps
  static constexpr int kSubsteps = 20;       // bank follower steps per sample
  static constexpr double kBankHz = 1.6;     // bank follower's natural frequency
  static constexpr double kGravityMps2 = 9.81;

  GroundPath() = default;  // no path: straight along +x, nothing mapped
  // turn_radps: the heading rate as a curve (SpeedKey speeds in rad/s);
  // covers t in [0, end_s] and holds after.
  GroundPath(const SpeedCurve& speed, const SpeedCurve& turn_radps, double end_s);
  // A script that turns on the spot (docs/motion.md, "Turning on the spot"):
  // `stepping` is the speed the legs walk at (the body model's distance u,
  // what the path is keyed by), the script's speed where the dog travels and
  // the turn's stepping speed where it stands and turns; `spins` the times
  // [from, to) it does so (to may be +inf). Without spins, stepping is speed.
  GroundPath(const SpeedCurve& speed, const SpeedCurve& stepping, const SpeedCurve& turn_radps,
             double end_s, const std::vector<std::pair<double, double>>& spins);

  // The stretch of stepping distance u whose path a body posed with its root
  // at u lies along (MapFrameToPath): the whole path for a script that does
  // not turn on the spot; else from the end of the last turn on the spot
  // before u to the start of the next one, beyond which the body runs
  // straight on; [u, u] while it turns on the spot (the body straight along
  // the heading it has turned to).
  struct Span {
    double lo = -std::numeric_limits<double>::infinity();
    double hi = std::numeric_limits<double>::infinity();
  };
  Span SpanAt(double u_m) const;
  // Each turn on the spot's stretch of stepping distance [from, to].
  const std::vector<std::pair<double, double>>& spins() const { return spin_u_; }

  bool turns() const { return !s_.empty(); }
  double HeadingAt(double time_s) const { return turn_.DistanceAt(time_s); }
  double TurnRateAt(double time_s) const { return turn_.SpeedAt(time_s); }
  // The root's place at a time (s = the speed's distance).
  PathPlace PlaceAt(double time_s) const;
  // The path point and heading at arc length s; before 0 and past the end it
  // runs straight on. curvature (1/m, + = turning left) of the step there.
  void At(double s_m, Vec3& point, double& heading_rad, double* curvature = nullptr) const;
  // The heading alone at arc length s (At without the point: no arc to sum).
  double HeadingAtS(double s_m) const;
  // The same two for many s near each other (one frame's joints): `hint` is
  // a sample index near s, updated to the one found; the search gallops from
  // it, so the result is the same bits as without it, in a few steps.
  void At(double s_m, Vec3& point, double& heading_rad, size_t& hint) const;
  double HeadingAtS(double s_m, size_t& hint) const;
  // The same inside a Span: past its ends the path runs straight on from them.
  void At(double s_m, const Span& span, Vec3& point, double& heading_rad, size_t& hint) const;
  double HeadingAtS(double s_m, const Span& span, size_t& hint) const;
  // The path's direction (cos, sin of its heading) at s inside a span, and
  // with with_point its point, as At gives them but from each sample's
  // stored direction turned by the turn inside the sample (a short series,
  // no sine or cosine): the same within an ulp or two. MapFrameToPath's.
  void Direction(double s_m, const Span& span, Vec3& point, bool with_point, double& cos_h,
                 double& sin_h, size_t& hint) const;
  // The root's travel (the script's distance) at a time.
  double TravelAt(double time_s) const { return speed_.DistanceAt(time_s); }
  // The stepping distance u at a time (= the travel without turns on the spot).
  double SteppingAt(double time_s) const { return stepping_.DistanceAt(time_s); }
  // The trunk's roll into the turn, radians (+ = top toward +z): a critically
  // damped follower of atan(v * turn rate / g) = atan(v^2 / (g r)), the lean
  // that balances the centripetal acceleration, integrated from t = 0.
  double BankAt(double time_s) const;
  // The lean the follower tracks at a time: atan(v omega / g).
  double BankTargetAt(double time_s) const;
  // The root's ground track every step_m of travel (at most max_points), for
  // drawing and framing.
  std::vector<Vec3> Track(double step_m, size_t max_points) const;
  double end_s() const { return end_s_; }
  size_t MemoryBytes() const {
    return (s_.capacity() * 9 + travel_.capacity()) * sizeof(double);
  }

 private:
  SpeedCurve speed_{std::vector<SpeedKey>{}}, turn_{std::vector<SpeedKey>{}};
  SpeedCurve stepping_{std::vector<SpeedKey>{}};
  // The last sample at or before s_m (> the first sample's s), as
  // upper_bound over all samples finds it, searched from `hint` outward.
  size_t SampleBefore(double s_m, size_t hint) const;
  // Both At()s: the search starts from `hint` (0 for a lone lookup).
  void AtFrom(double s_m, Vec3& point, double& heading_rad, size_t& hint, double* curvature) const;
  double end_s_ = 0;
  // Per sample k (t = k kSampleS): stepping distance u (the arc length when
  // the script does not turn on the spot), ground point, heading, bank and its rate.
  std::vector<double> s_, x_, z_, heading_, bank_, bank_rate_;
  std::vector<double> cos_, sin_;  // the heading's cosine and sine per sample
  std::vector<double> turn_rate_;  // the heading's change per metre of u to the next sample
  // Only for a script that turns on the spot: per sample the root's travel
  // (the arc length), and each spin's stretch of u.
  std::vector<double> travel_;
  std::vector<std::pair<double, double>> spin_u_;
};

// The stage after forward kinematics for a turning script: maps `frame`
// (posed in path coordinates by DogModel::Evaluate at time_s) to the world.
// The root maps through W(s, y, z) after rolling into the turn by BankAt
// about the ground line; every other joint but the legs' elbows, carpi,
// stifles, hocks and paws follows its parent by its posed offset, turned to
// the path's heading at the bone's middle and rolled likewise (bones keep
// their lengths, the spine bends with the path); the trunk then drops so no
// leg needs to be longer than posed. The paws map unbanked (a planted paw
// stays planted) and each leg is solved again (motion/leg_ik.h) from its
// banked hip or shoulder to its paw, in the plane through them that holds the
// path's tangent at the paw (its abduction or adduction). Only world_m and
// root_m change. Allocates nothing.
void MapFrameToPath(const GroundPath& path, const DogModel& model, double time_s,
                    MotionFrame& frame);

// Every joint's world orientation in a mapped frame, for the exports
// (docs/interchange.md, "Turning scripts"): `posed` is the frame
// DogModel::Evaluate gave at time_s (path coordinates), `mapped` the same
// after MapFrameToPath. A trunk, head or tail joint turns as the stage turned
// its bone to its main child (main_child: MainChildren of the skeleton): to
// the path's heading at that bone's middle, rolled by the bank, after its
// sagittal angle; a leg joint lies in its leg's plane (the path's tangent at
// the paw and the line up to the hip or shoulder), the plane's normal its z,
// turned by its segment's angle in that plane (the paw keeps its posed angle
// to its segment). Each rotation then turns by the round-off that puts its
// main child exactly on the mapped joint, so FK of these rotations over the
// skeleton's offsets reproduces every main child; another child of a
// branching joint is off its offset by the path's bend over the bones
// (millimetres) and the exports move it by a translation. Allocates nothing.
void TurnedJointFrames(const GroundPath& path, const DogModel& model, double time_s,
                       const MotionFrame& posed, const MotionFrame& mapped,
                       std::span<const int> main_child, JointFrames& out);

}  // namespace dogwalk
