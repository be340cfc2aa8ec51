#include "dogwalk/output/path_pattern.h"

#include <gtest/gtest.h>

namespace dogwalk {
namespace {

PathPattern P(std::string_view text) { return PathPattern::Parse(text, FileLoc{"--output"}); }

std::string ErrorOf(std::string_view text) {
  try {
    P(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(PathPattern, HashesPadToTheirCount) {
  EXPECT_EQ(P("out/walk/walk.####.png").Format(7), "out/walk/walk.0007.png");
  EXPECT_EQ(P("f#.exr").Format(12), "f12.exr");
  EXPECT_EQ(P("f###.png").Format(12345), "f12345.png");
}

TEST(PathPattern, PrintfStyle) {
  EXPECT_EQ(P("walk.%04d.png").Format(42), "walk.0042.png");
  EXPECT_EQ(P("walk.%d.png").Format(42), "walk.42.png");
  EXPECT_EQ(P("100%%/w.%03d.png").Format(5), "100%/w.005.png");
}

TEST(PathPattern, NoTokenAndExtension) {
  const PathPattern p = P("poster.PNG");
  EXPECT_FALSE(p.has_frame_number());
  EXPECT_EQ(p.Format(3), "poster.PNG");
  EXPECT_EQ(p.Extension(), "png");
  EXPECT_EQ(P("a/b.####.exr").Extension(), "exr");
  EXPECT_EQ(P("a/b.####").Extension(), "");
}

TEST(PathPattern, ErrorsSayWhatIsExpected) {
  EXPECT_EQ(ErrorOf("a.##.b.##.png"),
            "--output: output pattern 'a.##.b.##.png' has a second frame number at column 8; "
            "expected one frame number written as #### or %04d");
  EXPECT_EQ(ErrorOf("a.%s.png"),
            "--output: output pattern 'a.%s.png' has '%' at column 3 that is not %d, %0Nd or %%; "
            "expected one frame number written as #### or %04d");
  EXPECT_EQ(ErrorOf("a.%4d.png"),
            "--output: output pattern 'a.%4d.png' has '%' at column 3 that is not %d, %0Nd or %%; "
            "expected one frame number written as #### or %04d");
  EXPECT_EQ(ErrorOf("a%"),
            "--output: output pattern 'a%' ends with a lone '%'; expected one frame number "
            "written as #### or %04d");
  EXPECT_EQ(ErrorOf(""),
            "--output: output pattern '' is empty; expected a path such as out/walk/walk.####.png");
}

TEST(PathPattern, DefaultUsesTheScriptName) {
  EXPECT_EQ(DefaultPattern("scenes/demo.txt", "png"), "out/demo/demo.####.png");
  EXPECT_EQ(DefaultPattern("/tmp/x/run#2.txt", "exr"), "out/run_2/run_2.####.exr");
}

}  // namespace
}  // namespace dogwalk
