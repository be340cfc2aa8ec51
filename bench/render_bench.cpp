// Inner loops of a frame at 1280x720: drawing ~60 anti-aliased 3 px segments
// and 20 dots in linear float, the HUD text (FreeType), the sRGB table, PNG
// (libdeflate) and EXR (OpenEXR: half RGBA, float Z) encodes
// (docs/render.md, docs/performance.md); then the demo dog painted in each
// style (hull, skeleton, both) and the PNG write of its hull frame, so the
// drawing cost of a style can be set against the encode. One thread.
//   build/render_bench --benchmark_min_time=0.5
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <random>
#include <vector>

#include <benchmark/benchmark.h>

#include "demo_animation.h"
#include "dogwalk/output/deflate_bands.h"
#include "dogwalk/output/frame_writer.h"
#include "dogwalk/output/png_encoder.h"
#include "dogwalk/output/srgb.h"
#include "dogwalk/output/text.h"
#include "dogwalk/render/frame_painter.h"
#include "dogwalk/render/raster.h"

namespace dogwalk {
namespace {

constexpr int kW = 1280, kH = 720;

struct Scene {
  std::vector<std::pair<Vec2, Vec2>> segments;
  std::vector<Vec2> dots;
};

// A dog-sized tangle: 60 segments of 20-150 px and 20 dots in the middle of the frame.
const Scene& TestScene() {
  static const Scene scene = [] {
    Scene s;
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> x(400, 880), y(200, 560), len(20, 150), ang(0, 6.283);
    for (int i = 0; i < 60; ++i) {
      const Vec2 a{x(rng), y(rng)};
      const double l = len(rng), t = ang(rng);
      s.segments.push_back({a, {a.x + l * std::cos(t), a.y + l * std::sin(t)}});
    }
    for (int i = 0; i < 20; ++i) s.dots.push_back({x(rng), y(rng)});
    return s;
  }();
  return scene;
}

void Draw(Image& image) {
  image.Clear({0.83f, 0.81f, 0.76f, 1});
  for (const auto& [a, b] : TestScene().segments) DrawLine(image, a, b, 3, {0.2f, 0.06f, 0.015f, 1}, 2, 3);
  for (const Vec2& d : TestScene().dots) DrawDot(image, d, 2.7, {0.03f, 0.02f, 0.02f, 1}, 2);
}

void BM_Rasterize(benchmark::State& state) {
  Image image(kW, kH);
  for (auto _ : state) {
    Draw(image);
    benchmark::DoNotOptimize(image.drawn_chunk_count());
  }
}
BENCHMARK(BM_Rasterize)->Unit(benchmark::kMillisecond);

void BM_Hud(benchmark::State& state) {
  Image image(kW, kH);
  image.Clear({0.83f, 0.81f, 0.76f, 1});
  for (auto _ : state) DrawText(image, 16, 48, "t 12.47 s   6.50 m/s   gallop", 32, {0, 0, 0, 1});
}
BENCHMARK(BM_Hud)->Unit(benchmark::kMillisecond);

void BM_Srgb8(benchmark::State& state) {
  Image image(kW, kH);
  Draw(image);
  const std::vector<float> rgba = image.DenseRgba();
  std::vector<uint8_t> out(image.pixel_count() * 3);
  for (auto _ : state) {
    LinearToSrgb8(rgba, out, 3);
    benchmark::DoNotOptimize(out.data());
  }
}
BENCHMARK(BM_Srgb8)->Unit(benchmark::kMillisecond);

// Whole frame write: conversion + encode + temporary + rename, into /tmp.
void BM_Write(benchmark::State& state, ImageFormat format, int level) {
  Image image(kW, kH);
  Draw(image);
  FrameWriter writer({format, level});
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("dogwalk_bench_" + std::to_string(::getpid()) +
                             (format == ImageFormat::kPng ? ".png" : ".exr")))
                               .string();
  for (auto _ : state) writer.Write(image, {}, path);
  state.counters["bytes"] = static_cast<double>(std::filesystem::file_size(path));
  std::filesystem::remove(path);
}
BENCHMARK_CAPTURE(BM_Write, png_level1, ImageFormat::kPng, 1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Write, png_level6, ImageFormat::kPng, 6)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Write, png_level9, ImageFormat::kPng, 9)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Write, exr_half_rgbaz_zip, ImageFormat::kExr, 1)->Unit(benchmark::kMillisecond);

// The demo's frames 150, 225 and 320 (walk, trot, gallop) in turn, follow camera.
void BM_PaintDog(benchmark::State& state, DrawStyle draw) {
  const Animation& demo = DemoAnimation();
  FramePainter painter(demo.skeleton(), demo.hull());
  FrameStyle style = DefaultStyle(kH);
  style.draw = draw;
  const Framing framing = FramingOf(demo.PoseAt(0));
  const long long frames[] = {150, 225, 320};
  std::vector<Pose> poses;
  std::vector<Camera> cameras;
  for (long long f : frames) {
    poses.push_back(demo.PoseAt(f));
    cameras.push_back(MakeCamera(CameraKind::kFollow, framing, demo.TravelM(f), 0, kW, kH));
  }
  Image image(kW, kH, false);
  size_t i = 0;
  for (auto _ : state) {
    painter.Paint(poses[i].world_m, cameras[i], style, image);
    benchmark::DoNotOptimize(image.drawn_chunk_count());
    i = (i + 1) % poses.size();
  }
}
BENCHMARK_CAPTURE(BM_PaintDog, hull, DrawStyle::kHull)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PaintDog, skeleton, DrawStyle::kSkeleton)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PaintDog, both, DrawStyle::kBoth)->Unit(benchmark::kMillisecond);

// The demo's trot frame (225) in the hull style, follow camera.
const Image& HullTrotFrame() {
  static const Image image = [] {
    const Animation& demo = DemoAnimation();
    FramePainter painter(demo.skeleton(), demo.hull());
    const Camera camera = MakeCamera(CameraKind::kFollow, FramingOf(demo.PoseAt(0)),
                                     demo.TravelM(225), 0, kW, kH);
    Image frame(kW, kH, false);
    painter.Paint(demo.PoseAt(225).world_m, camera, DefaultStyle(kH), frame);
    return frame;
  }();
  return image;
}

// The PNG (level 1) write of that frame.
void BM_WriteHullFrame(benchmark::State& state) {
  const Image& image = HullTrotFrame();
  FrameWriter writer({ImageFormat::kPng, 1});
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("dogwalk_bench_hull_" + std::to_string(::getpid()) + ".png"))
                               .string();
  for (auto _ : state) writer.Write(image, {}, path);
  state.counters["bytes"] = static_cast<double>(std::filesystem::file_size(path));
  std::filesystem::remove(path);
}
BENCHMARK(BM_WriteHullFrame)->Unit(benchmark::kMillisecond);

// Finding where the deflate stream of that frame's PNG at level 2 ends, as
// the PNG encoder does at levels 2-3 for each band libdeflate compresses
// (deflate_bands.h): the walk over every block and code of the whole IDAT
// stream, its flat blocks and libdeflate's.
void BM_FindDeflateEnd(benchmark::State& state) {
  const std::vector<float> rgba = HullTrotFrame().DenseRgba();
  PngEncoder png(2);
  png.Begin(kW, kH, 3);
  for (int y = 0; y < kH; ++y) {
    LinearToSrgb8(std::span<const float>(rgba).subspan(static_cast<size_t>(y) * kW * 4, kW * 4),
                  std::span<uint8_t>(png.Row(y), kW * 3), 3);
  }
  const std::span<const uint8_t> file = png.Finish();
  // Signature (8), IHDR (25), then IDAT: its length, "IDAT", the zlib header (2).
  const size_t idat = 8 + 25;
  const size_t length = size_t{file[idat]} << 24 | size_t{file[idat + 1]} << 16 |
                        size_t{file[idat + 2]} << 8 | file[idat + 3];
  const uint8_t* stream = file.data() + idat + 8 + 2;
  const size_t stream_bytes = length - 2 - 4;  // less the zlib header and Adler-32
  DeflateEnd end;
  for (auto _ : state) {
    if (!FindDeflateEnd(stream, stream_bytes, end)) state.SkipWithError("not a deflate stream");
    benchmark::DoNotOptimize(end.end_bit);
  }
  state.counters["bytes"] = static_cast<double>(stream_bytes);
}
BENCHMARK(BM_FindDeflateEnd)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace dogwalk

BENCHMARK_MAIN();
