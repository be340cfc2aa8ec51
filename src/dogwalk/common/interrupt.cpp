#include "dogwalk/common/interrupt.h"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <string>

namespace dogwalk {
namespace {

std::atomic<int> g_signal{0};
std::atomic<bool> g_requested{false};
std::atomic<int> g_depth{0};  // InterruptScopes alive

// Outside a scope nothing is half written: say so and end at once (only
// async-signal-safe calls). Inside one, record the request.
extern "C" void OnInterrupt(int sig) {
  if (g_depth.load(std::memory_order_relaxed) == 0) {
    static constexpr char kInt[] = "dogwalk: interrupted by SIGINT\n";
    static constexpr char kTerm[] = "dogwalk: interrupted by SIGTERM\n";
    const bool term = sig == SIGTERM;
    [[maybe_unused]] const ssize_t n =
        ::write(STDERR_FILENO, term ? kTerm : kInt, (term ? sizeof kTerm : sizeof kInt) - 1);
    ::_exit(128 + sig);
  }
  g_signal.store(sig, std::memory_order_relaxed);
  g_requested.store(true, std::memory_order_relaxed);
}

void Install(int sig) {
  struct sigaction old {};
  if (sigaction(sig, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) return;  // stays ignored
  struct sigaction action {};
  action.sa_handler = OnInterrupt;
  sigemptyset(&action.sa_mask);
  action.sa_flags = 0;  // no SA_RESTART: blocking calls return EINTR
  sigaction(sig, &action, nullptr);
}

}  // namespace

void InstallInterruptHandlers() {
  Install(SIGINT);
  Install(SIGTERM);
  signal(SIGXFSZ, SIG_IGN);
}

InterruptScope::InterruptScope() { g_depth.fetch_add(1); }
InterruptScope::~InterruptScope() { g_depth.fetch_sub(1); }

int InterruptSignal() { return g_signal.load(std::memory_order_relaxed); }
const std::atomic<bool>& InterruptRequested() { return g_requested; }
void ClearInterrupt() {
  g_signal.store(0);
  g_requested.store(false);
}

Interrupted::Interrupted(int signal)
    : std::runtime_error(std::string("interrupted by ") + SignalName(signal)), signal_(signal) {}

void ThrowIfInterrupted() {
  if (const int sig = InterruptSignal(); sig != 0) throw Interrupted(sig);
}

const char* SignalName(int signal) { return signal == SIGTERM ? "SIGTERM" : "SIGINT"; }

}  // namespace dogwalk
