// FrameFileProblem: a frame FrameWriter wrote passes; the same bytes cut
// short anywhere, with one byte changed, or of another size do not.
#include "dogwalk/output/frame_check.h"

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>

#include "cli/run_binary.h"
#include "dogwalk/output/frame_writer.h"
#include "dogwalk/render/image.h"

namespace dogwalk {
namespace {
namespace fs = std::filesystem;

std::string WriteFrame(const fs::path& dir, ImageFormat format) {
  Image image;
  image.Resize(120, 80, format == ImageFormat::kExr);
  const std::string path = (dir / (format == ImageFormat::kExr ? "f.exr" : "f.png")).string();
  FrameWriter(EncodeOptions{format, 1}).Write(image, FrameInfo{}, path);
  return path;
}

void Put(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}

// --skip-existing keeps a PNG only when it has the alpha the render asks for:
// an opaque frame where a transparent one is wanted is rendered again.
TEST(FrameCheckAlphaTest, PngMustHaveTheAskedForAlpha) {
  testing::TempDir dir;
  Image image(120, 80, false);
  const std::string rgb = (dir.path() / "rgb.png").string();
  const std::string rgba = (dir.path() / "rgba.png").string();
  FrameWriter writer(EncodeOptions{ImageFormat::kPng, 1});
  writer.Write(image, FrameInfo{}, rgb);
  image.Clear({0, 0, 0, 0});
  writer.Write(image, FrameInfo{}, rgba);
  EXPECT_EQ(FrameFileProblem(rgb, ImageFormat::kPng, 120, 80, false), "");
  EXPECT_EQ(FrameFileProblem(rgba, ImageFormat::kPng, 120, 80, true), "");
  EXPECT_EQ(FrameFileProblem(rgb, ImageFormat::kPng, 120, 80, true), "it is not an 8-bit RGBA PNG");
  EXPECT_EQ(FrameFileProblem(rgba, ImageFormat::kPng, 120, 80, false), "it is not an 8-bit RGB PNG");
}

class FrameCheckTest : public ::testing::TestWithParam<ImageFormat> {};

TEST_P(FrameCheckTest, AWholeFramePassesAndEveryCutOrChangeFails) {
  testing::TempDir dir;
  const ImageFormat format = GetParam();
  const std::string path = WriteFrame(dir.path(), format);
  EXPECT_EQ(FrameFileProblem(path, format, 120, 80), "");
  EXPECT_EQ(FrameFileProblem(path, format, 121, 80), "it is 120x80, expected 121x80");
  const std::string whole = testing::ReadAll(path);
  const std::string other = (dir.path() / "cut").string();
  // Every length short of the whole file is refused.
  for (size_t n = 0; n < whole.size(); n += (n < 64 ? 1 : 7)) {
    Put(other, whole.substr(0, n));
    EXPECT_NE(FrameFileProblem(other, format, 120, 80), "") << n << " of " << whole.size();
  }
  Put(other, whole.substr(0, whole.size() - 1));
  EXPECT_NE(FrameFileProblem(other, format, 120, 80), "");
  Put(other, whole + "x");
  EXPECT_EQ(FrameFileProblem(other, format, 120, 80), "it has bytes after its end");
  Put(other, "");
  EXPECT_EQ(FrameFileProblem(other, format, 120, 80), "it is empty");
  Put(other, "duration 2\n");
  EXPECT_EQ(FrameFileProblem(other, format, 120, 80),
            format == ImageFormat::kPng ? "it is not a PNG file" : "it is not an EXR file");
  // The other format is not this frame.
  const ImageFormat wrong = format == ImageFormat::kPng ? ImageFormat::kExr : ImageFormat::kPng;
  EXPECT_NE(FrameFileProblem(path, wrong, 120, 80), "");
}

TEST(FrameCheck, APngWithAChangedByteFailsItsChecksum) {
  testing::TempDir dir;
  const std::string path = WriteFrame(dir.path(), ImageFormat::kPng);
  std::string bytes = testing::ReadAll(path);
  bytes[bytes.size() / 2] ^= 0x10;  // inside the image data
  Put(path, bytes);
  EXPECT_EQ(FrameFileProblem(path, ImageFormat::kPng, 120, 80), "a chunk's checksum is wrong");
}

INSTANTIATE_TEST_SUITE_P(Formats, FrameCheckTest,
                         ::testing::Values(ImageFormat::kPng, ImageFormat::kExr),
                         [](const auto& info) { return info.param == ImageFormat::kPng ? "png" : "exr"; });

}  // namespace
}  // namespace dogwalk
