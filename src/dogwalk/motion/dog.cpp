#include "dogwalk/motion/dog.h"

#include <optional>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "dogwalk/dog/dog_loader.h"
#include "dogwalk/gait/gait_timeline.h"
#include "dogwalk/script/speed_curve.h"
#include "dogwalk/skeleton/dog_skeleton.h"

namespace dogwalk {
namespace {

// Nothing of the standing dog may be below the ground: proportions that pass
// each key's range can still put the tail or the head under the paws.
void CheckStandingPose(const RawDog& raw, const Dog& dog, DiagnosticList& errors) {
  const SpeedCurve still(std::vector<SpeedKey>{});
  const GaitTimeline standing(dog.gait, still, 1.0);
  const BodyTrack track = dog.body.Simulate(standing, still, 1.0);
  const Pose pose = dog.body.PoseAt(standing, still, track, 0.5);
  // Paws stand at 0; a little float noise is not "below".
  constexpr double kToleranceM = 1e-4;
  int lowest = -1;
  for (size_t i = 0; i < pose.world_m.size(); ++i) {
    if (lowest < 0 || pose.world_m[i].y < pose.world_m[static_cast<size_t>(lowest)].y) {
      lowest = static_cast<int>(i);
    }
  }
  if (lowest < 0 || !(pose.world_m[static_cast<size_t>(lowest)].y < -kToleranceM)) return;
  errors.Add(raw.source.SectionLoc("skeleton"),
             fmt::format("the standing dog's '{}' is {:.3g} m below the ground, expected "
                         "proportions (bone lengths, heights, tail) that keep every joint "
                         "above the paws",
                         dog.body.skeleton().joints[static_cast<size_t>(lowest)].name,
                         -pose.world_m[static_cast<size_t>(lowest)].y));
}

}  // namespace

std::optional<Dog> ValidateAndBuild(const RawDog& raw, DiagnosticList& errors) {
  ValidateGaitSections(raw, errors);
  ValidateSkeleton(raw.skeleton, raw.source, errors);  // runs only on no errors so far
  if (!errors.empty()) return std::nullopt;
  // The gait choice uses what is derived from the skeleton (hip height, reach).
  ValidateGaitChoice(raw, errors);
  if (!errors.empty()) return std::nullopt;  // the pose needs a dog that builds
  Dog dog = BuildDog(raw);
  CheckStandingPose(raw, dog, errors);
  if (!errors.empty()) return std::nullopt;
  return dog;
}

void Validate(const RawDog& raw, DiagnosticList& errors) { ValidateAndBuild(raw, errors); }

Dog BuildDog(const RawDog& raw) {
  return Dog{BuildGaitParams(raw), DogModel::Build(raw.skeleton, raw.cycles, raw.body), raw.hull,
             raw.turn};
}

Dog LoadDog(const std::string& path) {
  const RawDog raw = LoadRawDog(path);
  DiagnosticList errors;
  std::optional<Dog> dog = ValidateAndBuild(raw, errors);
  errors.ThrowIfAny();
  return std::move(*dog);
}

}  // namespace dogwalk
