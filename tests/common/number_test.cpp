// The one number syntax of scripts and dog definitions (common/number.h).
#include "dogwalk/common/number.h"

#include <cmath>

#include <gtest/gtest.h>

namespace dogwalk {
namespace {

TEST(NumberTest, DecimalNumbersOnly) {
  for (const auto& [text, value] :
       {std::pair<const char*, double>{"12", 12}, {"1.5", 1.5}, {".5", 0.5}, {"5.", 5},
        {"+2", 2}, {"+0.3", 0.3}, {"-1", -1}, {"1e3", 1000}, {"1E-3", 0.001}, {"-0", 0}}) {
    const std::optional<double> v = ParseDecimalNumber(text);
    ASSERT_TRUE(v) << text;
    EXPECT_EQ(*v, value) << text;
  }
  for (const char* bad : {"", "+", "-", ".", "nan", "inf", "-inf", "0x10", "1,5", "1e", "1e+",
                          "++1", "1.5s", " 1", "1 ", "1e400", "-1e400"}) {
    EXPECT_FALSE(ParseDecimalNumber(bad)) << "'" << bad << "'";
  }
  EXPECT_EQ(ParseDecimalNumber("1e-400"), 0.0);  // underflow is a tiny number, not an error
}

TEST(NumberTest, PrefixLeavesTheUnit) {
  EXPECT_EQ(DecimalNumberLength("1.5s"), 3u);
  EXPECT_EQ(DecimalNumberLength("2e3ms"), 3u);
  EXPECT_EQ(DecimalNumberLength("2em"), 1u);  // an 'e' without digits is the unit's
  EXPECT_EQ(DecimalNumberLength("km"), 0u);
  EXPECT_TRUE(std::isinf(DecimalNumberValue("1e400")));
  EXPECT_EQ(DecimalNumberValue("-1e400"), -HUGE_VAL);
}

}  // namespace
}  // namespace dogwalk
