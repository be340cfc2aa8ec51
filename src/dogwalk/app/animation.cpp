#include "dogwalk/app/animation.h"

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

}  // namespace

Animation Animation::Load(Script script) {
  // The parser stores `dog FILE` already joined with the script's folder.
  const std::string dog_path = script.dog_path.set ? script.dog_path.value : DefaultDogPath();
  DiagnosticList errors;
  const RawDog raw = ReadRawDog(LoadDogFile(script, dog_path), errors);
  errors.ThrowIfAny();
  Validate(raw, errors);
  errors.ThrowIfAny();
  Dog dog = BuildDog(raw);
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
  BodyTrack track = dog.body.Simulate(timeline, timeline.speed(), script.DurationS() + 1.0);
  return Animation(std::move(script), std::move(inputs), std::move(timeline), std::move(dog.body),
                   std::move(track), dog.hull);
}

}  // namespace dogwalk
