#include "dogwalk/app/animation.h"

#include <optional>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <fmt/format.h>

#include "dogwalk/app/data_dir.h"
#include "dogwalk/dog/dog_file.h"
#include "dogwalk/dog/dog_loader.h"
#include "dogwalk/motion/dog.h"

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
                const GaitTimeline& timeline, const TurnLimits& limits, DiagnosticList& errors) {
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
    in_stretch = r < r_min * (1 - 1e-9);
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
    errors.Add(script.Loc(at),
               fmt::format("turn {:.4g} deg/s at {:.4g} m/s is a radius of {:.3g} m (at {:.4g} s, "
                           "{}), tighter than the {:.3g} m the dog can turn at that speed "
                           "([turn] of its dog file), expected at most {:.4g} deg/s",
                           w * kDegPerRad, v, r, t, GaitName(gait), r_min,
                           v / r_min * kDegPerRad));
  }
}

}  // namespace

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
  GaitTimeline timeline(gait, SpeedCurve(script.keys), script.DurationS());
  std::vector<std::string> inputs = {script.path, dog_path, raw.cycles.path};
  // A second past the script's end covers every frame's time.
  GroundPath path;
  if (!script.turns.empty()) {
    const SpeedCurve turn = TurnCurve(script);
    CheckTurns(script, timeline.speed(), turn, timeline, dog.turn, errors);
    errors.ThrowIfAny();
    path = GroundPath(timeline.speed(), turn, script.DurationS() + 1.0);
  }
  BodyTrack track = dog.body.Simulate(timeline, timeline.speed(), script.DurationS() + 1.0);
  return Animation(std::move(script), std::move(inputs), std::move(timeline), std::move(dog.body),
                   std::move(track), dog.hull, std::move(path));
}

}  // namespace dogwalk
