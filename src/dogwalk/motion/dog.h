// The dog as the animation uses it: raw (dog/raw_dog.h, read by the one
// loader dog/dog_loader.h) -> validated (Validate) -> built (BuildDog), as in
// ozz-animation. Everything derived from the data (the Froude leg length, the
// stance-travel caps, the skeleton's joints, the fitted curves, rest heights)
// is derived here once.
#pragma once

#include <optional>
#include <string>

#include "dogwalk/common/diagnostic.h"
#include "dogwalk/dog/raw_dog.h"
#include "dogwalk/gait/gait_params.h"
#include "dogwalk/motion/dog_model.h"

namespace dogwalk {

struct Dog {
  GaitParams gait;  // timing, gait choice, stance-travel caps
  DogModel body;    // skeleton, curves and body motion
  HullParams hull;  // the body hull's sizes, for the renderer
  TurnLimits turn;  // how tightly it can turn ([turn])
};

// Every rule across keys, each problem at the key to fix, each step only
// when the ones before pass: each gait section (ValidateGaitSections); the
// skeleton (ValidateSkeleton); the gait choice with what the skeleton gives it
// (ValidateGaitChoice); nothing of the standing dog below the ground. Run only
// on a dog read without errors.
void Validate(const RawDog& raw, DiagnosticList& errors);
// The same, and the dog it built to check the standing pose (BuildDog's),
// so a loader need not build it twice; nothing when there were errors.
std::optional<Dog> ValidateAndBuild(const RawDog& raw, DiagnosticList& errors);

// Builds a validated dog; pure, no checks.
Dog BuildDog(const RawDog& raw);

// Reads, validates and builds the dog file at `path`; throws InputError with
// every problem (benchmarks and tests: the animation reads its own, app/).
Dog LoadDog(const std::string& path);

}  // namespace dogwalk
