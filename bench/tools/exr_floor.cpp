// The EXR floor (issue 6): OpenImageIO writing dogwalk's EXR frames and
// nothing else. It reads the EXRs a `dogwalk render --format exr` wrote
// (untimed, a batch at a time, as half floats with their header: R G B A Z,
// zip, the same metadata), then writes the same buffers with the same spec
// through OIIO::ImageOutput on --threads threads into --output, and prints the
// wall time of the writes only, per frame.
//   exr_floor --input out/bench-exr --output /tmp/exr-floor --threads 2
// --exr-threads K sets OIIO's global "exr_threads", the size of OpenEXR's own
// compression pool (OIIO: 0 = one per core, -1 = none, the calling thread
// compresses); --oiio-threads K calls each ImageOutput's threads(K). Without
// them OIIO's defaults stay. The calling threads' CPU time is printed too
// (cpu_ms_per_frame); work done in OpenEXR's pool is not in it.
// Prints one line: exr_floor frames=N threads=T ms_per_frame=X (wall)
// cpu_ms_per_frame=C bytes_per_frame=B
#include <OpenImageIO/imageio.h>

#include <cstdio>
#include <string>
#include <vector>

#include "tool_util.h"

namespace {

struct Frame {
  std::string name;
  OIIO::ImageSpec spec;
  std::vector<unsigned char> pixels;  // half floats, spec.nchannels per pixel
};

Frame Read(const std::filesystem::path& path) {
  auto in = OIIO::ImageInput::open(path.string());
  if (!in) {
    std::fprintf(stderr, "error: cannot read %s: %s\n", path.c_str(), OIIO::geterror().c_str());
    std::exit(1);
  }
  Frame f;
  f.name = path.filename().string();
  f.spec = in->spec();
  f.pixels.resize(f.spec.image_pixels() * f.spec.nchannels * 2);
  if (!in->read_image(0, 0, 0, f.spec.nchannels, OIIO::TypeDesc::HALF, f.pixels.data())) {
    std::fprintf(stderr, "error: cannot decode %s: %s\n", path.c_str(), in->geterror().c_str());
    std::exit(1);
  }
  f.spec.set_format(OIIO::TypeDesc::HALF);
  return f;
}

void Write(const Frame& f, const std::string& path, int oiio_threads) {
  auto out = OIIO::ImageOutput::create("openexr");
  if (!out) {
    std::fprintf(stderr, "error: %s\n", OIIO::geterror().c_str());
    std::exit(1);
  }
  if (oiio_threads >= 0) out->threads(oiio_threads);
  if (!out->open(path, f.spec) || !out->write_image(OIIO::TypeDesc::HALF, f.pixels.data()) ||
      !out->close()) {
    std::fprintf(stderr, "error: cannot write %s: %s\n", path.c_str(), out->geterror().c_str());
    std::exit(1);
  }
}

}  // namespace

int main(int argc, char** argv) {
  using namespace dogwalk::bench;
  const Flags flags(argc, argv,
                    "exr_floor --input DIR --output DIR [--threads N] [--batch K] "
                    "[--exr-threads K] [--oiio-threads K]");
  const std::string input = flags.Get("input"), output = flags.Get("output");
  const int threads = flags.GetInt("threads", DefaultThreads());
  const size_t batch = static_cast<size_t>(flags.GetInt("batch", 32));
  const std::string exr_threads = flags.GetOr("exr-threads", "default");
  const int oiio_threads = flags.GetInt("oiio-threads", -1);
  if (exr_threads != "default") OIIO::attribute("exr_threads", std::atoi(exr_threads.c_str()));
  std::filesystem::create_directories(output);
  const auto files = ListFiles(input, ".exr");
  if (files.empty()) flags.Fail("no .exr files in " + input);

  double write_s = 0;
  std::vector<double> cpu_s(threads, 0);
  long long bytes = 0;
  for (size_t first = 0; first < files.size(); first += batch) {
    const size_t n = std::min(batch, files.size() - first);
    std::vector<Frame> frames(n);
    ParallelFor(n, threads, [&](size_t i, int) { frames[i] = Read(files[first + i]); });
    write_s += TimedParallelFor(n, threads, cpu_s, [&](size_t i) {
      Write(frames[i], output + "/" + frames[i].name, oiio_threads);
    });
    for (const Frame& f : frames) bytes += std::filesystem::file_size(output + "/" + f.name);
  }
  double cpu = 0;
  for (double c : cpu_s) cpu += c;
  std::printf("exr_floor frames=%zu threads=%d ms_per_frame=%.3f cpu_ms_per_frame=%.3f "
              "bytes_per_frame=%lld\n",
              files.size(), threads, 1000 * write_s / files.size(), 1000 * cpu / files.size(),
              bytes / static_cast<long long>(files.size()));
  return 0;
}
