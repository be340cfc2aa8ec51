#include "cli/commands.h"

namespace dogwalk {

void AddExportCommand(CLI::App& app, CommandRunner& run) {
  CLI::App* cmd = app.add_subcommand("export", "(not built yet)");
  cmd->callback([&run] { run = [] { return NotBuiltYet("export"); }; });
}

}  // namespace dogwalk
