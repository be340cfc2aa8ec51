#include "cli/commands.h"

namespace dogwalk {

void AddRenderCommand(CLI::App& app, CommandRunner& run) {
  CLI::App* cmd = app.add_subcommand("render", "(not built yet)");
  cmd->callback([&run] { run = [] { return NotBuiltYet("render"); }; });
}

}  // namespace dogwalk
