// `dogwalk render --progress auto|bar|lines|openjd|none` (docs/cli.md, "render
// progress"): which stream each style writes, what its lines look like, and
// that Open Job Description's messages are the only thing on stdout.
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cli/run_binary.h"

namespace dogwalk::testing {
namespace {

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

class ProgressTest : public ::testing::Test {
 protected:
  // 1 s at 30 fps: frames 0-29, small so each run takes a few milliseconds.
  void SetUp() override { script_ = dir_.Write("s.txt", "duration 1\nsize 160x90\n0 1.0\n1 2.0\n"); }
  RunResult Render(const std::vector<std::string>& extra, const std::string& folder = "out") {
    std::vector<std::string> args = {"render", script_, "--threads", "2", "--output",
                                     (dir_.path() / folder / "s.####.png").string()};
    args.insert(args.end(), extra.begin(), extra.end());
    return RunDogwalk(args);
  }
  TempDir dir_;
  std::string script_;
};

const std::regex kSummary(R"(dogwalk: wrote \d+ frames to .* in [0-9.]+ s \([0-9.]+ frames/s\).*)");

TEST_F(ProgressTest, OpenJdWritesItsMessagesOnStdoutOnly) {
  const RunResult r = Render({"--progress", "openjd"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<std::string> out = Lines(r.out);
  ASSERT_GE(out.size(), 4u) << r.out;
  EXPECT_EQ(out.front(), "openjd_status: rendering 30 frames");
  EXPECT_EQ(out.back(), "openjd_status: wrote 30 frames, kept 0");
  // Between them only progress, as whole percentages that rise to 100.
  const std::regex progress(R"(openjd_progress: (\d+))");
  int last = -1;
  for (size_t i = 1; i + 1 < out.size(); ++i) {
    std::smatch m;
    ASSERT_TRUE(std::regex_match(out[i], m, progress)) << "line " << i << ": " << out[i];
    const int percent = std::stoi(m[1]);
    EXPECT_GT(percent, last) << "line " << i;
    EXPECT_LE(percent, 100);
    last = percent;
  }
  EXPECT_EQ(out[1], "openjd_progress: 0");
  EXPECT_EQ(last, 100);
  // stderr keeps the summary and nothing of the progress.
  const std::vector<std::string> err = Lines(r.err);
  ASSERT_EQ(err.size(), 1u) << r.err;
  EXPECT_TRUE(std::regex_match(err[0], kSummary)) << err[0];
}

TEST_F(ProgressTest, OpenJdCountsFramesKeptOnDisk) {
  ASSERT_EQ(Render({"--frames", "0-19", "--quiet"}).exit_code, 0);
  const RunResult r = Render({"--progress", "openjd", "--skip-existing"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<std::string> out = Lines(r.out);
  ASSERT_GE(out.size(), 3u) << r.out;
  EXPECT_EQ(out[0], "openjd_status: rendering 10 frames (20 kept on disk)");
  EXPECT_EQ(out[1], "openjd_progress: 66");  // 20 of 30 before this run draws anything
  EXPECT_EQ(out.back(), "openjd_status: wrote 10 frames, kept 20");
}

TEST_F(ProgressTest, LinesWritesOneLineATenthOnStderr) {
  const RunResult r = Render({"--progress", "lines"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "");
  const std::vector<std::string> err = Lines(r.err);
  ASSERT_EQ(err.size(), 11u) << r.err;  // 3, 6, ... 30 frames, then the summary
  const std::regex line(R"(dogwalk: (\d+)/30 frames \((\d+) %\), [0-9.]+ frames/s, \d+:\d\d left)");
  for (int i = 0; i < 10; ++i) {
    std::smatch m;
    ASSERT_TRUE(std::regex_match(err[i], m, line)) << err[i];
    EXPECT_EQ(std::stoi(m[1]), 3 * (i + 1)) << err[i];
    EXPECT_EQ(std::stoi(m[2]), 10 * (i + 1)) << err[i];
  }
  EXPECT_TRUE(std::regex_match(err[10], kSummary)) << err[10];
}

TEST_F(ProgressTest, AutoWithoutATerminalIsLines) {
  const RunResult r = Render({});  // the test's stderr is a pipe
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(Lines(r.err).size(), 11u) << r.err;
  EXPECT_EQ(r.err.find('\r'), std::string::npos);
}

TEST_F(ProgressTest, BarRedrawsOneLineEvenWithoutATerminal) {
  const RunResult r = Render({"--progress", "bar"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err.rfind("\r[", 0), 0u) << r.err;
  EXPECT_NE(r.err.find("\r[##############################] 30/30 frames"), std::string::npos) << r.err;
  const std::vector<std::string> err = Lines(r.err);
  ASSERT_EQ(err.size(), 2u) << r.err;  // the bar's line, then the summary
  EXPECT_TRUE(std::regex_match(err[1], kSummary)) << err[1];
}

TEST_F(ProgressTest, NoneKeepsOnlyTheSummary) {
  const RunResult r = Render({"--progress", "none"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "");
  const std::vector<std::string> err = Lines(r.err);
  ASSERT_EQ(err.size(), 1u) << r.err;
  EXPECT_TRUE(std::regex_match(err[0], kSummary)) << err[0];
}

TEST_F(ProgressTest, UnknownStyleAndQuietTogetherAreCommandLineErrors) {
  RunResult r = Render({"--progress", "percent"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--progress: percent not in {auto,bar,lines,openjd,none}"), std::string::npos)
      << r.err;
  r = Render({"--progress", "lines", "--quiet"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--quiet excludes --progress"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir_.path() / "out")) << "nothing may be drawn";
}

}  // namespace
}  // namespace dogwalk::testing
