#include "cli/commands.h"

namespace dogwalk {

void AddExportCommand(CLI::App& app, CommandRunner& run) {
  CLI::App* cmd = app.add_subcommand(
      "export", "Export the posed skeleton of every frame to a file (not built yet)");
  cmd->allow_extras();  // so `dogwalk export ARGS...` says "not built yet", not "bad usage"
  cmd->callback([&run] { run = [] { return NotBuiltYet("export"); }; });
}

}  // namespace dogwalk
