#include "dogwalk/common/text_file.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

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

std::string ReadTextFile(const std::string& path) {
  namespace fs = std::filesystem;
  if (path.empty()) {
    throw InputError({}, "the file name is empty, expected the path of a text file");
  }
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (ec || !fs::exists(status)) {
    throw InputError({path, 0, 0}, "no such file");
  }
  if (fs::is_directory(status)) {
    throw InputError({path, 0, 0}, "is a folder, expected a text file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError({path, 0, 0}, fmt::format("cannot open: {}", std::strerror(errno)));
  }
  const auto size = fs::file_size(path, ec);
  if (!ec && size > kMaxInputFileBytes) {
    throw InputError({path, 0, 0}, fmt::format("file is {} bytes, larger than the {} MiB limit",
                                               size, kMaxInputFileBytes >> 20));
  }
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) {
    throw InputError({path, 0, 0}, fmt::format("cannot read: {}", std::strerror(errno)));
  }
  std::string text = std::move(buffer).str();
  if (text.size() > kMaxInputFileBytes) {
    throw InputError({path, 0, 0}, fmt::format("file is larger than the {} MiB limit",
                                               kMaxInputFileBytes >> 20));
  }
  if (text.compare(0, 3, "\xEF\xBB\xBF") == 0) text.erase(0, 3);
  CheckIsText(text, path);
  return text;
}

}  // namespace dogwalk
