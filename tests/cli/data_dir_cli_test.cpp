// The data folder from the command line: --data-dir and DOGWALK_DATA_DIR are
// used and checked, and a copy of the binary outside the build tree does not
// fall back on the source tree (the bug: every script naming no dog failed
// with a path into the build machine's source tree, or silently read it).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "cli/run_binary.h"

namespace dogwalk::testing {
namespace {

namespace fs = std::filesystem;

// Run options that set DOGWALK_DATA_DIR (empty: as if unset).
RunOptions WithDataDirVariable(const std::string& value) {
  RunOptions options;
  options.env = {"DOGWALK_DATA_DIR=" + value};
  return options;
}

// A data folder under `root` holding the default dog with its top speed set
// to `top_speed` and the leg cycles beside it.
void WriteDataDir(const TempDir& dir, const std::string& root, const std::string& top_speed) {
  std::string dog = ReadAll(DOGWALK_SOURCE_DIR "/scenes/dogs/default.dog");
  const std::string from = "top_speed_mps 9.0";
  const size_t at = dog.find(from);
  ASSERT_NE(at, std::string::npos);
  dog.replace(at, from.size(), "top_speed_mps " + top_speed);
  dir.Write(root + "/scenes/dogs/default.dog", dog);
  dir.Write(root + "/scenes/dogs/leg-cycles.txt",
            ReadAll(DOGWALK_SOURCE_DIR "/scenes/dogs/leg-cycles.txt"));
}

std::string TopSpeedLine() {
  const std::string dog = ReadAll(DOGWALK_SOURCE_DIR "/scenes/dogs/default.dog");
  int line = 1;
  for (size_t i = 0; i < dog.find("\ntop_speed_mps") + 1; ++i) line += dog[i] == '\n';
  return std::to_string(line);
}

// A script naming no dog that runs at 8.7 m/s, fine for the default dog
// (top speed 9), too fast for the slow dogs WriteDataDir writes.
const char kFast[] = "duration 2\n0 0\n2 8.7\n";

std::string TooFast(const std::string& script, const std::string& dog) {
  return script + ":3:3: speed 8.7 m/s is above the dog's top speed 8.5 m/s (set at " + dog + ":" +
         TopSpeedLine() + ")\n";
}

TEST(DataDirCliTest, OverridesAreUsed) {
  TempDir dir;
  const std::string fast = dir.Write("fast.txt", kFast);
  WriteDataDir(dir, "slow", "8.5");
  const std::string slow = (dir.path() / "slow").string();
  const std::string expected = TooFast(fast, slow + "/scenes/dogs/default.dog");
  RunResult r = RunDogwalk({"--data-dir", slow, "check", fast});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, expected);
  r = RunDogwalk({"check", fast}, WithDataDirVariable(slow));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, expected);
  // --data-dir wins over the environment; an empty variable counts as unset.
  r = RunDogwalk({"--data-dir", DOGWALK_SOURCE_DIR, "check", fast},
                 WithDataDirVariable(slow));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  r = RunDogwalk({"check", fast}, WithDataDirVariable(""));
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

TEST(DataDirCliTest, WrongOverrideIsBadInputEvenWhenTheScriptNamesADog) {
  TempDir dir;
  const std::string none = (dir.path() / "none").string();
  RunResult r = RunDogwalk({"--data-dir", none, "check", "scenes/all-forms.txt"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, "--data-dir: '" + none + "' is not a folder; expected dogwalk's data folder, "
                   "which holds scenes/dogs/default.dog (such as an installed "
                   "<prefix>/share/dogwalk or a source tree)\n");
  r = RunDogwalk({"check", "scenes/all-forms.txt"},
                 WithDataDirVariable(dir.path().string()));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "DOGWALK_DATA_DIR: '" + dir.path().string() +
                       "' holds no scenes/dogs/default.dog; expected dogwalk's data folder (such "
                       "as an installed <prefix>/share/dogwalk or a source tree)\n");
  // Rendering refuses before writing anything.
  r = RunDogwalk({"--data-dir", none, "render", "scenes/walk.txt", "--frames", "0", "--output",
                  (dir.path() / "f.####.png").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(fs::is_empty(dir.path()));
  // --help and --version need no data folder.
  EXPECT_EQ(RunDogwalk({"--data-dir", none, "--version"}).exit_code, 0);
}

TEST(DataDirCliTest, HelpNamesTheOption) {
  const RunResult r = RunDogwalk({"--help"});
  EXPECT_NE(r.out.find("--data-dir DIR"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("DOGWALK_DATA_DIR"), std::string::npos) << r.out;
}

TEST(DataDirCliTest, CopiedBinaryLooksBesideItselfNotInTheSourceTree) {
  TempDir dir;
  fs::create_directories(dir.path() / "bin");
  const std::string copy = (dir.path() / "bin/dogwalk").string();
  fs::copy_file(DOGWALK_BINARY, copy);
  // The source tree still exists here, but the copy must not use it.
  const RunOptions no_override = WithDataDirVariable("");
  RunResult r = RunProgram(copy, {"check", "scenes/walk.txt"}, no_override);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, "dogwalk: cannot find the default dog: looked for " + dir.path().string() +
                       "/share/dogwalk/scenes/dogs/default.dog (installed beside the executable "
                       "in " + dir.path().string() +
                       "/bin); set DOGWALK_DATA_DIR or pass --data-dir DIR to name dogwalk's "
                       "data folder (the one holding scenes/dogs/default.dog), or name a dog in "
                       "the script with 'dog FILE'\n");
  // A script that names its dog needs no data folder.
  r = RunProgram(copy, {"check", "scenes/all-forms.txt"}, no_override);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  // With a data folder in the install layout beside it, it uses that one.
  const std::string fast = dir.Write("fast.txt", kFast);
  WriteDataDir(dir, "share/dogwalk", "8.5");
  r = RunProgram(copy, {"check", fast}, no_override);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, TooFast(fast, dir.path().string() + "/share/dogwalk/scenes/dogs/default.dog"));
}

}  // namespace
}  // namespace dogwalk::testing
