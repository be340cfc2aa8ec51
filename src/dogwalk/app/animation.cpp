#include "dogwalk/app/animation.h"

#include <filesystem>

#include <fmt/format.h>

#include "dogwalk/app/data_dir.h"
#include "dogwalk/dog/dog_file.h"
#include "dogwalk/gait/gait_params.h"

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

// Nothing of the standing dog may be below the ground: proportions that pass
// each key's range can still put the tail or the head under the paws.
void CheckStandingPose(const DogFile& dog, const GaitParams& gait, const DogModel& body,
                       DiagnosticList& errors) {
  const SpeedCurve still(std::vector<SpeedKey>{});
  const GaitTimeline standing(gait, still, 1.0);
  const Pose pose = body.PoseAt(standing, still, 0.5);
  // Paws stand at 0; a little float noise is not "below".
  constexpr double kToleranceM = 1e-4;
  int lowest = -1;
  for (size_t i = 0; i < pose.world_m.size(); ++i) {
    if (lowest < 0 || pose.world_m[i].y < pose.world_m[static_cast<size_t>(lowest)].y) {
      lowest = static_cast<int>(i);
    }
  }
  if (lowest < 0 || !(pose.world_m[static_cast<size_t>(lowest)].y < -kToleranceM)) return;
  errors.Add(dog.SectionLoc("skeleton"),
             fmt::format("the standing dog's '{}' is {:.3g} m below the ground, expected "
                         "proportions (bone lengths, heights, tail) that keep every joint "
                         "above the paws",
                         body.skeleton().joints[static_cast<size_t>(lowest)].name,
                         -pose.world_m[static_cast<size_t>(lowest)].y));
}

}  // namespace

Animation Animation::Load(Script script) {
  // The parser stores `dog FILE` already joined with the script's folder.
  const std::string dog_path = script.dog_path.set ? script.dog_path.value : DefaultDogPath();
  const DogFile dog = LoadDogFile(script, dog_path);
  DiagnosticList errors;
  const GaitParams gait = LoadGaitParams(dog, errors);
  DogModel body = DogModel::Load(dog, errors);
  // Every stage's loader must have run before this, or its keys look unknown.
  dog.CheckAllRead(errors);
  errors.ThrowIfAny();
  CheckStandingPose(dog, gait, body, errors);
  errors.ThrowIfAny();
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
  std::vector<std::string> inputs = {script.path, dog_path, LegCyclesPath(dog)};
  return Animation(std::move(script), std::move(inputs), std::move(timeline), std::move(body));
}

}  // namespace dogwalk
