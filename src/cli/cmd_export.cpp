// dogwalk export SCRIPT -o motion.bvh: the posed skeleton of every frame as
// BVH motion capture (docs/motion.md, "BVH export").
#include <memory>
#include <string>

#include "cli/cli_output.h"
#include "cli/commands.h"
#include "cli/exit_codes.h"
#include "dogwalk/app/animation.h"
#include "dogwalk/common/atomic_file.h"
#include "dogwalk/common/interrupt.h"
#include "dogwalk/common/text_file.h"
#include "dogwalk/motion/bvh_writer.h"
#include "dogwalk/script/script.h"

namespace dogwalk {
namespace {

struct ExportOptions {
  std::string script_path;
  OutputArgs output;
};

int RunExport(const ExportOptions& o) {
  const Animation a = Animation::Load(ParseScript(ReadTextFile(o.script_path), o.script_path));
  const BvhFrameSource source = [&a](long long k, MotionFrame& frame) {
    ThrowIfInterrupted();  // SIGINT between frames: nothing is left behind
    a.Evaluate(a.FrameTimeS(k), frame);
  };
  const double frame_time_s = 1.0 / a.script().fps.value;
  const InterruptScope interruptible;
  AtomicTextFile file(o.output.path, RulesFor(o.output, a));
  WriteBvh(a.skeleton(), a.FrameCount(), frame_time_s, source, file.stream());
  file.Commit();
  return kExitOk;
}

}  // namespace

void AddExportCommand(CLI::App& app, CommandRunner& run) {
  CLI::App* cmd = app.add_subcommand(
      "export", "Write the dog's motion as BVH (one frame per frame, joints named as in trace)");
  auto o = std::make_shared<ExportOptions>();
  cmd->add_option("SCRIPT", o->script_path, "Speed script (format: docs/script-format.md)")
      ->required();
  AddOutputOptions(cmd, o->output, "BVH file to write");
  cmd->footer(
      "HIERARCHY: pelvis (root) with the legs LH/RH, tail, spine, withers, legs LF/RF, neck,\n"
      "head, muzzle; joints named as the trace's columns (X_j0..X_j3 per leg, j3 = paw).\n"
      "Channels: root Xposition Yposition Zposition Zrotation Xrotation Yrotation, others\n"
      "Zrotation Xrotation Yrotation; metres and degrees; x forward, y up, z to the dog's left.\n"
      "The file is written whole or not at all (docs/motion.md).\n"
      "\n"
      "Example:\n"
      "  dogwalk export scenes/demo.txt -o out/demo.bvh");
  cmd->callback([&run, o] { run = [o] { return RunExport(*o); }; });
}

}  // namespace dogwalk
