// dogwalk check SCRIPT: validates a speed script and prints its summary.
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <utility>

#include <fmt/format.h>

#include "cli/commands.h"
#include "cli/exit_codes.h"
#include "dogwalk/common/diagnostic.h"
#include "dogwalk/common/text_file.h"
#include "dogwalk/app/animation.h"
#include "dogwalk/app/motion_report.h"
#include "dogwalk/app/render_job.h"
#include "dogwalk/app/render_settings.h"
#include "dogwalk/gait/gait_timeline.h"
#include "dogwalk/script/script.h"
#include "dogwalk/script/summary.h"

namespace dogwalk {
namespace {

int RunCheck(const std::string& path, bool motion) {
  Script script = ParseScript(ReadTextFile(path), path);
  // The settings as `render` would use them, with no options: a script that
  // passes check is one that render accepts (output pattern, frame area, ...).
  const RenderSettings settings = ResolveRenderSettings(script, RenderOverrides{});
  // Loading the animation checks the script against its dog (top speed, the
  // dog definition itself) and gives the gait timeline.
  const Animation animation = Animation::Load(std::move(script));
  SummaryRows rows = ScriptSummaryRows(animation.script());
  std::string timeline = FormatGaitTimeline(animation.timeline());
  if (!timeline.empty() && timeline.back() == '\n') timeline.pop_back();
  rows.emplace_back("memory", fmt::format("at most {:.1f} MiB a render thread ({}x{} {} frames)",
                                          FrameBufferBytes(settings.width_px, settings.height_px,
                                                           settings.format) / 1048576.0,
                                          settings.width_px, settings.height_px,
                                          settings.format == ImageFormat::kExr ? "EXR" : "PNG"));
  rows.emplace_back("gaits", timeline);
  std::string summary = FormatSummary(rows);
  if (motion) summary += "\nmotion\n" + FormatMotionReport(MeasureMotion(animation));
  // Nothing is printed until the whole script is known to be good.
  if (std::fwrite(summary.data(), 1, summary.size(), stdout) != summary.size() ||
      std::fflush(stdout) != 0) {
    throw OutputError(fmt::format("cannot write the summary to standard output: {}",
                                  std::strerror(errno)));
  }
  return kExitOk;
}

}  // namespace

void AddCheckCommand(CLI::App& app, CommandRunner& run) {
  CLI::App* cmd = app.add_subcommand(
      "check",
      "Validate a speed script against its dog and print its summary and gait timeline");
  auto path = std::make_shared<std::string>();
  auto motion = std::make_shared<bool>(false);
  cmd->add_option("SCRIPT", *path, "Speed script to check (format: docs/script-format.md)")
      ->required();
  cmd->add_flag("--motion", *motion,
                "Also measure each steady gait's body motion against the real dog's "
                "ranges (docs/motion.md, \"Motion report\")");
  cmd->footer(
      "Every problem is reported on stderr as FILE:LINE:COLUMN: message (up to 20).\n"
      "The summary goes to stdout only when the script is valid.\n"
      "Exit codes: 0 valid, 1 bad command line, 2 bad script, 3 stdout not writable.\n"
      "\n"
      "Examples:\n"
      "  dogwalk check scenes/demo.txt\n"
      "  dogwalk check scenes/walk.txt > walk-summary.txt\n"
      "  dogwalk check --motion scenes/trot.txt\n"
      "  for f in scenes/*.txt; do dogwalk check \"$f\" > /dev/null || echo \"bad: $f\"; done");
  cmd->callback([&run, path, motion] { run = [path, motion] { return RunCheck(*path, *motion); }; });
}

}  // namespace dogwalk
