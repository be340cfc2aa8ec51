#include "dogwalk/output/frame_writer.h"

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include "dogwalk/common/diagnostic.h"
#include "dogwalk/output/srgb.h"
#include "dogwalk/render/raster.h"
#include "dogwalk/script/script.h"  // kMinFps, kMaxFps

namespace dogwalk {
namespace {
namespace fs = std::filesystem;

class FrameWriterTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("dogwalk_writer_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    image_.Resize(64, 32);
    image_.Clear({0.18f, 0.5f, 1.0f, 1});
    DrawLine(image_, {4, 16}, {60, 16}, 3, {0, 0, 0, 1}, 2.5f, 2.5f);
  }
  void TearDown() override {
    fs::permissions(dir_, fs::perms::owner_all);
    fs::remove_all(dir_);
  }
  static std::string Bytes(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
  }
  fs::path dir_;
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
    const std::string a = Bytes(dir_ / (std::string("a") + ext));
    EXPECT_FALSE(a.empty());
    EXPECT_EQ(a, Bytes(dir_ / (std::string("b") + ext))) << ext;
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

TEST_F(FrameWriterTest, ExrHasHalfRgbaZAndMetadata) {
  FrameWriter writer({ImageFormat::kExr, 1});
  const std::string path = (dir_ / "f.0007.exr").string();
  writer.Write(image_, {7, 7 / 29.97, 29.97, 2.25, "gallop", true}, path);
  auto in = OIIO::ImageInput::open(path);
  ASSERT_TRUE(in) << OIIO::geterror();
  const OIIO::ImageSpec& spec = in->spec();
  ASSERT_EQ(spec.nchannels, 5);
  EXPECT_EQ(spec.channelnames, (std::vector<std::string>{"R", "G", "B", "A", "Z"}));
  EXPECT_EQ(spec.format, OIIO::TypeDesc::HALF);
  const OIIO::ParamValue* fps = spec.find_attribute("framesPerSecond");
  ASSERT_NE(fps, nullptr);
  EXPECT_EQ(fps->type(), OIIO::TypeRational);
  const int* r = static_cast<const int*>(fps->data());
  EXPECT_EQ(r[0], 30000);
  EXPECT_EQ(r[1], 1001);
  EXPECT_EQ(spec.get_string_attribute("DateTime"), kFixedDateTime);
  EXPECT_EQ(spec.get_string_attribute("dogwalk:gait"), "gallop");
  EXPECT_FLOAT_EQ(spec.get_float_attribute("dogwalk:speed_mps"), 2.25f);
  EXPECT_FLOAT_EQ(spec.get_float_attribute("dogwalk:time_s"), static_cast<float>(7 / 29.97));
  EXPECT_EQ(spec.get_int_attribute("dogwalk:frame"), 7);
  EXPECT_EQ(spec.get_int_attribute("dogwalk:connecting"), 1);
  std::vector<float> px(64 * 32 * 5);
  ASSERT_TRUE(in->read_image(0, 0, 0, 5, OIIO::TypeDesc::FLOAT, px.data()));
  EXPECT_NEAR(px[0], 0.18f, 1e-3);
  EXPECT_EQ(px[3], 1.0f);
  EXPECT_EQ(px[4], kNoDepth);                     // background
  EXPECT_EQ(px[(16 * 64 + 30) * 5 + 4], 2.5f);    // on the line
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

TEST_F(FrameWriterTest, UnwritableFolderFailsClearlyAndWritesNothing) {
  if (::geteuid() == 0) GTEST_SKIP() << "root can write anywhere";
  fs::permissions(dir_, fs::perms::owner_read | fs::perms::owner_exec);
  FrameWriter writer({ImageFormat::kPng, 1});
  const std::string path = (dir_ / "f.png").string();
  try {
    writer.Write(image_, {}, path);
    FAIL() << "no error";
  } catch (const OutputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("cannot write " + path + ": ", 0), 0u) << e.what();
  }
  EXPECT_THROW(PrepareOutputFolder(path), OutputError);
  fs::permissions(dir_, fs::perms::owner_all);
  EXPECT_TRUE(fs::is_empty(dir_));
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
