#include "cli/commands.h"

namespace dogwalk {

void AddTraceCommand(CLI::App& app, CommandRunner& run) {
  CLI::App* cmd = app.add_subcommand("trace", "(not built yet)");
  cmd->callback([&run] { run = [] { return NotBuiltYet("trace"); }; });
}

}  // namespace dogwalk
