#include "dogwalk/common/text_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include <fmt/format.h>

#include "dogwalk/common/diagnostic.h"

namespace dogwalk {
namespace {

// Length of the UTF-8 sequence starting at text[i], or 0 if it is malformed.
size_t Utf8SequenceLength(const std::string& text, size_t i) {
  const auto byte = [&](size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char c = byte(i);
  size_t len = 0;
  if (c < 0x80) return 1;
  if (c >= 0xC2 && c <= 0xDF) len = 2;
  else if (c >= 0xE0 && c <= 0xEF) len = 3;
  else if (c >= 0xF0 && c <= 0xF4) len = 4;
  else return 0;
  if (i + len > text.size()) return 0;
  for (size_t k = 1; k < len; ++k) {
    if ((byte(i + k) & 0xC0) != 0x80) return 0;
  }
  // Overlong forms, surrogates and code points above U+10FFFF.
  if (c == 0xE0 && byte(i + 1) < 0xA0) return 0;
  if (c == 0xED && byte(i + 1) > 0x9F) return 0;
  if (c == 0xF0 && byte(i + 1) < 0x90) return 0;
  if (c == 0xF4 && byte(i + 1) > 0x8F) return 0;
  return len;
}

// Line and column (1-based, counting UTF-8 sequences as one column where they
// are well formed) of byte `offset`.
FileLoc LocOfByte(const std::string& text, size_t offset, const std::string& path) {
  int line = 1;
  int column = 1;
  for (size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) {
      ++column;
    }
  }
  return {path, line, column};
}

}  // namespace

void CheckIsText(const std::string& text, const std::string& path) {
  // A NUL anywhere means binary (an image, an archive) even where bad UTF-8
  // comes first, so look for it before decoding.
  if (const size_t nul = text.find('\0'); nul != std::string::npos) {
    throw InputError(LocOfByte(text, nul, path),
                     "this is a binary file (it contains a NUL byte), expected a text file");
  }
  int line = 1;
  int column = 1;
  for (size_t i = 0; i < text.size();) {
    const size_t len = Utf8SequenceLength(text, i);
    if (len == 0) {
      throw InputError({path, line, column},
                       fmt::format("invalid UTF-8 byte 0x{:02X}, expected a UTF-8 text file",
                                   static_cast<unsigned char>(text[i])));
    }
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
    i += len;
  }
}

namespace {

// What a path is when it is not a regular file, for messages.
const char* KindOf(mode_t mode) {
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

[[noreturn]] void NotRegular(const std::string& path, mode_t mode) {
  throw InputError({path, 0, 0}, fmt::format("is {}, expected a regular text file", KindOf(mode)));
}

[[noreturn]] void TooLarge(const std::string& path, long long size) {
  throw InputError({path, 0, 0}, fmt::format("file is {} bytes, larger than the {} MiB limit",
                                             size, kMaxInputFileBytes >> 20));
}

struct Fd {
  int fd = -1;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

std::string ReadTextFile(const std::string& path) {
  if (path.empty()) {
    throw InputError({}, "the file name is empty, expected the path of a text file");
  }
  // stat first (following a symlink: a link to a text file is fine), so a
  // FIFO or a device is refused without being opened; open non-blocking, so
  // a FIFO swapped in after the stat cannot block either; fstat the open file
  // to close that race; then read at most one byte past the limit.
  struct stat st{};
  if (::stat(path.c_str(), &st) != 0) {
    if (errno == ENOENT || errno == ENOTDIR) throw InputError({path, 0, 0}, "no such file");
    throw InputError({path, 0, 0}, fmt::format("cannot read the file: {}", std::strerror(errno)));
  }
  if (S_ISDIR(st.st_mode)) throw InputError({path, 0, 0}, "is a folder, expected a text file");
  if (!S_ISREG(st.st_mode)) NotRegular(path, st.st_mode);
  Fd file;
  file.fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (file.fd < 0) {
    throw InputError({path, 0, 0}, fmt::format("cannot read the file: {}", std::strerror(errno)));
  }
  if (::fstat(file.fd, &st) != 0) {
    throw InputError({path, 0, 0}, fmt::format("cannot read the file: {}", std::strerror(errno)));
  }
  if (S_ISDIR(st.st_mode)) throw InputError({path, 0, 0}, "is a folder, expected a text file");
  if (!S_ISREG(st.st_mode)) NotRegular(path, st.st_mode);
  if (static_cast<unsigned long long>(st.st_size) > kMaxInputFileBytes) {
    TooLarge(path, static_cast<long long>(st.st_size));
  }
  std::string text;
  text.resize(static_cast<size_t>(st.st_size) + 1);
  size_t used = 0;
  for (;;) {
    if (used == text.size()) {
      if (used > kMaxInputFileBytes) {
        throw InputError({path, 0, 0}, fmt::format("file is larger than the {} MiB limit",
                                                   kMaxInputFileBytes >> 20));
      }
      // The file grew since fstat: read on, but never past the limit + 1.
      text.resize(std::min(kMaxInputFileBytes + 1, std::max<size_t>(used * 2, 4096)));
    }
    const ssize_t n = ::read(file.fd, text.data() + used, text.size() - used);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw InputError({path, 0, 0}, fmt::format("cannot read the file: {}", std::strerror(errno)));
    }
    if (n == 0) break;
    used += static_cast<size_t>(n);
  }
  if (used > kMaxInputFileBytes) {
    throw InputError({path, 0, 0},
                     fmt::format("file is larger than the {} MiB limit", kMaxInputFileBytes >> 20));
  }
  text.resize(used);
  if (text.compare(0, 3, "\xEF\xBB\xBF") == 0) text.erase(0, 3);
  CheckIsText(text, path);
  return text;
}

}  // namespace dogwalk
