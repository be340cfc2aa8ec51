// dogwalk trace through the real binary.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli/run_binary.h"

namespace dogwalk {
namespace {

using testing::RunDogwalk;

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

TEST(TraceCli, WritesEveryFrameToStdout) {
  const auto r = RunDogwalk({"trace", "scenes/demo.txt", "-o", "-"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const auto lines = Lines(r.out);
  ASSERT_EQ(lines.size(), 481u);  // header + 16 s at 30 fps
  EXPECT_EQ(lines[0].substr(0, 40), "frame,time_s,speed_mps,gait,connecting,L");
  EXPECT_EQ(lines[480].substr(0, 4), "479,");
}

TEST(TraceCli, FramesSelectionGivesTheSameRowsAsTheFullTrace) {
  const auto full = Lines(RunDogwalk({"trace", "scenes/demo.txt", "-o", "-"}).out);
  const auto r = RunDogwalk({"trace", "scenes/demo.txt", "-o", "-", "--frames", "300-330x10,7"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto part = Lines(r.out);
  ASSERT_EQ(part.size(), 6u);
  EXPECT_EQ(part[0], full[0]);
  EXPECT_EQ(part[1], full[8]);
  EXPECT_EQ(part[2], full[301]);
  EXPECT_EQ(part[5], full[331]);
}

TEST(TraceCli, WritesAFileWholeAndIsByteStable) {
  testing::TempDir dir;
  const std::string path = (dir.path() / "t.csv").string();
  ASSERT_EQ(RunDogwalk({"trace", "scenes/demo.txt", "-o", path}).exit_code, 0);
  EXPECT_EQ(testing::ReadAll(path), RunDogwalk({"trace", "scenes/demo.txt", "-o", "-"}).out);
  // Only the file itself is left in the folder: no temporary.
  EXPECT_EQ(testing::Names(dir.path()), std::vector<std::string>{"t.csv"});
}

TEST(TraceCli, BadInputLeavesNoFile) {
  testing::TempDir dir;
  const std::string script = dir.Write("fast.txt", "0 0\n2 25\n");
  const std::string out = (dir.path() / "t.csv").string();
  const auto r = RunDogwalk({"trace", script, "-o", out});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("fast.txt:2:"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));

  const std::string ok = dir.Write("ok.txt", "0 0\n2 9.5\n");
  const auto top = RunDogwalk({"trace", ok, "-o", out});
  EXPECT_EQ(top.exit_code, 2);
  EXPECT_NE(top.err.find("ok.txt:2:3: speed 9.5 m/s is above the dog's top speed 9 m/s"),
            std::string::npos)
      << top.err;
  EXPECT_FALSE(std::filesystem::exists(out));

  const auto frames = RunDogwalk({"trace", "scenes/demo.txt", "-o", out, "--frames", "900"});
  EXPECT_EQ(frames.exit_code, 2);
  EXPECT_NE(frames.err.find("--frames:1:1:"), std::string::npos) << frames.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(TraceCli, AnUnwritableFolderIsAnOutputError) {
  const auto r = RunDogwalk({"trace", "scenes/demo.txt", "-o", "/nonexistent-dir/t.csv"});
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_EQ(r.err,
            "dogwalk: cannot write /nonexistent-dir/t.csv: No such file or directory\n");
}

}  // namespace
}  // namespace dogwalk
