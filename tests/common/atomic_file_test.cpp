// Whole-or-nothing output files: the bytes land under the final name only
// complete, rewrites of what was written already land where they belong,
// failures name the file and the system's reason, and no temporary is left
// behind either way.
#include "dogwalk/common/atomic_file.h"

#include <signal.h>
#include <sys/resource.h>
#include <unistd.h>

#include <filesystem>
#include <functional>
#include <fstream>
#include <iterator>
#include <vector>

#include <gtest/gtest.h>

#include "dogwalk/common/diagnostic.h"
#include "test_util.h"

namespace dogwalk {
namespace {
namespace fs = std::filesystem;

// Entries in the test folder, hidden temporaries included.
long Entries(const testing::TempDir& dir) { return static_cast<long>(testing::Names(dir.path()).size()); }

std::vector<uint8_t> Read(const fs::path& p) {
  const std::string bytes = testing::ReadAll(p);
  return {bytes.begin(), bytes.end()};
}

const OutputRules kReplace{.overwrite = true, .streams = false, .inputs = {}};
const OutputRules kStreams{.overwrite = false, .streams = true, .inputs = {}};

std::vector<uint8_t> Pattern(size_t n, int seed) {
  std::vector<uint8_t> v(n);
  for (size_t i = 0; i < n; ++i) v[i] = static_cast<uint8_t>(i * 7 + seed);
  return v;
}

TEST(AtomicFile, WritesTheBytesAndLeavesNoTemporary) {
  testing::TempDir dir;
  const std::string path = (dir.path() / "f.png").string();
  const std::vector<uint8_t> bytes = Pattern(700000, 1);  // more than one 256 KB buffer
  {
    AtomicFile file(path, kReplace);
    EXPECT_EQ(Entries(dir), 1);       // the temporary
    EXPECT_FALSE(fs::exists(path));    // nothing under the name yet
    file.Append({bytes.data(), 300000});
    file.Append({bytes.data() + 300000, bytes.size() - 300000});
    EXPECT_EQ(file.size(), bytes.size());
    file.Commit();
  }
  EXPECT_EQ(Read(path), bytes);
  {
    AtomicFile file(path, kReplace);
    file.Append({bytes.data(), 10});
    file.Commit();
  }
  EXPECT_EQ(Read(path), std::vector<uint8_t>(bytes.begin(), bytes.begin() + 10));  // replaced
  EXPECT_EQ(Entries(dir), 1);
}

TEST(AtomicFile, RewritesWrittenAndBufferedBytesAndFillsGapsWithZeros) {
  testing::TempDir dir;
  const std::string path = (dir.path() / "f.exr").string();
  std::vector<uint8_t> expected = Pattern(600000, 2);
  {
    AtomicFile file(path, kReplace);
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
  testing::TempDir dir;
  {
    AtomicFile file((dir.path() / "f.png").string(), kReplace);
    file.Append(Pattern(400000, 3));
  }
  EXPECT_EQ(Entries(dir), 0);
}

TEST(AtomicFile, AFailedWriteIsReportedAtCommitWithTheSystemsReason) {
  testing::TempDir dir;
  const std::string path = (dir.path() / "f.png").string();
  // A file size limit, with SIGXFSZ ignored so that write() fails with EFBIG.
  rlimit old{};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &old), 0);
  const auto old_handler = signal(SIGXFSZ, SIG_IGN);
  rlimit small = old;
  small.rlim_cur = 100000;
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
  std::string message;
  {
    AtomicFile file(path, kReplace);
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
  EXPECT_EQ(Entries(dir), 0);
}

TEST(AtomicFile, MissingFolderNamesTheFileAndTheReason) {
  testing::TempDir dir;
  const std::string path = (dir.path() / "gone" / "f.exr").string();
  try {
    AtomicFile file(path, kReplace);
    FAIL() << "no error";
  } catch (const OutputError& e) {
    EXPECT_EQ(std::string(e.what()), "cannot write " + path + ": No such file or directory");
  }
  EXPECT_EQ(Entries(dir), 0);
}

std::string MessageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const OutputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(AtomicFile, RefusesAnExistingFileUnlessTheRulesSayOverwrite) {
  testing::TempDir dir;
  const std::string path = (dir.path() / "t.csv").string();
  std::ofstream(path) << "mine";
  EXPECT_EQ(MessageOf([&] { AtomicFile file(path, OutputRules{}); }),
            path + " already exists; pass --overwrite to replace it");
  EXPECT_EQ(Read(path).size(), 4u);
  EXPECT_EQ(Entries(dir), 1);
}

TEST(AtomicFile, AFileThatAppearsWhileWritingIsKeptUnlessOverwriting) {
  testing::TempDir dir;
  const std::string path = (dir.path() / "t.csv").string();
  EXPECT_EQ(MessageOf([&] {
              AtomicFile file(path, OutputRules{});
              file.Append(std::vector<uint8_t>(3, 'x'));
              std::ofstream(path) << "another writer's";  // between the check and the rename
              file.Commit();
            }),
            path + " already exists; pass --overwrite to replace it");
  EXPECT_EQ(Read(path).size(), 16u);
  EXPECT_EQ(Entries(dir), 1);  // and no temporary
}

TEST(AtomicFile, ReplacesALinkInsteadOfWritingThroughIt) {
  testing::TempDir dir;
  const fs::path victim = dir.path() / "victim.txt", link = dir.path() / "out.csv";
  std::ofstream(victim) << "precious";
  fs::create_symlink(victim, link);
  EXPECT_EQ(MessageOf([&] { AtomicFile file(link.string(), OutputRules{}); }),
            link.string() + " already exists; pass --overwrite to replace it");
  {
    AtomicFile file(link.string(), kReplace);
    file.Append(std::vector<uint8_t>(3, 'x'));
    file.Commit();
  }
  EXPECT_FALSE(fs::is_symlink(link));
  EXPECT_EQ(Read(link.string()), std::vector<uint8_t>(3, 'x'));
  EXPECT_EQ(Read(victim.string()).size(), 8u);  // untouched
}

TEST(AtomicFile, NeverWritesAnInputWhateverNameReachesIt) {
  testing::TempDir dir;
  const fs::path script = dir.path() / "walk.txt";
  std::ofstream(script) << "duration 1";
  fs::create_symlink(script, dir.path() / "soft.txt");
  fs::create_hard_link(script, dir.path() / "hard.txt");
  const OutputRules rules{.overwrite = true, .streams = true, .inputs = {script.string()}};
  for (const char* name : {"walk.txt", "soft.txt", "hard.txt"}) {
    const std::string path = (dir.path() / name).string();
    EXPECT_EQ(MessageOf([&] { AtomicFile file(path, rules); }),
              "cannot write " + path + ": it is the input " + script.string() +
                  "; choose another output file");
  }
  EXPECT_EQ(Read(script.string()).size(), 10u);
}

TEST(AtomicFile, WritesDevicesDirectlyAndReportsTheirErrors) {
  const std::vector<uint8_t> bytes = Pattern(300000, 5);  // more than the buffer: a write happens
  {
    AtomicFile file("/dev/null", kStreams);
    file.Append(bytes);
    file.Commit();
  }
  EXPECT_TRUE(fs::is_character_file("/dev/null"));  // not replaced by a file
  EXPECT_EQ(MessageOf([&] {
              AtomicFile file("/dev/full", kStreams);
              file.Append(bytes);
              file.Commit();
            }),
            "cannot write /dev/full: No space left on device");
  // A stream cannot take back what it was sent (OpenEXR's offset table).
  EXPECT_EQ(MessageOf([&] {
              AtomicFile file("/dev/null", kStreams);
              file.Append(bytes);
              file.WriteAt(bytes.data(), 8, 0);
              file.Commit();
            }),
            "cannot write /dev/null: Illegal seek");
  // Frames are files: without OutputRules::streams a device is refused.
  EXPECT_EQ(MessageOf([&] { AtomicFile file("/dev/null", kReplace); }),
            "cannot write /dev/null: it is a character device, expected a regular file");
}

TEST(AtomicFile, RefusesFoldersWhateverTheRules) {
  testing::TempDir dir;
  EXPECT_EQ(MessageOf([&] { AtomicFile file(dir.path().string(), kStreams); }),
            "cannot write " + dir.path().string() + ": it is a folder, expected a regular file");
}

TEST(AtomicTextFile, WritesThroughTheCheckedFile) {
  testing::TempDir dir;
  const std::string path = (dir.path() / "t.csv").string();
  {
    AtomicTextFile file(path, OutputRules{});
    for (int i = 0; i < 100000; ++i) file.stream() << i << '\n';  // past every buffer
    EXPECT_FALSE(fs::exists(path));
    file.Commit();
  }
  std::ifstream in(path);
  int last = -1, value = 0;
  while (in >> value) last = value;
  EXPECT_EQ(last, 99999);
  EXPECT_EQ(Entries(dir), 1);
  {
    AtomicTextFile file(path, kReplace);
    file.stream() << "interrupted";
  }  // destroyed without Commit: the old file stays, no temporary
  EXPECT_EQ(Read(path).size(), 588890u);
  EXPECT_EQ(Entries(dir), 1);
}

}  // namespace
}  // namespace dogwalk
