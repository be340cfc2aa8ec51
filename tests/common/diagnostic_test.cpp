#include "dogwalk/common/diagnostic.h"

#include <gtest/gtest.h>

#include "dogwalk/common/text_file.h"

namespace dogwalk {
namespace {

TEST(DiagnosticTest, FormatsPositionParts) {
  EXPECT_EQ((Diagnostic{{"walk.txt", 3, 7}, "bad"}).Format(), "walk.txt:3:7: bad");
  EXPECT_EQ((Diagnostic{{"walk.txt", 3, 0}, "bad"}).Format(), "walk.txt:3: bad");
  EXPECT_EQ((Diagnostic{{"walk.txt", 0, 0}, "no such file"}).Format(), "walk.txt: no such file");
}

TEST(DiagnosticTest, ListKeepsAtMostTheBoundAndCountsTheRest) {
  DiagnosticList list;
  for (int i = 0; i < 25; ++i) list.Add({"a", i + 1, 1}, "x");
  EXPECT_EQ(list.size(), kMaxDiagnostics);
  try {
    list.ThrowIfAny();
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.diagnostics().size(), kMaxDiagnostics);
    EXPECT_NE(std::string(e.what()).find("... and 5 more error(s) not shown"), std::string::npos);
  }
}

TEST(TextFileTest, RejectsNulAndBadUtf8WithPosition) {
  try {
    CheckIsText(std::string("ab\ncd\0e", 7), "f.txt");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "f.txt:2:3: this is a binary file (it contains a NUL byte), expected a text file");
  }
  try {
    CheckIsText("ok\n\xC3\x28", "f.txt");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "f.txt:2:1: invalid UTF-8 byte 0xC3, expected a UTF-8 text file");
  }
  EXPECT_NO_THROW(CheckIsText("caf\xC3\xA9 \xE2\x82\xAC", "f.txt"));
}

TEST(TextFileTest, MissingFileAndFolder) {
  try {
    ReadTextFile("/nonexistent/dir/x.txt");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/dir/x.txt: no such file");
  }
  try {
    ReadTextFile("/tmp");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "/tmp: is a folder, expected a text file");
  }
}

}  // namespace
}  // namespace dogwalk

namespace dogwalk {
namespace {

TEST(TextFileTest, NulIsReportedAsBinaryEvenAfterBadUtf8) {
  // A PNG starts with byte 0x89 (not UTF-8) and has NUL bytes a few bytes on.
  const std::string png("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16);
  try {
    CheckIsText(png, "frame.png");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "frame.png:3:1: this is a binary file (it contains a NUL byte), expected a text file");
  }
}

}  // namespace
}  // namespace dogwalk
