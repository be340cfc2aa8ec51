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

}  // namespace
}  // namespace dogwalk::testing
