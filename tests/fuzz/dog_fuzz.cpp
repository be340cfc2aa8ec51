// libFuzzer target: the whole dog-definition loader (the tokenizer, the one
// loader ReadRawDog, Validate, BuildDog) must reject
// or accept any bytes without crashing. A definition it accepts must then drive
// a short animation (gait timeline from standing to its top speed and back,
// posed at a few frames) without tripping a check or a sanitizer: accepting a
// dog that crashes the renderer later would be a loader bug.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "dogwalk/common/diagnostic.h"
#include "dogwalk/common/text_file.h"
#include "dogwalk/dog/dog_file.h"
#include "dogwalk/dog/dog_loader.h"
#include "dogwalk/gait/gait_params.h"
#include "dogwalk/gait/gait_timeline.h"
#include "dogwalk/motion/dog.h"
#include "dogwalk/script/speed_curve.h"

namespace {

// Beside the real default dog, so `[curves] file leg-cycles.txt` resolves.
const std::string kPath = DOGWALK_SOURCE_DIR "/scenes/dogs/fuzz.dog";

void Animate(const dogwalk::GaitParams& gait, const dogwalk::DogModel& body) {
  const double top = std::isfinite(gait.top_speed_mps) ? gait.top_speed_mps : 9.0;
  std::vector<dogwalk::SpeedKey> keys(4);
  keys[0] = {0.0, 0.0, dogwalk::Segment::kLinear, {}};
  keys[1] = {1.0, top, dogwalk::Segment::kLinear, {}};
  keys[2] = {1.5, top, dogwalk::Segment::kLinear, {}};
  keys[3] = {2.5, 0.0, dogwalk::Segment::kLinear, {}};
  const dogwalk::SpeedCurve speed(keys);
  const dogwalk::GaitTimeline timeline(gait, speed, 3.0);
  const dogwalk::BodyTrack track = body.Simulate(timeline, speed, 4.0);
  for (int frame = 0; frame <= 90; frame += 7) {
    const double t = frame / 30.0;
    (void)timeline.At(t);
    (void)body.PoseAt(timeline, speed, track, t);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    dogwalk::CheckIsText(text, kPath);
    const dogwalk::DogFile file = dogwalk::DogFile::Parse(text, kPath);
    dogwalk::DiagnosticList errors;
    const dogwalk::RawDog raw = dogwalk::ReadRawDog(file, errors);
    errors.ThrowIfAny();
    dogwalk::Validate(raw, errors);
    errors.ThrowIfAny();
    const dogwalk::Dog dog = dogwalk::BuildDog(raw);
    Animate(dog.gait, dog.body);
  } catch (const dogwalk::InputError& e) {
    if (e.diagnostics().empty()) __builtin_trap();
  }
  return 0;
}
