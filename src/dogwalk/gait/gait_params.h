// Gait timing and gait choice, built from the dog definition's `[gait walk]`,
// `[gait trot]`, `[gait gallop]` and `[gait choice]` sections as the loader
// read them (RawGait, dog/raw_dog.h) and from the legs they move
// (docs/dog-format.md, "## Gait"; the model is explained in docs/gait.md).
#pragma once

#include <array>
#include <limits>
#include <string>

#include "dogwalk/common/diagnostic.h"
#include "dogwalk/dog/raw_dog.h"
#include "dogwalk/gait/gait.h"
#include "dogwalk/script/speed_curve.h"

namespace dogwalk {

// Standard gravity used for Froude numbers, m/s^2.
inline constexpr double kGravityMps2 = 9.81;

// One steady gait's timing (paper section 2). Swing time is constant; stance
// follows a power law of speed around a reference point:
//   stance_s(v) = stance_ref_s * (reference_speed_mps / v) ^ stance_speed_exponent
// with v clamped into [band_min_mps, band_max_mps], and then capped so the
// body never travels further than a leg can sweep over a planted paw:
//   stance_s(v) = min(stance_s(v), max_stance_travel_m / v).
// Exponent 1 keeps the distance the body travels over a planted paw constant
// (stance = length / v).
struct GaitTiming : RawGaitTiming {  // the timing as written, and:
  // Longest distance the body may travel over one planted paw in a steady
  // stance, m: steady_travel_fraction of the smaller of
  // GaitParams::max_stance_travel_m (set by BuildGaitParams). Caps the
  // stance: stance_s(v) <= max_stance_travel_m / v.
  double max_stance_travel_m = std::numeric_limits<double>::infinity();

  double StanceS(double speed_mps) const;
  double PeriodS(double speed_mps) const { return swing_s + StanceS(speed_mps); }
  double DutyFactor(double speed_mps) const { return StanceS(speed_mps) / PeriodS(speed_mps); }
};

// The gait choice's thresholds as written (RawGaitChoice), and:
struct GaitParams : RawGaitChoice {
  std::array<GaitTiming, kGaitCount> timing{};  // indexed by Gait; kStand's is unused

  // Froude number Fr = v^2 / (g * hip_height_m) (docs/gait.md), the skeleton's hip height.
  double hip_height_m = 0;
  FileLoc top_speed_loc;             // where top_speed_mps was written
  // Longest distance the body may travel while a paw is planted, m, fore and
  // hind (docs/gait.md, "Stance travel"): derived from the legs by
  // StanceTravelCapM. Any stance that would travel further ends early with an
  // extra step.
  std::array<double, 2> max_stance_travel_m{};

  double MaxStanceTravelM(Leg leg) const { return max_stance_travel_m[IsFore(leg) ? 0 : 1]; }

  const GaitTiming& operator[](Gait gait) const { return timing[static_cast<int>(gait)]; }
  double FroudeSpeedMps(double froude) const;  // sqrt(Fr * g * h)
  // Speed above which `from` switches to the next faster gait (gallop: +inf).
  double UpSpeedMps(Gait from) const;
  // Speed below which `from` switches to the next slower gait (stand: -inf).
  double DownSpeedMps(Gait from) const;
  // The gait to be in at `speed_mps`, given the gait last chosen: thresholds
  // with hysteresis, so a speed between a down and an up threshold keeps the
  // current gait. Several gaits may be skipped at once (sudden speed change).
  Gait Choose(Gait current, double speed_mps) const;
  // Upper bound on the length of any connecting state into a moving gait
  // `to`, s (docs/gait.md, "Transition bound"). Stops: StopBoundS.
  double TransitionBoundS(Gait to) const;
  // When the body comes to rest after a stop begun at t0_s: the first time
  // the speed rises above start_speed_mps again (a restart), else the
  // script's last key, s. Sampled every 0.01 s.
  double RestS(const SpeedCurve& speed, double t0_s) const;
  // Upper bound on the length of a stop begun at t0_s, s: to the time every
  // paw that cannot stay planted until RestS has reached its stance-travel
  // cap (docs/gait.md, "Transition bound"), then two longest swings and
  // min_stance_s (a paw that must step lifts within a swing, lands a swing later).
  double StopBoundS(const SpeedCurve& speed, double t0_s) const;
};

// The farthest the body may travel over a planted paw, m, fore and hind
// (docs/gait.md, "Stance travel"): the horizontal sweep of a leg of length L
// held at kLegReachFraction of its length, with the joint it hangs from at
// travel_height_fraction of its standing height h (the stand pose's height,
// sum of L_k cos(stand angle_k)),
//   travel = 2 * sqrt((kLegReachFraction * L)^2 - (travel_height_fraction * h)^2),
// rounded down to the centimetre (inside the reach). 0 when the leg cannot
// sweep at that height.
std::array<double, 2> StanceTravelCapM(const RawDog& raw);

// Gait parameters from a validated dog: the timing and thresholds as written,
// the hip height of the skeleton, the stance-travel caps (StanceTravelCapM).
GaitParams BuildGaitParams(const RawDog& raw);

// Checks the gait across keys; every problem is added to `errors` with the
// position of the offending key. Run only on a dog read without errors.
// Each gait section on its own: lift-off phases with LF = 0; a band that
// starts above 0 and ends above its start.
void ValidateGaitSections(const RawDog& raw, DiagnosticList& errors);
// Across sections, with what BuildGaitParams derives from the skeleton (so
// run it on a valid skeleton): a stance-travel cap of at least 1 cm;
// thresholds ordered with hysteresis; bands ordered and covering the speeds
// where the thresholds use them; every gait's shortest period longer than
// any swing plus min_stance_s (so a connecting state needs at most one extra
// cycle); a walk duty factor keeping two paws down across its band.
void ValidateGaitChoice(const RawDog& raw, DiagnosticList& errors);
// Both, the second only when the first passes.
void ValidateGait(const RawDog& raw, DiagnosticList& errors);

// Fewest paws on the ground at any instant of a steady cycle with these
// lift-off phases and duty factor (exact, from the stance intervals).
int MinPawsDown(const std::array<double, kLegCount>& lift_off_phase, double duty_factor);

}  // namespace dogwalk
