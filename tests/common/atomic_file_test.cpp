// Whole-or-nothing output files: the bytes land under the final name only
// complete, rewrites of what was written already land where they belong,
// failures name the file and the system's reason, and no temporary is left
// behind either way.
#include "dogwalk/common/atomic_file.h"

#include <signal.h>
#include <sys/resource.h>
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
  long Entries() const {
    return static_cast<long>(std::distance(fs::directory_iterator(path), fs::directory_iterator()));
  }
};

std::vector<uint8_t> Read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

std::vector<uint8_t> Pattern(size_t n, int seed) {
  std::vector<uint8_t> v(n);
  for (size_t i = 0; i < n; ++i) v[i] = static_cast<uint8_t>(i * 7 + seed);
  return v;
}

TEST(AtomicFile, WritesTheBytesAndLeavesNoTemporary) {
  TempFolder dir;
  const std::string path = (dir.path / "f.png").string();
  const std::vector<uint8_t> bytes = Pattern(700000, 1);  // more than one 256 KB buffer
  {
    AtomicFile file(path);
    EXPECT_EQ(dir.Entries(), 1);       // the temporary
    EXPECT_FALSE(fs::exists(path));    // nothing under the name yet
    file.Append({bytes.data(), 300000});
    file.Append({bytes.data() + 300000, bytes.size() - 300000});
    EXPECT_EQ(file.size(), bytes.size());
    file.Commit();
  }
  EXPECT_EQ(Read(path), bytes);
  {
    AtomicFile file(path);
    file.Append({bytes.data(), 10});
    file.Commit();
  }
  EXPECT_EQ(Read(path), std::vector<uint8_t>(bytes.begin(), bytes.begin() + 10));  // replaced
  EXPECT_EQ(dir.Entries(), 1);
}

TEST(AtomicFile, RewritesWrittenAndBufferedBytesAndFillsGapsWithZeros) {
  TempFolder dir;
  const std::string path = (dir.path / "f.exr").string();
  std::vector<uint8_t> expected = Pattern(600000, 2);
  {
    AtomicFile file(path);
    // Three appends of 200000: the buffer (256 KB) is written out after the
    // second, so 400000 bytes are in the file and 200000 are buffered.
    for (size_t at = 0; at < expected.size(); at += 200000) file.Append({expected.data() + at, 200000});
    const std::vector<uint8_t> patch = Pattern(40000, 9);
    file.WriteAt(patch.data(), patch.size(), 390000);  // across the written / buffered line
    std::copy(patch.begin(), patch.end(), expected.begin() + 390000);
    file.WriteAt(patch.data(), 16, 8);         // early, like OpenEXR's offset table
    std::copy(patch.begin(), patch.begin() + 16, expected.begin() + 8);
    file.WriteAt(patch.data(), 4, 600010);     // past the end, buffer not empty: a gap of zeros
    expected.resize(600010, 0);
    expected.insert(expected.end(), patch.begin(), patch.begin() + 4);
    EXPECT_EQ(file.size(), expected.size());
    file.Commit();
  }
  EXPECT_EQ(Read(path), expected);
}

TEST(AtomicFile, DestroyedWithoutCommitLeavesNothing) {
  TempFolder dir;
  {
    AtomicFile file((dir.path / "f.png").string());
    file.Append(Pattern(400000, 3));
  }
  EXPECT_EQ(dir.Entries(), 0);
}

TEST(AtomicFile, AFailedWriteIsReportedAtCommitWithTheSystemsReason) {
  TempFolder dir;
  const std::string path = (dir.path / "f.png").string();
  // A file size limit, with SIGXFSZ ignored so that write() fails with EFBIG.
  rlimit old{};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &old), 0);
  const auto old_handler = signal(SIGXFSZ, SIG_IGN);
  rlimit small = old;
  small.rlim_cur = 100000;
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
  std::string message;
  {
    AtomicFile file(path);
    file.Append(Pattern(300000, 4));  // does not throw: libpng could not carry it
    try {
      file.Commit();
    } catch (const OutputError& e) {
      message = e.what();
    }
  }
  setrlimit(RLIMIT_FSIZE, &old);
  signal(SIGXFSZ, old_handler);
  EXPECT_EQ(message, "cannot write " + path + ": File too large");
  EXPECT_EQ(dir.Entries(), 0);
}

TEST(AtomicFile, MissingFolderNamesTheFileAndTheReason) {
  TempFolder dir;
  const std::string path = (dir.path / "gone" / "f.exr").string();
  try {
    AtomicFile file(path);
    FAIL() << "no error";
  } catch (const OutputError& e) {
    EXPECT_EQ(std::string(e.what()), "cannot write " + path + ": No such file or directory");
  }
  EXPECT_EQ(dir.Entries(), 0);
}

TEST(AtomicFile, TakesAnotherNameWhenALeftoverHasTheNextOne) {
  // A process that had this pid before (pid 1 in a container, say) left the
  // temporaries this one would make next; they are not touched.
  TempFolder dir;
  const std::string path = (dir.path / "f.png").string();
  const std::string probe = TempPathFor(path);  // .f.png.tmp-<machine>-<pid>-<n>
  const std::string stem = probe.substr(0, probe.rfind('-') + 1);
  const long next = std::stol(probe.substr(probe.rfind('-') + 1)) + 1;
  for (long n = next; n < next + 3; ++n) std::ofstream(stem + std::to_string(n)) << "someone else's";
  {
    AtomicFile file(path);
    file.Append(std::vector<uint8_t>(5, 1));
    file.Commit();
  }
  EXPECT_EQ(Read(path), std::vector<uint8_t>(5, 1));
  for (long n = next; n < next + 3; ++n) EXPECT_EQ(Read(stem + std::to_string(n)).size(), 14u);
  EXPECT_EQ(dir.Entries(), 4);
}

}  // namespace
}  // namespace dogwalk
