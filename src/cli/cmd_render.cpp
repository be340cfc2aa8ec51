// dogwalk render SCRIPT: draws the script's dog frame by frame and writes PNG
// or EXR frames (docs/render.md). Options override the script's settings.
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <memory>
#include <numeric>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include "cli/cli_output.h"
#include "cli/commands.h"
#include "cli/exit_codes.h"
#include "dogwalk/app/animation.h"
#include "dogwalk/app/render_job.h"
#include "dogwalk/app/render_settings.h"
#include "dogwalk/common/check.h"
#include "dogwalk/common/diagnostic.h"
#include "dogwalk/common/interrupt.h"
#include "dogwalk/common/text_file.h"
#include "dogwalk/render/frame_painter.h"
#include "dogwalk/script/frame_selection.h"
#include "dogwalk/script/script.h"

namespace dogwalk {
namespace {

struct RenderArgs {
  std::string script_path;
  std::optional<std::string> frames, size, output, format, camera, background;
  std::optional<double> fps, line_width_px;
  int threads = 0;
  int png_compression = kDefaultPngCompression;
  std::string progress = "auto";
  std::string exr_compression{ExrCompressionName(kDefaultExrCompression)};
  bool skip_existing = false, overwrite = false, quiet = false, hud = false, labels = false;
  std::string style;                 // empty: the script's
  std::string hidden_lines = "hide";
};


ImageFormat FormatFromName(const std::string& name) {
  return name == "exr" ? ImageFormat::kExr : ImageFormat::kPng;
}

std::string Clock(double seconds) {
  const long long s = static_cast<long long>(seconds + 0.5);
  return s >= 3600 ? fmt::format("{}:{:02d}:{:02d}", s / 3600, s / 60 % 60, s % 60)
                   : fmt::format("{}:{:02d}", s / 60, s % 60);
}

// How progress is reported (--progress): a redrawn bar on stderr, plain lines
// on stderr for logs, Open Job Description's messages on stdout, or nothing.
enum class ProgressStyle { kBar, kLines, kOpenJd, kNone };

ProgressStyle ProgressFromName(const std::string& name, bool stderr_is_terminal) {
  if (name == "bar") return ProgressStyle::kBar;
  if (name == "lines") return ProgressStyle::kLines;
  if (name == "openjd") return ProgressStyle::kOpenJd;
  if (name == "none") return ProgressStyle::kNone;
  return stderr_is_terminal ? ProgressStyle::kBar : ProgressStyle::kLines;  // auto
}

// Writes to stdout and flushes at once: a scheduler reading a pipe must see a
// progress line when it is printed, not when the buffer fills at exit.
// Failures are ignored, as for stderr: progress never changes the outcome.
void PrintStdout(std::string_view text) noexcept {
  std::fwrite(text.data(), 1, text.size(), stdout);
  std::fflush(stdout);
  std::clearerr(stdout);
}

class Progress {
 public:
  explicit Progress(ProgressStyle style) : style_(style), start_(Now()) {}
  void Update(long long done, long long total) {
    if (style_ == ProgressStyle::kNone) return;
    if (first_ < 0) {  // the first call: frames kept on disk, not rendered by this run
      first_ = done;
      start_ = Now();
      if (style_ == ProgressStyle::kOpenJd) {
        OpenJd(fmt::format("openjd_status: rendering {} frames{}\n", total - done,
                           done ? fmt::format(" ({} kept on disk)", done) : ""));
        Percent(done, total);
      }
      return;
    }
    const double elapsed = Now() - start_;
    const double rate = elapsed > 0 ? (done - first_) / elapsed : 0;
    const double left = rate > 0 ? (total - done) / rate : 0;
    switch (style_) {
      case ProgressStyle::kBar: {
        if (done < total && elapsed - last_draw_ < 0.1) return;
        last_draw_ = elapsed;
        const int width = 30;
        const int filled = total > 0 ? static_cast<int>(width * done / total) : width;
        Say("\r[{}{}] {}/{} frames  {:.1f} frames/s  {} left ", std::string(filled, '#'),
            std::string(width - filled, '-'), done, total, rate, Clock(left));
        if (done == total) Say("\n");
        return;
      }
      case ProgressStyle::kLines: {
        // A line each time another tenth of the selection is done: at most
        // ten lines a task, whatever its length.
        const long long step = std::max(1LL, total / 10);
        if (done == total || done / step != last_line_ / step) {
          last_line_ = done;
          Say("dogwalk: {}/{} frames ({:.0f} %), {:.1f} frames/s, {} left\n", done, total,
              100.0 * done / total, rate, Clock(left));
        }
        return;
      }
      case ProgressStyle::kOpenJd:
        Percent(done, total);
        return;
      case ProgressStyle::kNone:
        return;
    }
  }
  // The closing status line (openjd only); the summary on stderr is separate.
  void Finish(const std::string& status) {
    if (style_ == ProgressStyle::kOpenJd) OpenJd(fmt::format("openjd_status: {}\n", status));
  }
  bool draws_bar() const { return style_ == ProgressStyle::kBar; }

 private:
  static double Now() {
    using namespace std::chrono;
    return duration<double>(steady_clock::now().time_since_epoch()).count();
  }
  static void OpenJd(const std::string& line) { PrintStdout(line); }
  // "openjd_progress: P" with P in 0..100, printed when its whole percent
  // changes, so at most 101 lines however many frames.
  void Percent(long long done, long long total) {
    const int percent = total > 0 ? static_cast<int>(100 * done / total) : 100;
    if (percent == last_percent_) return;
    last_percent_ = percent;
    OpenJd(fmt::format("openjd_progress: {}\n", percent));
  }
  ProgressStyle style_;
  double start_;
  double last_draw_ = -1;
  long long last_line_ = 0;
  long long first_ = -1;  // frames already done when the run began; -1 before the first call
  int last_percent_ = -1;
};

int RunRender(const RenderArgs& args) {
  Script script = ParseScript(ReadTextFile(args.script_path), args.script_path);
  // Every setting is resolved and checked before any work (docs/robustness.md).
  RenderOverrides overrides;
  overrides.fps = args.fps;
  overrides.size = args.size;
  overrides.output = args.output;
  if (args.format) overrides.format = FormatFromName(*args.format);
  if (args.camera) overrides.camera = CameraOf(*args.camera);
  overrides.hud = args.hud;
  if (!args.style.empty()) {
    DrawStyle style;
    DOGWALK_CHECK(DrawStyleFromName(args.style, &style));  // the option admits only these
    overrides.style = style;
  }
  overrides.line_width_px = args.line_width_px;
  overrides.background = args.background;
  const RenderSettings settings = ResolveRenderSettings(script, overrides);
  // Frame times come from the script's fps: the resolved one.
  if (args.fps) script.fps = {settings.fps, {}, true};

  const Animation animation = Animation::Load(std::move(script));
  RenderJobOptions job;
  if (args.frames) {
    job.frames = ParseFrameSelection(*args.frames, animation.FrameCount());
  } else {
    job.frames.resize(static_cast<size_t>(animation.FrameCount()));
    std::iota(job.frames.begin(), job.frames.end(), 0LL);
  }
  const std::string& pattern_text = settings.pattern;
  job.width_px = settings.width_px;
  job.height_px = settings.height_px;
  job.camera = settings.camera;
  job.encode = {settings.format, args.png_compression, kDefaultExrCompression};
  // The option's check admits only the names ExrCompressionFromName knows.
  DOGWALK_CHECK(ExrCompressionFromName(args.exr_compression, &job.encode.exr_compression));
  job.pattern = pattern_text;
  job.threads = args.threads;
  job.existing = args.overwrite        ? ExistingFrames::kOverwrite
                 : args.skip_existing  ? ExistingFrames::kSkip
                                       : ExistingFrames::kRefuse;
  job.hud = settings.hud;
  job.labels = args.labels;
  job.style = settings.style;
  job.hidden_opacity = args.hidden_lines == "dim" ? kDimmedHiddenOpacity : 0.0f;
  job.line_width_px = settings.line_width_px;
  job.background = settings.background;
  job.cancel = &InterruptRequested();
  job.inputs = animation.InputPaths();

  const InterruptScope interruptible;  // SIGINT, SIGTERM: finish the frames in flight, then stop

  const auto start = std::chrono::steady_clock::now();
  Progress progress(args.quiet ? ProgressStyle::kNone
                               : ProgressFromName(args.progress, isatty(STDERR_FILENO) == 1));
  RenderProgress on_progress;
  if (!args.quiet) {
    on_progress = [&progress](long long done, long long total) { progress.Update(done, total); };
  }
  const RenderJobResult result = RunRenderJob(animation, job, on_progress);
  if (result.threads_capped && !args.quiet) {
    Say("dogwalk: rendered with {} threads: each {}x{} {} frame can take up to {:.0f} MiB and "
        "more would not fit in the memory available\n",
        result.threads, job.width_px, job.height_px, settings.format == ImageFormat::kExr ? "EXR" : "PNG",
        FrameBufferBytes(job.width_px, job.height_px, settings.format) / 1048576.0);
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (result.cancelled) {
    const int sig = InterruptSignal() ? InterruptSignal() : SIGINT;
    // The bar is still on its line.
    if (progress.draws_bar()) Say("\n");
    progress.Finish(fmt::format("interrupted by {}; {} frames written", SignalName(sig),
                                result.rendered));
    Say("dogwalk: interrupted by {}; {} frames written, none partial (resume with "
        "--skip-existing)\n",
        SignalName(sig), result.rendered);
    return 128 + sig;
  }
  progress.Finish(fmt::format("wrote {} frames, kept {}", result.rendered, result.skipped));
  if (!args.quiet) {
    Say("dogwalk: wrote {} frames to {} in {:.1f} s ({:.1f} frames/s){}{}\n", result.rendered,
        pattern_text, seconds, seconds > 0 ? result.rendered / seconds : 0.0,
        result.skipped ? fmt::format("; kept {} existing", result.skipped) : "",
        result.incomplete ? fmt::format("; rendered {} incomplete again (first: {})",
                                        result.incomplete, result.first_incomplete)
                          : "");
  }
  return kExitOk;
}

}  // namespace

void AddRenderCommand(CLI::App& app, CommandRunner& run) {
  CLI::App* cmd = app.add_subcommand(
      "render", "Render a speed script as PNG or EXR frames of a walking, trotting, galloping dog");
  auto a = std::make_shared<RenderArgs>();
  cmd->add_option("SCRIPT", a->script_path, "Speed script (docs/script-format.md)")->required();
  cmd->add_option("--frames", a->frames,
                  "Frames to render, numbered from 0 (frame k shows t = k/fps): N, A-B, A-BxS, "
                  "A-B:S, comma lists; default all");
  cmd->add_option("--size", a->size, "Image size WIDTHxHEIGHT in pixels (script: size; default 1280x720)");
  cmd->add_option("--fps", a->fps, "Frames per second (script: fps; default 30)");
  cmd->add_option("--format", a->format, "png (8-bit sRGB) or exr (half float linear RGBA + Z); "
                                         "default from the script, then the --output extension, then png")
      ->check(CLI::IsMember({"png", "exr"}));
  AddCameraOption(cmd, a->camera,
                  "follow (side view tracking the dog, default), fixed (side view the dog "
                  "crosses), three-quarter (perspective from front-left, above) or front "
                  "(perspective, nearly head-on) (script: camera)");
  cmd->add_option("--output", a->output,
                  "Path pattern with #### or %04d for the frame number; default "
                  "out/<script name>/<script name>.####.<png|exr>; missing folders are created");
  cmd->add_option("--threads", a->threads, "Frames rendered in parallel (default: all cores)")
      ->check(CLI::Range(1, 1024));
  auto* skip = cmd->add_flag("--skip-existing", a->skip_existing,
                             "Keep frames already on disk and render only the missing ones");
  auto* over = cmd->add_flag("--overwrite", a->overwrite, "Replace frames already on disk");
  skip->excludes(over);
  over->excludes(skip);
  auto* quiet = cmd->add_flag("--quiet", a->quiet,
                              "No progress or summary on stderr (errors are still printed)");
  cmd->add_option("--progress", a->progress,
                  "auto (a bar on a terminal, else lines; default), bar, lines (a line on "
                  "stderr every 10 %, for logs), openjd (openjd_progress: and openjd_status: "
                  "lines on stdout for Open Job Description schedulers) or none")
      ->check(CLI::IsMember({"auto", "bar", "lines", "openjd", "none"}))
      ->excludes(quiet);
  cmd->add_flag("--hud", a->hud, "Draw time, speed and gait in the top-left corner");
  cmd->add_flag("--labels", a->labels,
                "Draw each joint's name beside it (the skeleton's names, as in trace and "
                "BVH): an anatomy figure");
  cmd->add_option("--style", a->style,
                  "hull (the body as a wireframe with hidden lines, default), skeleton (bones "
                  "and joints, the paper's view) or both (script: style)")
      ->check(CLI::IsMember({"hull", "skeleton", "both"}));
  cmd->add_option("--hidden-lines", a->hidden_lines,
                  "hull lines behind the body: hide (default) or dim (drawn faintly)")
      ->check(CLI::IsMember({"hide", "dim"}));
  cmd->add_option("--background", a->background,
                  "'#rrggbb' (an sRGB colour; quote the #), transparent (premultiplied RGBA, "
                  "A = 0 where nothing is drawn; PNG frames get straight RGBA) or default "
                  "(script: background; default an opaque light grey)");
  cmd->add_option("--png-compression", a->png_compression,
                  "zlib level for PNG, 0-9 (default 1: fast; 6-9: smaller, several times slower)")
      ->check(CLI::Range(0, 9));
  {
    std::vector<std::string> names;
    for (int c = 0; c <= static_cast<int>(ExrCompression::kDwab); ++c) {
      names.emplace_back(ExrCompressionName(static_cast<ExrCompression>(c)));
    }
    cmd->add_option("--exr-compression", a->exr_compression,
                    "EXR compression: none, rle, zips, zip (default: lossless, small and fast), "
                    "piz, pxr24, b44, b44a, dwaa, dwab (pxr24 and later are lossy)")
        ->check(CLI::IsMember(names));
  }
  cmd->add_option("--line-width", a->line_width_px,
                  "Bone width in pixels (default: image height / 240, at least 1.25)")
      ->check(CLI::PositiveNumber);
  cmd->footer(
      "Frames that already exist are an error unless --overwrite or --skip-existing is given.\n"
      "Each frame is written to a hidden temporary name in its folder, then renamed.\n"
      "Exit codes: 0 ok, 1 bad command line, 2 bad script or option value, 3 output failure,\n"
      "130/143 interrupted by SIGINT/SIGTERM (finished frames are kept, none is partial).\n"
      "\n"
      "Examples:\n"
      "  dogwalk render scenes/demo.txt\n"
      "  dogwalk render scenes/demo.txt --frames 0-89 --size 640x360 --camera three-quarter\n"
      "  dogwalk render scenes/demo.txt --frames 225 --camera front --style both\n"
      "  dogwalk render scenes/demo.txt --frames 0 --style skeleton --labels --size 1920x1080\n"
      "  dogwalk render scenes/demo.txt --format exr --output out/exr/demo.%04d.exr --overwrite\n"
      "  dogwalk render scenes/demo.txt --format exr --background transparent --frames 0-29\n"
      "  scripts/make-video.sh out/demo out/demo.mp4");
  cmd->callback([&run, a] { run = [a] { return RunRender(*a); }; });
}

}  // namespace dogwalk
