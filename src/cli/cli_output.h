// What every subcommand shares about its outputs and messages: the -o and
// --overwrite options and their rules, and stderr that never fails the work.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "dogwalk/common/atomic_file.h"
#include "dogwalk/common/vocabulary.h"

namespace dogwalk {

class Animation;

// Writes to stderr, ignoring failures: a full or closed stderr must not
// change the outcome of the work or its exit code.
void PrintStderr(std::string_view text) noexcept;
template <typename... T>
void Say(fmt::format_string<T...> format, T&&... args) noexcept {
  try {
    PrintStderr(fmt::format(format, std::forward<T>(args)...));
  } catch (...) {  // formatting ran out of memory: say nothing
  }
}

// Opens /dev/null on standard input, output and error where they are closed
// (`2>&-`), so no file dogwalk opens gets descriptor 2 and receives messages.
void EnsureStandardDescriptors() noexcept;

struct OutputArgs {
  std::string path;
  bool overwrite = false;
};

// Adds -o/--output (required; `what` says what is written) and --overwrite.
void AddOutputOptions(CLI::App* cmd, OutputArgs& args, const std::string& what);

// The rules for an output of `animation` (common/atomic_file.h): an existing
// file only with --overwrite, devices and FIFOs and "-" written directly, the
// animation's inputs never. Throws InputError at --output for an empty path.
OutputRules RulesFor(const OutputArgs& args, const Animation& animation);

// The --camera option of render and export: one of CameraName's names.
void AddCameraOption(CLI::App* cmd, std::optional<std::string>& camera, const std::string& help);
// The kind --camera named (the option admits only CameraName's names).
CameraKind CameraOf(const std::string& name);

}  // namespace dogwalk
