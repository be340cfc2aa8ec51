#include "dogwalk/common/atomic_file.h"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include <fmt/format.h>

#include "dogwalk/common/check.h"
#include "dogwalk/common/diagnostic.h"

namespace dogwalk {

namespace {

std::string ReadFirstLine(const char* path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  return line;
}

// This machine as temporaries name it: the host name and a hash of what
// tells machines and pid namespaces apart (TempPathFor in the header).
const std::string& MachineTag() {
  static const std::string tag = [] {
    char name[256] = {};
    std::string host = gethostname(name, sizeof name - 1) == 0 && name[0] != '\0' ? name : "host";
    if (host.size() > 24) host.resize(24);
    for (char& c : host) {
      const bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                        c == '.' || c == '_';
      if (!keep) c = '_';
    }
    char pid_ns[64] = {};
    const ssize_t n = readlink("/proc/self/ns/pid", pid_ns, sizeof pid_ns - 1);
    const std::string identity = ReadFirstLine("/proc/sys/kernel/random/boot_id") + "/" +
                                 (n > 0 ? std::string(pid_ns, static_cast<size_t>(n)) : "");
    uint32_t hash = 2166136261u;  // FNV-1a
    for (unsigned char c : identity) hash = (hash ^ c) * 16777619u;
    return fmt::format("{}.{:08x}", host, hash);
  }();
  return tag;
}

// Throws OutputError "cannot write <path>: <why>" after removing the temporary.
[[noreturn]] void Fail(const std::string& temp_path, const std::string& path, const std::string& why) {
  ::unlink(temp_path.c_str());
  throw OutputError(fmt::format("cannot write {}: {}", path, why));
}

// Renames a complete temporary over path, or removes it and throws.
void RenameIntoPlace(const std::string& temp_path, const std::string& path) {
  if (::rename(temp_path.c_str(), path.c_str()) != 0) Fail(temp_path, path, std::strerror(errno));
}

bool AllDigits(const std::string& s) {
  return !s.empty() && s.find_first_not_of("0123456789") == std::string::npos;
}

}  // namespace

std::string TempPathFor(const std::string& path) {
  static std::atomic<unsigned long long> counter{0};
  const std::filesystem::path p(path);
  const std::string name = fmt::format(".{}.tmp-{}-{}-{}", p.filename().string(), MachineTag(),
                                       static_cast<long>(getpid()), counter.fetch_add(1));
  return (p.parent_path() / name).string();
}

int RemoveStaleTemporaries(const std::vector<std::string>& paths) {
  namespace fs = std::filesystem;
  std::map<fs::path, std::set<std::string>> names_by_folder;
  for (const std::string& path : paths) {
    const fs::path p(path);
    names_by_folder[p.parent_path()].insert(p.filename().string());
  }
  const std::string token = ".tmp-" + MachineTag() + "-";
  int removed = 0;
  for (const auto& [folder, names] : names_by_folder) {
    std::error_code ec;
    for (auto it = fs::directory_iterator(folder.empty() ? fs::path(".") : folder, ec);
         !ec && it != fs::directory_iterator(); it.increment(ec)) {
      const std::string entry = it->path().filename().string();
      // .<name>.tmp-<machine>-<pid>-<n>; <machine> has no '-'.
      const size_t tmp = entry.rfind(token);
      if (entry.size() < 2 || entry[0] != '.' || tmp == std::string::npos || tmp < 1) continue;
      if (!names.count(entry.substr(1, tmp - 1))) continue;
      const std::string rest = entry.substr(tmp + token.size());
      const size_t dash = rest.find('-');
      if (dash == std::string::npos || !AllDigits(rest.substr(0, dash)) ||
          !AllDigits(rest.substr(dash + 1))) {
        continue;
      }
      const long pid = std::strtol(rest.substr(0, dash).c_str(), nullptr, 10);
      if (pid <= 0) continue;
      // Alive (or not ours to judge): keep. This process has written none yet.
      if (pid != static_cast<long>(getpid()) &&
          (kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH)) {
        continue;
      }
      std::error_code remove_ec;
      if (fs::remove(it->path(), remove_ec)) ++removed;
    }
  }
  return removed;
}

namespace {

// pwrite()s all of [data, data + size) at offset; false with errno set on failure.
bool WriteAllAt(int fd, const uint8_t* data, size_t size, uint64_t offset) {
  while (size > 0) {
    const ssize_t n = ::pwrite(fd, data, size, static_cast<off_t>(offset));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      if (n == 0) errno = ENOSPC;
      return false;
    }
    data += n, size -= static_cast<size_t>(n), offset += static_cast<uint64_t>(n);
  }
  return true;
}

}  // namespace

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)), temp_path_(TempPathFor(path_)) {
  buffer_.reserve(kBufferBytes);  // before the file exists: nothing to leak if this throws
  for (int attempt = 0; attempt < 100; ++attempt) {
    fd_ = ::open(temp_path_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd_ >= 0 || errno != EEXIST) break;
    temp_path_ = TempPathFor(path_);  // someone's leftover has this name: not ours to touch
  }
  if (fd_ < 0) {
    done_ = true;
    throw OutputError(fmt::format("cannot write {}: {}", path_, std::strerror(errno)));
  }
}

AtomicFile::~AtomicFile() {
  if (done_) return;
  ::close(fd_);
  ::unlink(temp_path_.c_str());
}

void AtomicFile::WriteAt(const void* data, size_t size, uint64_t offset) {
  DOGWALK_CHECK(!done_);
  if (error_ != 0 || size == 0) return;
  const uint8_t* p = static_cast<const uint8_t*>(data);
  if (offset < flushed_) {  // the part already in the file
    const size_t n = static_cast<size_t>(std::min<uint64_t>(size, flushed_ - offset));
    if (!WriteAllAt(fd_, p, n, offset)) {
      error_ = errno;
      return;
    }
    p += n, size -= n, offset += n;
    if (size == 0) return;
  }
  const size_t at = static_cast<size_t>(offset - flushed_);
  if (at + size > buffer_.size()) {
    try {
      buffer_.resize(at + size);  // zeros in a gap (encoders leave none, or small ones)
    } catch (const std::bad_alloc&) {
      error_ = ENOMEM;  // no exception may cross the encoder's C code
      return;
    }
  }
  std::memcpy(buffer_.data() + at, p, size);
  size_ = flushed_ + buffer_.size();
  if (buffer_.size() >= kBufferBytes) Flush();
}

bool AtomicFile::Flush() {
  if (error_ == 0 && !WriteAllAt(fd_, buffer_.data(), buffer_.size(), flushed_)) error_ = errno;
  flushed_ += buffer_.size();
  buffer_.clear();
  return error_ == 0;
}

void AtomicFile::Commit() {
  DOGWALK_CHECK(!done_);
  Flush();
  if (::close(fd_) != 0 && error_ == 0) error_ = errno;
  done_ = true;
  if (error_ != 0) Fail(temp_path_, path_, std::strerror(error_));
  RenameIntoPlace(temp_path_, path_);
}

AtomicTextFile::AtomicTextFile(std::string path)
    : path_(std::move(path)), temp_path_(TempPathFor(path_)) {
  stream_.open(temp_path_, std::ios::binary | std::ios::trunc);
  if (!stream_) {
    throw OutputError(fmt::format("cannot write {}: {}", path_, std::strerror(errno)));
  }
}

AtomicTextFile::~AtomicTextFile() {
  if (!committed_) {
    stream_.close();
    ::unlink(temp_path_.c_str());
  }
}

void AtomicTextFile::Commit() {
  stream_.flush();
  const bool ok = static_cast<bool>(stream_);
  stream_.close();
  committed_ = true;  // from here the temporary is renamed or removed below
  if (!ok || stream_.fail()) Fail(temp_path_, path_, "the write failed (disk full?)");
  RenameIntoPlace(temp_path_, path_);
}

}  // namespace dogwalk
