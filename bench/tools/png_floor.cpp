// The PNG encode floor (issue 6): the least any program must spend to write
// dogwalk's frames as PNG. It decodes the PNGs a `dogwalk render` wrote
// (untimed, a batch at a time, into memory as 8-bit RGB), then encodes them
// again with plain libpng (png_encode.h) - zlib level --level (default 1), row
// filter --filter (default none), RGB 8-bit: the product's settings - on
// --threads threads into --output, one file per frame, and prints the wall
// time of the encodes only, per frame.
//   png_floor --input out/bench --output /tmp/floor --threads 2
// Prints one line: png_floor frames=N threads=T level=L filter=F ms_per_frame=X (wall)
// cpu_ms_per_frame=C (thread CPU time of the encodes) bytes_per_frame=B
#include <png.h>

#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "png_encode.h"
#include "tool_util.h"

namespace {

struct Frame {
  std::string name;
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;
};

Frame Decode(const std::filesystem::path& path) {
  png_image image;
  std::memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, path.c_str())) {
    std::fprintf(stderr, "error: cannot read %s: %s\n", path.c_str(), image.message);
    std::exit(1);
  }
  image.format = PNG_FORMAT_RGB;
  Frame f;
  f.name = path.filename().string();
  f.width = static_cast<int>(image.width);
  f.height = static_cast<int>(image.height);
  f.rgb.resize(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, f.rgb.data(), 0, nullptr)) {
    std::fprintf(stderr, "error: cannot decode %s: %s\n", path.c_str(), image.message);
    std::exit(1);
  }
  return f;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace dogwalk::bench;
  const Flags flags(argc, argv,
                    "png_floor --input DIR --output DIR [--threads N] [--level 0-9] "
                    "[--filter none|adaptive] [--batch K]");
  const std::string input = flags.Get("input"), output = flags.Get("output");
  const int threads = flags.GetInt("threads", DefaultThreads());
  const int level = flags.GetInt("level", 1);
  const PngFilter filter = ParsePngFilter(flags.GetOr("filter", "none"));
  const size_t batch = static_cast<size_t>(flags.GetInt("batch", 64));
  std::filesystem::create_directories(output);
  const auto files = ListFiles(input, ".png");
  if (files.empty()) flags.Fail("no .png files in " + input);

  double encode_s = 0;
  std::vector<double> cpu_s(threads, 0);
  long long bytes = 0;
  std::vector<long> sizes;
  for (size_t first = 0; first < files.size(); first += batch) {
    const size_t n = std::min(batch, files.size() - first);
    std::vector<Frame> frames(n);
    ParallelFor(n, threads, [&](size_t i, int) { frames[i] = Decode(files[first + i]); });
    sizes.assign(n, 0);
    const double start = NowS();
    ParallelFor(n, threads, [&](size_t i, int t) {
      const double c0 = ThreadCpuS();
      const Frame& f = frames[i];
      const size_t stride = static_cast<size_t>(f.width) * 3;
      sizes[i] = EncodePngRgb(output + "/" + f.name, f.width, f.height, level, filter,
                              [&](int y) { return f.rgb.data() + y * stride; });
      cpu_s[t] += ThreadCpuS() - c0;
    });
    encode_s += NowS() - start;
    for (long s : sizes) bytes += s;
  }
  double cpu = 0;
  for (double c : cpu_s) cpu += c;
  std::printf("png_floor frames=%zu threads=%d level=%d filter=%s ms_per_frame=%.3f cpu_ms_per_frame=%.3f "
              "bytes_per_frame=%lld\n",
              files.size(), threads, level, PngFilterName(filter), 1000 * encode_s / files.size(),
              1000 * cpu / files.size(),
              bytes / static_cast<long long>(files.size()));
  return 0;
}
