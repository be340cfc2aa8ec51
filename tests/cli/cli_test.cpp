// The dogwalk binary's top level: --version, --help, usage errors, stubs.
#include <gtest/gtest.h>

#include "cli/run_binary.h"

namespace dogwalk::testing {
namespace {

bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(CliTest, Version) {
  const RunResult r = RunDogwalk({"--version"});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out, std::string("dogwalk ") + DOGWALK_VERSION + "\n");
  EXPECT_EQ(r.err, "");
}

TEST(CliTest, HelpListsEverySubcommandAndExitCodes) {
  const RunResult r = RunDogwalk({"--help"});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.err, "");
  for (const char* name : {"render", "check", "trace", "diagram", "export"}) {
    EXPECT_TRUE(Contains(r.out, std::string("\n  ") + name + " ")) << name;
  }
  EXPECT_TRUE(Contains(r.out, "Exit codes: 0 ok, 1 usage, 2 bad input, 3 output failure"));
}

TEST(CliTest, CheckHelpHasExamples) {
  const RunResult r = RunDogwalk({"check", "--help"});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.err, "");
  EXPECT_TRUE(Contains(r.out, "Usage: dogwalk check [OPTIONS] SCRIPT")) << r.out;
  EXPECT_TRUE(Contains(r.out, "Examples:\n  dogwalk check scenes/demo.txt\n")) << r.out;
}

TEST(CliTest, UsageErrorsExitOne) {
  RunResult r = RunDogwalk({});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, "A subcommand is required\nRun with --help for more information.\n");
  r = RunDogwalk({"check"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "SCRIPT is required\nRun with --help for more information.\n");
  r = RunDogwalk({"check", "a.txt", "b.txt"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "The following argument was not expected: b.txt\nRun with --help for more information.\n");
  r = RunDogwalk({"fly"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.out, "");
}

// A subcommand whose help still says "(not built yet)" must say so when run
// and exit 4, whatever its arguments; once built, its own tests take over.
TEST(CliTest, StubsSayNotBuiltYet) {
  const std::string help = RunDogwalk({"--help"}).out;
  for (const char* name : {"render", "trace", "diagram", "export"}) {
    const size_t line = help.find(std::string("\n  ") + name + " ");
    ASSERT_NE(line, std::string::npos) << name;
    if (help.substr(line, help.find('\n', line + 1) - line).find("(not built yet)") ==
        std::string::npos) {
      continue;
    }
    const RunResult r = RunDogwalk({name, "scenes/demo.txt", "--frames", "0-3"});
    EXPECT_EQ(r.exit_code, 4) << name;
    EXPECT_EQ(r.out, "") << name;
    EXPECT_EQ(r.err, std::string("dogwalk: '") + name + "' is not built yet in this version\n");
  }
}

}  // namespace
}  // namespace dogwalk::testing
