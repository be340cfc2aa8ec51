#include "dogwalk/output/exr_chunk_writer.h"

#include <string>
#include <vector>

#include <Imath/half.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <OpenEXR/ImfThreading.h>
#include <gtest/gtest.h>

#include "dogwalk/common/atomic_file.h"
#include "dogwalk/output/frame_writer.h"
#include "dogwalk/render/raster.h"
#include "test_util.h"

namespace dogwalk {
namespace {

constexpr Imf::Compression kMethods[] = {
    Imf::NO_COMPRESSION,  Imf::RLE_COMPRESSION, Imf::ZIPS_COMPRESSION, Imf::ZIP_COMPRESSION,
    Imf::PIZ_COMPRESSION, Imf::PXR24_COMPRESSION, Imf::B44_COMPRESSION, Imf::B44A_COMPRESSION,
    Imf::DWAA_COMPRESSION, Imf::DWAB_COMPRESSION};

// The frame's pixels dense, as dogwalk converts them: half R, G, B, A, float Z.
struct DensePixels {
  std::vector<Imath::half> rgba;
  std::vector<float> z;
  int width = 0;
  explicit DensePixels(const Image& image) : width(image.width()) {
    for (int y = 0; y < image.height(); ++y) {
      for (int x = 0; x < image.width(); ++x) {
        const Rgba p = image.Pixel(x, y);
        for (float v : {p.r, p.g, p.b, p.a}) rgba.push_back(Imath::half(v));
        z.push_back(image.Depth(x, y));
      }
    }
  }
  // Slices of rows [y0, y1) (the whole frame is held, so any rows).
  void Fill(Imf::FrameBuffer& fb) {
    const size_t hx = 4 * sizeof(Imath::half);
    const char* names[4] = {"R", "G", "B", "A"};
    for (int c = 0; c < 4; ++c) {
      fb.insert(names[c], Imf::Slice(Imf::HALF, reinterpret_cast<char*>(rgba.data() + c), hx, hx * width));
    }
    fb.insert("Z", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(z.data()), sizeof(float),
                              sizeof(float) * width));
  }
};

// The oracle: OpenEXR alone, one Imf::OutputFile writing every row of the
// pixels with `header`, as dogwalk wrote its frames before the chunk writer.
std::string OpenExrAlone(const Imf::Header& header, DensePixels& pixels, const std::string& path) {
  {
    Imf::OutputFile out(path.c_str(), header, Imf::globalThreadCount());
    Imf::FrameBuffer fb;
    pixels.Fill(fb);
    out.setFrameBuffer(fb);
    const Imath::Box2i dw = header.dataWindow();
    out.writePixels(dw.max.y - dw.min.y + 1);
  }
  return testing::ReadAll(path);
}

Imf::Header TestHeader(int w, int h, Imf::Compression c) {
  Imf::Header header(w, h);
  header.compression() = c;
  for (const char* name : {"R", "G", "B", "A"}) header.channels().insert(name, Imf::Channel(Imf::HALF));
  header.channels().insert("Z", Imf::Channel(Imf::FLOAT));
  header.insert("note", Imf::StringAttribute("a test"));
  return header;
}

std::string ChunkWriterFile(ExrChunkWriter& writer, const Imf::Header& header, const Image& image,
                            const std::string& path) {
  DensePixels pixels(image);
  AtomicFile file(path, OutputRules{.overwrite = true, .streams = false, .inputs = {}});
  writer.Write(header, image, [&](int, int, Imf::FrameBuffer& fb) { pixels.Fill(fb); }, file);
  file.Commit();
  return testing::ReadAll(path);
}

// Frames with drawing in some blocks and not others, the last block short,
// the background changed between frames and the width too: every file is
// byte for byte what OpenEXR alone writes for the same pixels and header,
// and after the first frame background blocks come from the cache.
TEST(ExrChunkWriter, SameBytesAsOpenExrAloneForEveryMethod) {
  testing::TempDir tmp;
  for (int threads : {0, 2}) {
    Imf::setGlobalThreadCount(threads);
    for (Imf::Compression c : kMethods) {
      SCOPED_TRACE(::testing::Message() << "method " << int(c) << ", threads " << threads);
      ExrChunkWriter writer;
      const int h = 600;  // 600 % 16 == 8, % 32 == 24, % 256 == 88: a short last block
      struct Case {
        int w;
        Rgba background;
        std::vector<int> line_rows;  // rows a horizontal line is drawn across
      };
      const Case cases[] = {{90, {0.18f, 0.5f, 1.0f, 1}, {40, 41, 150}},
                            {90, {0.18f, 0.5f, 1.0f, 1}, {10, 200, 296}},
                            {90, {0.18f, 0.5f, 1.0f, 1}, {}},
                            {90, {0.9f, 0.1f, 0.3f, 1}, {100}},
                            {70, {0.9f, 0.1f, 0.3f, 1}, {5, 299}}};
      long long compressed_before = 0;
      for (size_t i = 0; i < std::size(cases); ++i) {
        const Case& k = cases[i];
        Image image(k.w, h);
        image.Clear(k.background);
        for (int y : k.line_rows) DrawLine(image, {3, y + 0.5}, {k.w - 3.0, y + 0.5}, 1.5, {0, 0, 0, 1}, 2, 3);
        const Imf::Header header = TestHeader(k.w, h, c);
        const std::string got = ChunkWriterFile(writer, header, image, (tmp.path() / "got.exr").string());
        DensePixels pixels(image);
        const std::string want = OpenExrAlone(header, pixels, (tmp.path() / "want.exr").string());
        EXPECT_EQ(got.size(), want.size()) << "frame " << i;
        EXPECT_TRUE(got == want) << "frame " << i;
        const int lines = ExrLinesPerBlock(c);
        const long long blocks = (h + lines - 1) / lines;
        const long long compressed = writer.compressed_blocks() - compressed_before;
        compressed_before = writer.compressed_blocks();
        if (i == 1 && lines < h) {
          // The background blocks of frame 0 (a full and the short one) are
          // cached: only the blocks holding frame 1's lines are compressed.
          long long drawn = 0;
          for (int b = 0; b < blocks; ++b) {
            bool any = false;
            for (int y = b * lines; y < std::min(h, (b + 1) * lines); ++y) any |= image.RowHasDrawing(y);
            drawn += any;
          }
          EXPECT_EQ(compressed, drawn);
          EXPECT_LT(compressed, blocks);
        }
        if (i == 2 && lines < h) {
          EXPECT_EQ(compressed, 0);  // nothing drawn: all from the cache
        }
      }
      EXPECT_GT(writer.cached_blocks(), 0);
    }
  }
}

// Through FrameWriter, with dogwalk's own header (timeCode, chromaticities,
// the dogwalk: attributes): the same bytes as OpenEXR alone writing the same
// pixels under the header it wrote, for every --exr-compression.
TEST(ExrChunkWriter, FrameWriterFilesAreOpenExrAlone) {
  testing::TempDir tmp;
  for (int k = 0; k <= static_cast<int>(ExrCompression::kDwab); ++k) {
    const auto method = static_cast<ExrCompression>(k);
    SCOPED_TRACE(std::string(ExrCompressionName(method)));
    FrameWriter writer({ImageFormat::kExr, 1, method});
    for (int frame = 0; frame < 3; ++frame) {
      Image image(320, 270);
      image.Clear({0.18f, 0.5f, 1.0f, 1});
      DrawLine(image, {10, 20.0 + 60 * frame}, {300, 120.0 + 50 * frame}, 3, {0, 0, 0, 1}, 2.5f, 4.5f);
      DrawDot(image, {160, 260}, 4, {1, 1, 1, 1}, 3);
      const std::string path = (tmp.path() / ("f." + std::to_string(frame) + ".exr")).string();
      writer.Write(image, {.frame = frame}, path);
      const Imf::Header header = Imf::InputFile(path.c_str()).header();
      DensePixels pixels(image);
      const std::string want = OpenExrAlone(header, pixels, (tmp.path() / "want.exr").string());
      EXPECT_TRUE(testing::ReadAll(path) == want) << "frame " << frame;
    }
  }
}

}  // namespace
}  // namespace dogwalk
