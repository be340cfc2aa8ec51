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
  // 64 random bits: nobody can place a link at the name beforehand.
  const std::string random = rest.substr(host.size() + pid.size());
  EXPECT_EQ(random.size(), 16u) << rest;
  EXPECT_EQ(random.find_first_not_of("0123456789abcdef"), std::string::npos) << rest;
  EXPECT_NE(a.substr(a.size() - 16), b.substr(b.size() - 16));
}

TEST(StaleTemporaries, LongFileNamesGetTemporariesWithinNameMax) {
  const std::string base(240, 'a');
  for (const std::string& name : {base + ".0001.png", base + ".0002.png", std::string(255, 'b')}) {
    const std::string temp = fs::path(TempPathFor("out/" + name)).filename().string();
    EXPECT_LE(temp.size(), 255u) << temp;
    EXPECT_EQ(temp.rfind(fmt::format(".{}.tmp-", TempStem(name)), 0), 0u) << temp;
  }
  // Cut names keep apart: the hash of the whole name follows the cut.
  EXPECT_NE(TempStem(base + ".0001.png"), TempStem(base + ".0002.png"));
  EXPECT_EQ(TempStem("w.0001.png"), "w.0001.png");
}

TEST(StaleTemporaries, RemovesOnlyDeadProcessesTemporariesOfTheGivenFramesOnThisMachine) {
  TempDir dir;
  // pid 2^22 + 1 is above Linux's pid_max limit, so no process has it.
  const std::string dead = std::to_string((1 << 22) + 1);
  const std::string alive = std::to_string(getppid());
  const std::string t1 = OurTag("w.0001.png"), t2 = OurTag("w.0002.png"), t3 = OurTag("w.0003.png");
  dir.Write(t1 + dead + "-00000000000000ab", "partial");      // removed
  dir.Write(t2 + dead + "-0123456789abcdef", "partial");      // removed
  dir.Write(t2 + alive + "-0000000000000001", "in flight");   // kept: its writer runs
  dir.Write(t2 + std::to_string(getpid()) + "-0000000000000009", "an earlier process with our pid");  // removed
  dir.Write(t3 + dead + "-0000000000000000", "other frame");  // kept: not asked for
  const std::string twin = t1.substr(0, t1.size() - 9) + "00000000-";  // same host name, other machine
  dir.Write(twin + dead + "-0", "elsewhere");                           // kept: another machine's
  dir.Write(".w.0001.png.tmp-otherhost-" + dead + "-0", "elsewhere");  // kept: another machine's
  dir.Write(".w.0001.png.tmp-" + dead + "-0", "no host");              // kept: not our name scheme
  dir.Write(t1 + "x-0", "not ours");                                    // kept: not our name scheme
  dir.Write("w.0001.png", "a frame");                                   // kept
  const auto ours = [](std::string_view stem) { return stem == "w.0001.png" || stem == "w.0002.png"; };
  EXPECT_EQ(RemoveStaleTemporaries(dir.path().string(), ours), 3);
  EXPECT_FALSE(fs::exists(dir.path() / (t1 + dead + "-00000000000000ab")));
  EXPECT_FALSE(fs::exists(dir.path() / (t2 + dead + "-0123456789abcdef")));
  EXPECT_FALSE(fs::exists(dir.path() / (t2 + std::to_string(getpid()) + "-0000000000000009")));
  for (const std::string& kept : {t2 + alive + "-0000000000000001", t3 + dead + "-0000000000000000",
                                 twin + dead + "-0",
                                 ".w.0001.png.tmp-otherhost-" + dead + "-0",
                                 ".w.0001.png.tmp-" + dead + "-0", t1 + "x-0",
                                 std::string("w.0001.png")}) {
    EXPECT_TRUE(fs::exists(dir.path() / kept)) << kept;
  }
  EXPECT_EQ(RemoveStaleTemporaries((dir.path() / "missing").string(), ours), 0);
}

}  // namespace
}  // namespace dogwalk::testing
