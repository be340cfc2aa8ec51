// dogwalk diagram SCRIPT -o FILE: the footfall (Hildebrand) diagram of a
// script's gait timeline as an image.
#include <cmath>
#include <memory>
#include <optional>
#include <utility>
#include <string>

#include <fmt/format.h>

#include "cli/cli_output.h"
#include "cli/commands.h"
#include "cli/exit_codes.h"
#include "dogwalk/app/animation.h"
#include "dogwalk/common/diagnostic.h"
#include "dogwalk/common/interrupt.h"
#include "dogwalk/common/text_file.h"
#include "dogwalk/gait/gait_timeline.h"
#include "dogwalk/output/image_module.h"
#include "dogwalk/script/script.h"

namespace dogwalk {
namespace {

struct DiagramOptions {
  std::string script_path;
  OutputArgs output;
  double start_s = 0;
  std::optional<double> end_s;  // default: the script's duration
  int width_px = 1600;
};

int RunDiagram(const DiagramOptions& o) {
  const Animation animation =
      Animation::Load(ParseScript(ReadTextFile(o.script_path), o.script_path));
  const double duration_s = animation.timeline().duration_s();
  // The diagram is drawn over [start, end]: both must be finite and within
  // the script (at most kMaxDurationS), or its drawing would never end.
  for (const auto& [name, value] : {std::pair<const char*, double>{"--start", o.start_s},
                                    {"--end", o.end_s.value_or(duration_s)}}) {
    if (!std::isfinite(value)) {
      throw InputError({name, 0, 0},
                       fmt::format("{} is not a time; expected a finite number of seconds from "
                                   "0 to the script's duration {:g} s",
                                   value, duration_s));
    }
    if (value > duration_s) {
      throw InputError({name, 0, 0},
                       fmt::format("{:g} s is past the end of the script; expected a time from 0 "
                                   "to the script's duration {:g} s",
                                   value, duration_s));
    }
  }
  const double end_s = o.end_s.value_or(duration_s);
  if (o.start_s < 0 || end_s <= o.start_s) {
    throw InputError({"--start", 0, 0},
                     fmt::format("the time range {:g} .. {:g} s is empty; --start must be >= 0 "
                                 "and below --end", o.start_s, end_s));
  }
  FootfallDiagramOptions options;
  options.start_s = o.start_s;
  options.end_s = end_s;
  options.width_px = o.width_px;
  options.title = o.script_path;
  // A turning script's diagram shows its turns in a strip under the speed.
  const SpeedCurve turn = TurnCurve(animation.script());
  if (animation.Turns()) options.turn_radps = &turn;
  const InterruptScope interruptible;
  WriteFootfallDiagramWithModule(animation.timeline(), options, o.output.path,
                                 RulesFor(o.output, animation));
  return kExitOk;
}

}  // namespace

void AddDiagramCommand(CLI::App& app, CommandRunner& run) {
  CLI::App* cmd = app.add_subcommand(
      "diagram", "Draw the footfall (Hildebrand) diagram of a script's gaits as an image");
  auto o = std::make_shared<DiagramOptions>();
  cmd->add_option("SCRIPT", o->script_path, "Speed script (format: docs/script-format.md)")
      ->required();
  AddOutputOptions(cmd, o->output, "Image to write; the extension picks the format (.png)");
  cmd->add_option("--start", o->start_s, "First time shown, seconds (default 0)");
  cmd->add_option("--end", o->end_s, "Last time shown, seconds (default: the script's duration)");
  cmd->add_option("--width", o->width_px, "Image width in pixels (default 1600)")
      ->check(CLI::Range(400, 20000));
  cmd->footer(
      "One bar per leg (LF, RF, LH, RH): filled while the paw is on the ground. Gait\n"
      "intervals are tinted and named under the bars; connecting states are striped in\n"
      "the old and new gait's tints. Below: the speed curve and the time axis.\n"
      "The image is written whole or not at all.\n"
      "\n"
      "Examples:\n"
      "  dogwalk diagram scenes/demo.txt -o out/footfall.png\n"
      "  dogwalk diagram scenes/demo.txt -o out/start.png --start 0 --end 4 --width 1200");
  cmd->callback([&run, o] { run = [o] { return RunDiagram(*o); }; });
}

}  // namespace dogwalk
