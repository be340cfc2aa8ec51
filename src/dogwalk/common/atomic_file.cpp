#include "dogwalk/common/atomic_file.h"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>

#include <fmt/format.h>

#include "dogwalk/common/diagnostic.h"

namespace dogwalk {

namespace {

// This machine's name as temporaries carry it.
const std::string& HostTag() {
  static const std::string tag = [] {
    char name[256] = {};
    if (gethostname(name, sizeof name - 1) != 0 || name[0] == '\0') return std::string("host");
    std::string t(name);
    for (char& c : t) {
      const bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                        c == '.' || c == '_';
      if (!keep) c = '_';
    }
    return t;
  }();
  return tag;
}

bool AllDigits(const std::string& s) {
  return !s.empty() && s.find_first_not_of("0123456789") == std::string::npos;
}

}  // namespace

std::string TempPathFor(const std::string& path) {
  static std::atomic<unsigned long long> counter{0};
  const std::filesystem::path p(path);
  const std::string name = fmt::format(".{}.tmp-{}-{}-{}", p.filename().string(), HostTag(),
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
  int removed = 0;
  for (const auto& [folder, names] : names_by_folder) {
    std::error_code ec;
    for (auto it = fs::directory_iterator(folder.empty() ? fs::path(".") : folder, ec);
         !ec && it != fs::directory_iterator(); it.increment(ec)) {
      const std::string entry = it->path().filename().string();
      // .<name>.tmp-<host>-<pid>-<n>, the host without '-'
      const size_t tmp = entry.rfind(".tmp-");
      if (entry.size() < 2 || entry[0] != '.' || tmp == std::string::npos || tmp < 1) continue;
      if (!names.count(entry.substr(1, tmp - 1))) continue;
      const std::string rest = entry.substr(tmp + 5);
      const size_t dash1 = rest.find('-');
      const size_t dash2 = dash1 == std::string::npos ? dash1 : rest.find('-', dash1 + 1);
      if (dash2 == std::string::npos || rest.substr(0, dash1) != HostTag() ||
          !AllDigits(rest.substr(dash1 + 1, dash2 - dash1 - 1)) || !AllDigits(rest.substr(dash2 + 1))) {
        continue;
      }
      const std::string pid_text = rest.substr(dash1 + 1, dash2 - dash1 - 1);
      const long pid = std::strtol(pid_text.c_str(), nullptr, 10);
      if (pid <= 0 || pid == static_cast<long>(getpid())) continue;
      if (kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;  // alive, or unknown
      std::error_code remove_ec;
      if (fs::remove(it->path(), remove_ec)) ++removed;
    }
  }
  return removed;
}

void WriteFileAtomically(std::span<const uint8_t> bytes, const std::string& temp_path,
                         const std::string& path) {
  auto fail = [&](int error) {
    ::unlink(temp_path.c_str());
    throw OutputError(fmt::format("cannot write {}: {}", path, std::strerror(error)));
  };
  const int fd = ::open(temp_path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) {
    const int error = errno;
    throw OutputError(fmt::format("cannot write {}: {}", path, std::strerror(error)));
  }
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int error = n < 0 ? errno : ENOSPC;
      ::close(fd);
      fail(error);
    }
    done += static_cast<size_t>(n);
  }
  if (::close(fd) != 0) fail(errno);
  if (::rename(temp_path.c_str(), path.c_str()) != 0) fail(errno);
}

AtomicTextFile::AtomicTextFile(std::string path)
    : path_(std::move(path)), temp_path_(TempPathFor(path_)) {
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
  if (std::rename(temp_path_.c_str(), path_.c_str()) != 0) {
    const int error = errno;
    std::error_code ec;
    std::filesystem::remove(temp_path_, ec);
    committed_ = true;  // nothing left to remove
    throw OutputError(fmt::format("{}: could not write the file: {}", path_, std::strerror(error)));
  }
  committed_ = true;
}

}  // namespace dogwalk
