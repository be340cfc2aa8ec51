// SIGINT and SIGTERM: while an output is being written (an InterruptScope)
// the handler only records the signal, and the loops that write (frames,
// trace rows, BVH frames) ask between units of work, so every output is left
// whole or not at all (docs/robustness.md). Outside a scope nothing is half
// written: the handler prints "dogwalk: interrupted by SIGINT" and exits
// 128 + signal at once.
#pragma once

#include <atomic>
#include <stdexcept>

namespace dogwalk {

// Once, at start-up: the SIGINT and SIGTERM handler (without SA_RESTART, so
// a blocked write or open returns EINTR and the caller can look), except for
// a signal that came in ignored (`nohup`, a shell's background job): it stays
// ignored. SIGXFSZ is ignored, so a file-size limit (`ulimit -f`) makes
// write() fail with EFBIG, reported like a full disk (exit 3) instead of
// killing the process.
void InstallInterruptHandlers();

// While one is alive, SIGINT and SIGTERM are recorded instead of ending the
// process. Scopes nest.
class InterruptScope {
 public:
  InterruptScope();
  ~InterruptScope();
  InterruptScope(const InterruptScope&) = delete;
  InterruptScope& operator=(const InterruptScope&) = delete;
};

// The signal that asked to stop (SIGINT or SIGTERM), or 0.
int InterruptSignal();
// True once a stop was asked for: for loops that take a flag (RenderJobOptions).
const std::atomic<bool>& InterruptRequested();
// For tests: forget an earlier request.
void ClearInterrupt();

// Thrown by ThrowIfInterrupted(); the CLI prints it and exits 128 + signal.
class Interrupted : public std::runtime_error {
 public:
  explicit Interrupted(int signal);
  int signal() const { return signal_; }

 private:
  int signal_;
};

// Throws Interrupted when a stop was asked for. Cheap: one atomic load.
void ThrowIfInterrupted();

// The name of an interrupting signal: "SIGINT", "SIGTERM".
const char* SignalName(int signal);

}  // namespace dogwalk
