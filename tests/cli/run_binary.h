// Runs a program (by default the built dogwalk) and captures its exit code,
// stdout and stderr separately, for CLI tests. Header-only: only *_test.cpp
// files are compiled into the test binary.
//
//   RunResult r = RunDogwalk({"check", "scenes/demo.txt"});
//   EXPECT_EQ(r.exit_code, 0); EXPECT_EQ(r.err, "");
//
// Both pipes are drained together with poll(), so a program that writes a lot
// to one stream while the other fills cannot deadlock. No shell is involved:
// arguments are passed verbatim. Tests run with the repo root as cwd.
#pragma once

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "test_util.h"

namespace dogwalk::testing {

struct RunResult {
  int exit_code = -1;  // the process's exit status, or 128 + signal if it was killed
  std::string out;     // everything written to stdout
  std::string err;     // everything written to stderr
};

struct RunOptions {
  std::optional<std::string> stdin_text;  // fed to stdin, then closed; default: /dev/null
  std::optional<std::string> cwd;         // working folder; default: the test's (repo root)
  std::vector<std::string> env;           // NAME=VALUE entries set over the inherited environment
};

// Runs `program` with `args` (argv[1..]). Throws std::runtime_error if it cannot start.
inline RunResult RunProgram(const std::string& program, const std::vector<std::string>& args,
                            const RunOptions& options = {}) {
  int out_pipe[2], err_pipe[2], in_pipe[2];
  if (pipe(out_pipe) != 0 || pipe(err_pipe) != 0 || pipe(in_pipe) != 0) {
    throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  }
  std::vector<std::string> argv_storage;
  argv_storage.push_back(program);
  argv_storage.insert(argv_storage.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_storage) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::vector<char*> envp;
  std::vector<std::string> env_storage = options.env;
  for (char** e = environ; *e != nullptr; ++e) {
    const std::string_view inherited(*e);
    bool overridden = false;
    for (const std::string& entry : env_storage) {
      const size_t eq = entry.find('=');
      overridden = overridden || inherited.substr(0, inherited.find('=')) == entry.substr(0, eq);
    }
    if (!overridden) envp.push_back(*e);
  }
  for (std::string& entry : env_storage) envp.push_back(entry.data());
  envp.push_back(nullptr);

  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
  if (pid == 0) {
    // Child: only async-signal-safe calls until exec.
    dup2(in_pipe[0], STDIN_FILENO);
    dup2(out_pipe[1], STDOUT_FILENO);
    dup2(err_pipe[1], STDERR_FILENO);
    for (int fd : {in_pipe[0], in_pipe[1], out_pipe[0], out_pipe[1], err_pipe[0], err_pipe[1]}) {
      close(fd);
    }
    if (options.cwd && chdir(options.cwd->c_str()) != 0) _exit(126);
    execve(program.c_str(), argv.data(), envp.data());
    const char message[] = "RunProgram: exec failed\n";
    (void)!write(STDERR_FILENO, message, sizeof message - 1);
    _exit(127);
  }
  close(in_pipe[0]);
  close(out_pipe[1]);
  close(err_pipe[1]);
  // stdin: write it all (small inputs in tests) then close, so the child sees EOF.
  if (options.stdin_text) {
    signal(SIGPIPE, SIG_IGN);  // a child that does not read stdin must not kill the test
    const std::string& text = *options.stdin_text;
    size_t written = 0;
    while (written < text.size()) {
      const ssize_t n = write(in_pipe[1], text.data() + written, text.size() - written);
      if (n <= 0) break;
      written += static_cast<size_t>(n);
    }
  }
  close(in_pipe[1]);

  RunResult result;
  pollfd fds[2] = {{out_pipe[0], POLLIN, 0}, {err_pipe[0], POLLIN, 0}};
  std::string* sinks[2] = {&result.out, &result.err};
  int open_count = 2;
  char buffer[65536];
  while (open_count > 0) {
    if (poll(fds, 2, -1) < 0) {
      if (errno == EINTR) continue;
      break;
    }
    for (int i = 0; i < 2; ++i) {
      if (fds[i].fd < 0 || !(fds[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      const ssize_t n = read(fds[i].fd, buffer, sizeof buffer);
      if (n > 0) {
        sinks[i]->append(buffer, static_cast<size_t>(n));
      } else if (n == 0 || errno != EINTR) {
        close(fds[i].fd);
        fds[i].fd = -1;
        --open_count;
      }
    }
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFEXITED(status)) {
    result.exit_code = WEXITSTATUS(status);
  } else if (WIFSIGNALED(status)) {
    result.exit_code = 128 + WTERMSIG(status);
  }
  return result;
}

// Starts dogwalk with `args` in `cwd`, stderr into the file `err_path` (read
// back, then removed), waits (at most 60 s) until `ready(pid)` holds, sends
// `sig` and waits for the exit. With `ignore_sigint` the child starts with
// SIGINT ignored, as nohup or a shell's background job leaves it; it is then
// expected to keep running, checked 300 ms later, and is sent SIGTERM.
struct Signalled {
  int exit_code = -1;  // 128 + signal if killed
  std::string err;
  bool ready = false;  // `ready` held in time (and, ignoring SIGINT, it kept running)
  double stop_s = 0;   // from the signal to the exit
};
inline Signalled RunAndSignal(const std::vector<std::string>& args, const std::string& cwd,
                              const std::string& err_path, const std::function<bool(pid_t)>& ready,
                              int sig, bool ignore_sigint = false) {
  using Clock = std::chrono::steady_clock;
  std::vector<std::string> all = {DOGWALK_BINARY};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    if (chdir(cwd.c_str()) != 0 || std::freopen(err_path.c_str(), "w", stderr) == nullptr) _exit(126);
    signal(SIGINT, ignore_sigint ? SIG_IGN : SIG_DFL);
    signal(SIGTERM, SIG_DFL);
    execv(argv[0], argv.data());
    _exit(127);
  }
  Signalled s;
  if (pid < 0) return s;
  const auto deadline = Clock::now() + std::chrono::seconds(60);
  while (!(s.ready = ready(pid)) && Clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  const auto sent = Clock::now();
  kill(pid, sig);
  int status = 0;
  if (ignore_sigint) {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    s.ready = s.ready && waitpid(pid, &status, WNOHANG) == 0;
    kill(pid, SIGTERM);
  }
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  s.stop_s = std::chrono::duration<double>(Clock::now() - sent).count();
  s.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  s.err = ReadAll(err_path);
  std::filesystem::remove(err_path);
  return s;
}

// Runs the dogwalk binary under test (DOGWALK_BINARY, set by CMake).
inline RunResult RunDogwalk(const std::vector<std::string>& args, const RunOptions& options = {}) {
  return RunProgram(DOGWALK_BINARY, args, options);
}

// Whether the program runs as root, which passes every permission check.
inline bool RunningAsRoot() { return geteuid() == 0; }

// Root reads and writes whatever a file's mode says because it holds
// CAP_DAC_OVERRIDE and CAP_DAC_READ_SEARCH. Without them the kernel checks the
// mode for uid 0 as for anyone, so a chmod refusal is real for root too: this
// runs dogwalk with both dropped from its bounding set (setpriv), and as
// another user it is RunDogwalk. FileModesUnenforceable() says why it cannot.
inline RunResult RunDogwalkUnderFileModes(const std::vector<std::string>& args) {
  if (!RunningAsRoot()) return RunDogwalk(args);
  std::vector<std::string> all = {"--bounding-set=-dac_override,-dac_read_search", "--", DOGWALK_BINARY};
  all.insert(all.end(), args.begin(), args.end());
  return RunProgram("/usr/bin/setpriv", all);
}

// "" when RunDogwalkUnderFileModes makes file modes bind; else why not.
inline std::string FileModesUnenforceable() {
  if (!RunningAsRoot()) return "";
  if (access("/usr/bin/setpriv", X_OK) != 0) return "running as root without /usr/bin/setpriv (util-linux)";
  const RunResult r = RunProgram("/usr/bin/setpriv", {"--bounding-set=-dac_override,-dac_read_search", "--", "/bin/true"});
  if (r.exit_code != 0) return "running as root, and setpriv cannot drop CAP_DAC_OVERRIDE: " + r.err;
  return "";
}

// Runs `script` with /bin/sh ("$1"... = `args`) in a private mount namespace,
// so what it mounts is seen by nobody else and vanishes with it: `unshare -m`
// as root, `unshare -rm` (a user namespace in which we are root) otherwise.
// Even root gets EROFS from a read-only bind mount, and a small tmpfs fills.
inline RunResult RunInPrivateMounts(const std::string& script, const std::vector<std::string>& args) {
  std::vector<std::string> all = {RunningAsRoot() ? "-m" : "-rm", "/bin/sh", "-c", script, "sh"};
  all.insert(all.end(), args.begin(), args.end());
  return RunProgram("/usr/bin/unshare", all);
}

// "" when RunInPrivateMounts can mount; else why not (no unshare, user
// namespaces disabled, no CAP_SYS_ADMIN in a container).
inline std::string PrivateMountsUnavailable() {
  if (access("/usr/bin/unshare", X_OK) != 0) return "no /usr/bin/unshare (util-linux)";
  const RunResult r = RunInPrivateMounts("mount -t tmpfs -o size=4k tmpfs /mnt", {});
  if (r.exit_code != 0) {
    return std::string(RunningAsRoot() ? "unshare -m" : "unshare -rm (user namespaces)") +
           " cannot mount here: " + r.err;
  }
  return "";
}

}  // namespace dogwalk::testing
