// What every output of dogwalk promises whatever stands at its path or
// happens to the process (docs/robustness.md, "Outputs"): no link is written
// through, devices stay devices, SIGINT / SIGTERM / a file-size limit leave
// nothing behind with a message and an exit code, a broken stderr does not
// change the outcome, and --skip-existing keeps only whole frames. Cases that
// fit the catalogue's shape (refused, nothing written) are in bad_input_test.cpp.
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "cli/run_binary.h"
#include "dogwalk/common/atomic_file.h"
#include "dogwalk/common/text_file.h"
#include "dogwalk/output/frame_check.h"

namespace dogwalk::testing {
namespace {
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// Runs a shell command line with $D the dogwalk binary, in `cwd`.
RunResult Sh(const std::string& command, const fs::path& cwd) {
  return RunProgram("/bin/sh", {"-c", command},
                    RunOptions{.stdin_text = {}, .cwd = cwd.string(),
                               .env = {std::string("D=") + DOGWALK_BINARY}});
}

const std::string kShort = "duration 2\n0 0\n1 1.5\n";
// Long enough that trace and export are still writing when the signal comes
// (80 MB of trace), and that loading kVeryLong takes seconds (it is the
// longest script the 4 h bound allows; a longer one is refused at once).
const std::string kLong = "duration 4000\n0 0.8\n100 3\n";
const std::string kVeryLong = "duration 14400\n0 0.8\n100 3\n";

TEST(OutputSafety, AnExistingLinkIsReplacedNeverWrittenThrough) {
  TempDir dir;
  dir.Write("s.txt", kShort);
  dir.Write("victim.txt", "precious");
  fs::create_symlink("victim.txt", dir.path() / "t.csv");
  const RunResult r = Sh("$D trace s.txt -o t.csv --overwrite", dir.path());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(fs::is_symlink(dir.path() / "t.csv"));
  EXPECT_EQ(ReadAll(dir.path() / "victim.txt"), "precious");
  EXPECT_EQ(ReadAll(dir.path() / "t.csv").substr(0, 6), "frame,");
  EXPECT_EQ(Names(dir.path()), (std::vector<std::string>{"s.txt", "t.csv", "victim.txt"}));
}

TEST(OutputSafety, DevicesAndStandardOutputAreWrittenDirectly) {
  TempDir dir;
  dir.Write("s.txt", kShort);
  RunResult file = Sh("$D trace s.txt -o t.csv", dir.path());
  ASSERT_EQ(file.exit_code, 0) << file.err;
  const std::string trace = ReadAll(dir.path() / "t.csv");
  for (const char* target : {"-", "/dev/stdout", "/dev/fd/1"}) {
    const RunResult r = Sh(std::string("$D trace s.txt -o ") + target, dir.path());
    EXPECT_EQ(r.exit_code, 0) << target << r.err;
    EXPECT_EQ(r.out, trace) << target;
  }
  // A shell's redirection is kept (its offset and O_APPEND), not reopened.
  const RunResult appended = Sh("echo head > a.csv && $D trace s.txt -o /dev/stdout >> a.csv", dir.path());
  EXPECT_EQ(appended.exit_code, 0) << appended.err;
  EXPECT_EQ(ReadAll(dir.path() / "a.csv"), "head\n" + trace);
  const RunResult null = Sh("$D export s.txt -o /dev/null && $D diagram s.txt -o /dev/null", dir.path());
  EXPECT_EQ(null.exit_code, 0) << null.err;
  struct stat st {};
  ASSERT_EQ(stat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode)) << "/dev/null was replaced";
  const RunResult png = Sh("$D diagram s.txt -o - | head -c 8 | od -An -c", dir.path());
  EXPECT_NE(png.out.find("P   N   G"), std::string::npos) << png.out;
  // A FIFO gets the bytes in order.
  ASSERT_EQ(mkfifo((dir.path() / "pipe").c_str(), 0600), 0);
  const RunResult fifo = Sh("cat pipe > from-fifo.csv & $D trace s.txt -o pipe; rc=$?; wait; exit $rc", dir.path());
  EXPECT_EQ(fifo.exit_code, 0) << fifo.err;
  EXPECT_EQ(ReadAll(dir.path() / "from-fifo.csv"), trace);
}

// Where a signalled run's stderr goes: beside the test folder, so the
// folder holds only what dogwalk wrote.
std::string Err(const TempDir& dir) { return dir.path().string() + ".stderr"; }

// True once process `pid` handles `sig` (its SigCgt mask in /proc): it has
// started and installed its handlers.
bool Catches(pid_t pid, int sig) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("SigCgt:", 0) == 0) return (std::stoull(line.substr(7), nullptr, 16) >> (sig - 1)) & 1;
  }
  return false;
}

bool HasTemporary(const fs::path& folder) {
  for (const std::string& name : Names(folder)) {
    if (name.find(".tmp-") != std::string::npos) return true;
  }
  return false;
}

TEST(OutputSafety, SigintAndSigtermStopTraceAndExportLeavingNothing) {
  TempDir dir;
  dir.Write("long.txt", kLong);
  for (const char* command : {"trace", "export"}) {
    for (int sig : {SIGINT, SIGTERM}) {
      const Signalled s = RunAndSignal({command, "long.txt", "-o", "out.data"}, dir.path(), Err(dir),
                                       [&](pid_t) { return HasTemporary(dir.path()); }, sig);
      EXPECT_TRUE(s.ready) << command << ": never started writing";
      EXPECT_EQ(s.exit_code, 128 + sig) << command << s.err;
      EXPECT_EQ(s.err, std::string("dogwalk: interrupted by ") +
                           (sig == SIGINT ? "SIGINT" : "SIGTERM") + "; nothing written\n")
          << command;
      EXPECT_EQ(Names(dir.path()), std::vector<std::string>{"long.txt"}) << command;
    }
  }
  // Before any output exists (loading a script that takes seconds, once the
  // handler is in place) the signal ends the run at once, saying so.
  dir.Write("very-long.txt", kVeryLong);
  const Signalled early = RunAndSignal({"trace", "very-long.txt", "-o", "out.data"}, dir.path(), Err(dir),
                                       [](pid_t pid) { return Catches(pid, SIGTERM); }, SIGTERM);
  EXPECT_TRUE(early.ready) << "never installed its handlers";
  EXPECT_EQ(early.exit_code, 143);
  EXPECT_EQ(early.err, "dogwalk: interrupted by SIGTERM\n");
  EXPECT_EQ(Names(dir.path()), (std::vector<std::string>{"long.txt", "very-long.txt"}));
}

TEST(OutputSafety, AnInheritedIgnoredSigintStaysIgnored) {
  TempDir dir;
  dir.Write("long.txt", kLong);
  const Signalled s = RunAndSignal({"trace", "long.txt", "-o", "out.csv"}, dir.path(), Err(dir),
                                   [&](pid_t) { return HasTemporary(dir.path()); }, SIGINT,
                                   /*ignore_sigint=*/true);
  EXPECT_TRUE(s.ready) << "stopped by an ignored SIGINT";
  EXPECT_EQ(s.exit_code, 143) << s.err;  // the SIGTERM after it
  EXPECT_EQ(Names(dir.path()), std::vector<std::string>{"long.txt"});
}

TEST(OutputSafety, AFileSizeLimitIsExit3WithAMessageForEveryWriter) {
  // SIGXFSZ is not ignored by the shell: dogwalk ignores it itself.
  TempDir dir;
  dir.Write("s.txt", kShort);
  for (const std::string command : {"$D trace s.txt -o out.csv", "$D export s.txt -o out.bvh",
                                    "$D render s.txt --quiet --frames 0-3 --output out.####.png"}) {
    const RunResult r = Sh("ulimit -f 2 && " + command, dir.path());
    EXPECT_EQ(r.exit_code, 3) << command << r.err;
    EXPECT_NE(r.err.find(": File too large\n"), std::string::npos) << command << r.err;
    EXPECT_EQ(Names(dir.path()), std::vector<std::string>{"s.txt"}) << command;
  }
}

TEST(OutputSafety, ABrokenStderrDoesNotChangeTheOutcome) {
  TempDir dir;
  dir.Write("s.txt", kShort);
  // Progress and summary into a full or closed stderr: every frame is written, exit 0.
  for (const std::string redirect : {"2>/dev/full", "2>&-"}) {
    fs::remove_all(dir.path() / "out");
    const RunResult r = Sh("$D render s.txt --size 160x90 --output out/f.####.png " + redirect, dir.path());
    EXPECT_EQ(r.exit_code, 0) << redirect;
    ASSERT_EQ(Names(dir.path() / "out").size(), 60u) << redirect;
    for (const std::string& name : Names(dir.path() / "out")) {
      EXPECT_EQ(FrameFileProblem((dir.path() / "out" / name).string(), ImageFormat::kPng, 160, 90), "")
          << redirect << " " << name;  // no message landed in a frame
    }
  }
  // A refusal keeps its exit code when it cannot be printed.
  EXPECT_EQ(Sh("$D check missing.txt 2>/dev/full", dir.path()).exit_code, 2);
  EXPECT_EQ(Sh("$D check missing.txt 2>&-", dir.path()).exit_code, 2);
}

TEST(OutputSafety, SkipExistingRendersIncompleteFramesAgainAndSaysSo) {
  TempDir dir;
  dir.Write("s.txt", kShort);
  const std::string render = "$D render s.txt --size 160x90 --frames 0-4 --output out/f.####.png";
  ASSERT_EQ(Sh(render + " --quiet", dir.path()).exit_code, 0);
  const std::string whole = ReadAll(dir.path() / "out/f.0002.png");
  dir.Write("out/f.0001.png", "");
  dir.Write("out/f.0002.png", whole.substr(0, whole.size() - 20));
  const RunResult r = Sh(render + " --skip-existing 2>&1 | tail -n 1", dir.path());
  EXPECT_NE(r.out.find("dogwalk: wrote 2 frames to out/f.####.png in "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("; kept 3 existing; rendered 2 incomplete again (first: out/f.0001.png: it "
                       "is empty)\n"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(ReadAll(dir.path() / "out/f.0002.png"), whole);
}

// Regression cases the hardening review found handled well; they stay so.
TEST(OutputSafety, ConcurrentRendersIntoOneFolderLeaveWholeFramesOnly) {
  TempDir dir;
  dir.Write("s.txt", kShort);
  const std::string render = "$D render s.txt --size 160x90 --threads 1 --quiet --output out/f.####.png";
  // Two halves side by side, then the same range twice at once (both render
  // what is missing; the frames are the same bytes whoever wins the rename).
  const RunResult halves = Sh("(" + render + " --frames 0-29 & " + render +
                                  " --frames 30-59; a=$?; wait $!; b=$?; exit $((a + b)))",
                              dir.path());
  EXPECT_EQ(halves.exit_code, 0) << halves.err;
  const RunResult twice = Sh("(" + render + " --frames 20-59 --skip-existing & " + render +
                                 " --frames 10-59 --skip-existing; a=$?; wait $!; b=$?; exit $((a + b)))",
                             dir.path());
  EXPECT_EQ(twice.exit_code, 0) << twice.err;
  const std::vector<std::string> names = Names(dir.path() / "out");
  EXPECT_EQ(names.size(), 60u);
  for (const std::string& name : names) {
    EXPECT_EQ(FrameFileProblem((dir.path() / "out" / name).string(), ImageFormat::kPng, 160, 90), "")
        << name;
  }
}

TEST(OutputSafety, ALinkNamedLikeADeadRendersTemporaryIsNeitherFollowedNorRemoved) {
  TempDir dir;
  dir.Write("s.txt", kShort);
  dir.Write("victim.txt", "precious");
  ASSERT_EQ(Sh("$D render s.txt --frames 0 --size 160x90 --quiet --output out/f.####.png", dir.path()).exit_code, 0);
  // This machine's tag, as a temporary of frame 1 by a process that no longer runs.
  std::string tag;
  for (const std::string& name : Names(dir.path() / "out")) tag = name;  // f.0000.png
  const std::string probe = fs::path(TempPathFor((dir.path() / "out/f.0001.png").string())).filename().string();
  const std::string dead = probe.substr(0, probe.rfind('-', probe.rfind('-') - 1)) + "-4194305-00000000000000ab";
  fs::create_symlink(dir.path() / "victim.txt", dir.path() / "out" / dead);
  const RunResult r = Sh("$D render s.txt --frames 0-3 --size 160x90 --quiet --skip-existing "
                         "--output out/f.####.png", dir.path());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(ReadAll(dir.path() / "victim.txt"), "precious");
  EXPECT_TRUE(fs::is_symlink(dir.path() / "out" / dead)) << "a link is not ours to remove";
  EXPECT_EQ(Names(dir.path() / "out").size(), 5u);
}

TEST(OutputSafety, AScriptOfTheLargestSizeIsReadAndOneByteMoreIsRefused) {
  TempDir dir;
  // 256 MiB of comment lines (each under the 4096-byte line limit).
  const std::string head = "duration 2\n0 1\n";
  const std::string line = std::string(4000, '#') + "\n";
  std::string text = head;
  text.reserve(kMaxInputFileBytes + 1);
  while (text.size() + line.size() <= kMaxInputFileBytes) text += line;
  text += std::string(kMaxInputFileBytes - text.size() - 1, '#') + "\n";
  ASSERT_EQ(text.size(), kMaxInputFileBytes);
  dir.Write("big.txt", text);
  const RunResult ok = Sh("$D check big.txt > /dev/null", dir.path());
  EXPECT_EQ(ok.exit_code, 0) << ok.err.substr(0, 300);
  text.insert(0, "#");
  dir.Write("big.txt", text);
  const RunResult refused = Sh("$D check big.txt", dir.path());
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_EQ(refused.err.substr(0, 8), "big.txt:") << refused.err;
  EXPECT_NE(refused.err.find("256 MiB"), std::string::npos) << refused.err;
}

}  // namespace
}  // namespace dogwalk::testing
