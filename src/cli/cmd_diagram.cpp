#include "cli/commands.h"

namespace dogwalk {

void AddDiagramCommand(CLI::App& app, CommandRunner& run) {
  CLI::App* cmd = app.add_subcommand(
      "diagram", "Draw the gait diagram (footfall timeline) of a script as an image (not built yet)");
  cmd->allow_extras();  // so `dogwalk diagram ARGS...` says "not built yet", not "bad usage"
  cmd->callback([&run] { run = [] { return NotBuiltYet("diagram"); }; });
}

}  // namespace dogwalk
