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
  const RawDog raw = ReadRawDog(file, errors, kSkeletonSection | kBodySections | kCurvesSection);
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
  EXPECT_EQ(LoadErrors("[skeleton]\nscapula_m 0.04\n[curves]\nfile leg-cycles.txt\n"),
            std::vector<std::string>{
                "scenes/dogs/x.dog:2:1: the shoulder joints must lie below the withers by less "
                "than the scapula (0.040 m), got 0.050 m below"});
  EXPECT_EQ(LoadErrors("[curves]\nfile nowhere.txt\n"),
            std::vector<std::string>{"scenes/dogs/nowhere.txt: no such file"});
  EXPECT_EQ(LoadErrors("[stand]\nfore_deg 1 2\n[curves]\nfile leg-cycles.txt\n"),
            (std::vector<std::string>{"scenes/dogs/x.dog:2:1: 'fore_deg' takes 3 number(s), got 2",
                                      "scenes/dogs/x.dog: section '[stand]' needs 'hind_deg'"}));
}

}  // namespace
}  // namespace dogwalk
