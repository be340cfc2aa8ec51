// The OpenEXR floor (issue 18): OpenEXR alone writing dogwalk's EXR frames.
// It reads the EXRs a `dogwalk render --format exr` wrote (untimed, a batch
// at a time, every channel in its own type: half R G B A, float Z), then
// writes the same pixels with the same header (compression, attributes)
// through Imf::OutputFile on --threads threads into --output, with OpenEXR's
// pool of one thread per core as dogwalk has it, and prints the wall time of
// the writes only, per frame.
//   openexr_floor --input out/bench-exr --output /tmp/exr-floor --threads 2
// Prints one line: openexr_floor frames=N threads=T compression=C ms_per_frame=X (wall)
// cpu_ms_per_frame=C (calling threads only) bytes_per_frame=B
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfCompressionAttribute.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfThreading.h>

#include <cstdio>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "tool_util.h"

namespace {

struct Frame {
  std::string name;
  std::unique_ptr<Imf::Header> header;
  std::vector<std::vector<char>> planes;  // one per channel, in the header's order
};

size_t Bytes(Imf::PixelType t) { return t == Imf::HALF ? 2 : 4; }

Imf::FrameBuffer Buffer(Frame& f) {
  const Imath::Box2i dw = f.header->dataWindow();
  const int w = dw.max.x - dw.min.x + 1;
  Imf::FrameBuffer fb;
  size_t i = 0;
  for (auto it = f.header->channels().begin(); it != f.header->channels().end(); ++it, ++i) {
    const size_t px = Bytes(it.channel().type);
    char* base = f.planes[i].data() - (static_cast<ptrdiff_t>(dw.min.y) * w + dw.min.x) * px;
    fb.insert(it.name(), Imf::Slice(it.channel().type, base, px, px * w));
  }
  return fb;
}

Frame Read(const std::filesystem::path& path) {
  Imf::InputFile in(path.c_str());
  Frame f;
  f.name = path.filename().string();
  f.header = std::make_unique<Imf::Header>(in.header());
  const Imath::Box2i dw = f.header->dataWindow();
  const size_t pixels = static_cast<size_t>(dw.max.x - dw.min.x + 1) * (dw.max.y - dw.min.y + 1);
  for (auto it = f.header->channels().begin(); it != f.header->channels().end(); ++it) {
    f.planes.emplace_back(pixels * Bytes(it.channel().type));
  }
  in.setFrameBuffer(Buffer(f));
  in.readPixels(dw.min.y, dw.max.y);
  return f;
}

void Write(Frame& f, const std::string& path, int zip_level) {
  if (zip_level >= 0) f.header->zipCompressionLevel() = zip_level;
  Imf::OutputFile out(path.c_str(), *f.header, Imf::globalThreadCount());
  out.setFrameBuffer(Buffer(f));
  const Imath::Box2i dw = f.header->dataWindow();
  out.writePixels(dw.max.y - dw.min.y + 1);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace dogwalk::bench;
  const Flags flags(argc, argv, "openexr_floor --input DIR --output DIR [--threads N] [--batch K] [--zip-level L]");
  const std::string input = flags.Get("input"), output = flags.Get("output");
  const int threads = flags.GetInt("threads", DefaultThreads());
  const size_t batch = static_cast<size_t>(flags.GetInt("batch", 32));
  // zlib level of zip and zips (not stored in the file); -1: OpenEXR's default.
  const int zip_level = flags.GetInt("zip-level", -1);
  Imf::setGlobalThreadCount(static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
  std::filesystem::create_directories(output);
  const auto files = ListFiles(input, ".exr");
  if (files.empty()) flags.Fail("no .exr files in " + input);

  double write_s = 0;
  std::vector<double> cpu_s(threads, 0);
  long long bytes = 0;
  std::string compression = "?";
  for (size_t first = 0; first < files.size(); first += batch) {
    const size_t n = std::min(batch, files.size() - first);
    std::vector<Frame> frames(n);
    ParallelFor(n, threads, [&](size_t i, int) { frames[i] = Read(files[first + i]); });
    if (first == 0) {
      static const char* kNames[] = {"none", "rle",  "zips", "zip",  "piz",
                                     "pxr24", "b44", "b44a", "dwaa", "dwab"};
      const int c = static_cast<int>(frames[0].header->compression());
      compression = c >= 0 && c < 10 ? kNames[c] : "?";
    }
    write_s += TimedParallelFor(n, threads, cpu_s, [&](size_t i) {
      Write(frames[i], output + "/" + frames[i].name, zip_level);
    });
    for (const Frame& f : frames) bytes += std::filesystem::file_size(output + "/" + f.name);
  }
  double cpu = 0;
  for (double c : cpu_s) cpu += c;
  std::printf("openexr_floor frames=%zu threads=%d compression=%s ms_per_frame=%.3f "
              "cpu_ms_per_frame=%.3f bytes_per_frame=%lld\n",
              files.size(), threads, compression.c_str(), 1000 * write_s / files.size(),
              1000 * cpu / files.size(), bytes / static_cast<long long>(files.size()));
  return 0;
}
