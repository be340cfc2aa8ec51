// Each subcommand registers itself on the CLI11 app and returns an exit code
// through the callback it installs. Only the CLI includes CLI11.
#pragma once

#include <functional>

#include <CLI/CLI.hpp>

namespace dogwalk {

// The command that was chosen runs by calling this.
using CommandRunner = std::function<int()>;

void AddRenderCommand(CLI::App& app, CommandRunner& run);
void AddCheckCommand(CLI::App& app, CommandRunner& run);
void AddTraceCommand(CLI::App& app, CommandRunner& run);
void AddDiagramCommand(CLI::App& app, CommandRunner& run);
void AddExportCommand(CLI::App& app, CommandRunner& run);


}  // namespace dogwalk
