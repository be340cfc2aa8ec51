// Whole-or-nothing output files: the bytes land under the final name only
// complete, failures name the file and the system's reason, and no
// temporary is left behind either way.
#include "dogwalk/common/atomic_file.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include <gtest/gtest.h>

#include "dogwalk/common/diagnostic.h"

namespace dogwalk {
namespace {
namespace fs = std::filesystem;

struct TempFolder {
  fs::path path = fs::temp_directory_path() / ("dogwalk_atomic_" + std::to_string(::getpid()));
  TempFolder() {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempFolder() { fs::remove_all(path); }
};

std::vector<uint8_t> Read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

TEST(WriteFileAtomically, WritesTheBytesAndLeavesNoTemporary) {
  TempFolder dir;
  std::vector<uint8_t> bytes(300000);
  for (size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<uint8_t>(i * 7);
  const std::string path = (dir.path / "f.png").string();
  WriteFileAtomically(bytes, path);
  EXPECT_EQ(Read(path), bytes);
  WriteFileAtomically({bytes.data(), 10}, path);
  EXPECT_EQ(Read(path), std::vector<uint8_t>(bytes.begin(), bytes.begin() + 10));  // replaced
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path), fs::directory_iterator()), 1);
}

TEST(WriteFileAtomically, MissingFolderNamesTheFileAndTheReason) {
  TempFolder dir;
  const std::string path = (dir.path / "gone" / "f.exr").string();
  try {
    WriteFileAtomically(std::vector<uint8_t>(5, 1), path);
    FAIL() << "no error";
  } catch (const OutputError& e) {
    EXPECT_EQ(std::string(e.what()), "cannot write " + path + ": No such file or directory");
  }
  EXPECT_TRUE(fs::is_empty(dir.path));
}

TEST(WriteFileAtomically, TakesAnotherNameWhenALeftoverHasTheNextOne) {
  // A process that had this pid before (pid 1 in a container, say) left the
  // temporaries this one would make next; they are not touched.
  TempFolder dir;
  const std::string path = (dir.path / "f.png").string();
  const std::string probe = TempPathFor(path);  // .f.png.tmp-<machine>-<pid>-<n>
  const std::string stem = probe.substr(0, probe.rfind('-') + 1);
  const long next = std::stol(probe.substr(probe.rfind('-') + 1)) + 1;
  for (long n = next; n < next + 3; ++n) std::ofstream(stem + std::to_string(n)) << "someone else's";
  WriteFileAtomically(std::vector<uint8_t>(5, 1), path);
  EXPECT_EQ(Read(path), std::vector<uint8_t>(5, 1));
  for (long n = next; n < next + 3; ++n) EXPECT_EQ(Read(stem + std::to_string(n)).size(), 14u);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path), fs::directory_iterator()), 4);
}

}  // namespace
}  // namespace dogwalk
