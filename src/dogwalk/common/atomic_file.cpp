#include "dogwalk/common/atomic_file.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/random.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>

#include <fmt/format.h>

#include "dogwalk/common/check.h"
#include "dogwalk/common/diagnostic.h"
#include "dogwalk/common/interrupt.h"

namespace dogwalk {

namespace {

std::string ReadFirstLine(const char* path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  return line;
}

uint32_t Fnv1a(std::string_view text) {
  uint32_t hash = 2166136261u;
  for (unsigned char c : text) hash = (hash ^ c) * 16777619u;
  return hash;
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
    return fmt::format("{}.{:08x}", host, Fnv1a(identity));
  }();
  return tag;
}

// 64 unguessable bits: the kernel's random pool, or (where getrandom is not
// there) the clock mixed with a counter, which is still unique per process.
uint64_t RandomBits() {
  uint64_t bits = 0;
  if (getrandom(&bits, sizeof bits, GRND_NONBLOCK) == static_cast<ssize_t>(sizeof bits)) return bits;
  static std::atomic<uint64_t> counter{0};
  const uint64_t now = static_cast<uint64_t>(
      std::chrono::steady_clock::now().time_since_epoch().count());
  return (now * 0x9E3779B97F4A7C15ull) ^ (counter.fetch_add(1) << 1) ^ static_cast<uint64_t>(getpid());
}

// ".tmp-<machine>-<pid>-<16 hex>": the longest suffix a temporary adds.
size_t TempSuffixBytes() {
  return 5 + MachineTag().size() + 1 + 10 + 1 + 16;  // pids have at most 10 digits
}

[[noreturn]] void RefuseExisting(const std::string& path) {
  throw OutputError(fmt::format("{} already exists; pass --overwrite to replace it", path));
}

[[noreturn]] void Refuse(const std::string& name, const std::string& why) {
  throw OutputError(fmt::format("cannot write {}: {}", name, why));
}

// Throws OutputError "cannot write <path>: <why>" after removing the temporary.
[[noreturn]] void Fail(const std::string& temp_path, const std::string& name, const std::string& why) {
  if (!temp_path.empty()) ::unlink(temp_path.c_str());
  Refuse(name, why);
}

bool AllDigits(std::string_view s) {
  return !s.empty() && s.find_first_not_of("0123456789") == std::string::npos;
}
bool AllHex(std::string_view s) {
  return !s.empty() && s.find_first_not_of("0123456789abcdef") == std::string::npos;
}

// The descriptor a path names when it names one: "-" and /dev/stdout are 1,
// /dev/stderr 2, /dev/fd/N and /proc/self/fd/N are N. Writing to the
// descriptor itself keeps the shell's redirection (its offset, O_APPEND)
// instead of opening the file it points at anew.
std::optional<int> DescriptorOf(const std::string& path) {
  if (path == "-" || path == "/dev/stdout") return 1;
  if (path == "/dev/stderr") return 2;
  for (std::string_view prefix : {"/dev/fd/", "/proc/self/fd/"}) {
    if (path.size() > prefix.size() && path.compare(0, prefix.size(), prefix) == 0 &&
        AllDigits(std::string_view(path).substr(prefix.size())) && path.size() - prefix.size() < 8) {
      return std::atoi(path.c_str() + prefix.size());
    }
  }
  return std::nullopt;
}

const char* KindName(mode_t mode) {
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

// Refuses a target that is the same file as one of the inputs.
void CheckNotAnInput(const std::string& name, const struct stat& target, const OutputRules& rules) {
  for (const std::string& input : rules.inputs) {
    struct stat in {};
    if (::stat(input.c_str(), &in) == 0 && in.st_dev == target.st_dev && in.st_ino == target.st_ino) {
      Refuse(name, fmt::format("it is the input {}; choose another output file", input));
    }
  }
}

// pwrite()s (or, for a stream, write()s) all of [data, data + size) at
// offset; false with errno set on failure.
bool WriteAll(int fd, bool stream, const uint8_t* data, size_t size, uint64_t offset) {
  while (size > 0) {
    const ssize_t n = stream ? ::write(fd, data, size)
                             : ::pwrite(fd, data, size, static_cast<off_t>(offset));
    if (n < 0 && errno == EINTR && InterruptSignal() == 0) continue;
    if (n <= 0) {
      if (n == 0) errno = ENOSPC;
      return false;
    }
    data += n, size -= static_cast<size_t>(n), offset += static_cast<uint64_t>(n);
  }
  return true;
}

}  // namespace

std::string TempStem(std::string_view file_name) {
  const size_t room = NAME_MAX - 1 - TempSuffixBytes();  // 1: the leading '.'
  if (file_name.size() <= room) return std::string(file_name);
  // Cut at a UTF-8 boundary, then the hash keeps long names apart.
  size_t cut = room - 9;
  while (cut > 0 && (static_cast<unsigned char>(file_name[cut]) & 0xC0) == 0x80) --cut;
  return fmt::format("{}~{:08x}", file_name.substr(0, cut), Fnv1a(file_name));
}

std::string TempPathFor(const std::string& path) {
  const std::filesystem::path p(path);
  const std::string name = fmt::format(".{}.tmp-{}-{}-{:016x}", TempStem(p.filename().string()),
                                       MachineTag(), static_cast<long>(getpid()), RandomBits());
  return (p.parent_path() / name).string();
}

bool CheckOutputPath(const std::string& path, const OutputRules& rules) {
  if (path.empty()) Refuse("''", "the path is empty");
  if (const std::optional<int> fd = DescriptorOf(path)) {
    const std::string name = path == "-" ? "standard output" : path;
    struct stat st {};
    if (::fstat(*fd, &st) != 0) Refuse(name, fmt::format("descriptor {} is not open", *fd));
    if (!rules.streams) Refuse(name, "it is a stream, expected a file");
    CheckNotAnInput(name, st, rules);
    return true;
  }
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0) {
    if (errno == ENOENT) return false;  // a new file; its folder is checked when it is made
    Refuse(path, std::strerror(errno));
  }
  if (S_ISLNK(st.st_mode)) {
    struct stat target {};
    if (::stat(path.c_str(), &target) == 0) {
      if (!S_ISREG(target.st_mode) &&
          !(rules.streams && (S_ISCHR(target.st_mode) || S_ISFIFO(target.st_mode)))) {
        Refuse(path, fmt::format("it is a link to {}, expected a regular file",
                                 KindName(target.st_mode)));
      }
      CheckNotAnInput(path, target, rules);
      if (!S_ISREG(target.st_mode)) return true;  // a link to /dev/null and the like
    }
    // A link to a file, or a dangling one: replaced like a file, never followed.
  } else if (S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode)) {
    if (!rules.streams) Refuse(path, fmt::format("it is {}, expected a regular file", KindName(st.st_mode)));
    return true;
  } else if (!S_ISREG(st.st_mode)) {
    Refuse(path, fmt::format("it is {}, expected a regular file", KindName(st.st_mode)));
  } else {
    CheckNotAnInput(path, st, rules);
  }
  if (!rules.overwrite) {
    RefuseExisting(path);
  }
  return false;
}

int RemoveStaleTemporaries(const std::string& folder,
                           const std::function<bool(std::string_view stem)>& is_ours) {
  namespace fs = std::filesystem;
  const std::string token = ".tmp-" + MachineTag() + "-";
  int removed = 0;
  std::error_code ec;
  for (auto it = fs::directory_iterator(folder.empty() ? fs::path(".") : fs::path(folder), ec);
       !ec && it != fs::directory_iterator(); it.increment(ec)) {
    const std::string entry = it->path().filename().string();
    // .<stem>.tmp-<machine>-<pid>-<hex>; <machine> has no '-'.
    const size_t tmp = entry.rfind(token);
    if (entry.size() < 2 || entry[0] != '.' || tmp == std::string::npos || tmp < 1) continue;
    const std::string_view rest = std::string_view(entry).substr(tmp + token.size());
    const size_t dash = rest.find('-');
    if (dash == std::string::npos || !AllDigits(rest.substr(0, dash)) ||
        !AllHex(rest.substr(dash + 1))) {
      continue;
    }
    if (!is_ours(std::string_view(entry).substr(1, tmp - 1))) continue;
    const long pid = std::strtol(std::string(rest.substr(0, dash)).c_str(), nullptr, 10);
    if (pid <= 0) continue;
    // Alive (or not ours to judge): keep. This process has written none yet.
    if (pid != static_cast<long>(getpid()) &&
        (kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH)) {
      continue;
    }
    std::error_code type_ec;
    if (!it->is_regular_file(type_ec) || it->is_symlink(type_ec)) continue;
    std::error_code remove_ec;
    if (fs::remove(it->path(), remove_ec)) ++removed;
  }
  return removed;
}

AtomicFile::AtomicFile(std::string path, const OutputRules& rules)
    : path_(std::move(path)), name_(path_ == "-" ? "standard output" : path_) {
  const bool stream = CheckOutputPath(path_, rules);
  replace_ = rules.overwrite;
  buffer_.reserve(kBufferBytes);  // before the file exists: nothing to leak if this throws
  if (stream) {
    if (const std::optional<int> fd = DescriptorOf(path_)) {
      fd_ = ::fcntl(*fd, F_DUPFD_CLOEXEC, 3);
    } else {
      do {  // a FIFO waits for its reader; SIGINT or SIGTERM end the wait
        fd_ = ::open(path_.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC);
      } while (fd_ < 0 && errno == EINTR && InterruptSignal() == 0);
      ThrowIfInterrupted();
    }
  } else {
    for (int attempt = 0; attempt < 100; ++attempt) {
      temp_path_ = TempPathFor(path_);
      fd_ = ::open(temp_path_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
      if (fd_ >= 0 || errno != EEXIST) break;  // a taken name is someone else's: take another
    }
  }
  if (fd_ < 0) {
    done_ = true;
    Refuse(name_, std::strerror(errno));
  }
}

AtomicFile::~AtomicFile() {
  if (done_) return;
  ::close(fd_);
  if (!temp_path_.empty()) ::unlink(temp_path_.c_str());
}

void AtomicFile::WriteAt(const void* data, size_t size, uint64_t offset) {
  DOGWALK_CHECK(!done_);
  if (error_ != 0 || size == 0) return;
  const uint8_t* p = static_cast<const uint8_t*>(data);
  if (offset < flushed_) {  // the part already in the file
    if (temp_path_.empty()) {
      error_ = ESPIPE;  // a stream cannot take it back
      return;
    }
    const size_t n = static_cast<size_t>(std::min<uint64_t>(size, flushed_ - offset));
    if (!WriteAll(fd_, false, p, n, offset)) {
      error_ = errno;
      return;
    }
    p += n, size -= n, offset += n;
    if (size == 0) return;
  }
  const size_t at = static_cast<size_t>(offset - flushed_);
  if (at == buffer_.size() && at + size >= kBufferBytes) {
    // An append that fills the buffer: what is buffered, then the data
    // itself, without copying it (an uncompressed EXR's rows are megabytes).
    if (!Flush()) return;
    if (!WriteAll(fd_, temp_path_.empty(), p, size, flushed_)) {
      error_ = errno;
      return;
    }
    flushed_ += size;
    size_ = flushed_;
    return;
  }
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
  if (error_ == 0 && !WriteAll(fd_, temp_path_.empty(), buffer_.data(), buffer_.size(), flushed_)) {
    error_ = errno;
  }
  flushed_ += buffer_.size();
  buffer_.clear();
  return error_ == 0;
}

void AtomicFile::Commit() {
  DOGWALK_CHECK(!done_);
  Flush();
  if (::close(fd_) != 0 && error_ == 0) error_ = errno;
  done_ = true;
  if (error_ != 0) Fail(temp_path_, name_, std::strerror(error_));
  if (temp_path_.empty()) return;
  if (replace_) {
    if (::rename(temp_path_.c_str(), path_.c_str()) != 0) Fail(temp_path_, name_, std::strerror(errno));
    return;
  }
  // Not to replace: a file that appeared since the constructor looked (another
  // process writing the same name) is kept. renameat2 refuses atomically; where
  // the file system lacks it, link() does the same.
  int rc = ::renameat2(AT_FDCWD, temp_path_.c_str(), AT_FDCWD, path_.c_str(), RENAME_NOREPLACE);
  if (rc != 0 && errno == EINVAL) {
    rc = ::link(temp_path_.c_str(), path_.c_str());
    if (rc == 0) ::unlink(temp_path_.c_str());
  }
  if (rc != 0) {
    const int error = errno;
    ::unlink(temp_path_.c_str());
    if (error == EEXIST) {
      RefuseExisting(path_);
    }
    Refuse(name_, std::strerror(error));
  }
}

AtomicTextFile::Buffer::Buffer(AtomicFile& file) : file_(file), bytes_(64 * 1024) {
  setp(bytes_.data(), bytes_.data() + bytes_.size());
}

AtomicTextFile::Buffer::int_type AtomicTextFile::Buffer::overflow(int_type c) {
  sync();
  if (!traits_type::eq_int_type(c, traits_type::eof())) {
    *pptr() = traits_type::to_char_type(c);
    pbump(1);
  }
  return traits_type::not_eof(c);
}

int AtomicTextFile::Buffer::sync() {
  const size_t n = static_cast<size_t>(pptr() - pbase());
  file_.Append({reinterpret_cast<const uint8_t*>(pbase()), n});
  setp(bytes_.data(), bytes_.data() + bytes_.size());
  return 0;
}

namespace {

// Clears this machine's dead temporaries of `path` before a new one is made.
const std::string& WithoutStaleTemporaries(const std::string& path) {
  if (!DescriptorOf(path)) {
    const std::filesystem::path p(path);
    const std::string stem = TempStem(p.filename().string());
    RemoveStaleTemporaries(p.parent_path().string(),
                           [&stem](std::string_view s) { return s == stem; });
  }
  return path;
}

}  // namespace

AtomicTextFile::AtomicTextFile(std::string path, const OutputRules& rules)
    : file_(WithoutStaleTemporaries(path), rules), buffer_(file_), stream_(&buffer_) {}

AtomicTextFile::~AtomicTextFile() = default;  // file_ removes the temporary

void AtomicTextFile::Commit() {
  stream_.flush();
  file_.Commit();
}

}  // namespace dogwalk
