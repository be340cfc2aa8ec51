#include "cli/commands.h"

namespace dogwalk {

void AddDiagramCommand(CLI::App& app, CommandRunner& run) {
  CLI::App* cmd = app.add_subcommand("diagram", "(not built yet)");
  cmd->callback([&run] { run = [] { return NotBuiltYet("diagram"); }; });
}

}  // namespace dogwalk
