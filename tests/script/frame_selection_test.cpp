#include "dogwalk/script/frame_selection.h"

#include <gtest/gtest.h>

#include "dogwalk/common/diagnostic.h"

namespace dogwalk {
namespace {

using Frames = std::vector<long long>;

std::string Errors(std::string_view spec, long long frame_count) {
  try {
    ParseFrameSelection(spec, frame_count);
    return "";
  } catch (const InputError& e) {
    return e.what();
  }
}

TEST(FrameSelectionTest, SingleFramesAndRanges) {
  EXPECT_EQ(ParseFrameSelection("0", 10), Frames({0}));
  EXPECT_EQ(ParseFrameSelection("9", 10), Frames({9}));
  EXPECT_EQ(ParseFrameSelection("2-5", 10), Frames({2, 3, 4, 5}));
  EXPECT_EQ(ParseFrameSelection("3-3", 10), Frames({3}));
  EXPECT_EQ(ParseFrameSelection("0-9", 10), Frames({0, 1, 2, 3, 4, 5, 6, 7, 8, 9}));
}

TEST(FrameSelectionTest, Steps) {
  EXPECT_EQ(ParseFrameSelection("0-9x3", 10), Frames({0, 3, 6, 9}));
  EXPECT_EQ(ParseFrameSelection("1-9:4", 10), Frames({1, 5, 9}));
  EXPECT_EQ(ParseFrameSelection("1-8x4", 10), Frames({1, 5}));
  EXPECT_EQ(ParseFrameSelection("4-4x100", 10), Frames({4}));
  EXPECT_EQ(ParseFrameSelection("0-9x1", 10), ParseFrameSelection("0-9", 10));
}

TEST(FrameSelectionTest, ListsAreSortedAndDeduplicated) {
  EXPECT_EQ(ParseFrameSelection("7,1-3,2", 10), Frames({1, 2, 3, 7}));
  EXPECT_EQ(ParseFrameSelection("0-9x2, 1-9x2", 10), Frames({0, 1, 2, 3, 4, 5, 6, 7, 8, 9}));
  EXPECT_EQ(ParseFrameSelection("5,5,5", 10), Frames({5}));
  EXPECT_EQ(ParseFrameSelection("  1 ,\t2 ,3  ", 10), Frames({1, 2, 3}));
}

TEST(FrameSelectionTest, OvershootingRangesAreClamped) {
  // A farm chunking 480 frames by 100 asks for 400-499.
  const Frames frames = ParseFrameSelection("400-499", 480);
  ASSERT_EQ(frames.size(), 80u);
  EXPECT_EQ(frames.front(), 400);
  EXPECT_EQ(frames.back(), 479);
  EXPECT_EQ(ParseFrameSelection("470-1000000000x5", 480), Frames({470, 475}));
  EXPECT_EQ(ParseFrameSelection("0-999999999999999999", 3), Frames({0, 1, 2}));
}

TEST(FrameSelectionTest, LargeSelectionIsLinear) {
  const Frames frames = ParseFrameSelection("0-9999999, 0-9999999, 5", 10'000'000);
  ASSERT_EQ(frames.size(), 10'000'000u);
  EXPECT_EQ(frames[1234567], 1234567);
}

TEST(FrameSelectionErrorTest, Messages) {
  EXPECT_EQ(Errors("", 10),
            "--frames:1:1: expected frames such as '0-99', '0-99x10' or '0,5,9', got nothing");
  EXPECT_EQ(Errors("   ", 10),
            "--frames:1:4: expected frames such as '0-99', '0-99x10' or '0,5,9', got nothing");
  EXPECT_EQ(Errors("abc", 10), "--frames:1:1: expected a frame number (0 or more), got 'abc'");
  EXPECT_EQ(Errors("1-abc", 10), "--frames:1:3: expected a frame number (0 or more), got 'abc'");
  EXPECT_EQ(Errors("-5", 10), "--frames:1:1: expected a frame number (0 or more), got '-5'");
  EXPECT_EQ(Errors("1-", 10), "--frames:1:3: expected a frame number (0 or more), got the end");
  EXPECT_EQ(Errors("1,", 10), "--frames:1:3: expected a frame number (0 or more), got the end");
  EXPECT_EQ(Errors("1,,2", 10), "--frames:1:3: expected a frame number (0 or more), got ','");
  EXPECT_EQ(Errors("5a", 10), "--frames:1:2: expected ',' or the end after a frame range, got 'a'");
  EXPECT_EQ(Errors("1 2", 10), "--frames:1:3: expected ',' or the end after a frame range, got '2'");
  EXPECT_EQ(Errors("1.5", 10),
            "--frames:1:2: expected ',' or the end after a frame range, got '.5'");
  EXPECT_EQ(Errors("5-2", 10),
            "--frames:1:1: range 5-2 is reversed, expected FIRST-LAST with FIRST <= LAST");
  EXPECT_EQ(Errors("0,12", 10),
            "--frames:1:3: frame 12 is past the last frame 9 (the script has 10 frames, numbered "
            "from 0)");
  EXPECT_EQ(Errors("10", 10),
            "--frames:1:1: frame 10 is past the last frame 9 (the script has 10 frames, numbered "
            "from 0)");
  EXPECT_EQ(Errors("20-30", 10),
            "--frames:1:1: range 20-30 starts past the last frame 9 (the script has 10 frames, "
            "numbered from 0)");
  EXPECT_EQ(Errors("0-9x0", 10), "--frames:1:5: step must be a whole number of at least 1, got '0'");
  EXPECT_EQ(Errors("0-9:", 10), "--frames:1:5: expected a step after ':', got the end");
  EXPECT_EQ(Errors("0-9x-2", 10), "--frames:1:5: expected a step after 'x', got '-2'");
  EXPECT_EQ(Errors("99999999999999999999", 10),
            "--frames:1:1: number '99999999999999999999' is too large");
}

TEST(FrameSelectionErrorTest, EveryBadItemIsReported) {
  EXPECT_EQ(Errors("1, x, 5-2, 3, 0-4x0", 10),
            "--frames:1:4: expected a frame number (0 or more), got 'x'\n"
            "--frames:1:7: range 5-2 is reversed, expected FIRST-LAST with FIRST <= LAST\n"
            "--frames:1:19: step must be a whole number of at least 1, got '0'");
}

}  // namespace
}  // namespace dogwalk
