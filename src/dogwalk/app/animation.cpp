#include "dogwalk/app/animation.h"

#include <optional>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

#include <fmt/format.h>

#include "dogwalk/app/data_dir.h"
#include "dogwalk/dog/dog_file.h"
#include "dogwalk/dog/dog_loader.h"
#include "dogwalk/motion/dog.h"
#include "dogwalk/skeleton/forward_kinematics.h"

namespace dogwalk {

std::string DefaultDogPath() {
  return (std::filesystem::path(FindDataDir(ProcessDataDirSearch())) / kDefaultDogInDataDir)
      .generic_string();
}

namespace {

// Reads the dog definition. A dog the script names but that cannot be read is
// reported at the script's `dog` line, so the user sees which line to fix.
DogFile LoadDogFile(const Script& script, const std::string& dog_path) {
  try {
    return DogFile::Load(dog_path);
  } catch (const InputError& e) {
    const Diagnostic& first = e.diagnostics().front();
    if (!script.dog_path.set || first.loc.line > 0) throw;
    throw InputError(script.dog_path.loc,
                     fmt::format("cannot read the dog definition: {}", first.Format()));
  }
}

// Refuses every key whose turn is tighter than the dog can make at the speed
// (TurnLimits::MinRadiusM), checked on the path's step over the whole script,
// each stretch of time that is too tight reported once, where it begins, at
// the key nearest to that time (its `turn` rate, else its speed).
void CheckTurns(const Script& script, const SpeedCurve& speed, const SpeedCurve& turn,
                const GaitTimeline& timeline, const TurnLimits& limits, const SpotTurn& spot,
                DiagnosticList& errors) {
  constexpr double kDegPerRad = 180 / 3.14159265358979323846;
  std::vector<const TurnKey*> turn_of(script.keys.size(), nullptr);
  for (const TurnKey& t : script.turns) turn_of[t.key_index] = &t;
  std::vector<bool> reported(script.keys.size(), false);
  bool in_stretch = false;  // the previous sample was too tight as well
  const double end_s = script.DurationS();
  const long long n = static_cast<long long>(std::ceil(end_s / GroundPath::kSampleS));
  for (long long k = 0; k <= n; ++k) {
    const double t = std::min(end_s, k * GroundPath::kSampleS);
    const double w = turn.SpeedAt(t);
    if (w == 0) {
      in_stretch = false;
      continue;
    }
    const double v = speed.SpeedAt(t);
    const Gait gait = timeline.At(t).gait;
    const double r_min = limits.MinRadiusM(gait, v);
    const double r = v / std::abs(w);
    const bool was_in_stretch = in_stretch;
    // Standing, the dog turns on the spot, as fast as its walk can step the
    // fore paws round; moving, no tighter than the least radius.
    const bool spin = v == 0;
    in_stretch = spin ? std::abs(w) > spot.max_rate_radps : r < r_min * (1 - 1e-9);
    if (!in_stretch || was_in_stretch) continue;
    // The segment's two keys; the nearer one that has a turn written.
    const auto after = std::upper_bound(script.keys.begin(), script.keys.end(), t,
                                        [](double x, const SpeedKey& key) { return x < key.time_s; });
    size_t i = after == script.keys.begin() ? 0 : static_cast<size_t>(after - script.keys.begin()) - 1;
    if (i + 1 < script.keys.size()) {
      const bool next_nearer = script.keys[i + 1].time_s - t < t - script.keys[i].time_s;
      const size_t near = next_nearer ? i + 1 : i, far = next_nearer ? i : i + 1;
      i = turn_of[near] != nullptr || turn_of[far] == nullptr ? near : far;
    }
    if (reported[i]) continue;
    reported[i] = true;
    const TextPos at = turn_of[i] != nullptr ? turn_of[i]->at : script.keys[i].speed_at;
    if (spin) {
      errors.Add(script.Loc(at),
                 fmt::format("turn {:.4g} deg/s on the spot (at {:.4g} s, speed 0) is faster than "
                             "the dog can step round: its fore paws, {:.3g} m from the pivot at "
                             "its hindquarters, would have to walk {:.3g} m/s, above the {:.3g} m/s "
                             "its walk reaches (walk_to_trot_froude of its dog file), expected at "
                             "most {:.4g} deg/s",
                             w * kDegPerRad, t, spot.radius_m, std::abs(w) * spot.radius_m,
                             spot.max_rate_radps * spot.radius_m,
                             spot.max_rate_radps * kDegPerRad));
      continue;
    }
    errors.Add(script.Loc(at),
               fmt::format("turn {:.4g} deg/s at {:.4g} m/s is a radius of {:.3g} m (at {:.4g} s, "
                           "{}), tighter than the {:.3g} m the dog can turn at that speed "
                           "([turn] of its dog file), expected at most {:.4g} deg/s",
                           w * kDegPerRad, v, r, t, GaitName(gait), r_min,
                           v / r_min * kDegPerRad));
  }
}

// Where a key's turn was written, else its speed.
TextPos TurnOrSpeedAt(const Script& script, size_t key) {
  for (const TurnKey& t : script.turns) {
    if (t.key_index == key) return t.at;
  }
  return script.keys[key].speed_at;
}

// The segment from key i turns on the spot: both its keys stand still
// (speed 0: so does every time between them) and its rate is not 0.
bool SpinSegment(const Script& script, const SpeedCurve& turn, size_t i) {
  const auto& keys = turn.keys();
  if (script.keys[i].speed_mps != 0) return false;
  if (i + 1 == keys.size()) return keys[i].speed_mps != 0;  // held past the end
  if (script.keys[i + 1].speed_mps != 0) return false;
  return keys[i].speed_mps != 0 ||
         (keys[i].to_next != Segment::kHold && keys[i + 1].speed_mps != 0);
}

// Refuses what turning on the spot cannot do: a rate that changes sign inside
// a segment (the stepping speed R |rate| would not follow the segment's
// shape), and a spin the path does not reach and leave straight for a body's
// length (the body turns rigidly about its pivot; it would have to jump from
// a bent path to a straight one).
void CheckSpins(const Script& script, const SpeedCurve& turn, const GroundPath& path,
                const SpotTurn& spot, DiagnosticList& errors) {
  constexpr double kDegPerRad = 180 / 3.14159265358979323846;
  const auto& keys = turn.keys();
  for (size_t i = 0; i + 1 < keys.size(); ++i) {
    if (!SpinSegment(script, turn, i) || keys[i].to_next == Segment::kHold) continue;
    if (keys[i].speed_mps * keys[i + 1].speed_mps < 0) {
      errors.Add(script.Loc(TurnOrSpeedAt(script, i + 1)),
                 fmt::format("turn on the spot reverses inside a segment ({:.4g} to {:.4g} deg/s "
                             "between {:.4g} and {:.4g} s), expected a key with turn 0 between",
                             keys[i].speed_mps * kDegPerRad, keys[i + 1].speed_mps * kDegPerRad,
                             keys[i].time_s, keys[i + 1].time_s));
    }
  }
  size_t hint = 0;
  for (const auto& [a, b] : path.spins()) {
    // The key the spin starts at, for the message.
    size_t first = 0;
    while (first + 1 < keys.size() && !(SpinSegment(script, turn, first) &&
                                         path.SteppingAt(keys[first].time_s) >= a)) {
      ++first;
    }
    const double before = path.HeadingAtS(a, hint), after = path.HeadingAtS(b, hint);
    double worst = 0, where = a;
    for (double u = std::max(0.0, a - spot.straight_m); u < a; u += 0.01) {
      const double off = std::abs(path.HeadingAtS(u, hint) - before);
      if (off > worst) worst = off, where = u;
    }
    if (!std::isinf(b)) {
      for (double u = b; u <= b + spot.straight_m; u += 0.01) {
        const double off = std::abs(path.HeadingAtS(u, hint) - after);
        if (off > worst) worst = off, where = u;
      }
    }
    if (worst > 1e-9) {
      errors.Add(script.Loc(TurnOrSpeedAt(script, first)),
                 fmt::format("turn on the spot from {:.4g} s: the path turns {:.3g} deg within "
                             "{:.3g} m of it ({} it, the dog's length), expected it to stop and "
                             "set off again straight (turn 0 on the keys around)",
                             keys[first].time_s, worst * kDegPerRad, spot.straight_m,
                             where < a ? "before" : "after"));
    }
  }
}

// The keys' stepping speeds: a key that stands still and turns steps at
// R |rate|, and no slower than SpotTurn::min_stepping_mps (a slower turn
// takes smaller steps: the map turns the paws by the heading, not the steps).
SpeedCurve SteppingCurve(const Script& script, const SpeedCurve& turn, const SpotTurn& spot) {
  std::vector<SpeedKey> keys = script.keys;
  for (size_t i = 0; i < keys.size(); ++i) {
    const double rate = turn.keys()[i].speed_mps;
    if (keys[i].speed_mps == 0 && rate != 0) {
      keys[i].speed_mps = std::max(spot.radius_m * std::abs(rate), spot.min_stepping_mps);
    }
  }
  return SpeedCurve(keys);
}

}  // namespace

SpotTurn SpotTurnOf(const DogModel& body, const GaitParams& gait) {
  SpotTurn s;
  for (int leg = 0; leg < kLegCount; ++leg) {
    if (!IsFore(static_cast<Leg>(leg))) continue;
    s.radius_m = std::max(s.radius_m, std::hypot(body.StandPawAheadM(leg), body.StandPawSideM(leg)));
  }
  s.max_rate_radps = gait.UpSpeedMps(Gait::kWalk) / s.radius_m;
  s.min_stepping_mps = 2 * gait.start_speed_mps;
  // The body's reach along x from its root, rest pose, and a stride more.
  const Skeleton& skeleton = body.skeleton();
  std::vector<double> local(skeleton.joints.size(), 0.0), angle(skeleton.joints.size());
  std::vector<Vec3> world(skeleton.joints.size());
  ForwardKinematics(skeleton, {}, local, world, angle);
  double reach = 0;
  for (const Vec3& p : world) reach = std::max(reach, std::abs(p.x));
  s.straight_m = reach + std::max(gait.max_stance_travel_m[0], gait.max_stance_travel_m[1]);
  return s;
}

SpeedCurve TurnCurve(const Script& script) {
  std::vector<SpeedKey> keys = script.keys;
  for (SpeedKey& k : keys) k.speed_mps = 0;
  for (const TurnKey& t : script.turns) keys[t.key_index].speed_mps = t.rate_radps;
  return SpeedCurve(keys);
}

Animation Animation::Load(Script script) {
  // The parser stores `dog FILE` already joined with the script's folder.
  const std::string dog_path = script.dog_path.set ? script.dog_path.value : DefaultDogPath();
  DiagnosticList errors;
  const RawDog raw = ReadRawDog(LoadDogFile(script, dog_path), errors);
  errors.ThrowIfAny();
  std::optional<Dog> built = ValidateAndBuild(raw, errors);
  errors.ThrowIfAny();
  Dog dog = std::move(*built);
  const GaitParams& gait = dog.gait;
  for (const SpeedKey& key : script.keys) {
    if (key.speed_mps > gait.top_speed_mps) {
      errors.Add(script.Loc(key.speed_at),
                 fmt::format("speed {} m/s is above the dog's top speed {} m/s (set at {}:{})",
                             key.speed_mps, gait.top_speed_mps, gait.top_speed_loc.file,
                             gait.top_speed_loc.line));
    }
  }
  errors.ThrowIfAny();
  // A script that turns on the spot walks its legs at the stepping speed
  // there (docs/motion.md, "Turning on the spot"); any other at its speed.
  const SpeedCurve speed(script.keys);
  const SpeedCurve turn = TurnCurve(script);
  const SpotTurn spot = SpotTurnOf(dog.body, gait);
  std::vector<std::pair<double, double>> spins;
  for (size_t i = 0; !script.turns.empty() && i < script.keys.size(); ++i) {
    if (!SpinSegment(script, turn, i)) continue;
    const double from = script.keys[i].time_s;
    const double to = i + 1 < script.keys.size() ? script.keys[i + 1].time_s
                                                 : std::numeric_limits<double>::infinity();
    if (!spins.empty() && spins.back().second == from) {
      spins.back().second = to;
    } else {
      spins.emplace_back(from, to);
    }
  }
  GaitTimeline timeline(gait, spins.empty() ? speed : SteppingCurve(script, turn, spot),
                        script.DurationS());
  std::vector<std::string> inputs = {script.path, dog_path, raw.cycles.path};
  // A second past the script's end covers every frame's time.
  GroundPath path;
  if (!script.turns.empty()) {
    CheckTurns(script, speed, turn, timeline, dog.turn, spot, errors);
    errors.ThrowIfAny();
    path = spins.empty()
               ? GroundPath(speed, turn, script.DurationS() + 1.0)
               : GroundPath(speed, timeline.speed(), turn, script.DurationS() + 1.0, spins);
    CheckSpins(script, turn, path, spot, errors);
    errors.ThrowIfAny();
  }
  BodyTrack track = dog.body.Simulate(timeline, timeline.speed(), script.DurationS() + 1.0);
  return Animation(std::move(script), std::move(inputs), std::move(timeline), std::move(dog.body),
                   std::move(track), dog.hull, std::move(path));
}

}  // namespace dogwalk
