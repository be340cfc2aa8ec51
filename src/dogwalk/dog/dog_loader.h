// The one loader of dog definitions: reads every section of a dog file
// (docs/dog-format.md) and the leg cycles it names into a plain RawDog. It
// knows every section's keys, so a key no section has (a typo) is an error,
// not ignored. It checks each value on its own (a number, in range, the right
// count); what holds across keys is checked by Validate (motion/dog.h).
#pragma once

#include <string>

#include "dogwalk/common/diagnostic.h"
#include "dogwalk/dog/raw_dog.h"

namespace dogwalk {

class DogFile;

// Which sections ReadRawDog reads (tests read a stage's sections alone).
enum DogSections : unsigned {
  kGaitSections = 1,      // [gait walk], [gait trot], [gait gallop], [gait choice]
  kSkeletonSection = 2,   // [skeleton]
  kBodySections = 4,      // [stand], [body]
  kCurvesSection = 8,     // [curves] and the leg-cycle file it names
  kHullSection = 16,      // [hull]
  kAllDogSections = 31,
};

// Reads the sections in `which` from a parsed dog file, then reports every
// key that is in no section's list (in any section). Problems go to `errors`
// with their positions, each value read as a harmless stand-in (0 or the
// default), so one load reports every problem at once; the result is only
// meaningful when none were added.
RawDog ReadRawDog(const DogFile& file, DiagnosticList& errors,
                  unsigned which = kAllDogSections);

// Reads `path` and every section of it: throws InputError for the file or any
// value (Validate is not run).
RawDog LoadRawDog(const std::string& path);

// Reads a leg-cycle file's `[cycle GAIT LEG]` sections (GAIT walk|trot|gallop,
// LEG fore|hind), all six required, and reports unknown keys in it.
RawLegCycles ReadLegCycles(const DogFile& file, DiagnosticList& errors);

}  // namespace dogwalk
