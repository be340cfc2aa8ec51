// The Cairo baseline (issue 6): what many users would reach for - Cairo
// drawing the same frames. Poses come from dogwalk_core and are projected with
// dogwalk's Camera exactly as `dogwalk render` does (same framing, same follow
// offset, same line width and dot radius, same colours converted to sRGB);
// Cairo draws the ground line and its marks, a soft shadow (a radial
// gradient), the bones (round caps) and the joint dots - far side, centre,
// near side - anti-aliased, into one RGB24 surface per thread, and writes frame
// after frame into --output in one of two ways:
//   --png cairo   (default) cairo_surface_write_to_png: libpng with its
//                 defaults, zlib level 6 and adaptive row filters;
//   --png libpng  the surface's pixels (xRGB words) packed into 8-bit RGB rows
//                 and encoded by plain libpng at --level (default 1) and
//                 --filter (default none): with the defaults, dogwalk's own
//                 PNG settings, so the difference is what the drawing costs.
// Evaluation and projection are done first, untimed; the wall time of drawing
// plus writing is timed, and drawing alone is reported too (summed thread time).
//   cairo_baseline scenes/bench.txt --output /tmp/cairo --threads 2 [--frames 0-599] [--size 1280x720]
//       [--png cairo|libpng] [--level 0-9] [--filter none|adaptive]
// Prints one line: cairo_baseline frames=N threads=T png=cairo|libpng level=L filter=F
// ms_per_frame=X draw_ms_per_frame=D bytes_per_frame=B (level and filter are
// libpng's defaults, 6 and adaptive, for --png cairo)
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numeric>
#include <string>
#include <vector>

#include "dogwalk/app/animation.h"
#include "dogwalk/app/render_job.h"
#include "dogwalk/common/diagnostic.h"
#include "dogwalk/common/text_file.h"
#include "dogwalk/output/srgb.h"
#include "dogwalk/render/camera.h"
#include "dogwalk/render/frame_painter.h"
#include "dogwalk/script/frame_selection.h"
#include "png_encode.h"
#include "tool_util.h"

namespace dogwalk {
namespace {

struct Projected {
  long long frame = 0;
  std::vector<Vec2> joints_px;
  std::vector<std::pair<Vec2, Vec2>> ground_px;  // ground line and its marks
  Vec2 shadow_center_px;
  double shadow_rx_px = 0, shadow_ry_px = 0;
  BodySide near = BodySide::kLeft;
};

struct Color {
  double r, g, b;
};
Color ToSrgb(Rgba c) { return {LinearToSrgb(c.r), LinearToSrgb(c.g), LinearToSrgb(c.b)}; }

Projected Project(const FrameSource& source, const Camera& camera, const FrameStyle& style,
                  long long frame, int width_px, int height_px) {
  Projected p;
  p.frame = frame;
  const Pose pose = source.PoseAt(frame);
  double lo = pose.world_m[0].x, hi = lo, x = 0, z = 0;
  for (const Vec3& q : pose.world_m) {
    p.joints_px.push_back(camera.ToPixel(q));
    lo = std::min(lo, q.x), hi = std::max(hi, q.x);
    x += q.x, z += q.z;
  }
  x /= static_cast<double>(pose.world_m.size());
  z /= static_cast<double>(pose.world_m.size());
  p.near = camera.NearSide({x, 0, z});
  // Ground (side views): the line and the marks frame_painter.cpp draws.
  const double ppm = camera.PixelsPerMetreAt(1);
  const double origin_px = camera.ToPixel({0, 0, z}).x;
  const double left_m = (-2 - origin_px) / ppm, right_m = (width_px + 2 - origin_px) / ppm;
  p.ground_px.push_back({camera.ToPixel({left_m, 0, z}), camera.ToPixel({right_m, 0, z})});
  const long long per_metre = std::max(1LL, std::llround(1.0 / style.ground_tick_m));
  for (long long k = static_cast<long long>(std::floor(left_m / style.ground_tick_m));
       k <= static_cast<long long>(std::ceil(right_m / style.ground_tick_m)); ++k) {
    const double x = k * style.ground_tick_m;
    const double len_m = (k % per_metre == 0 ? 0.08 : 0.035) * (height_px / ppm) / 2.0;
    p.ground_px.push_back({camera.ToPixel({x, 0, z}), camera.ToPixel({x, -len_m, z})});
  }
  const Vec3 c{(lo + hi) / 2, 0, z};
  const double half_m = std::max((hi - lo) * 0.45, 0.05);
  p.shadow_center_px = camera.ToPixel(c);
  p.shadow_rx_px = std::abs(camera.ToPixel(c + Vec3{half_m, 0, 0}).x -
                            camera.ToPixel(c - Vec3{half_m, 0, 0}).x) / 2;
  p.shadow_ry_px = p.shadow_rx_px * 0.08;
  return p;
}

void Draw(cairo_t* cr, const Skeleton& skeleton, const Projected& p, const FrameStyle& style) {
  const Color bg = ToSrgb(style.background), ground = ToSrgb(style.ground),
              center = ToSrgb(style.center), near = ToSrgb(style.near_side);
  const Rgba far_linear{style.near_side.r + (style.background.r - style.near_side.r) * style.far_mix,
                        style.near_side.g + (style.background.g - style.near_side.g) * style.far_mix,
                        style.near_side.b + (style.background.b - style.near_side.b) * style.far_mix, 1};
  const Color far = ToSrgb(far_linear);
  cairo_set_source_rgb(cr, bg.r, bg.g, bg.b);
  cairo_paint(cr);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_set_source_rgb(cr, ground.r, ground.g, ground.b);
  cairo_set_line_width(cr, std::max(1.0, style.line_width_px * 0.5));
  for (const auto& [a, b] : p.ground_px) {
    cairo_move_to(cr, a.x, a.y);
    cairo_line_to(cr, b.x, b.y);
  }
  cairo_stroke(cr);
  // Shadow: a radial gradient in a scaled unit circle.
  cairo_save(cr);
  cairo_translate(cr, p.shadow_center_px.x, p.shadow_center_px.y);
  cairo_scale(cr, std::max(p.shadow_rx_px, 1e-3), std::max(p.shadow_ry_px, 1e-3));
  cairo_pattern_t* shadow = cairo_pattern_create_radial(0, 0, 0, 0, 0, 1);
  cairo_pattern_add_color_stop_rgba(shadow, 0, 0, 0, 0, style.shadow_opacity);
  cairo_pattern_add_color_stop_rgba(shadow, 1, 0, 0, 0, 0);
  cairo_set_source(cr, shadow);
  cairo_arc(cr, 0, 0, 1, 0, 2 * M_PI);
  cairo_fill(cr);
  cairo_pattern_destroy(shadow);
  cairo_restore(cr);

  const BodySide far_side = p.near == BodySide::kLeft ? BodySide::kRight : BodySide::kLeft;
  cairo_set_line_width(cr, style.line_width_px);
  for (BodySide side : {far_side, BodySide::kCenter, p.near}) {
    const Color c = side == BodySide::kCenter ? center : side == p.near ? near : far;
    cairo_set_source_rgb(cr, c.r, c.g, c.b);
    for (size_t i = 0; i < skeleton.joints.size(); ++i) {
      const Joint& j = skeleton.joints[i];
      if (j.side != side || j.parent < 0) continue;
      cairo_move_to(cr, p.joints_px[j.parent].x, p.joints_px[j.parent].y);
      cairo_line_to(cr, p.joints_px[i].x, p.joints_px[i].y);
      cairo_stroke(cr);
    }
    for (size_t i = 0; i < skeleton.joints.size(); ++i) {
      if (skeleton.joints[i].side != side) continue;
      cairo_new_sub_path(cr);
      cairo_arc(cr, p.joints_px[i].x, p.joints_px[i].y, style.joint_radius_px, 0, 2 * M_PI);
      cairo_fill(cr);
    }
  }
}

// --png libpng: packs the surface's rows (CAIRO_FORMAT_RGB24: one native-endian
// 32-bit word a pixel, 0x00RRGGBB) into 8-bit RGB one row at a time, as
// dogwalk converts its rows, and encodes them with plain libpng.
void WritePacked(cairo_surface_t* surface, std::vector<unsigned char>& row,
                 const std::string& path, int level, bench::PngFilter filter) {
  const int width = cairo_image_surface_get_width(surface);
  const int height = cairo_image_surface_get_height(surface);
  const int stride = cairo_image_surface_get_stride(surface);
  const unsigned char* data = cairo_image_surface_get_data(surface);
  row.resize(static_cast<size_t>(width) * 3);
  bench::EncodePngRgb(path, width, height, level, filter, [&](int y) {
    const auto* words = reinterpret_cast<const uint32_t*>(data + static_cast<size_t>(y) * stride);
    for (int x = 0; x < width; ++x) {
      row[3 * x] = static_cast<unsigned char>(words[x] >> 16);
      row[3 * x + 1] = static_cast<unsigned char>(words[x] >> 8);
      row[3 * x + 2] = static_cast<unsigned char>(words[x]);
    }
    return row.data();
  });
}

int Run(int argc, char** argv) {
  using namespace dogwalk::bench;
  const Flags flags(argc, argv,
                    "cairo_baseline SCRIPT --output DIR [--threads N] [--frames SEL] [--size WxH] "
                    "[--png cairo|libpng] [--level 0-9] [--filter none|adaptive]");
  if (flags.positional().size() != 1) flags.Fail("expected one SCRIPT");
  const std::string script_path = flags.positional()[0];
  const std::string output = flags.Get("output");
  const int threads = flags.GetInt("threads", DefaultThreads());
  const std::string png_writer = flags.GetOr("png", "cairo");
  if (png_writer != "cairo" && png_writer != "libpng") flags.Fail("--png must be cairo or libpng");
  const bool own_writer = png_writer == "cairo";
  const int level = own_writer ? 6 : flags.GetInt("level", 1);
  const PngFilter filter =
      own_writer ? PngFilter::kAdaptive : ParsePngFilter(flags.GetOr("filter", "none"));
  if (own_writer && (flags.GetOr("level", "") != "" || flags.GetOr("filter", "") != "")) {
    flags.Fail("--level and --filter go with --png libpng; --png cairo keeps libpng's defaults");
  }
  Script script = ParseScript(ReadTextFile(script_path), script_path);
  const std::string size = flags.GetOr("size", "");
  if (!size.empty()) {
    int w = 0, h = 0;
    if (std::sscanf(size.c_str(), "%dx%d", &w, &h) != 2) flags.Fail("bad --size " + size);
    script.width = {w, {}, true};
    script.height = {h, {}, true};
  }
  const Animation animation = Animation::Load(std::move(script));
  const FrameSource& source = animation;
  const int width_px = animation.script().width.value, height_px = animation.script().height.value;
  std::vector<long long> frames;
  const std::string selection = flags.GetOr("frames", "");
  if (!selection.empty()) {
    frames = ParseFrameSelection(selection, animation.FrameCount());
  } else {
    frames.resize(static_cast<size_t>(animation.FrameCount()));
    std::iota(frames.begin(), frames.end(), 0LL);
  }
  std::filesystem::create_directories(output);

  // The same framing and camera as RunRenderJob (app/render_job.cpp).
  const Framing framing = FramingOf(source.PoseAt(0));
  const double offset_x_m = framing.center_x_m - source.TravelM(0);
  const double fixed_x_m = source.TravelM(source.FrameCount() / 2) + offset_x_m;
  const FrameStyle style = DefaultStyle(height_px);
  std::vector<Projected> projected(frames.size());
  ParallelFor(frames.size(), threads, [&](size_t i, int) {
    const Camera camera = MakeCamera(animation.script().camera.value, framing,
                                     source.TravelM(frames[i]) + offset_x_m, fixed_x_m, width_px,
                                     height_px);
    projected[i] = Project(source, camera, style, frames[i], width_px, height_px);
  });

  std::vector<cairo_surface_t*> surfaces(threads);
  for (auto& s : surfaces) s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, width_px, height_px);
  std::vector<std::vector<unsigned char>> rows(threads);  // one RGB row per thread
  std::vector<double> draw_s(threads, 0);
  const double start = NowS();
  ParallelFor(frames.size(), threads, [&](size_t i, int t) {
    const double t0 = NowS();
    cairo_t* cr = cairo_create(surfaces[t]);
    Draw(cr, animation.skeleton(), projected[i], style);
    cairo_destroy(cr);
    cairo_surface_flush(surfaces[t]);
    draw_s[t] += NowS() - t0;
    char name[64];
    std::snprintf(name, sizeof name, "/cairo.%04lld.png", projected[i].frame);
    if (!own_writer) {
      WritePacked(surfaces[t], rows[t], output + name, level, filter);
    } else if (cairo_surface_write_to_png(surfaces[t], (output + name).c_str()) !=
               CAIRO_STATUS_SUCCESS) {
      std::fprintf(stderr, "error: cannot write %s%s\n", output.c_str(), name);
      std::exit(1);
    }
  });
  const double wall_s = NowS() - start;
  for (auto* s : surfaces) cairo_surface_destroy(s);
  long long bytes = 0;
  for (const auto& f : ListFiles(output, ".png")) bytes += std::filesystem::file_size(f);
  const double n = static_cast<double>(frames.size());
  std::printf("cairo_baseline frames=%zu threads=%d png=%s level=%d filter=%s ms_per_frame=%.3f "
              "draw_ms_per_frame=%.3f bytes_per_frame=%lld\n",
              frames.size(), threads, png_writer.c_str(), level, PngFilterName(filter),
              1000 * wall_s / n,
              1000 * std::accumulate(draw_s.begin(), draw_s.end(), 0.0) / n,
              bytes / static_cast<long long>(frames.size()));
  return 0;
}

}  // namespace
}  // namespace dogwalk

int main(int argc, char** argv) {
  try {
    return dogwalk::Run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
}
