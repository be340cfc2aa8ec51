#include "dogwalk/gait/gait_params.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>

#include "dogwalk/dog/dog_file.h"
#include "dogwalk/dog/dog_loader.h"
#include "gait/gait_test_util.h"

namespace dogwalk {
namespace {

using testing::DefaultParams;

struct Table1Row {
  Gait gait;
  double stance_min_s, stance_max_s, swing_min_s, swing_max_s, period_min_s, period_max_s;
};

// The paper's Table 1 (seconds).
constexpr Table1Row kTable1[] = {
    {Gait::kWalk, 0.60, 0.63, 0.26, 0.33, 0.86, 0.96},
    {Gait::kTrot, 0.17, 0.20, 0.20, 0.23, 0.37, 0.43},
    {Gait::kGallop, 0.10, 0.13, 0.26, 0.33, 0.36, 0.43},
};

TEST(GaitParams, DefaultDogMatchesTable1AtEachReferenceSpeed) {
  const GaitParams& p = DefaultParams();
  for (const Table1Row& row : kTable1) {
    SCOPED_TRACE(std::string(GaitName(row.gait)));
    const GaitTiming& t = p[row.gait];
    const double v = t.reference_speed_mps;
    EXPECT_GE(t.StanceS(v), row.stance_min_s);
    EXPECT_LE(t.StanceS(v), row.stance_max_s);
    EXPECT_GE(t.swing_s, row.swing_min_s);
    EXPECT_LE(t.swing_s, row.swing_max_s);
    EXPECT_GE(t.PeriodS(v), row.period_min_s);
    EXPECT_LE(t.PeriodS(v), row.period_max_s);
  }
}

TEST(GaitParams, StanceShrinksWithSpeedAndIsClampedToTheBand) {
  const GaitTiming& trot = DefaultParams()[Gait::kTrot];
  EXPECT_GT(trot.StanceS(1.5), trot.StanceS(2.0));
  EXPECT_GT(trot.StanceS(2.0), trot.StanceS(2.5));
  // Power law: doubling the speed divides stance by 2^exponent.
  EXPECT_NEAR(trot.StanceS(1.2) / trot.StanceS(2.4), std::pow(2.0, trot.stance_speed_exponent),
              1e-12);
  EXPECT_EQ(trot.StanceS(0.0), trot.StanceS(trot.band_min_mps));
  EXPECT_EQ(trot.StanceS(50.0), trot.StanceS(trot.band_max_mps));
}

TEST(GaitParams, DefaultDogCoversEveryScriptSpeedUpToEightMetresPerSecond) {
  const GaitParams& p = DefaultParams();
  EXPECT_GE(p.top_speed_mps, 8.0);
  EXPECT_GE(p[Gait::kGallop].band_max_mps, p.top_speed_mps);
}

TEST(GaitParams, FroudeThresholdsGiveSpeedsFromHipHeight) {
  const GaitParams& p = DefaultParams();
  EXPECT_NEAR(p.UpSpeedMps(Gait::kWalk), std::sqrt(0.55 * 9.81 * 0.36), 1e-12);
  EXPECT_NEAR(p.DownSpeedMps(Gait::kTrot), std::sqrt(0.40 * 9.81 * 0.36), 1e-12);
  EXPECT_NEAR(p.UpSpeedMps(Gait::kTrot), std::sqrt(2.5 * 9.81 * 0.36), 1e-12);
  EXPECT_NEAR(p.DownSpeedMps(Gait::kGallop), std::sqrt(2.0 * 9.81 * 0.36), 1e-12);
}

TEST(GaitParams, ChooseHasHysteresisAndSkipsGaitsOnSuddenChanges) {
  const GaitParams& p = DefaultParams();
  const double between_walk_and_trot = 1.3;  // above 1.19 (down), below 1.39 (up)
  EXPECT_EQ(p.Choose(Gait::kWalk, between_walk_and_trot), Gait::kWalk);
  EXPECT_EQ(p.Choose(Gait::kTrot, between_walk_and_trot), Gait::kTrot);
  EXPECT_EQ(p.Choose(Gait::kWalk, 1.40), Gait::kTrot);
  EXPECT_EQ(p.Choose(Gait::kTrot, 1.18), Gait::kWalk);
  EXPECT_EQ(p.Choose(Gait::kTrot, 2.8), Gait::kTrot);
  EXPECT_EQ(p.Choose(Gait::kGallop, 2.8), Gait::kGallop);
  EXPECT_EQ(p.Choose(Gait::kStand, 0.07), Gait::kStand);
  EXPECT_EQ(p.Choose(Gait::kWalk, 0.07), Gait::kWalk);
  EXPECT_EQ(p.Choose(Gait::kWalk, 0.04), Gait::kStand);
  EXPECT_EQ(p.Choose(Gait::kStand, 6.5), Gait::kGallop);
  EXPECT_EQ(p.Choose(Gait::kGallop, 0.0), Gait::kStand);
  EXPECT_EQ(p.Choose(Gait::kGallop, 0.9), Gait::kWalk);
}

TEST(GaitParams, MinPawsDownIsExact) {
  const std::array<double, kLegCount> trot{0, 0.5, 0.5, 0};
  EXPECT_EQ(MinPawsDown(trot, 0.5), 2);
  EXPECT_EQ(MinPawsDown(trot, 0.6), 2);
  EXPECT_EQ(MinPawsDown(trot, 0.45), 0);  // flight phase
  const std::array<double, kLegCount> walk{0, 0.5, 0.82, 0.33};
  EXPECT_EQ(MinPawsDown(walk, 0.75), 2);  // RH and RF swings overlap
  EXPECT_EQ(MinPawsDown(walk, 0.9), 3);
  EXPECT_EQ(MinPawsDown(walk, 0.6), 2);
  EXPECT_EQ(MinPawsDown(walk, 0.4), 1);
}

// A complete, valid gait definition; tests break one line of it.
const char* const kGoodDog =
    "[gait walk]\n"                          // 1
    "swing_s 0.3\n"                          // 2
    "stance_s 0.6\n"                         // 3
    "reference_speed_mps 0.7\n"              // 4
    "stance_speed_exponent 0.7\n"            // 5
    "speed_band_mps 0.05 1.45\n"             // 6
    "lift_off_phase 0 0.5 0.82 0.33\n"       // 7
    "[gait trot]\n"                          // 8
    "swing_s 0.215\n"                        // 9
    "stance_s 0.185\n"                       // 10
    "reference_speed_mps 2.0\n"              // 11
    "stance_speed_exponent 0.8\n"            // 12
    "speed_band_mps 1.15 3.05\n"             // 13
    "lift_off_phase 0 0.5 0.52 0.02\n"       // 14
    "[gait gallop]\n"                        // 15
    "swing_s 0.3\n"                          // 16
    "stance_s 0.115\n"                       // 17
    "reference_speed_mps 4.5\n"              // 18
    "stance_speed_exponent 0.8\n"            // 19
    "speed_band_mps 2.6 9.0\n"               // 20
    "lift_off_phase 0 0.21 0.82 0.68\n"      // 21
    "[gait choice]\n"                        // 22
    "steady_travel_fraction 0.9\n"          // 23
    "walk_to_trot_froude 0.55\n"             // 24
    "trot_to_walk_froude 0.40\n"             // 25
    "trot_to_gallop_froude 2.5\n"            // 26
    "gallop_to_trot_froude 2.0\n"            // 27
    "start_speed_mps 0.10\n"                 // 28
    "stop_speed_mps 0.05\n"                  // 29
    "top_speed_mps 9.0\n"                    // 30
    "min_stance_s 0.04\n"                    // 31
    "travel_height_fraction 0.9\n";         // 32

// Loads kGoodDog with line `line` (1-based) replaced; returns every message.
std::string LoadErrors(int line, const std::string& replacement) {
  std::string text;
  int n = 0;
  for (const char* p = kGoodDog; *p != 0;) {
    const char* eol = std::strchr(p, '\n');
    ++n;
    text += n == line ? replacement : std::string(p, eol);
    text += '\n';
    p = eol + 1;
  }
  const DogFile dog = DogFile::Parse(text, "t.dog");
  DiagnosticList errors;
  const RawDog raw = ReadRawDog(dog, errors, kGaitSections);
  if (errors.empty()) ValidateGait(raw, errors);
  std::string out;
  for (const Diagnostic& d : errors.items()) out += d.Format() + "\n";
  return out;
}

TEST(GaitParams, GoodDefinitionHasNoErrors) { EXPECT_EQ(LoadErrors(0, ""), ""); }

TEST(GaitParams, HysteresisThresholdsMustBeOrdered) {
  EXPECT_EQ(LoadErrors(25, "trot_to_walk_froude 0.6"),
            "t.dog:25:1: 'trot_to_walk_froude' (0.6) must be below 'walk_to_trot_froude' (0.55), "
            "so the gait choice has hysteresis and cannot chatter\n");
  EXPECT_EQ(LoadErrors(29, "stop_speed_mps 0.2"),
            "t.dog:29:1: 'stop_speed_mps' (0.2) must be below 'start_speed_mps' (0.1), so the "
            "gait choice has hysteresis and cannot chatter\n");
}

TEST(GaitParams, BandsMustCoverWhereTheyAreUsedAndNotOverlapBeyondNeighbours) {
  EXPECT_EQ(LoadErrors(13, "speed_band_mps 1.25 3.05"),
            "t.dog:13:1: the trot speed band 1.25..3.05 m/s must cover 1.189..2.971 m/s, where "
            "the gait choice uses it ([gait choice] thresholds)\n");
  EXPECT_EQ(LoadErrors(6, "speed_band_mps 0.05 2.7"),
            "t.dog:6:1: the walk speed band overlaps the gallop band; a band may overlap only "
            "the next gait's\n");
  EXPECT_EQ(LoadErrors(20, "speed_band_mps 2.6 8.0"),
            "t.dog:20:1: the gallop speed band 2.6..8 m/s must cover 2.658..9.000 m/s, where the "
            "gait choice uses it ([gait choice] thresholds and top_speed_mps)\n");
  EXPECT_EQ(LoadErrors(6, "speed_band_mps 0.05 0.04"),
            "t.dog:6:21: the walk speed band must end above where it starts (0.05 m/s), got 0.04\n");
}

TEST(GaitParams, PhasesAreRelativeToLeftFore) {
  EXPECT_EQ(LoadErrors(7, "lift_off_phase 0.1 0.5 0.82 0.33"),
            "t.dog:7:16: lift_off_phase is relative to LF, so its first value (LF) must be 0\n");
  EXPECT_EQ(LoadErrors(7, "lift_off_phase 0 1.5 0.82 0.33"),
            "t.dog:7:18: 'lift_off_phase' must be between 0 and 0.999999, got 1.5\n");
}

TEST(GaitParams, ASwingLongerThanTheShortestPeriodIsRefused) {
  EXPECT_EQ(LoadErrors(16, "swing_s 0.4"),
            "t.dog:10:1: at 3.05 m/s the trot period is 0.347 s, which must be longer than the "
            "longest swing (0.400 s) plus min_stance_s (0.040 s)\n");
}

TEST(GaitParams, AWalkThatWouldStandOnOnePawIsRefused) {
  EXPECT_EQ(LoadErrors(3, "stance_s 0.3"),
            "t.dog:3:1: at 1.45 m/s the walk (duty factor 0.375) has only 1 paw(s) down at "
            "times; a walk needs at least 2\n");
}

TEST(GaitParams, MissingAndUnknownKeysAreReported) {
  EXPECT_EQ(LoadErrors(31, ""), "t.dog: section '[gait choice]' needs 'min_stance_s'\n");
  EXPECT_EQ(LoadErrors(31, "min_stance_s 0.04\nswing_time 3"),
            "t.dog:32:1: unknown key 'swing_time' in section '[gait choice]'\n");
  const std::string misspelt = LoadErrors(22, "[gait chioce]");
  EXPECT_EQ(misspelt.substr(0, misspelt.find("t.dog:23")),
            "t.dog:22:1: unknown section '[gait chioce]', expected '[gait walk]', '[gait trot]', "
            "'[gait gallop]' or '[gait choice]'\n"
            "t.dog: the dog definition needs a '[gait choice]' section\n");
}

}  // namespace
}  // namespace dogwalk
