#include "cli/commands.h"

namespace dogwalk {

void AddRenderCommand(CLI::App& app, CommandRunner& run) {
  CLI::App* cmd = app.add_subcommand(
      "render", "Render a speed script to PNG or EXR frames (not built yet)");
  cmd->allow_extras();  // so `dogwalk render ARGS...` says "not built yet", not "bad usage"
  cmd->callback([&run] { run = [] { return NotBuiltYet("render"); }; });
}

}  // namespace dogwalk
