#include "dogwalk/app/render_job.h"

#include <algorithm>
#include <filesystem>
#include <mutex>
#include <optional>

#include <fmt/format.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "dogwalk/common/check.h"
#include "dogwalk/common/diagnostic.h"
#include "dogwalk/output/text.h"
#include "dogwalk/render/frame_painter.h"

namespace dogwalk {
namespace {

// Per-thread state: one frame buffer and one encoder, reused frame after frame.
struct Worker {
  explicit Worker(const EncodeOptions& encode) : writer(encode) {}
  Image image;
  FrameWriter writer;
};

}  // namespace

std::string HudText(const GaitSample& s) {
  const std::string gait(GaitName(s.gait));
  return fmt::format("t {:.2f} s   {:.2f} m/s   {}", s.time_s, s.speed_mps,
                     s.connecting ? "to " + gait : gait);
}

RenderJobResult RunRenderJob(const FrameSource& source, const RenderJobOptions& options,
                             const RenderProgress& progress) {
  DOGWALK_CHECK(options.width_px > 0 && options.height_px > 0);
  const PathPattern pattern = PathPattern::Parse(options.pattern, FileLoc{"--output"});
  if (!pattern.has_frame_number() && options.frames.size() > 1) {
    throw InputError(FileLoc{"--output"},
                     fmt::format("output pattern '{}' has no frame number but {} frames are "
                                 "selected; expected #### or %04d in the file name",
                                 options.pattern, options.frames.size()));
  }
  for (long long f : options.frames) {
    DOGWALK_CHECK(f >= 0 && f < source.FrameCount());
  }

  // Decide every frame's fate before drawing anything.
  std::vector<long long> todo;
  long long existing = 0;
  std::string first_existing;
  for (long long f : options.frames) {
    const std::string path = pattern.Format(f);
    std::error_code ec;
    if (std::filesystem::exists(path, ec)) {
      if (existing++ == 0) first_existing = path;
      if (options.existing == ExistingFrames::kSkip) continue;
    }
    todo.push_back(f);
  }
  if (existing > 0 && options.existing == ExistingFrames::kRefuse) {
    throw OutputError(fmt::format(
        "{} already exists{}; pass --overwrite to replace existing frames or --skip-existing "
        "to keep them",
        first_existing,
        existing > 1 ? fmt::format(" (and {} more of the selected frames)", existing - 1) : ""));
  }
  // Framing from frame 0 and the fixed camera's spot from the middle of the
  // script, whatever the selection, so split renders match whole ones.
  const Framing framing = FramingOf(source.PoseAt(0));
  const double offset_x_m = framing.center_x_m - source.TravelM(0);
  const double fixed_x_m = source.TravelM(source.FrameCount() / 2) + offset_x_m;

  RenderJobResult result;
  result.skipped = static_cast<long long>(options.frames.size() - todo.size());
  if (!todo.empty()) PrepareOutputFolder(pattern.Format(todo.front()));
  FrameStyle style = DefaultStyle(options.height_px);
  if (options.line_width_px > 0) {
    style.line_width_px = options.line_width_px;
    style.joint_radius_px = options.line_width_px * 0.9;
  }
  const int hud_size_px = std::max(9, options.height_px / 22);

  std::mutex progress_mutex;
  long long done = result.skipped;
  const long long total = static_cast<long long>(options.frames.size());
  if (progress && done > 0) progress(done, total);
  std::atomic<long long> rendered{0};
  std::atomic<bool> cancelled{false};
  tbb::enumerable_thread_specific<Worker> workers(options.encode);

  auto render_one = [&](long long frame) {
    Worker& w = workers.local();
    w.image.Resize(options.width_px, options.height_px,
                   options.encode.format == ImageFormat::kExr);
    const Pose pose = source.PoseAt(frame);
    const Camera camera = MakeCamera(options.camera, framing, source.TravelM(frame) + offset_x_m,
                                     fixed_x_m, options.width_px, options.height_px);
    PaintFrame(source.skeleton(), pose.world_m, camera, style, w.image);
    const GaitSample sample = source.GaitAt(frame);
    if (options.hud) {
      DrawText(w.image, hud_size_px / 2, hud_size_px * 3 / 2, HudText(sample), hud_size_px,
               style.center);
    }
    FrameInfo info;
    info.frame = frame;
    info.time_s = sample.time_s;
    info.fps = source.Fps();
    info.speed_mps = sample.speed_mps;
    info.gait = GaitName(sample.gait);
    info.connecting = sample.connecting;
    w.writer.Write(w.image, info, pattern.Format(frame));
    rendered.fetch_add(1);
    if (progress) {
      std::lock_guard lock(progress_mutex);
      progress(++done, total);
    }
  };

  const int threads = options.threads > 0 ? options.threads : tbb::info::default_concurrency();
  tbb::task_arena arena(threads);
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<size_t>(0, todo.size(), 1),
                      [&](const tbb::blocked_range<size_t>& range) {
                        for (size_t i = range.begin(); i != range.end(); ++i) {
                          if (options.cancel && options.cancel->load()) {
                            cancelled = true;
                            return;
                          }
                          render_one(todo[i]);
                        }
                      });
  });
  result.rendered = rendered.load();
  result.cancelled = cancelled.load();
  return result;
}

}  // namespace dogwalk
