// FindDataDir over fake folder layouts: an install prefix, a build tree with
// its source tree, a copied binary, and the overrides. No real install.
#include "dogwalk/app/data_dir.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cli/run_binary.h"
#include "dogwalk/app/animation.h"
#include "dogwalk/common/diagnostic.h"

namespace dogwalk {
namespace {

namespace fs = std::filesystem;

std::string Error(const DataDirSearch& search) {
  try {
    const std::string found = FindDataDir(search);
    return "no error, found " + found;
  } catch (const InputError& e) {
    return e.what();
  }
}

// root/prefix/{bin,share/dogwalk/scenes/dogs/default.dog},
// root/src/scenes/dogs/default.dog, root/build, root/copy (a binary's folder
// that is neither).
class DataDirTest : public ::testing::Test {
 protected:
  void SetUp() override {
    fs::create_directories(root() / "prefix/bin");
    fs::create_directories(root() / "build");
    fs::create_directories(root() / "copy");
    dir_.Write("prefix/share/dogwalk/scenes/dogs/default.dog", "");
    dir_.Write("src/scenes/dogs/default.dog", "");
  }
  fs::path root() const { return dir_.path(); }
  std::string At(const std::string& relative) const { return (root() / relative).string(); }
  DataDirSearch From(const std::string& exe_dir) const {
    DataDirSearch s;
    s.exe_dir = At(exe_dir);
    s.build_bin_dir = At("build");
    s.build_data_dir = At("src");
    s.installed_from_bin = "../share/dogwalk";
    return s;
  }

  testing::TempDir dir_;
};

TEST_F(DataDirTest, InstalledBinaryFindsItsPrefixShare) {
  EXPECT_EQ(FindDataDir(From("prefix/bin")), At("prefix/share/dogwalk"));
}

TEST_F(DataDirTest, MovedPrefixStillFindsItsShare) {
  fs::rename(root() / "prefix", root() / "moved");
  EXPECT_EQ(FindDataDir(From("moved/bin")), At("moved/share/dogwalk"));
}

TEST_F(DataDirTest, BuildTreeBinaryUsesTheSourceTreeVerbatim) {
  EXPECT_EQ(FindDataDir(From("build")), At("src"));
  // By identity, not by spelling: a symlink to the build folder is the build folder.
  fs::create_directory_symlink(root() / "build", root() / "build-link");
  EXPECT_EQ(FindDataDir(From("build-link")), At("src"));
}

TEST_F(DataDirTest, CopiedBinaryNeverReadsTheSourceTree) {
  EXPECT_EQ(Error(From("copy")),
            "dogwalk: cannot find the default dog: looked for " + At("share/dogwalk") +
                "/scenes/dogs/default.dog (installed beside the executable in " + At("copy") +
                "); set DOGWALK_DATA_DIR or pass --data-dir DIR to name dogwalk's data folder "
                "(the one holding scenes/dogs/default.dog), or name a dog in the script with "
                "'dog FILE'");
}

TEST_F(DataDirTest, BuildTreeWithoutItsSourceTreeFallsBackAndNamesBoth) {
  fs::remove_all(root() / "src");
  DataDirSearch s = From("build");
  EXPECT_EQ(Error(s), "dogwalk: cannot find the default dog: looked for " + At("src") +
                          "/scenes/dogs/default.dog (the source tree of the build in " +
                          At("build") + ") and " + At("share/dogwalk") +
                          "/scenes/dogs/default.dog (installed beside the executable in " +
                          At("build") +
                          "); set DOGWALK_DATA_DIR or pass --data-dir DIR to name dogwalk's data "
                          "folder (the one holding scenes/dogs/default.dog), or name a dog in "
                          "the script with 'dog FILE'");
  // A build installed into itself (prefix = build tree's parent) is still found.
  dir_.Write("share/dogwalk/scenes/dogs/default.dog", "");
  EXPECT_EQ(FindDataDir(s), At("share/dogwalk"));
}

TEST_F(DataDirTest, UnknownExecutableFolder) {
  DataDirSearch s = From("prefix/bin");
  s.exe_dir.clear();
  EXPECT_EQ(Error(s),
            "dogwalk: cannot find the default dog: looked for nothing, the executable's folder "
            "is unknown; set DOGWALK_DATA_DIR or pass --data-dir DIR to name dogwalk's data "
            "folder (the one holding scenes/dogs/default.dog), or name a dog in the script with "
            "'dog FILE'");
}

TEST_F(DataDirTest, OverrideWinsAndIsUsedAsGiven) {
  dir_.Write("mine/scenes/dogs/default.dog", "");
  for (const char* exe : {"build", "prefix/bin", "copy"}) {
    DataDirSearch s = From(exe);
    s.override_dir = At("mine");
    s.override_name = "--data-dir";
    EXPECT_EQ(FindDataDir(s), At("mine")) << exe;
  }
  DataDirSearch s = From("copy");
  s.override_dir = At("mine") + "/";
  s.override_name = "DOGWALK_DATA_DIR";
  EXPECT_EQ(FindDataDir(s), At("mine") + "/");
}

TEST_F(DataDirTest, OverrideThatIsNoDataFolderIsAnError) {
  DataDirSearch s = From("build");  // the build tree's data would be found: no fallback
  s.override_name = "--data-dir";
  s.override_dir = At("none");
  EXPECT_EQ(Error(s), "--data-dir: '" + At("none") +
                          "' is not a folder; expected dogwalk's data folder, which holds "
                          "scenes/dogs/default.dog (such as an installed <prefix>/share/dogwalk "
                          "or a source tree)");
  s.override_dir = At("src/scenes/dogs/default.dog");
  EXPECT_EQ(Error(s), "--data-dir: '" + At("src/scenes/dogs/default.dog") +
                          "' is not a folder; expected dogwalk's data folder, which holds "
                          "scenes/dogs/default.dog (such as an installed <prefix>/share/dogwalk "
                          "or a source tree)");
  s.override_name = "DOGWALK_DATA_DIR";
  s.override_dir = At("prefix");
  EXPECT_EQ(Error(s), "DOGWALK_DATA_DIR: '" + At("prefix") +
                          "' holds no scenes/dogs/default.dog; expected dogwalk's data folder "
                          "(such as an installed <prefix>/share/dogwalk or a source tree)");
  s.override_dir = "";
  EXPECT_EQ(Error(s), "DOGWALK_DATA_DIR: '' is not a folder; expected dogwalk's data folder, "
                      "which holds scenes/dogs/default.dog (such as an installed "
                      "<prefix>/share/dogwalk or a source tree)");
}

// This test binary runs from the build tree, so the default dog is the source
// tree's, spelled exactly as before the data folder was looked up (messages
// that name it stay the same).
TEST(DataDir, TestBinaryUsesTheSourceTree) {
  const DataDirSearch s = ProcessDataDirSearch();
  EXPECT_TRUE(fs::equivalent(s.exe_dir, s.build_bin_dir)) << s.exe_dir << " " << s.build_bin_dir;
  if (!s.override_dir) {
    EXPECT_EQ(DefaultDogPath(), DOGWALK_SOURCE_DIR "/scenes/dogs/default.dog");
  }
}

}  // namespace
}  // namespace dogwalk
