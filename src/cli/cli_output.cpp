#include "cli/cli_output.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <vector>

#include "dogwalk/app/animation.h"
#include "dogwalk/common/check.h"
#include "dogwalk/common/diagnostic.h"

namespace dogwalk {

void PrintStderr(std::string_view text) noexcept {
  std::fwrite(text.data(), 1, text.size(), stderr);
  std::fflush(stderr);
  std::clearerr(stderr);
}

void EnsureStandardDescriptors() noexcept {
  for (int fd = 0; fd <= 2; ++fd) {
    if (::fcntl(fd, F_GETFD) != -1 || errno != EBADF) continue;
    const int null_fd = ::open("/dev/null", fd == 0 ? O_RDONLY : O_WRONLY);
    if (null_fd >= 0 && null_fd != fd) {  // open() takes the lowest free descriptor
      ::dup2(null_fd, fd);
      ::close(null_fd);
    }
  }
}

void AddOutputOptions(CLI::App* cmd, OutputArgs& args, const std::string& what) {
  cmd->add_option("-o,--output", args.path,
                  what + "; '-' for standard output. An existing file is refused unless "
                         "--overwrite is given")
      ->required();
  cmd->add_flag("--overwrite", args.overwrite, "Replace the output file if it exists");
}

OutputRules RulesFor(const OutputArgs& args, const Animation& animation) {
  if (args.path.empty()) {
    throw InputError(FileLoc{"--output"},
                     "the path is empty; expected a file name, or '-' for standard output");
  }
  return OutputRules{.overwrite = args.overwrite, .streams = true, .inputs = animation.InputPaths()};
}

void AddCameraOption(CLI::App* cmd, std::optional<std::string>& camera, const std::string& help) {
  std::vector<std::string> names;
  for (int k = 0; k < kCameraKindCount; ++k) {
    names.emplace_back(CameraName(static_cast<CameraKind>(k)));
  }
  cmd->add_option("--camera", camera, help)->check(CLI::IsMember(names));
}

CameraKind CameraOf(const std::string& name) {
  CameraKind kind;
  DOGWALK_CHECK(CameraKindFromName(name, &kind));
  return kind;
}

}  // namespace dogwalk
