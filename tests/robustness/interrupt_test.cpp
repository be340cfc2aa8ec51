// Interrupted renders (docs/robustness.md): SIGINT and SIGTERM stop the render
// between frames with exit 130 / 143, leaving only whole frames and no
// temporaries; SIGKILL leaves no truncated frame under a frame's name; and
// `--skip-existing` then completes the sequence with bytes identical to an
// uninterrupted render.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "cli/run_binary.h"

namespace dogwalk::testing {
namespace {
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

int CountFrames(const fs::path& folder) {
  int n = 0;
  std::error_code ec;
  for (auto it = fs::directory_iterator(folder, ec); !ec && it != fs::directory_iterator();
       it.increment(ec)) {
    if (it->path().filename().string()[0] != '.') ++n;
  }
  return n;
}

// The render every case is compared with: 60 frames, large enough (1280x720)
// that a render with one thread is still running when the signal comes.
const std::string kScript = "duration 4\n0 0\n2 2\n4 5\n";
const std::vector<std::string> kRenderArgs = {"--frames", "0-59", "--quiet"};

class InterruptTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir;
    script_ = dir_->Write("run.txt", kScript);
    std::vector<std::string> args = {"render", script_, "--output", Pattern("ref"), "--threads", "2"};
    args.insert(args.end(), kRenderArgs.begin(), kRenderArgs.end());
    const RunResult r = RunDogwalk(args);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    reference_ = new std::map<std::string, std::string>(Contents(dir_->path() / "ref"));
  }
  static void TearDownTestSuite() {
    delete reference_;
    delete dir_;
  }
  static std::string Pattern(const std::string& folder) {
    return (dir_->path() / folder / "run.####.png").string();
  }

  // Starts a one-thread render into `folder`, waits until it has written two
  // frames, sends `sig` and returns the exit code (128 + signal if killed),
  // the seconds from the signal to the exit, and stderr.
  struct Stopped {
    int exit_code = -1;
    double stop_s = 0;
    std::string err;
  };
  static Stopped RenderAndSignal(const std::string& folder, int sig) {
    std::vector<std::string> args = {"render", script_, "--output", Pattern(folder), "--threads", "1"};
    args.insert(args.end(), kRenderArgs.begin(), kRenderArgs.end());
    const Signalled s = RunAndSignal(
        args, fs::current_path().string(), (dir_->path() / (folder + ".err")).string(),
        [&](pid_t) { return CountFrames(dir_->path() / folder) >= 2; }, sig);
    return {s.exit_code, s.stop_s, s.err};
  }

  // Every file in `folder` is a finished frame, byte-identical to the
  // reference's frame of the same name; returns how many there are.
  static size_t ExpectOnlyWholeFrames(const std::string& folder) {
    // No folder yet is no frame yet.
    const fs::path path = dir_->path() / folder;
    const auto files = fs::exists(path) ? Contents(path) : std::map<std::string, std::string>{};
    for (const auto& [name, bytes] : files) {
      const auto ref = reference_->find(name);
      if (ref == reference_->end()) {
        ADD_FAILURE() << "unexpected file " << name << " (" << bytes.size() << " bytes)";
        continue;
      }
      EXPECT_TRUE(bytes == ref->second) << name << " differs from the uninterrupted render ("
                                        << bytes.size() << " vs " << ref->second.size() << " bytes)";
    }
    return files.size();
  }

  static void ExpectResumeCompletes(const std::string& folder) {
    std::vector<std::string> args = {"render", script_, "--output", Pattern(folder), "--skip-existing"};
    args.insert(args.end(), kRenderArgs.begin(), kRenderArgs.end());
    const RunResult r = RunDogwalk(args);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(Contents(dir_->path() / folder) == *reference_)
        << "the resumed render differs from the uninterrupted one";
  }

  // SIGINT and SIGTERM: exit 128 + the signal, only whole frames left, the
  // message counts them, the stop is prompt, and --skip-existing completes it.
  static void ExpectStoppedCleanly(const std::string& folder, int signal_number, const std::string& signal_name) {
    const Stopped s = RenderAndSignal(folder, signal_number);
    EXPECT_EQ(s.exit_code, 128 + signal_number) << s.err;
    const size_t kept = ExpectOnlyWholeFrames(folder);
    EXPECT_GE(kept, 2u);
    EXPECT_LT(kept, 60u) << "the render was not stopped";
    EXPECT_EQ(s.err, "dogwalk: interrupted by " + signal_name + "; " + std::to_string(kept) +
                         " frames written, none partial (resume with --skip-existing)\n");
    // A stop between frames takes at most about one frame; 20 s means a hang.
    EXPECT_LT(s.stop_s, 20.0);
    std::printf("%s: stopped %.3f s after the signal with %zu frames\n", signal_name.c_str(), s.stop_s, kept);
    ExpectResumeCompletes(folder);
  }

  static TempDir* dir_;
  static std::string script_;
  static std::map<std::string, std::string>* reference_;
};

TempDir* InterruptTest::dir_ = nullptr;
std::string InterruptTest::script_;
std::map<std::string, std::string>* InterruptTest::reference_ = nullptr;

TEST_F(InterruptTest, ReferenceHasEveryFrame) { EXPECT_EQ(reference_->size(), 60u); }

TEST_F(InterruptTest, SigintStopsWith130AndLeavesOnlyWholeFrames) { ExpectStoppedCleanly("int", SIGINT, "SIGINT"); }

TEST_F(InterruptTest, SigtermStopsWith143AndLeavesOnlyWholeFrames) { ExpectStoppedCleanly("term", SIGTERM, "SIGTERM"); }

TEST_F(InterruptTest, SigkillLeavesNoTruncatedFrameAndSkipExistingResumesToTheSameBytes) {
  const Stopped s = RenderAndSignal("kill", SIGKILL);
  EXPECT_EQ(s.exit_code, 128 + SIGKILL);
  // A frame being encoded when the process died is only a hidden temporary;
  // every file under a frame's name is whole.
  size_t frames = 0;
  for (const auto& [name, bytes] : Contents(dir_->path() / "kill")) {
    if (name[0] == '.') continue;
    ++frames;
    ASSERT_TRUE(reference_->count(name)) << name;
    EXPECT_TRUE(bytes == reference_->at(name)) << name << " is not the whole frame";
  }
  EXPECT_GE(frames, 2u);
  EXPECT_LT(frames, 60u);
  ExpectResumeCompletes("kill");
}

}  // namespace
}  // namespace dogwalk::testing
