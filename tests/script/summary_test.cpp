#include "dogwalk/script/summary.h"

#include <gtest/gtest.h>

namespace dogwalk {
namespace {

TEST(SummaryTest, StandingScriptAndUnits) {
  const Script s = ParseScript("duration 2.5\nfps 24\nsize 640x480\nhud on\n", "stand.txt");
  EXPECT_EQ(ScriptSummary(s),
            "script     stand.txt\n"
            "duration   2.5 s  (line 1)\n"
            "frames     60 (0-59, frame k at t = k / fps)\n"
            "fps        24  (line 2)\n"
            "size       640x480  (line 3)\n"
            "camera     follow  (default)\n"
            "format     png  (default)\n"
            "output     (default)\n"
            "dog        (default)\n"
            "hud        on  (line 4)\n"
            "speed      0 m/s (no keyframes: the dog stands)\n"
            "keyframes  0\n");
}

TEST(SummaryTest, DurationFromTheLastKeyAndSpeedRange) {
  const Script s = ParseScript("0 1.5 ease\n2 36km/h hold\n3 0.5\n", "k.txt");
  const SummaryRows rows = ScriptSummaryRows(s);
  ASSERT_EQ(rows.size(), 12u);
  EXPECT_EQ(rows[1], (std::pair<std::string, std::string>{"duration",
                                                          "3 s  (time of the last keyframe)"}));
  EXPECT_EQ(rows[10].second, "0.5-10 m/s (1.8-36 km/h)");
  EXPECT_EQ(rows[11].second, "3");
}

TEST(SummaryTest, FormatAlignsLabelsAndIndentsContinuationLines) {
  EXPECT_EQ(FormatSummary({{"a", "1"}, {"gaits", "walk 0-2 s\ntrot 2-5 s"}}),
            "a      1\n"
            "gaits  walk 0-2 s\n"
            "       trot 2-5 s\n");
  EXPECT_EQ(FormatSummary({}), "");
}

}  // namespace
}  // namespace dogwalk
