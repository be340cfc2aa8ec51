// The CLI's exit codes (documented in README.md and docs/cli.md).
#pragma once

namespace dogwalk {

enum ExitCode : int {
  kExitOk = 0,
  kExitUsage = 1,        // bad command line
  kExitInput = 2,        // bad input: script, dog definition, frame range
  kExitOutput = 3,       // output could not be written
  kExitInternal = 70,    // a bug: please report it
  kExitInterrupted = 130 // SIGINT (SIGTERM gives 143)
};

}  // namespace dogwalk
