// RemoveStaleTemporaries: what a SIGKILLed render leaves is cleaned up by the
// next render of the same frames, and nothing else is touched.
#include <unistd.h>

#include <filesystem>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "cli/run_binary.h"
#include "dogwalk/common/atomic_file.h"

namespace dogwalk::testing {
namespace {
namespace fs = std::filesystem;

// This machine's tag as TempPathFor() writes it: ".<name>.tmp-<machine>-".
std::string OurTag(const std::string& name) {
  const std::string temp = fs::path(TempPathFor("/x/" + name)).filename().string();
  const size_t machine = temp.rfind(".tmp-") + 5;
  return temp.substr(0, temp.find('-', machine) + 1);
}

TEST(StaleTemporaries, TempPathForNamesTheFileTheHostAndTheProcess) {
  const std::string a = TempPathFor("out/w.0001.png"), b = TempPathFor("out/w.0001.png");
  EXPECT_NE(a, b);
  const std::string name = fs::path(a).filename().string();
  EXPECT_EQ(fs::path(a).parent_path(), "out");
  EXPECT_EQ(name.rfind(".w.0001.png.tmp-", 0), 0u) << name;
  const std::string rest = name.substr(std::string(".w.0001.png.tmp-").size());
  const std::string host = rest.substr(0, rest.find('-'));  // <host name>.<8 hex digits>
  ASSERT_GT(host.size(), 9u) << host;
  EXPECT_LE(host.size(), 24u + 9u) << host;
  EXPECT_EQ(host[host.size() - 9], '.') << host;
  EXPECT_EQ(host.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789._"),
            std::string::npos) << host;
  EXPECT_EQ(host.substr(host.size() - 8).find_first_not_of("0123456789abcdef"), std::string::npos)
      << host;
  const std::string pid = fmt::format("-{}-", getpid());
  EXPECT_EQ(rest.compare(host.size(), pid.size(), pid), 0) << rest;
  const std::string counter = rest.substr(host.size() + pid.size());
  EXPECT_FALSE(counter.empty());
  EXPECT_EQ(counter.find_first_not_of("0123456789"), std::string::npos) << rest;
}

TEST(StaleTemporaries, RemovesOnlyDeadProcessesTemporariesOfTheGivenFramesOnThisMachine) {
  TempDir dir;
  const std::string f1 = (dir.path() / "w.0001.png").string();
  const std::string f2 = (dir.path() / "w.0002.png").string();
  // pid 2^22 + 1 is above Linux's pid_max limit, so no process has it.
  const std::string dead = std::to_string((1 << 22) + 1);
  const std::string alive = std::to_string(getppid());
  const std::string t1 = OurTag("w.0001.png"), t2 = OurTag("w.0002.png"), t3 = OurTag("w.0003.png");
  dir.Write(t1 + dead + "-0", "partial");      // removed
  dir.Write(t2 + dead + "-7", "partial");      // removed
  dir.Write(t2 + alive + "-1", "in flight");   // kept: its writer runs
  dir.Write(t2 + std::to_string(getpid()) + "-9", "an earlier process with our pid");  // removed
  dir.Write(t3 + dead + "-0", "other frame");  // kept: not asked for
  const std::string twin = t1.substr(0, t1.size() - 9) + "00000000-";  // same host name, other machine
  dir.Write(twin + dead + "-0", "elsewhere");                           // kept: another machine's
  dir.Write(".w.0001.png.tmp-otherhost-" + dead + "-0", "elsewhere");  // kept: another machine's
  dir.Write(".w.0001.png.tmp-" + dead + "-0", "no host");              // kept: not our name scheme
  dir.Write(t1 + "x-0", "not ours");                                    // kept: not our name scheme
  dir.Write("w.0001.png", "a frame");                                   // kept
  EXPECT_EQ(RemoveStaleTemporaries({f1, f2}), 3);
  EXPECT_FALSE(fs::exists(dir.path() / (t1 + dead + "-0")));
  EXPECT_FALSE(fs::exists(dir.path() / (t2 + dead + "-7")));
  EXPECT_FALSE(fs::exists(dir.path() / (t2 + std::to_string(getpid()) + "-9")));
  for (const std::string& kept : {t2 + alive + "-1", t3 + dead + "-0", twin + dead + "-0",
                                 ".w.0001.png.tmp-otherhost-" + dead + "-0",
                                 ".w.0001.png.tmp-" + dead + "-0", t1 + "x-0",
                                 std::string("w.0001.png")}) {
    EXPECT_TRUE(fs::exists(dir.path() / kept)) << kept;
  }
  EXPECT_EQ(RemoveStaleTemporaries({(dir.path() / "missing" / "w.0001.png").string()}), 0);
}

}  // namespace
}  // namespace dogwalk::testing
