#include "dogwalk/common/atomic_file.h"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>

#include <fmt/format.h>

#include "dogwalk/common/diagnostic.h"

namespace dogwalk {

std::string TempPathBeside(const std::string& path) {
  static std::atomic<unsigned> counter{0};
  const std::filesystem::path p(path);
  const std::string name = fmt::format(".{}.tmp-{}-{}", p.filename().string(),
                                       static_cast<long>(getpid()), counter++);
  return (p.parent_path() / name).string();
}

void CommitTempFile(const std::string& temp_path, const std::string& path) {
  std::error_code ec;
  std::filesystem::rename(temp_path, path, ec);
  if (ec) {
    std::filesystem::remove(temp_path, ec);
    throw OutputError(fmt::format("{}: could not write the file: {}", path, ec.message()));
  }
}

AtomicTextFile::AtomicTextFile(std::string path)
    : path_(std::move(path)), temp_path_(TempPathBeside(path_)) {
  stream_.open(temp_path_, std::ios::binary | std::ios::trunc);
  if (!stream_) {
    throw OutputError(fmt::format("{}: could not create the file: {}", path_, std::strerror(errno)));
  }
}

AtomicTextFile::~AtomicTextFile() {
  if (!committed_) {
    stream_.close();
    std::error_code ec;
    std::filesystem::remove(temp_path_, ec);
  }
}

void AtomicTextFile::Commit() {
  stream_.flush();
  const bool ok = static_cast<bool>(stream_);
  stream_.close();
  if (!ok || stream_.fail()) {
    throw OutputError(fmt::format("{}: could not write the file (disk full?)", path_));
  }
  CommitTempFile(temp_path_, path_);
  committed_ = true;
}

}  // namespace dogwalk
