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
  WriteFileAtomically(bytes, (dir.path / ".f.png.tmp-1-0").string(), path);
  EXPECT_EQ(Read(path), bytes);
  WriteFileAtomically({bytes.data(), 10}, (dir.path / ".f.png.tmp-1-1").string(), path);
  EXPECT_EQ(Read(path), std::vector<uint8_t>(bytes.begin(), bytes.begin() + 10));  // replaced
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path), fs::directory_iterator()), 1);
}

TEST(WriteFileAtomically, MissingFolderNamesTheFileAndTheReason) {
  TempFolder dir;
  const std::string path = (dir.path / "gone" / "f.exr").string();
  try {
    WriteFileAtomically(std::vector<uint8_t>(5, 1), (dir.path / "gone" / ".t").string(), path);
    FAIL() << "no error";
  } catch (const OutputError& e) {
    EXPECT_EQ(std::string(e.what()), "cannot write " + path + ": No such file or directory");
  }
  EXPECT_TRUE(fs::is_empty(dir.path));
}

TEST(WriteFileAtomically, NeverWritesThroughAnExistingTemporary) {
  TempFolder dir;
  const fs::path temp = dir.path / ".t";
  std::ofstream(temp) << "someone else's";
  const std::string path = (dir.path / "f.png").string();
  EXPECT_THROW(WriteFileAtomically(std::vector<uint8_t>(5, 1), temp.string(), path), OutputError);
  EXPECT_FALSE(fs::exists(path));
  EXPECT_EQ(Read(temp).size(), 14u);  // left alone: it is not ours
}

}  // namespace
}  // namespace dogwalk
