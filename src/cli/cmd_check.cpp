#include "cli/commands.h"

namespace dogwalk {

void AddCheckCommand(CLI::App& app, CommandRunner& run) {
  CLI::App* cmd = app.add_subcommand("check", "(not built yet)");
  cmd->callback([&run] { run = [] { return NotBuiltYet("check"); }; });
}

}  // namespace dogwalk
