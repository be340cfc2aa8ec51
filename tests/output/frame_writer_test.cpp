#include "dogwalk/output/frame_writer.h"

#include <linux/capability.h>
#include <poll.h>
#include <sched.h>
#include <signal.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <cerrno>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include <fmt/format.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFloatAttribute.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfIntAttribute.h>
#include <OpenEXR/ImfStandardAttributes.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include "dogwalk/common/diagnostic.h"
#include "dogwalk/output/srgb.h"
#include "dogwalk/render/raster.h"
#include "dogwalk/script/script.h"  // kMinFps, kMaxFps
#include "test_util.h"

namespace dogwalk {
namespace {
namespace fs = std::filesystem;

class FrameWriterTest : public ::testing::Test {
 protected:
  void SetUp() override {
    image_.Resize(64, 32);
    image_.Clear({0.18f, 0.5f, 1.0f, 1});
    DrawLine(image_, {4, 16}, {60, 16}, 3, {0, 0, 0, 1}, 2.5f, 2.5f);
  }
  // What writing a frame into dir_ and PrepareOutputFolder on it say.
  struct Refusals {
    std::string write = "no error", prepare = "no error";
  };
  Refusals TryToWrite() const {
    Refusals r;
    FrameWriter writer({ImageFormat::kPng, 1});
    const std::string path = (dir_ / "f.png").string();
    try {
      writer.Write(image_, {}, path);
    } catch (const OutputError& e) {
      r.write = e.what();
    }
    try {
      PrepareOutputFolder(path);
    } catch (const OutputError& e) {
      r.prepare = e.what();
    }
    return r;
  }
  // Both refuse with the system's `reason`, and nothing is left in dir_.
  void ExpectUnwritable(const Refusals& got, const std::string& reason) const {
    EXPECT_EQ(got.write, "cannot write " + (dir_ / "f.png").string() + ": " + reason);
    EXPECT_EQ(got.prepare, "output folder " + dir_.string() + " is not writable: " + reason);
    EXPECT_EQ(testing::Names(dir_), std::vector<std::string>{});
  }
  testing::TempDir tmp_;
  const fs::path dir_ = tmp_.path();
  Image image_;
};

TEST_F(FrameWriterTest, PngIsSrgb8BitRgbAndLeavesNoTemporary) {
  FrameWriter writer({ImageFormat::kPng, 1});
  const std::string path = (dir_ / "f.0001.png").string();
  writer.Write(image_, {}, path);
  OIIO::ImageBuf buf(path);
  ASSERT_TRUE(buf.read(0, 0, true, OIIO::TypeDesc::UINT8)) << buf.geterror();
  EXPECT_EQ(buf.spec().nchannels, 3);
  unsigned char px[3];
  buf.get_pixels(OIIO::ROI(2, 3, 2, 3, 0, 1, 0, 3), OIIO::TypeDesc::UINT8, px);
  EXPECT_EQ(px[0], LinearToSrgb8(0.18f));
  EXPECT_EQ(px[1], LinearToSrgb8(0.5f));
  EXPECT_EQ(px[2], 255);
  buf.get_pixels(OIIO::ROI(30, 31, 15, 16, 0, 1, 0, 3), OIIO::TypeDesc::UINT8, px);
  EXPECT_EQ(px[0], 0);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);
}

TEST_F(FrameWriterTest, SameFrameGivesSameBytes) {
  const FrameInfo info{3, 0.1, 30, 1.5, "trot", false};
  FrameWriter png({ImageFormat::kPng, 1}), exr({ImageFormat::kExr, 1});
  png.Write(image_, info, (dir_ / "a.png").string());
  exr.Write(image_, info, (dir_ / "a.exr").string());
  sleep(1);  // a time stamp would differ now
  png.Write(image_, info, (dir_ / "b.png").string());
  exr.Write(image_, info, (dir_ / "b.exr").string());
  for (const char* ext : {".png", ".exr"}) {
    const std::string a = testing::ReadAll(dir_ / (std::string("a") + ext));
    EXPECT_FALSE(a.empty());
    EXPECT_EQ(a, testing::ReadAll(dir_ / (std::string("b") + ext))) << ext;
  }
}

TEST_F(FrameWriterTest, MissingFolderIsAnOutputErrorAndLeavesNothing) {
  FrameWriter writer({ImageFormat::kPng, 1});
  const std::string path = (dir_ / "missing" / "f.png").string();
  try {
    writer.Write(image_, {}, path);
    FAIL() << "no error";
  } catch (const OutputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("cannot write " + path + ": ", 0), 0u) << e.what();
  }
  EXPECT_TRUE(fs::is_empty(dir_));
}

TEST_F(FrameWriterTest, ExrHasHalfRgbaFloatZAndMetadata) {
  FrameWriter writer({ImageFormat::kExr, 1});
  const std::string path = (dir_ / "f.0007.exr").string();
  writer.Write(image_, {7, 7 / 29.97, 29.97, 2.25, "gallop", true}, path);
  // Read back with OpenEXR itself: the attributes as the standard names them.
  Imf::InputFile in(path.c_str());
  const Imf::Header& h = in.header();
  std::vector<std::pair<std::string, Imf::PixelType>> channels;
  for (auto it = h.channels().begin(); it != h.channels().end(); ++it) {
    channels.emplace_back(it.name(), it.channel().type);
  }
  EXPECT_EQ(channels, (std::vector<std::pair<std::string, Imf::PixelType>>{
                          {"A", Imf::HALF}, {"B", Imf::HALF}, {"G", Imf::HALF},
                          {"R", Imf::HALF}, {"Z", Imf::FLOAT}}));
  EXPECT_EQ(h.compression(), Imf::ZIP_COMPRESSION);
  ASSERT_TRUE(Imf::hasFramesPerSecond(h));
  EXPECT_EQ(Imf::framesPerSecond(h).n, 30000);
  EXPECT_EQ(Imf::framesPerSecond(h).d, 1001u);
  ASSERT_TRUE(Imf::hasCapDate(h));
  EXPECT_EQ(Imf::capDate(h), kFixedDateTime);
  // Frame 7 at 29.97 fps (nominal 30, no drop-frame): 00:00:00:07.
  ASSERT_TRUE(Imf::hasTimeCode(h));
  const Imf::TimeCode& tc = Imf::timeCode(h);
  EXPECT_EQ(tc.hours(), 0);
  EXPECT_EQ(tc.minutes(), 0);
  EXPECT_EQ(tc.seconds(), 0);
  EXPECT_EQ(tc.frame(), 7);
  EXPECT_FALSE(tc.dropFrame());
  ASSERT_TRUE(Imf::hasChromaticities(h));
  const Imf::Chromaticities& c = Imf::chromaticities(h);
  EXPECT_FLOAT_EQ(c.red.x, 0.64f);
  EXPECT_FLOAT_EQ(c.red.y, 0.33f);
  EXPECT_FLOAT_EQ(c.green.x, 0.30f);
  EXPECT_FLOAT_EQ(c.green.y, 0.60f);
  EXPECT_FLOAT_EQ(c.blue.x, 0.15f);
  EXPECT_FLOAT_EQ(c.blue.y, 0.06f);
  EXPECT_FLOAT_EQ(c.white.x, 0.3127f);
  EXPECT_FLOAT_EQ(c.white.y, 0.3290f);
  EXPECT_EQ(h.typedAttribute<Imf::StringAttribute>("dogwalk:gait").value(), "gallop");
  EXPECT_FLOAT_EQ(h.typedAttribute<Imf::FloatAttribute>("dogwalk:speed_mps").value(), 2.25f);
  EXPECT_FLOAT_EQ(h.typedAttribute<Imf::FloatAttribute>("dogwalk:time_s").value(),
                  static_cast<float>(7 / 29.97));
  EXPECT_EQ(h.typedAttribute<Imf::IntAttribute>("dogwalk:frame").value(), 7);
  EXPECT_EQ(h.typedAttribute<Imf::IntAttribute>("dogwalk:connecting").value(), 1);

  std::vector<Imath::half> rgba(64 * 32 * 4);
  std::vector<float> z(64 * 32);
  Imf::FrameBuffer fb;
  const char* names[4] = {"R", "G", "B", "A"};
  for (int k = 0; k < 4; ++k) {
    fb.insert(names[k], Imf::Slice(Imf::HALF, reinterpret_cast<char*>(&rgba[k]),
                                   4 * sizeof(Imath::half), 64 * 4 * sizeof(Imath::half)));
  }
  fb.insert("Z", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(z.data()), sizeof(float),
                            64 * sizeof(float)));
  in.setFrameBuffer(fb);
  in.readPixels(0, 31);
  EXPECT_NEAR(float(rgba[0]), 0.18f, 1e-3);
  EXPECT_EQ(float(rgba[3]), 1.0f);
  EXPECT_EQ(z[0], kNoDepth);            // background
  EXPECT_EQ(z[16 * 64 + 30], 2.5f);     // on the line, a 32-bit float
}

// Every --exr-compression method writes a file OpenEXR reads back with that
// method, the same colours (the lossless ones exactly), and the same bytes twice.
TEST_F(FrameWriterTest, EveryExrCompressionRoundTrips) {
  for (int k = 0; k <= static_cast<int>(ExrCompression::kDwab); ++k) {
    const auto method = static_cast<ExrCompression>(k);
    const std::string name(ExrCompressionName(method));
    ExrCompression parsed;
    ASSERT_TRUE(ExrCompressionFromName(name, &parsed)) << name;
    EXPECT_EQ(parsed, method);
    FrameWriter writer({ImageFormat::kExr, 1, method});
    const std::string a = (dir_ / ("a-" + name + ".exr")).string();
    const std::string b = (dir_ / ("b-" + name + ".exr")).string();
    writer.Write(image_, {}, a);
    writer.Write(image_, {}, b);
    EXPECT_EQ(testing::ReadAll(a), testing::ReadAll(b)) << name;
    Imf::InputFile in(a.c_str());
    EXPECT_EQ(static_cast<int>(in.header().compression()), k) << name;  // OpenEXR's numbering
    std::vector<Imath::half> r(64 * 32);
    Imf::FrameBuffer fb;
    fb.insert("R", Imf::Slice(Imf::HALF, reinterpret_cast<char*>(r.data()), sizeof(Imath::half),
                              64 * sizeof(Imath::half)));
    in.setFrameBuffer(fb);
    in.readPixels(0, 31);
    const bool lossless = k <= static_cast<int>(ExrCompression::kPiz);
    EXPECT_NEAR(float(r[2 * 64 + 2]), 0.18f, lossless ? 1e-3 : 2e-2) << name;
    EXPECT_NEAR(float(r[16 * 64 + 30]), 0.0f, lossless ? 1e-3 : 2e-2) << name;
  }
  ExrCompression unused;
  EXPECT_FALSE(ExrCompressionFromName("zip2", &unused));
  EXPECT_FALSE(ExrCompressionFromName("", &unused));
}

TEST_F(FrameWriterTest, TimeCodes) {
  const auto tc = [](long long frame, double fps) {
    const TimeCodeFields t = FrameTimeCode(frame, fps);
    return fmt::format("{:02d}:{:02d}:{:02d}:{:02d}", t.hours, t.minutes, t.seconds, t.frame);
  };
  EXPECT_EQ(tc(0, 30), "00:00:00:00");
  EXPECT_EQ(tc(29, 30), "00:00:00:29");
  EXPECT_EQ(tc(30, 30), "00:00:01:00");
  EXPECT_EQ(tc(30 * 3661 + 5, 30), "01:01:01:05");
  EXPECT_EQ(tc(30000, 29.97), "00:16:40:00");       // nominal 30, no drop-frame
  EXPECT_EQ(tc(25 * 86400 + 3, 25), "00:00:00:03");  // hours wrap at 24
  EXPECT_EQ(tc(59, 60), "00:00:00:29");              // frame pairs above 30 fps
  EXPECT_EQ(tc(61, 60), "00:00:01:00");
  EXPECT_EQ(tc(999, 1000), "00:00:00:29");
  EXPECT_EQ(tc(3, 0.5), "00:00:06:00");              // other rates: from the frame's time
  EXPECT_EQ(tc(12, 12.5), "00:00:00:12");
  EXPECT_EQ(tc(13, 12.5), "00:00:01:00");
  EXPECT_EQ(tc(1, kMinFps), "00:01:40:00");
}

TEST_F(FrameWriterTest, FpsRationals) {
  int n, d;
  FpsRational(30, &n, &d);
  EXPECT_EQ(n, 30);
  EXPECT_EQ(d, 1);
  FpsRational(23.976, &n, &d);
  EXPECT_EQ(n, 24000);
  EXPECT_EQ(d, 1001);
  FpsRational(12.5, &n, &d);
  EXPECT_EQ(n, 12500);
  EXPECT_EQ(d, 1000);
  FpsRational(24000.0 / 1001, &n, &d);
  EXPECT_EQ(n, 24000);
  EXPECT_EQ(d, 1001);
  // Every fps a script or --fps may give is a positive rational (it was
  // 0/1000 below 0.0005 fps, before fps had a floor).
  FpsRational(kMinFps, &n, &d);
  EXPECT_EQ(n, 10);
  EXPECT_EQ(d, 1000);
  FpsRational(0.0149, &n, &d);
  EXPECT_EQ(n, 15);
  EXPECT_EQ(d, 1000);
  FpsRational(kMaxFps, &n, &d);
  EXPECT_EQ(n, 1000);
  EXPECT_EQ(d, 1);
}

// Capabilities are per thread: dropping CAP_DAC_OVERRIDE and
// CAP_DAC_READ_SEARCH from this thread's effective and permitted sets makes
// file modes bind it even as root (access() checks the permitted set).
bool DropFileOverridesInThisThread() {
  __user_cap_header_struct header{_LINUX_CAPABILITY_VERSION_3, 0};
  __user_cap_data_struct data[_LINUX_CAPABILITY_U32S_3]{};
  if (syscall(SYS_capget, &header, data) != 0) return false;
  for (int cap : {CAP_DAC_OVERRIDE, CAP_DAC_READ_SEARCH}) {
    data[cap / 32].effective &= ~(1u << (cap % 32));
    data[cap / 32].permitted &= ~(1u << (cap % 32));
  }
  return syscall(SYS_capset, &header, data) == 0;
}

TEST_F(FrameWriterTest, UnwritableFolderFailsClearlyAndWritesNothing) {
  fs::permissions(dir_, fs::perms::owner_read | fs::perms::owner_exec);
  if (::geteuid() != 0) return ExpectUnwritable(TryToWrite(), "Permission denied");
  // Root: the same chmod, in a thread without root's override.
  Refusals got;
  std::thread([&] {
    if (!DropFileOverridesInThisThread()) {
      ADD_FAILURE() << "running as root and cannot drop CAP_DAC_OVERRIDE: " << std::strerror(errno);
      return;
    }
    got = TryToWrite();
  }).join();
  ExpectUnwritable(got, "Permission denied");
}

// Makes `folder` read-only for this thread: a mount namespace of its own,
// made private so nothing propagates back, with the folder bind-mounted
// read-only over itself. As another user it first enters a user namespace in
// which it is root (only a single-threaded process may). "" or what failed.
std::string BindReadOnlyInOwnNamespace(const char* folder) {
  const uid_t uid = ::geteuid();
  const gid_t gid = ::getegid();
  if (uid != 0) {
    if (unshare(CLONE_NEWUSER | CLONE_NEWNS) != 0) return std::string("unshare(CLONE_NEWUSER): ") + std::strerror(errno);
    const auto put = [](const char* file, const std::string& text) {
      std::ofstream out(file);
      out << text;
      return static_cast<bool>(out.flush());
    };
    if (!put("/proc/self/setgroups", "deny") || !put("/proc/self/uid_map", fmt::format("0 {} 1", uid)) ||
        !put("/proc/self/gid_map", fmt::format("0 {} 1", gid))) {
      return "cannot map our ids in the user namespace";
    }
  } else if (unshare(CLONE_NEWNS) != 0) {
    return std::string("unshare(CLONE_NEWNS): ") + std::strerror(errno);
  }
  if (mount(nullptr, "/", nullptr, MS_REC | MS_PRIVATE, nullptr) != 0 ||
      mount(folder, folder, nullptr, MS_BIND, nullptr) != 0 ||
      mount(nullptr, folder, nullptr, MS_REMOUNT | MS_BIND | MS_RDONLY, nullptr) != 0) {
    return std::string("bind-mounting the folder read-only: ") + std::strerror(errno);
  }
  return "";
}

// A read-only file system refuses root too. As root the write runs in a
// thread with the folder read-only in its own mount namespace (it ends with
// the thread); as another user in a forked child, single-threaded, which may
// enter a user namespace, and which reports the two messages through a pipe.
TEST_F(FrameWriterTest, ReadOnlyFolderFailsClearlyAndWritesNothing) {
  Refusals got;
  if (::geteuid() == 0) {
    std::string failed;
    std::thread([&] {
      failed = BindReadOnlyInOwnNamespace(dir_.c_str());
      if (failed.empty()) got = TryToWrite();
    }).join();
    ASSERT_EQ(failed, "") << "running as root";
  } else {
    int fds[2];
    ASSERT_EQ(pipe(fds), 0);
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      close(fds[0]);
      const std::string failed = BindReadOnlyInOwnNamespace(dir_.c_str());
      Refusals r;
      if (failed.empty()) r = TryToWrite();
      const std::string report = failed.empty() ? r.write + '\n' + r.prepare : failed;
      (void)!write(fds[1], report.data(), report.size());
      _exit(failed.empty() ? 0 : 2);
    }
    close(fds[1]);
    std::string report;
    char buffer[4096];
    pollfd in{fds[0], POLLIN, 0};
    // A child that hangs fails the test after 30 s instead of hanging it.
    while (poll(&in, 1, 30000) == 1) {
      const ssize_t n = read(fds[0], buffer, sizeof buffer);
      if (n <= 0) break;
      report.append(buffer, static_cast<size_t>(n));
    }
    close(fds[0]);
    kill(pid, SIGKILL);  // gone already unless it hung
    int status = 0;
    waitpid(pid, &status, 0);
    if (WIFEXITED(status) && WEXITSTATUS(status) == 2) {
      GTEST_SKIP() << "not root, and no user namespace here to mount in (" << report
                   << "); BadInputPermissionsTest.ReadOnlyOutputFolder skips likewise";
    }
    ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "the child failed or hung: " << report;
    const size_t cut = report.find('\n');
    ASSERT_NE(cut, std::string::npos) << report;
    got = {report.substr(0, cut), report.substr(cut + 1)};
  }
  ExpectUnwritable(got, "Read-only file system");
  // The mount ended with its namespace: the folder is writable here.
  EXPECT_EQ(::access(dir_.c_str(), W_OK), 0);
}

TEST_F(FrameWriterTest, PrepareCreatesMissingFoldersAndRefusesAFileInTheWay) {
  PrepareOutputFolder((dir_ / "a/b/f.####.png").string());
  EXPECT_TRUE(fs::is_directory(dir_ / "a/b"));
  std::ofstream(dir_ / "file") << "x";
  try {
    PrepareOutputFolder((dir_ / "file/f.png").string());
    FAIL() << "no error";
  } catch (const OutputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "output folder " + (dir_ / "file").string() + " is not a folder");
  }
}

}  // namespace
}  // namespace dogwalk
