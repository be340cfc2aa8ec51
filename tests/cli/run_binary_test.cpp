// The CLI test helper itself: streams are kept apart, exit codes and signals
// come through, large outputs do not deadlock.
#include "cli/run_binary.h"

#include <gtest/gtest.h>

namespace dogwalk::testing {
namespace {

TEST(RunBinaryTest, SeparatesStreamsAndExitCode) {
  const RunResult r = RunProgram("/bin/sh", {"-c", "echo out; echo err >&2; exit 7"});
  EXPECT_EQ(r.exit_code, 7);
  EXPECT_EQ(r.out, "out\n");
  EXPECT_EQ(r.err, "err\n");
}

TEST(RunBinaryTest, PassesArgumentsVerbatimWithoutAShell) {
  const RunResult r = RunProgram("/bin/echo", {"a b", "$HOME", "*"});
  EXPECT_EQ(r.out, "a b $HOME *\n");
}

TEST(RunBinaryTest, LargeOutputOnBothStreams) {
  // 1 MB on each stream, far past a pipe's buffer.
  const RunResult r = RunProgram(
      "/bin/sh", {"-c", "head -c 1000000 /dev/zero; head -c 1000000 /dev/zero >&2; echo x >&2"});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out.size(), 1000000u);
  EXPECT_EQ(r.err.size(), 1000002u);
}

TEST(RunBinaryTest, StdinCwdEnvAndSignals) {
  RunOptions options;
  options.stdin_text = "hello";
  options.cwd = "/";
  options.env = {"DOGWALK_TEST_VAR=42", "HOME=/nowhere"};
  const RunResult r = RunProgram("/bin/sh", {"-c", "cat; pwd; echo $DOGWALK_TEST_VAR $HOME"}, options);
  EXPECT_EQ(r.out, "hello/\n42 /nowhere\n");
  EXPECT_EQ(RunProgram("/bin/sh", {"-c", "kill -TERM $$"}).exit_code, 128 + 15);
  EXPECT_EQ(RunProgram("/nonexistent/program", {}).exit_code, 127);
}

TEST(RunBinaryTest, TempDirWritesAndCleansUp) {
  std::filesystem::path kept;
  {
    TempDir dir;
    kept = dir.path();
    const std::string file = dir.Write("sub/a.txt", std::string("x\0y", 3));
    EXPECT_EQ(std::filesystem::file_size(file), 3u);
  }
  EXPECT_FALSE(std::filesystem::exists(kept));
}

}  // namespace
}  // namespace dogwalk::testing
