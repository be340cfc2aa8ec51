// RemoveStaleTemporaries: what a SIGKILLed render leaves is cleaned up by the
// next render of the same frames, and nothing else is touched.
#include <unistd.h>

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "cli/run_binary.h"
#include "dogwalk/common/atomic_file.h"

namespace dogwalk::testing {
namespace {
namespace fs = std::filesystem;

TEST(StaleTemporaries, RemovesOnlyDeadProcessesTemporariesOfTheGivenFrames) {
  TempDir dir;
  const std::string f1 = (dir.path() / "w.0001.png").string();
  const std::string f2 = (dir.path() / "w.0002.png").string();
  // pid 2^22 + 1 is above Linux's pid_max limit, so no process has it.
  const std::string dead = std::to_string((1 << 22) + 1);
  const std::string alive = std::to_string(getppid());
  dir.Write(".w.0001.png.tmp-" + dead + "-0", "partial");     // removed
  dir.Write(".w.0002.png.tmp-" + dead + "-7", "partial");     // removed
  dir.Write(".w.0002.png.tmp-" + alive + "-1", "in flight");  // kept: its writer runs
  dir.Write(".w.0003.png.tmp-" + dead + "-0", "other frame"); // kept: not asked for
  dir.Write(".w.0001.png.tmp-x-0", "not ours");               // kept: not our name scheme
  dir.Write("w.0001.png", "a frame");                         // kept
  EXPECT_EQ(RemoveStaleTemporaries({f1, f2}), 2);
  EXPECT_FALSE(fs::exists(dir.path() / (".w.0001.png.tmp-" + dead + "-0")));
  EXPECT_FALSE(fs::exists(dir.path() / (".w.0002.png.tmp-" + dead + "-7")));
  EXPECT_TRUE(fs::exists(dir.path() / (".w.0002.png.tmp-" + alive + "-1")));
  EXPECT_TRUE(fs::exists(dir.path() / (".w.0003.png.tmp-" + dead + "-0")));
  EXPECT_TRUE(fs::exists(dir.path() / ".w.0001.png.tmp-x-0"));
  EXPECT_TRUE(fs::exists(dir.path() / "w.0001.png"));
  EXPECT_EQ(RemoveStaleTemporaries({(dir.path() / "missing" / "w.0001.png").string()}), 0);
}

}  // namespace
}  // namespace dogwalk::testing
