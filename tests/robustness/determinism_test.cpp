// Determinism through the real binary (docs/robustness.md): the same script
// gives byte-identical PNG and EXR frames with one thread or several, rendered
// whole or in split frame ranges (as a farm would), and run after run; also
// transparent frames from the perspective camera with the HUD (its EXR
// camera matrices change every frame).
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cli/run_binary.h"

namespace dogwalk::testing {
namespace {
namespace fs = std::filesystem;

// Walk into trot into gallop, so frames show every gait and connecting state.
const std::string kScript = "duration 3\n0 0\n1 1.6\n2 4\n3 4\n";

class DeterminismTest : public ::testing::TestWithParam<std::string> {
 protected:
  // Renders `frames` into folder `name` with `threads`; returns the folder.
  fs::path Render(const std::string& name, const std::string& frames, int threads) {
    const fs::path folder = dir_.path() / name;
    // "exr" or "exr-transparent": the format, then what else is asked for.
    const std::string ext = GetParam().substr(0, 3);
    std::vector<std::string> args{"render", script_, "--size", "320x180", "--frames", frames,
                                  "--threads", std::to_string(threads), "--quiet", "--output",
                                  (folder / ("f.####." + ext)).string()};
    if (GetParam().ends_with("-transparent")) {
      args.insert(args.end(), {"--background", "transparent", "--camera", "three-quarter", "--hud"});
    }
    const RunResult r = RunDogwalk(args);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return folder;
  }
  TempDir dir_;
  std::string script_ = dir_.Write("d.txt", kScript);
};

TEST_P(DeterminismTest, SameBytesForAnyThreadCountSplitAndRun) {
  const auto whole = Contents(Render("one-thread", "0-89x3", 1));
  ASSERT_EQ(whole.size(), 30u);
  for (const auto& [name, bytes] : whole) ASSERT_FALSE(bytes.empty()) << name;
  EXPECT_TRUE(Contents(Render("four-threads", "0-89x3", 4)) == whole) << "threads 1 vs 4";
  EXPECT_TRUE(Contents(Render("again", "0-89x3", 4)) == whole) << "a second run";
  // A farm's split: three ranges, out of order, into one folder.
  Render("split", "60-89x3", 2);
  Render("split", "0-29x3", 3);
  Render("split", "30-59x3", 1);
  EXPECT_TRUE(Contents(dir_.path() / "split") == whole) << "split frame ranges";
  // One frame alone is the same as that frame in the whole run.
  const auto single = Contents(Render("single", "45", 1));
  ASSERT_EQ(single.size(), 1u);
  EXPECT_TRUE(single.begin()->second == whole.at(single.begin()->first)) << "frame 45 alone";
}

INSTANTIATE_TEST_SUITE_P(Formats, DeterminismTest,
                         ::testing::Values("png", "exr", "png-transparent", "exr-transparent"),
                         [](const auto& info) {
                           std::string name = info.param;
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

}  // namespace
}  // namespace dogwalk::testing
