// Scale-out (docs/scale-out.md): a render split into frame ranges run as
// separate processes at the same time, into one folder, gives the same files,
// byte for byte, as one whole render - including a last chunk whose range
// overshoots the script's end, as render farms' fixed-size chunks do.
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "cli/run_binary.h"

namespace dogwalk::testing {
namespace {
namespace fs = std::filesystem;

TEST(SplitRenderTest, ThreeParallelChunksEqualOneWholeRender) {
  TempDir dir;
  // 1 s at 30 fps = frames 0-29: a walk speeding into a trot.
  const std::string script = dir.Write("s.txt", "duration 1\nsize 320x180\n0 1.0\n1 2.4\n");
  const std::string chunks[] = {"0-9", "10-19", "20-39"};  // the last overshoots frame 29
  std::vector<RunResult> results(3);
  std::vector<std::thread> processes;
  for (int i = 0; i < 3; ++i) {
    processes.emplace_back([&, i] {
      results[i] = RunDogwalk({"render", script, "--frames", chunks[i], "--threads", "1",
                               "--quiet", "--output", (dir.path() / "split" / "s.####.png").string()});
    });
  }
  for (std::thread& p : processes) p.join();
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(results[i].exit_code, 0) << chunks[i] << ": " << results[i].err;
    EXPECT_EQ(results[i].err, "") << chunks[i];
  }
  const RunResult whole = RunDogwalk(
      {"render", script, "--quiet", "--output", (dir.path() / "whole" / "s.####.png").string()});
  ASSERT_EQ(whole.exit_code, 0) << whole.err;

  const auto split = Contents(dir.path() / "split"), all = Contents(dir.path() / "whole");
  ASSERT_EQ(all.size(), 30u);
  EXPECT_EQ(all.begin()->first, "s.0000.png");
  EXPECT_EQ(all.rbegin()->first, "s.0029.png");  // the overshoot was clamped, not an error
  ASSERT_EQ(split.size(), all.size());
  for (const auto& [name, bytes] : all) {
    const auto it = split.find(name);
    ASSERT_NE(it, split.end()) << name;
    EXPECT_TRUE(it->second == bytes) << name << " differs between the split and the whole render";
  }
}

}  // namespace
}  // namespace dogwalk::testing
