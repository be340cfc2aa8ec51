// The render job: draws and writes a selection of an animation's frames, in
// parallel, with bounded memory (each thread owns one frame buffer and one
// encoder; nothing is kept per frame). Bytes are identical for any thread count
// or frame selection, because a frame depends only on its index.
#pragma once

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "dogwalk/dog/raw_dog.h"
#include "dogwalk/gait/gait.h"
#include "dogwalk/motion/path.h"
#include "dogwalk/output/frame_writer.h"
#include "dogwalk/output/path_pattern.h"
#include "dogwalk/render/camera.h"
#include "dogwalk/script/script.h"
#include "dogwalk/skeleton/skeleton.h"

namespace dogwalk {

// What the renderer needs per frame: an Animation (app/animation.h), or a
// stick figure in the tests. Implementations are immutable and safe to
// call from several threads at once.
class FrameSource {
 public:
  virtual ~FrameSource() = default;
  virtual long long FrameCount() const = 0;
  virtual double Fps() const = 0;
  virtual const Skeleton& skeleton() const = 0;
  virtual Pose PoseAt(long long frame) const = 0;
  virtual GaitSample GaitAt(long long frame) const = 0;
  // Distance travelled along x at a frame, metres; the cameras track it (it is
  // smoother than any joint, which surges and bobs within a stride).
  virtual double TravelM(long long frame) const = 0;
  // A turning script's root on its path (motion/path.h): the cameras follow
  // it and the ground shows its track. Straight sources keep these defaults:
  // the travel along +x, heading 0, no track.
  virtual bool Turns() const { return false; }
  virtual PathPlace PlaceAt(long long frame) const {
    const double travel = TravelM(frame);
    return {travel, travel, 0, 0};
  }
  // The root's whole ground track, world metres (empty when straight).
  virtual std::vector<Vec3> GroundTrackM() const { return {}; }
  // The body hull's sizes (dog/raw_dog.h); a skeleton without the dog's
  // joint names gets no hull whatever these are.
  virtual const HullParams& hull() const {
    static const HullParams kDefault;
    return kDefault;
  }
};

// What to do with a file already at a selected frame's path. Whatever the
// choice, a folder, a device or a FIFO there is refused before anything is
// drawn, and so is a frame path that is one of the inputs.
enum class ExistingFrames {
  kRefuse,     // any selected frame already on disk: OutputError before drawing anything
  kSkip,       // keep complete frames of this size and format (output/frame_check.h),
               // render the others again
  kOverwrite,  // replace them
};

struct RenderJobOptions {
  std::vector<long long> frames;  // frame indices to render, each < FrameCount()
  int width_px = 1280;
  int height_px = 720;
  CameraKind camera = CameraKind::kFollow;
  EncodeOptions encode;
  std::string pattern;            // output path pattern (output/path_pattern.h)
  int threads = 0;                // 0: all cores
  ExistingFrames existing = ExistingFrames::kRefuse;
  bool hud = false;               // time, speed and gait in the top-left corner
  bool labels = false;            // each joint's name beside it (output/joint_labels.h)
  DrawStyle style = DrawStyle::kHull;  // what is drawn of the dog
  float hidden_opacity = 0;       // hull lines behind the body: 0 hidden, else this opacity
  double line_width_px = 0;       // 0: DefaultStyle(height_px)
  Background background;          // transparent: premultiplied RGBA (docs/render.md)
  const std::atomic<bool>* cancel = nullptr;  // when it becomes true, no new frame starts
  std::vector<std::string> inputs;  // files the run reads: never written (OutputRules)
};

struct RenderJobResult {
  long long rendered = 0;
  long long skipped = 0;      // kept: complete frames already on disk (ExistingFrames::kSkip)
  long long incomplete = 0;   // on disk but not whole frames, rendered again (kSkip)
  std::string first_incomplete;  // "<path>: <what is wrong>" of the first of them
  bool cancelled = false;
  int threads = 0;            // render threads used
  bool threads_capped = false;  // fewer than asked for: their frames would not fit in memory
};

// The most memory one render thread holds for a frame of this size and
// format, bytes: its frame buffer drawn everywhere (16 bytes a pixel, 20 with
// EXR's depth; frames are sparse, so most take far less), the hull's depth
// window over the whole frame (8 bytes a pixel; it covers the dog) plus its
// writer's buffers (WriterBufferBytes, output/frame_writer.h: for PNG the whole
// frame as rows and the compressed file, about 6 bytes a pixel, and the
// compressor). Peak memory of a render
// is about the libraries' share (docs/performance.md) plus threads times this.
uint64_t FrameBufferBytes(int width_px, int height_px, ImageFormat format);

// Threads a render of `frames` frames uses: `requested` (0: all cores), at
// most one per frame, and at most as many as `available_bytes` holds at
// FrameBufferBytes each (at least 1). Sets *capped when memory lowered it.
int RenderThreads(int requested, long long frames, uint64_t frame_buffer_bytes,
                  uint64_t available_bytes, bool* capped);

// MemAvailable of /proc/meminfo in bytes, or 0 when it cannot be read.
uint64_t AvailableMemoryBytes();

// Called once before the first frame with the frames kept (done = skipped),
// then after each frame, one call at a time, with frames finished (rendered
// or skipped) and the total selected.
using RenderProgress = std::function<void(long long done, long long total)>;

// Throws InputError for a pattern without a frame number when more than one
// frame is selected or names too long for the file system, OutputError for
// existing frames (kRefuse), something other than a file at a frame's path,
// a folder that cannot be made or written, or a failed write. All of these
// but a failed write come before the first frame is drawn. Memory: the
// selection (8 bytes a frame) plus the frames found on disk; the folder is
// listed once, not probed per frame.
RenderJobResult RunRenderJob(const FrameSource& source, const RenderJobOptions& options,
                             const RenderProgress& progress = {});

// The HUD line for a frame, e.g. "t 3.47 s   2.40 m/s   trot".
std::string HudText(const GaitSample& sample);

}  // namespace dogwalk
