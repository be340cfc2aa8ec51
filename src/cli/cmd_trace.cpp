#include "cli/commands.h"

namespace dogwalk {

void AddTraceCommand(CLI::App& app, CommandRunner& run) {
  CLI::App* cmd = app.add_subcommand(
      "trace", "Print per-frame time, speed, gait and leg phases of a script as text (not built yet)");
  cmd->allow_extras();  // so `dogwalk trace ARGS...` says "not built yet", not "bad usage"
  cmd->callback([&run] { run = [] { return NotBuiltYet("trace"); }; });
}

}  // namespace dogwalk
