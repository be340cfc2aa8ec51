#include "dogwalk/gait/gait_params.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include <fmt/format.h>

namespace dogwalk {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr Gait kMovingGaitList[] = {Gait::kWalk, Gait::kTrot, Gait::kGallop};
// Step of the scan for when a stopping dog's body comes to rest, s.
constexpr double kRestScanS = 0.01;
constexpr double kDegToRad = std::numbers::pi / 180.0;

std::string SectionOf(Gait gait) { return fmt::format("gait {}", GaitName(gait)); }

}  // namespace

double GaitTiming::StanceS(double speed_mps) const {
  const double v = std::clamp(speed_mps, band_min_mps, band_max_mps);
  return std::min(stance_ref_s * std::pow(reference_speed_mps / v, stance_speed_exponent),
                  max_stance_travel_m / v);
}

double GaitParams::FroudeSpeedMps(double froude) const {
  return std::sqrt(froude * kGravityMps2 * hip_height_m);
}

double GaitParams::UpSpeedMps(Gait from) const {
  switch (from) {
    case Gait::kStand: return start_speed_mps;
    case Gait::kWalk: return FroudeSpeedMps(walk_to_trot_froude);
    case Gait::kTrot: return FroudeSpeedMps(trot_to_gallop_froude);
    case Gait::kGallop: return kInf;
  }
  return kInf;
}

double GaitParams::DownSpeedMps(Gait from) const {
  switch (from) {
    case Gait::kStand: return -kInf;
    case Gait::kWalk: return stop_speed_mps;
    case Gait::kTrot: return FroudeSpeedMps(trot_to_walk_froude);
    case Gait::kGallop: return FroudeSpeedMps(gallop_to_trot_froude);
  }
  return -kInf;
}

Gait GaitParams::Choose(Gait current, double speed_mps) const {
  Gait g = current;
  while (g != Gait::kGallop && speed_mps > UpSpeedMps(g)) g = static_cast<Gait>(static_cast<int>(g) + 1);
  while (g != Gait::kStand && speed_mps < DownSpeedMps(g)) g = static_cast<Gait>(static_cast<int>(g) - 1);
  return g;
}

double GaitParams::TransitionBoundS(Gait to) const {
  double longest_swing_s = 0;
  for (Gait g : kMovingGaitList) longest_swing_s = std::max(longest_swing_s, (*this)[g].swing_s);
  if (to == Gait::kStand) return kInf;  // see StopBoundS
  // Every leg's entry lift-off is its first new-gait crossing at most 1.5
  // cycles ahead, pushed by at most one cycle when that crossing comes before
  // the leg may lift (still swinging, or planted less than min_stance_s); a
  // walk adds one more cycle for a lift-off held back to keep two paws down.
  // The new clock is never slower than one cycle per longest period.
  const GaitTiming& t = (*this)[to];
  const double cycles = to == Gait::kWalk ? 3.5 : 2.5;
  return cycles * t.PeriodS(t.band_min_mps);
}

double GaitParams::RestS(const SpeedCurve& speed, double t0_s) const {
  const double last_key_s = speed.keys().empty() ? 0.0 : speed.keys().back().time_s;
  for (long long k = 1;; ++k) {
    const double t = t0_s + static_cast<double>(k) * kRestScanS;
    if (t >= last_key_s) return std::max(t0_s, last_key_s);
    if (speed.SpeedAt(t) > start_speed_mps) return t;
  }
}

double GaitParams::StopBoundS(const SpeedCurve& speed, double t0_s) const {
  double longest_swing_s = 0;
  for (Gait g : kMovingGaitList) longest_swing_s = std::max(longest_swing_s, (*this)[g].swing_s);
  const double cap_m = std::min(max_stance_travel_m[0], max_stance_travel_m[1]);
  const double rest_s = RestS(speed, t0_s);
  const double rest_m = speed.DistanceAt(rest_s);
  // From fit_s on, a paw planted fits until the rest; a paw planted before it
  // that does not fit reaches its cap (and steps) before the body has gone a
  // cap past fit_s, or before the rest.
  double fit_s = t0_s;
  while (fit_s < rest_s && rest_m - speed.DistanceAt(fit_s) > cap_m) fit_s += kRestScanS;
  double step_s = fit_s;
  const double step_m = std::min(rest_m, speed.DistanceAt(fit_s) + cap_m);
  while (step_s < rest_s && speed.DistanceAt(step_s) < step_m) step_s += kRestScanS;
  return step_s - t0_s + 2 * longest_swing_s + min_stance_s;
}

int MinPawsDown(const std::array<double, kLegCount>& lift_off_phase, double duty_factor) {
  const double swing_fraction = 1.0 - duty_factor;
  std::vector<double> events;
  for (double p : lift_off_phase) {
    events.push_back(p);
    events.push_back(std::fmod(p + swing_fraction, 1.0));
  }
  std::sort(events.begin(), events.end());
  int fewest = kLegCount;
  for (size_t i = 0; i < events.size(); ++i) {
    const double next = i + 1 < events.size() ? events[i + 1] : events[0] + 1.0;
    if (next - events[i] <= 1e-12) continue;
    const double x = 0.5 * (events[i] + next);  // strictly inside one interval
    int down = 0;
    for (double p : lift_off_phase) {
      double into = std::fmod(x - p, 1.0);
      if (into < 0) into += 1.0;
      if (into >= swing_fraction) ++down;
    }
    fewest = std::min(fewest, down);
  }
  return fewest;
}

std::array<double, 2> StanceTravelCapM(const RawDog& raw) {
  std::array<double, 2> cap_m{};
  for (int side = 0; side < 2; ++side) {
    const std::array<double, 3>& bones = raw.skeleton.leg_m[side];
    double length_m = 0, height_m = 0;
    for (int k = 0; k < 3; ++k) {
      length_m += bones[k];
      height_m += bones[k] * std::cos(raw.body.stand_deg[side][k] * kDegToRad);
    }
    const double reach_m = kLegReachFraction * length_m;
    const double low_m = raw.gait.travel_height_fraction * height_m;
    const double travel_m = 2 * std::sqrt(std::max(0.0, reach_m * reach_m - low_m * low_m));
    cap_m[side] = std::floor(travel_m * 100) / 100;
  }
  return cap_m;
}

GaitParams BuildGaitParams(const RawDog& raw) {
  const RawGait& r = raw.gait;
  GaitParams p;
  for (Gait g : kMovingGaitList) {
    static_cast<RawGaitTiming&>(p.timing[static_cast<int>(g)]) = r.timing[static_cast<int>(g)];
  }
  static_cast<RawGaitChoice&>(p) = r.choice;
  p.hip_height_m = raw.skeleton.hip_height_m;
  p.top_speed_loc = raw.source.KeyLoc("gait choice", "top_speed_mps");
  p.max_stance_travel_m = StanceTravelCapM(raw);
  // Every leg shares a gait's stance, so the shorter travel (fore or hind)
  // caps it, less a margin that leaves a leg room to catch up with its gait
  // after an extra step (docs/gait.md, "Stance travel").
  for (Gait g : kMovingGaitList) {
    p.timing[static_cast<int>(g)].max_stance_travel_m =
        r.steady_travel_fraction * std::min(p.max_stance_travel_m[0], p.max_stance_travel_m[1]);
  }
  return p;
}

void ValidateGaitSections(const RawDog& raw, DiagnosticList& errors) {
  const DogSourceMap& src = raw.source;
  for (Gait gait : kMovingGaitList) {
    const std::string s = SectionOf(gait);
    const RawGaitTiming& t = raw.gait.timing[static_cast<int>(gait)];
    const DogSourceMap::Key* band_entry = src.Find(s, "speed_band_mps");
    if (band_entry != nullptr && band_entry->values.size() == 2 && t.band_min_mps > 0 &&
        t.band_max_mps <= t.band_min_mps) {
      errors.Add(band_entry->values[1],
                 fmt::format("the {} speed band must end above where it starts ({} m/s), got {}",
                             GaitName(gait), t.band_min_mps, t.band_max_mps));
    }
    if (band_entry != nullptr && t.band_min_mps <= 0 && band_entry->values.size() == 2) {
      errors.Add(band_entry->values[0],
                 fmt::format("the {} speed band must start above 0 m/s (the stand covers 0)",
                             GaitName(gait)));
    }
    const DogSourceMap::Key* phase_entry = src.Find(s, "lift_off_phase");
    if (phase_entry != nullptr && phase_entry->values.size() == kLegCount &&
        t.lift_off_phase[0] != 0.0) {
      errors.Add(phase_entry->values[0],
                 "lift_off_phase is relative to LF, so its first value (LF) must be 0");
    }
  }
}

void ValidateGaitChoice(const RawDog& raw, DiagnosticList& errors) {
  const DogSourceMap& src = raw.source;
  const std::string c = "gait choice";
  const GaitParams p = BuildGaitParams(raw);
  for (int side = 0; side < 2; ++side) {
    if (p.max_stance_travel_m[side] < 0.01) {
      errors.Add(src.KeyLoc(c, "travel_height_fraction"),
                 fmt::format("a planted {} leg can sweep only {:.3f} m with its joint at "
                             "travel_height_fraction ({}) of its standing height, expected at "
                             "least 0.01 m (a lower fraction, or longer legs)",
                             side == 0 ? "fore" : "hind", p.max_stance_travel_m[side],
                             raw.gait.travel_height_fraction));
    }
  }
  if (!errors.empty()) return;  // the checks below need every value

  // Thresholds: ordered, with hysteresis (down strictly below up).
  auto order = [&](const std::string& low_key, double low, const std::string& high_key,
                   double high) {
    if (low >= high) {
      errors.Add(src.KeyLoc(c, low_key),
                 fmt::format("'{}' ({}) must be below '{}' ({}), so the gait choice has "
                             "hysteresis and cannot chatter", low_key, low, high_key, high));
    }
  };
  order("stop_speed_mps", p.stop_speed_mps, "start_speed_mps", p.start_speed_mps);
  order("trot_to_walk_froude", p.trot_to_walk_froude, "walk_to_trot_froude", p.walk_to_trot_froude);
  order("gallop_to_trot_froude", p.gallop_to_trot_froude, "trot_to_gallop_froude",
        p.trot_to_gallop_froude);
  order("walk_to_trot_froude", p.walk_to_trot_froude, "gallop_to_trot_froude",
        p.gallop_to_trot_froude);
  if (!errors.empty()) return;

  // Each gait is used from its down threshold to its up threshold; its band
  // must cover that, and a band may overlap only its neighbours.
  const Gait gaits[] = {Gait::kWalk, Gait::kTrot, Gait::kGallop};
  for (int i = 0; i < 3; ++i) {
    const Gait g = gaits[i];
    const GaitTiming& t = p[g];
    const std::string s = SectionOf(g);
    const double used_min = std::max(p.DownSpeedMps(g), 0.0);
    const double used_max = g == Gait::kGallop ? p.top_speed_mps : p.UpSpeedMps(g);
    const FileLoc band_loc = src.KeyLoc(s, "speed_band_mps");
    if (t.band_min_mps > used_min || t.band_max_mps < used_max) {
      errors.Add(band_loc,
                 fmt::format("the {} speed band {}..{} m/s must cover {:.3f}..{:.3f} m/s, where "
                             "the gait choice uses it ([gait choice] thresholds{})",
                             GaitName(g), t.band_min_mps, t.band_max_mps, used_min, used_max,
                             g == Gait::kGallop ? " and top_speed_mps" : ""));
    }
    if (i + 2 < 3 && t.band_max_mps >= p[gaits[i + 2]].band_min_mps) {
      errors.Add(band_loc, fmt::format("the {} speed band overlaps the {} band; a band may "
                                       "overlap only the next gait's",
                                       GaitName(g), GaitName(gaits[i + 2])));
    }
    if (i + 1 < 3 && (t.band_min_mps >= p[gaits[i + 1]].band_min_mps ||
                      t.band_max_mps >= p[gaits[i + 1]].band_max_mps)) {
      errors.Add(band_loc, fmt::format("speed bands must go up from walk to trot to gallop; "
                                       "the {} band is not below the {} band",
                                       GaitName(g), GaitName(gaits[i + 1])));
    }
    if (t.reference_speed_mps < t.band_min_mps || t.reference_speed_mps > t.band_max_mps) {
      errors.Add(src.KeyLoc(s, "reference_speed_mps"),
                 fmt::format("reference_speed_mps {} is outside the {} speed band {}..{} m/s",
                             t.reference_speed_mps, GaitName(g), t.band_min_mps, t.band_max_mps));
    }
  }
  if (!errors.empty()) return;

  // Cycle checks: the shortest period must hold any swing plus min_stance_s,
  // so a connecting state pushes a lift-off by at most one cycle.
  double longest_swing_s = 0;
  for (Gait g : kMovingGaitList) longest_swing_s = std::max(longest_swing_s, p[g].swing_s);
  for (Gait g : kMovingGaitList) {
    const GaitTiming& t = p[g];
    const std::string s = SectionOf(g);
    const double shortest_period_s = t.PeriodS(t.band_max_mps);
    if (shortest_period_s <= longest_swing_s + p.min_stance_s) {
      errors.Add(src.KeyLoc(s, "stance_s"),
                 fmt::format("at {} m/s the {} period is {:.3f} s, which must be longer than the "
                             "longest swing ({:.3f} s) plus min_stance_s ({:.3f} s)",
                             t.band_max_mps, GaitName(g), shortest_period_s, longest_swing_s,
                             p.min_stance_s));
    }
    if (t.StanceS(t.band_max_mps) < p.min_stance_s) {
      errors.Add(src.KeyLoc(s, "stance_s"),
                 fmt::format("at {} m/s the {} stance is {:.3f} s, shorter than min_stance_s "
                             "({:.3f} s)", t.band_max_mps, GaitName(g),
                             t.StanceS(t.band_max_mps), p.min_stance_s));
    }
  }
  // A walk keeps two paws down (the stand-to-walk invariant); the duty factor
  // is smallest at the top of the band.
  const GaitTiming& walk = p[Gait::kWalk];
  for (double v : {walk.band_min_mps, walk.band_max_mps}) {
    const int down = MinPawsDown(walk.lift_off_phase, walk.DutyFactor(v));
    if (down < 2) {
      errors.Add(src.KeyLoc("gait walk", "stance_s"),
                 fmt::format("at {} m/s the walk (duty factor {:.3f}) has only {} paw(s) down "
                             "at times; a walk needs at least 2", v, walk.DutyFactor(v), down));
      break;
    }
  }
}

void ValidateGait(const RawDog& raw, DiagnosticList& errors) {
  ValidateGaitSections(raw, errors);
  if (errors.empty()) ValidateGaitChoice(raw, errors);
}

}  // namespace dogwalk
