// dogwalk trace SCRIPT -o FILE: the per-frame gait state as CSV
// (docs/trace-format.md).
#include <memory>
#include <sstream>
#include <string>

#include "cli/cli_output.h"
#include "cli/commands.h"
#include "cli/exit_codes.h"
#include "dogwalk/app/animation.h"
#include "dogwalk/app/trace.h"
#include "dogwalk/common/atomic_file.h"
#include "dogwalk/common/interrupt.h"
#include "dogwalk/common/text_file.h"
#include "dogwalk/script/frame_selection.h"
#include "dogwalk/script/script.h"

namespace dogwalk {
namespace {

struct TraceOptions {
  std::string script_path;
  OutputArgs output;
  std::string frames;  // empty: every frame
};

int RunTrace(const TraceOptions& o) {
  const Animation animation =
      Animation::Load(ParseScript(ReadTextFile(o.script_path), o.script_path));
  std::vector<long long> frames;
  if (o.frames.empty()) {
    frames.reserve(static_cast<size_t>(animation.FrameCount()));
    for (long long f = 0; f < animation.FrameCount(); ++f) frames.push_back(f);
  } else {
    frames = ParseFrameSelection(o.frames, animation.FrameCount());
  }
  const InterruptScope interruptible;  // SIGINT between rows: nothing is left behind
  AtomicTextFile file(o.output.path, RulesFor(o.output, animation));
  WriteTrace(animation, frames, file.stream());
  file.Commit();
  return kExitOk;
}

}  // namespace

void AddTraceCommand(CLI::App& app, CommandRunner& run) {
  CLI::App* cmd = app.add_subcommand(
      "trace", "Write the gait state of every frame as CSV (phase and stance of each leg)");
  auto o = std::make_shared<TraceOptions>();
  cmd->add_option("SCRIPT", o->script_path, "Speed script (format: docs/script-format.md)")
      ->required();
  AddOutputOptions(cmd, o->output, "CSV file to write");
  cmd->add_option("--frames", o->frames,
                  "Frames to trace, as for render: N, A-B, A-BxS, lists (default: all)");
  cmd->footer(
      "Columns (docs/trace-format.md): frame,time_s,speed_mps,gait,connecting, then\n"
      "L_phase,L_stance for L in LF,RF,LH,RH. Numbers have 6 decimals; a frame's row is\n"
      "the same whatever --frames selects. The file is written whole or not at all\n"
      "(SIGINT or SIGTERM leave nothing: exit 130 / 143).\n"
      "\n"
      "Examples:\n"
      "  dogwalk trace scenes/demo.txt -o out/demo-trace.csv\n"
      "  dogwalk trace scenes/demo.txt -o - --frames 0-90x10");
  cmd->callback([&run, o] { run = [o] { return RunTrace(*o); }; });
}

}  // namespace dogwalk
