#include "dogwalk/gait/gait_params.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "dogwalk/dog/dog_file.h"

namespace dogwalk {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr Gait kMovingGaits[] = {Gait::kWalk, Gait::kTrot, Gait::kGallop};
// Step of the scan for when a stopping dog's body comes to rest, s.
constexpr double kRestScanS = 0.01;
// Fraction of the stance-travel cap a steady stance may use.
constexpr double kSteadyTravelFraction = 0.9;

std::string SectionOf(Gait gait) { return fmt::format("gait {}", GaitName(gait)); }

// Where a key was written, or the section header when it is missing.
FileLoc LocOf(const DogFile& dog, const std::string& section, const std::string& key) {
  const DogEntry* e = dog.Find(section, key);
  return e != nullptr ? e->loc : dog.SectionLoc(section);
}

GaitTiming LoadTiming(const DogFile& dog, Gait gait, DiagnosticList& errors) {
  const std::string s = SectionOf(gait);
  GaitTiming t;
  t.swing_s = dog.Number(s, "swing_s", 0.01, 5.0, errors);
  t.stance_ref_s = dog.Number(s, "stance_s", 0.01, 20.0, errors);
  t.reference_speed_mps = dog.Number(s, "reference_speed_mps", 0.01, 100.0, errors);
  t.stance_speed_exponent = dog.Number(s, "stance_speed_exponent", 0.0, 2.0, errors);
  const std::vector<double> band = dog.Numbers(s, "speed_band_mps", 2, 0.0, 100.0, errors);
  t.band_min_mps = band[0];
  t.band_max_mps = band[1];
  const std::vector<double> phases =
      dog.Numbers(s, "lift_off_phase", kLegCount, 0.0, 0.999999, errors);
  std::copy(phases.begin(), phases.end(), t.lift_off_phase.begin());

  const DogEntry* band_entry = dog.Find(s, "speed_band_mps");
  if (band_entry != nullptr && band_entry->values.size() == 2 && t.band_min_mps > 0 &&
      t.band_max_mps <= t.band_min_mps) {
    errors.Add(band_entry->values[1].loc,
               fmt::format("the {} speed band must end above where it starts ({} m/s), got {}",
                           GaitName(gait), t.band_min_mps, t.band_max_mps));
  }
  if (band_entry != nullptr && t.band_min_mps <= 0 && band_entry->values.size() == 2) {
    errors.Add(band_entry->values[0].loc,
               fmt::format("the {} speed band must start above 0 m/s (the stand covers 0)",
                           GaitName(gait)));
  }
  const DogEntry* phase_entry = dog.Find(s, "lift_off_phase");
  if (phase_entry != nullptr && phase_entry->values.size() == kLegCount &&
      t.lift_off_phase[0] != 0.0) {
    errors.Add(phase_entry->values[0].loc,
               "lift_off_phase is relative to LF, so its first value (LF) must be 0");
  }
  return t;
}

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
  for (Gait g : kMovingGaits) longest_swing_s = std::max(longest_swing_s, (*this)[g].swing_s);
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
  for (Gait g : kMovingGaits) longest_swing_s = std::max(longest_swing_s, (*this)[g].swing_s);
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

GaitParams LoadGaitParams(const DogFile& dog, DiagnosticList& errors) {
  GaitParams p;
  for (Gait g : kMovingGaits) {
    const std::string s = SectionOf(g);
    if (!dog.HasSection(s)) {
      errors.Add({dog.path(), 0, 0}, fmt::format("the dog definition needs a '[{}]' section", s));
      continue;
    }
    p.timing[static_cast<int>(g)] = LoadTiming(dog, g, errors);
  }
  for (const std::string& s : dog.SectionsWithPrefix("gait ")) {
    if (s != "gait walk" && s != "gait trot" && s != "gait gallop" && s != "gait choice") {
      errors.Add(dog.SectionLoc(s),
                 fmt::format("unknown section '[{}]', expected '[gait walk]', '[gait trot]', "
                             "'[gait gallop]' or '[gait choice]'", s));
    }
  }
  const std::string c = "gait choice";
  if (!dog.HasSection(c)) {
    errors.Add({dog.path(), 0, 0}, "the dog definition needs a '[gait choice]' section");
    return p;
  }
  p.hip_height_m = dog.Number(c, "hip_height_m", 0.05, 5.0, errors);
  p.walk_to_trot_froude = dog.Number(c, "walk_to_trot_froude", 0.01, 100.0, errors);
  p.trot_to_walk_froude = dog.Number(c, "trot_to_walk_froude", 0.01, 100.0, errors);
  p.trot_to_gallop_froude = dog.Number(c, "trot_to_gallop_froude", 0.01, 100.0, errors);
  p.gallop_to_trot_froude = dog.Number(c, "gallop_to_trot_froude", 0.01, 100.0, errors);
  p.start_speed_mps = dog.Number(c, "start_speed_mps", 0.001, 10.0, errors);
  p.stop_speed_mps = dog.Number(c, "stop_speed_mps", 0.0, 10.0, errors);
  p.top_speed_mps = dog.Number(c, "top_speed_mps", 0.1, 100.0, errors);
  p.top_speed_loc = LocOf(dog, c, "top_speed_mps");
  p.min_stance_s = dog.Number(c, "min_stance_s", 0.001, 1.0, errors);
  const std::vector<double> travel = dog.Numbers(c, "max_stance_travel_m", 2, 0.01, 5.0, errors);
  p.max_stance_travel_m = {travel[0], travel[1]};
  if (!errors.empty()) return p;  // the checks below need every value
  // Every leg shares a gait's stance, so the shorter travel (fore or hind)
  // caps it, less a margin that leaves a leg room to catch up with its gait
  // after an extra step (docs/gait.md, "Stance travel").
  for (Gait g : kMovingGaits) {
    p.timing[static_cast<int>(g)].max_stance_travel_m =
        kSteadyTravelFraction * std::min(p.max_stance_travel_m[0], p.max_stance_travel_m[1]);
  }

  // Thresholds: ordered, with hysteresis (down strictly below up).
  auto order = [&](const std::string& low_key, double low, const std::string& high_key,
                   double high) {
    if (low >= high) {
      errors.Add(LocOf(dog, c, low_key),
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
  if (!errors.empty()) return p;

  // Each gait is used from its down threshold to its up threshold; its band
  // must cover that, and a band may overlap only its neighbours.
  const Gait gaits[] = {Gait::kWalk, Gait::kTrot, Gait::kGallop};
  for (int i = 0; i < 3; ++i) {
    const Gait g = gaits[i];
    const GaitTiming& t = p[g];
    const std::string s = SectionOf(g);
    const double used_min = std::max(p.DownSpeedMps(g), 0.0);
    const double used_max = g == Gait::kGallop ? p.top_speed_mps : p.UpSpeedMps(g);
    const FileLoc band_loc = LocOf(dog, s, "speed_band_mps");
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
      errors.Add(LocOf(dog, s, "reference_speed_mps"),
                 fmt::format("reference_speed_mps {} is outside the {} speed band {}..{} m/s",
                             t.reference_speed_mps, GaitName(g), t.band_min_mps, t.band_max_mps));
    }
  }
  if (!errors.empty()) return p;

  // Cycle checks: the shortest period must hold any swing plus min_stance_s,
  // so a connecting state pushes a lift-off by at most one cycle.
  double longest_swing_s = 0;
  for (Gait g : kMovingGaits) longest_swing_s = std::max(longest_swing_s, p[g].swing_s);
  for (Gait g : kMovingGaits) {
    const GaitTiming& t = p[g];
    const std::string s = SectionOf(g);
    const double shortest_period_s = t.PeriodS(t.band_max_mps);
    if (shortest_period_s <= longest_swing_s + p.min_stance_s) {
      errors.Add(LocOf(dog, s, "stance_s"),
                 fmt::format("at {} m/s the {} period is {:.3f} s, which must be longer than the "
                             "longest swing ({:.3f} s) plus min_stance_s ({:.3f} s)",
                             t.band_max_mps, GaitName(g), shortest_period_s, longest_swing_s,
                             p.min_stance_s));
    }
    if (t.StanceS(t.band_max_mps) < p.min_stance_s) {
      errors.Add(LocOf(dog, s, "stance_s"),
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
      errors.Add(LocOf(dog, "gait walk", "stance_s"),
                 fmt::format("at {} m/s the walk (duty factor {:.3f}) has only {} paw(s) down "
                             "at times; a walk needs at least 2", v, walk.DutyFactor(v), down));
      break;
    }
  }
  return p;
}

GaitParams LoadGaitParams(const std::string& dog_path) {
  const DogFile dog = DogFile::Load(dog_path);
  DiagnosticList errors;
  GaitParams params = LoadGaitParams(dog, errors);
  errors.ThrowIfAny();
  return params;
}

}  // namespace dogwalk
