#include "dogwalk/app/render_job.h"

#include <malloc.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <optional>

#include <fmt/format.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "dogwalk/app/camera_track.h"
#include "dogwalk/common/atomic_file.h"
#include "dogwalk/common/check.h"
#include "dogwalk/common/diagnostic.h"
#include "dogwalk/output/frame_check.h"
#include "dogwalk/output/joint_labels.h"
#include "dogwalk/output/srgb.h"
#include "dogwalk/output/text.h"
#include "dogwalk/render/frame_painter.h"

namespace dogwalk {
namespace {

// Per-thread state: one frame buffer and one encoder, reused frame after frame.
struct Worker {
  explicit Worker(const EncodeOptions& encode) : writer(encode) {}
  Image image;
  FrameWriter writer;
  std::optional<FramePainter> painter;  // made on the thread's first frame
};

}  // namespace

std::string HudText(const GaitSample& s) {
  const std::string gait(GaitName(s.gait));
  return fmt::format("t {:.2f} s   {:.2f} m/s   {}", s.time_s, s.speed_mps,
                     s.connecting ? "to " + gait : gait);
}

uint64_t FrameBufferBytes(int width_px, int height_px, ImageFormat format) {
  const uint64_t pixels = static_cast<uint64_t>(width_px) * static_cast<uint64_t>(height_px);
  // The frame drawn everywhere: RGBA float (+ float depth for EXR); the hull's
  // depth window, a depth and a slope float a pixel, at most the frame; then
  // the writer's buffers (output/frame_writer.h).
  return pixels * (format == ImageFormat::kExr ? 20 : 16) + pixels * 8 +
         WriterBufferBytes(width_px, height_px, format);
}

int RenderThreads(int requested, long long frames, uint64_t frame_buffer_bytes,
                  uint64_t available_bytes, bool* capped) {
  int threads = requested > 0 ? requested : tbb::info::default_concurrency();
  threads = static_cast<int>(std::min<long long>(threads, std::max(1LL, frames)));
  const uint64_t fit = std::max<uint64_t>(1, available_bytes / std::max<uint64_t>(1, frame_buffer_bytes));
  *capped = static_cast<uint64_t>(threads) > fit;
  return *capped ? static_cast<int>(fit) : threads;
}

uint64_t AvailableMemoryBytes() {
  std::ifstream in("/proc/meminfo");
  std::string key;
  uint64_t kib = 0;
  std::string unit;
  while (in >> key >> kib >> unit) {
    if (key == "MemAvailable:") return kib * 1024;
  }
  return 0;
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
  DOGWALK_CHECK(std::is_sorted(options.frames.begin(), options.frames.end()));
  DOGWALK_CHECK(options.frames.empty() ||
                (options.frames.front() >= 0 && options.frames.back() < source.FrameCount()));
  RenderJobResult result;
  if (options.frames.empty()) return result;
  pattern.CheckNameLengths(options.frames.back(), FileLoc{"--output"});
  const auto stop = [&] { return options.cancel && options.cancel->load(); };

  // Decide every frame's fate before drawing anything, from one listing of
  // the folder (a frame-by-frame probe of ten million names took 21 s).
  const std::string folder = pattern.Folder();
  std::vector<long long> on_disk;  // selected frames with something at their path
  {
    std::error_code ec;
    for (auto it = std::filesystem::directory_iterator(folder.empty() ? "." : folder, ec);
         !ec && it != std::filesystem::directory_iterator(); it.increment(ec)) {
      std::optional<long long> f = pattern.MatchFileName(it->path().filename().string());
      if (f && !pattern.has_frame_number()) f = options.frames.front();  // its one frame
      if (f && std::binary_search(options.frames.begin(), options.frames.end(), *f)) {
        on_disk.push_back(*f);
      }
      if (stop()) return {.cancelled = true};
    }
    std::sort(on_disk.begin(), on_disk.end());
  }
  if (!on_disk.empty() && options.existing == ExistingFrames::kRefuse) {
    throw OutputError(fmt::format(
        "{} already exists{}; pass --overwrite to replace existing frames or --skip-existing "
        "to keep them",
        pattern.Format(on_disk.front()),
        on_disk.size() > 1 ? fmt::format(" (and {} more of the selected frames)", on_disk.size() - 1)
                           : ""));
  }
  std::vector<long long> kept;  // complete frames left as they are (kSkip)
  const OutputRules replace{.overwrite = true, .streams = false, .inputs = options.inputs};
  for (long long f : on_disk) {
    const std::string path = pattern.Format(f);
    CheckOutputPath(path, replace);  // a folder, a device, an input: refused
    if (options.existing != ExistingFrames::kSkip) continue;
    const std::string problem =
        FrameFileProblem(path, options.encode.format, options.width_px, options.height_px,
                         options.background.kind == Background::Kind::kTransparent);
    if (problem.empty()) {
      kept.push_back(f);
    } else if (result.incomplete++ == 0) {
      result.first_incomplete = fmt::format("{}: {}", path, problem);
    }
    if (stop()) return {.cancelled = true};
  }
  const auto is_kept = [&kept](long long f) {
    return std::binary_search(kept.begin(), kept.end(), f);
  };

  // Framing from frame 0 and the fixed camera's spot from the middle of the
  // script, whatever the selection, so split renders match whole ones.
  const CameraTrack cameras(source, options.camera, options.width_px, options.height_px);

  result.skipped = static_cast<long long>(kept.size());
  if (kept.size() < options.frames.size()) {
    PrepareOutputFolder(pattern.Format(options.frames.front()));
    // Temporaries of this pattern's frames left by a killed render (docs/robustness.md).
    RemoveStaleTemporaries(folder, [&pattern](std::string_view stem) {
      return pattern.MatchFileName(stem).has_value();
    });
  }
  FrameStyle style = DefaultStyle(options.height_px);
  style.draw = options.style;
  style.hidden_opacity = options.hidden_opacity;
  if (options.line_width_px > 0) {
    style.line_width_px = options.line_width_px;
    style.joint_radius_px = options.line_width_px * 0.9;
  }
  if (options.background.kind == Background::Kind::kTransparent) {
    style.background = {0, 0, 0, 0};  // Image::Blend over it composites premultiplied
  } else if (options.background.kind == Background::Kind::kColor) {
    const auto& c = options.background.srgb;
    style.background = {static_cast<float>(SrgbToLinear(c[0] / 255.0)),
                        static_cast<float>(SrgbToLinear(c[1] / 255.0)),
                        static_cast<float>(SrgbToLinear(c[2] / 255.0)), 1};
  }
  const int hud_size_px = std::max(9, options.height_px / 22);
  const int label_size_px = JointLabelSizePx(options.height_px);

  std::mutex progress_mutex;
  long long done = result.skipped;
  const long long total = static_cast<long long>(options.frames.size());
  if (progress) progress(done, total);
  std::atomic<long long> rendered{0};
  std::atomic<bool> cancelled{false};
  tbb::enumerable_thread_specific<Worker> workers(options.encode);

  const std::vector<Vec3> ground_track = source.GroundTrackM();
  auto render_one = [&](long long frame) {
    Worker& w = workers.local();
    w.image.Resize(options.width_px, options.height_px,
                   options.encode.format == ImageFormat::kExr);
    const Pose pose = source.PoseAt(frame);
    const Camera camera = cameras.At(source.PlaceAt(frame));
    if (!w.painter) {
      w.painter.emplace(source.skeleton(), source.hull());
      w.painter->SetGroundTrack(ground_track);
    }
    w.painter->Paint(pose.world_m, camera, style, w.image);
    if (options.labels) {
      const std::vector<JointLabel> labels =
          PlaceJointLabels(source.skeleton(), pose.world_m, camera, options.width_px,
                           options.height_px, label_size_px);
      DrawJointLabels(w.image, labels, label_size_px, style.center,
                      std::max(1.0, style.line_width_px * 0.35));
    }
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
    info.camera = &camera;
    w.writer.Write(w.image, info, pattern.Format(frame));
    rendered.fetch_add(1);
    if (progress) {
      std::lock_guard lock(progress_mutex);
      progress(++done, total);
    }
  };

  // Keep glibc from handing frame-sized blocks back to the kernel after every
  // frame (OpenImageIO allocates per write): without this, big EXR frames
  // spend most of their time in page faults.
  mallopt(M_MMAP_THRESHOLD, 64 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  const uint64_t available = AvailableMemoryBytes();
  const int threads = RenderThreads(
      options.threads, static_cast<long long>(options.frames.size() - kept.size()),
      FrameBufferBytes(options.width_px, options.height_px, options.encode.format),
      available > 0 ? available * 3 / 4 : UINT64_MAX, &result.threads_capped);
  result.threads = threads;
  // TBB allows as many workers as cores unless told otherwise; asking for
  // more prints a warning on stderr (even under --quiet) and ignores it.
  tbb::global_control allow(tbb::global_control::max_allowed_parallelism,
                            static_cast<size_t>(std::max(threads, tbb::info::default_concurrency())));
  tbb::task_arena arena(threads);
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<size_t>(0, options.frames.size(), 1),
                      [&](const tbb::blocked_range<size_t>& range) {
                        for (size_t i = range.begin(); i != range.end(); ++i) {
                          if (stop()) {
                            cancelled = true;
                            return;
                          }
                          if (!is_kept(options.frames[i])) render_one(options.frames[i]);
                        }
                      });
  });
  result.rendered = rendered.load();
  result.cancelled = cancelled.load();
  return result;
}

}  // namespace dogwalk
