// OpenImageIO's encoders write through AtomicFileProxy: sequential writes,
// seeks back into bytes already on disk (OpenEXR's offset table) and seeks
// to the end must all land where a plain file would have them, and a large
// EXR written through it must read back as what was written.
#include "dogwalk/output/atomic_file_proxy.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include "test_util.h"

namespace dogwalk {
namespace {
namespace fs = std::filesystem;

TEST(AtomicFileProxy, SeeksAndWritesLikeAFile) {
  testing::TempDir dir;
  const std::string path = (dir.path() / "f.bin").string();
  std::vector<uint8_t> expected(300000);
  for (size_t i = 0; i < expected.size(); ++i) expected[i] = static_cast<uint8_t>(i * 13);
  {
    AtomicFile file(path, OutputRules{.overwrite = true, .streams = false, .inputs = {}});
    AtomicFileProxy proxy(file);
    EXPECT_EQ(proxy.write(expected.data(), expected.size()), expected.size());  // 256 KB on disk
    EXPECT_EQ(proxy.tell(), 300000);
    const uint8_t table[8] = {1, 2, 3, 4, 5, 6, 7, 8};
    proxy.seek(8);
    proxy.write(table, sizeof table);  // back into the written part
    std::copy(table, table + 8, expected.begin() + 8);
    proxy.seek(static_cast<int64_t>(proxy.size()));
    proxy.write(table, 3);
    expected.insert(expected.end(), table, table + 3);
    EXPECT_EQ(proxy.pwrite(table, 2, 299999), 2u);
    expected[299999] = 1, expected[300000] = 2;
    EXPECT_EQ(proxy.size(), expected.size());
    file.Commit();
  }
  EXPECT_EQ(testing::ReadAll(path), std::string(expected.begin(), expected.end()));
}

TEST(AtomicFileProxy, ALargeExrReadsBackAsWritten) {
  // 512x512 float RGBA of noise: several MB, so OpenEXR's offset table is
  // written back over bytes already on disk.
  testing::TempDir dir;
  const std::string path = (dir.path() / "noise.exr").string();
  const int w = 512, h = 512;
  std::vector<float> pixels(static_cast<size_t>(w) * h * 4);
  uint32_t x = 12345;
  for (float& p : pixels) p = static_cast<float>((x = x * 1664525u + 1013904223u) >> 8) / 16777216.0f;
  {
    AtomicFile file(path, OutputRules{.overwrite = true, .streams = false, .inputs = {}});
    AtomicFileProxy proxy(file);
    auto out = OIIO::ImageOutput::create("openexr");
    ASSERT_TRUE(out && out->supports("ioproxy"));
    OIIO::ImageSpec spec(w, h, 4, OIIO::TypeDesc::FLOAT);
    spec.attribute("compression", "zip");
    ASSERT_TRUE(out->set_ioproxy(&proxy) && out->open(path, spec));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, pixels.data()));
    ASSERT_TRUE(out->close());
    EXPECT_GT(file.size(), 1u << 20);
    out.reset();
    file.Commit();
  }
  OIIO::ImageBuf back(path);
  ASSERT_TRUE(back.read(0, 0, true, OIIO::TypeDesc::FLOAT)) << back.geterror();
  std::vector<float> got(pixels.size());
  ASSERT_TRUE(back.get_pixels(back.roi(), OIIO::TypeDesc::FLOAT, got.data()));
  EXPECT_EQ(got, pixels);
}

}  // namespace
}  // namespace dogwalk
