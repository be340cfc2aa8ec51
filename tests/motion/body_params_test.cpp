// The body stage's sections of the dog definition: defaults, errors with positions.
#include <gtest/gtest.h>

#include "dogwalk/dog/dog_file.h"
#include "dogwalk/dog/dog_loader.h"
#include "dogwalk/skeleton/dog_skeleton.h"

namespace dogwalk {
namespace {

std::vector<std::string> LoadErrors(const std::string& text) {
  const DogFile file = DogFile::Parse(text, "scenes/dogs/x.dog");
  DiagnosticList errors;
  const RawDog raw = ReadRawDog(file, errors,
                                kSkeletonSection | kBodySections | kCurvesSection | kHullSection);
  ValidateSkeleton(raw.skeleton, raw.source, errors);  // adds nothing after errors
  std::vector<std::string> out;
  for (const Diagnostic& d : errors.items()) out.push_back(d.Format());
  return out;
}

TEST(BodyParamsTest, DefaultsLoadWithTheCurvesBesideTheDogFile) {
  EXPECT_EQ(LoadErrors("[curves]\nfile leg-cycles.txt\n"), std::vector<std::string>{});
}

TEST(BodyParamsTest, ProblemsAreReportedWithTheirPositions) {
  EXPECT_EQ(LoadErrors("[curves]\nfile leg-cycles.txt\n[body]\nhead_steadiness 2\ntail_lag 0.1\n"),
            (std::vector<std::string>{
                "scenes/dogs/x.dog:4:17: 'head_steadiness' must be between 0 and 1, got 2",
                "scenes/dogs/x.dog:5:1: unknown key 'tail_lag' in section '[body]'"}));
  EXPECT_EQ(LoadErrors("[skeleton]\nscapula_m 0.05\n[curves]\nfile leg-cycles.txt\n"),
            std::vector<std::string>{
                "scenes/dogs/x.dog:2:1: the shoulder joints must lie below the withers by less "
                "than the scapula's height (scapula_m x cos scapula_deg, 0.047 m), got 0.050 m "
                "below"});
  EXPECT_EQ(LoadErrors("[skeleton]\nscapula_deg 80\n[curves]\nfile leg-cycles.txt\n"),
            std::vector<std::string>{
                "scenes/dogs/x.dog:2:1: the shoulder joints must lie below the withers by less "
                "than the scapula's height (scapula_m x cos scapula_deg, 0.023 m), got 0.050 m "
                "below"});
  EXPECT_EQ(LoadErrors("[skeleton]\nscapula_pivot -0.1\n[curves]\nfile leg-cycles.txt\n"),
            std::vector<std::string>{
                "scenes/dogs/x.dog:2:15: 'scapula_pivot' must be between 0 and 0.9, got -0.1"});
  EXPECT_EQ(LoadErrors("[curves]\nfile nowhere.txt\n"),
            std::vector<std::string>{"scenes/dogs/nowhere.txt: no such file"});
  EXPECT_EQ(LoadErrors("[stand]\nfore_deg 1 2\n[curves]\nfile leg-cycles.txt\n"),
            (std::vector<std::string>{"scenes/dogs/x.dog:2:1: 'fore_deg' takes 3 number(s), got 2",
                                      "scenes/dogs/x.dog: section '[stand]' needs 'hind_deg'"}));
}

TEST(BodyParamsTest, SwingClearancesAreReadPerGaitAndCheckedForRange) {
  const DogFile file = DogFile::Parse(
      "[body]\nfore_clearance_m 0.07 0.1 0.2\nhind_clearance_m 0.05 0.08 0.16\n", "x.dog");
  DiagnosticList errors;
  const RawDog raw = ReadRawDog(file, errors, kBodySections);
  EXPECT_TRUE(errors.empty());
  EXPECT_EQ(raw.body.fore_clearance_m, (std::array<double, 3>{0.07, 0.1, 0.2}));
  EXPECT_EQ(raw.body.hind_clearance_m, (std::array<double, 3>{0.05, 0.08, 0.16}));
  EXPECT_EQ(LoadErrors("[curves]\nfile leg-cycles.txt\n[body]\nhind_clearance_m 0.05 0.08 0.9\n"
                       "fore_clearance_m 0.1\n"),
            (std::vector<std::string>{
                "scenes/dogs/x.dog:5:1: 'fore_clearance_m' takes 3 number(s), got 1",
                "scenes/dogs/x.dog:4:28: 'hind_clearance_m' must be between 0.005 and 0.5, got 0.9"}));
}

TEST(BodyParamsTest, GirdleRidesAreReadPerGaitAndCheckedForRange) {
  const DogFile file =
      DogFile::Parse("[body]\nfore_girdle_ride 1 0.5 0.2\nhind_girdle_ride 0 1.5 2\n", "x.dog");
  DiagnosticList errors;
  const RawDog raw = ReadRawDog(file, errors, kBodySections);
  EXPECT_TRUE(errors.empty());
  EXPECT_EQ(raw.body.fore_girdle_ride, (std::array<double, 3>{1, 0.5, 0.2}));
  EXPECT_EQ(raw.body.hind_girdle_ride, (std::array<double, 3>{0, 1.5, 2}));
  EXPECT_EQ(LoadErrors("[curves]\nfile leg-cycles.txt\n[body]\nfore_girdle_ride 1 -0.5 0\n"
                       "hind_girdle_ride 1 1\n"),
            (std::vector<std::string>{
                "scenes/dogs/x.dog:4:20: 'fore_girdle_ride' must be between 0 and 2, got -0.5",
                "scenes/dogs/x.dog:5:1: 'hind_girdle_ride' takes 3 number(s), got 2"}));
}

TEST(BodyParamsTest, HullSectionsAreReadAndTheirProblemsReported) {
  const DogFile file = DogFile::Parse(
      "[hull]\nchest_m 0.08 0.12 0.01\nfore_leg_radius_m 0.05 0.03 0.02 0.01\nring_segments 8\n",
      "x.dog");
  DiagnosticList errors;
  const RawDog raw = ReadRawDog(file, errors, kHullSection);
  EXPECT_TRUE(errors.empty());
  EXPECT_EQ(raw.hull.chest.half_width_m, 0.08);
  EXPECT_EQ(raw.hull.chest.half_height_m, 0.12);
  EXPECT_EQ(raw.hull.chest.top_m, 0.01);
  EXPECT_EQ(raw.hull.fore_leg_radius_m[3], 0.01);
  EXPECT_EQ(raw.hull.ring_segments, 8);
  EXPECT_EQ(raw.hull.loin.half_width_m, HullParams{}.loin.half_width_m);  // left out: default

  EXPECT_EQ(LoadErrors("[curves]\nfile leg-cycles.txt\n[hull]\nchest_m 0 0.1 0\n"
                       "ring_segments 10\ntail_radius_m 0.02\nwings 2\n"),
            (std::vector<std::string>{
                "scenes/dogs/x.dog:4:1: 'chest_m' needs a positive half width and half height, "
                "got 0 0.1",
                "scenes/dogs/x.dog:6:1: 'tail_radius_m' takes 2 number(s), got 1",
                "scenes/dogs/x.dog:5:1: 'ring_segments' must be a multiple of 4 from 4 to 64, "
                "got 10",
                "scenes/dogs/x.dog:7:1: unknown key 'wings' in section '[hull]'"}));
}

}  // namespace
}  // namespace dogwalk
