// Gait timing and gait choice, loaded from the dog definition's `[gait walk]`,
// `[gait trot]`, `[gait gallop]` and `[gait choice]` sections
// (docs/dog-format.md, "## Gait"; the model is explained in docs/gait.md).
#pragma once

#include <array>
#include <limits>
#include <string>

#include "dogwalk/common/diagnostic.h"
#include "dogwalk/gait/gait.h"
#include "dogwalk/script/speed_curve.h"

namespace dogwalk {

class DogFile;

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
struct GaitTiming {
  double swing_s = 0;                // paw in the air, s; the same at every speed
  double stance_ref_s = 0;           // paw on the ground at reference_speed_mps, s
  double reference_speed_mps = 0;    // where Table 1's timing is measured
  double stance_speed_exponent = 1;  // 0 = stance independent of speed, 1 = stance ∝ 1/v
  double band_min_mps = 0;           // slowest speed the gait is used at
  double band_max_mps = 0;           // fastest speed the gait is used at
  // Longest distance the body may travel over one planted paw, m (the smaller
  // of GaitParams::max_stance_travel_m; set by LoadGaitParams). Caps the
  // stance: stance_s(v) <= max_stance_travel_m / v.
  double max_stance_travel_m = std::numeric_limits<double>::infinity();
  // Lift-off phase of each leg (LF, RF, LH, RH) as a fraction of the cycle,
  // LF = 0. All legs share swing and stance, so these equal the touch-down
  // offsets of dog-locomotion.md's footfall table.
  std::array<double, kLegCount> lift_off_phase{};

  double StanceS(double speed_mps) const;
  double PeriodS(double speed_mps) const { return swing_s + StanceS(speed_mps); }
  double DutyFactor(double speed_mps) const { return StanceS(speed_mps) / PeriodS(speed_mps); }
};

struct GaitParams {
  std::array<GaitTiming, kGaitCount> timing{};  // indexed by Gait; kStand's is unused

  // Gait choice (docs/gait.md): Froude number Fr = v^2 / (g * hip_height_m).
  double hip_height_m = 0;
  double walk_to_trot_froude = 0;    // accelerating walk -> trot above this
  double trot_to_walk_froude = 0;    // slowing trot -> walk below this (< walk_to_trot)
  double trot_to_gallop_froude = 0;  // accelerating trot -> gallop above this
  double gallop_to_trot_froude = 0;  // slowing gallop -> trot below this (< trot_to_gallop)
  double start_speed_mps = 0;        // a standing dog starts moving above this speed
  double stop_speed_mps = 0;         // a moving dog stops below this (< start_speed_mps)
  double top_speed_mps = 0;          // fastest speed a script may ask for
  FileLoc top_speed_loc;             // where top_speed_mps was written
  double min_stance_s = 0;           // shortest stance in a connecting state, s
  // Longest distance the body may travel while a paw is planted, m, fore and
  // hind (docs/gait.md, "Stance travel"): the leg's sweep at its reach. Any
  // stance that would travel further ends early with an extra step.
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

// Reads the gait sections and validates them; every problem is added to
// `errors` with the position of the offending key (nothing is thrown here).
// Checks: value ranges; lift-off phases in [0, 1) with LF = 0; walk duty
// factor keeping two paws down across its band; bands ordered and covering
// the speeds where the thresholds use them; thresholds ordered with
// hysteresis; every gait's shortest period longer than any swing plus
// min_stance_s (so a connecting state needs at most one extra cycle).
GaitParams LoadGaitParams(const DogFile& dog, DiagnosticList& errors);
// The gait part of the dog file at dog_path on its own (benchmarks, tests):
// throws InputError for the file or its gait sections; other sections are
// not checked.
GaitParams LoadGaitParams(const std::string& dog_path);

// Fewest paws on the ground at any instant of a steady cycle with these
// lift-off phases and duty factor (exact, from the stance intervals).
int MinPawsDown(const std::array<double, kLegCount>& lift_off_phase, double duty_factor);

}  // namespace dogwalk
