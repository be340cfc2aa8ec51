// Golden frames of the real dog (scenes/demo.txt through the dogwalk binary):
// each gait, a transition, each camera, the HUD, PNG and EXR, at 320x180, in
// the default hull style, and the skeleton and both styles from each camera.
// They change whenever the gait or body changes: regenerate them with
// scripts/update-goldens.sh and look at the new frames before committing.
#include <filesystem>

#include <ostream>

#include <gtest/gtest.h>

#include "cli/run_binary.h"
#include "golden/golden.h"

namespace dogwalk::testing {
namespace {
namespace fs = std::filesystem;

struct DogCase {
  const char* name;  // reference file name
  const char* frame;
  const char* camera;
  bool hud;
  const char* style = "hull";
};

// Names the case in test listings (gtest would otherwise print the struct's
// bytes, pointers included, so CTest's test names changed from build to build).
void PrintTo(const DogCase& c, std::ostream* os) { *os << c.name; }

class DogGolden : public ::testing::TestWithParam<DogCase> {};

TEST_P(DogGolden, MatchesReference) {
  const DogCase& c = GetParam();
  const std::string out = (fs::path(GoldenOutputDir()) / c.name).string();
  std::vector<std::string> args = {"render", "scenes/demo.txt", "--frames", c.frame,
                                   "--size", "320x180", "--camera", c.camera,
                                   "--style", c.style, "--output", out, "--overwrite",
                                   "--quiet"};
  if (c.hud) args.push_back("--hud");
  const RunResult r = RunDogwalk(args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(CompareToGolden(out, c.name), "");
}

// Demo times: stand until 1 s, walk 2.5-5 s, trot 6.5-8.5 s, gallop 9.5-11.5 s.
INSTANTIATE_TEST_SUITE_P(
    Demo, DogGolden,
    ::testing::Values(DogCase{"dog_stand.png", "0", "follow", false},
                      DogCase{"dog_walk.png", "150", "follow", false},
                      DogCase{"dog_trot.png", "225", "follow", false},
                      DogCase{"dog_gallop.png", "320", "follow", false},
                      DogCase{"dog_to_gallop.png", "270", "follow", true},
                      DogCase{"dog_fixed.png", "240", "fixed", false},
                      DogCase{"dog_three_quarter.png", "330", "three-quarter", false},
                      DogCase{"dog_trot.exr", "225", "follow", false},
                      // The other styles, from each camera kind.
                      DogCase{"dog_trot_skeleton.png", "225", "follow", false, "skeleton"},
                      DogCase{"dog_trot_both.png", "225", "follow", false, "both"},
                      DogCase{"dog_three_quarter_skeleton.png", "330", "three-quarter", false,
                              "skeleton"},
                      DogCase{"dog_three_quarter_both.png", "330", "three-quarter", false,
                              "both"},
                      DogCase{"dog_fixed_skeleton.png", "240", "fixed", false, "skeleton"},
                      // The front camera in each style, at a trot.
                      DogCase{"dog_front.png", "225", "front", false},
                      DogCase{"dog_front_skeleton.png", "225", "front", false, "skeleton"},
                      DogCase{"dog_front_both.png", "225", "front", false, "both"}),
    [](const auto& info) {
      std::string name = info.param.name;
      for (char& ch : name) if (ch == '.') ch = '_';
      return name;
    });

// Turning scenes (docs/motion.md, "Turning"): the path-following cameras
// (follow and front turn with the heading; three-quarter and fixed frame the
// whole track, its line drawn on the ground), the bank and the bent spine.
struct TurnCase {
  const char* name;
  const char* script;
  const char* frame;
  const char* camera;
};
void PrintTo(const TurnCase& c, std::ostream* os) { *os << c.name; }

class TurnGolden : public ::testing::TestWithParam<TurnCase> {};

TEST_P(TurnGolden, MatchesReference) {
  const TurnCase& c = GetParam();
  const std::string out = (fs::path(GoldenOutputDir()) / c.name).string();
  const RunResult r = RunDogwalk({"render", c.script, "--frames", c.frame, "--size", "320x180",
                                  "--camera", c.camera, "--output", out, "--overwrite",
                                  "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(CompareToGolden(out, c.name), "");
}

INSTANTIATE_TEST_SUITE_P(
    Turning, TurnGolden,
    ::testing::Values(TurnCase{"turn_circle_trot_follow.png", "scenes/circle-trot.txt", "150", "follow"},
                      TurnCase{"turn_circle_gallop_front.png", "scenes/circle-gallop.txt", "240", "front"},
                      TurnCase{"turn_eight_three_quarter.png", "scenes/figure-eight.txt", "120",
                               "three-quarter"},
                      TurnCase{"turn_eight_fixed.png", "scenes/figure-eight.txt", "230", "fixed"},
                      TurnCase{"turn_slalom_front.png", "scenes/slalom.txt", "190", "front"},
                      TurnCase{"turn_spot_three_quarter.png", "scenes/turn-on-spot.txt", "213",
                               "three-quarter"}),
    [](const auto& info) {
      std::string name = info.param.name;
      for (char& ch : name) if (ch == '.') ch = '_';
      return name;
    });

}  // namespace
}  // namespace dogwalk::testing
