// Reading users' text files. Every failure is an InputError naming the path.
#pragma once

#include <string>

namespace dogwalk {

// Largest input file accepted, in bytes (a million keyframes fit easily).
inline constexpr size_t kMaxInputFileBytes = 256u << 20;

// Reads a whole text file. Refuses (InputError naming `path`) a missing file,
// a folder, anything but a regular file (a FIFO, a device, a socket: checked
// before opening and again on the open file, never blocking; a symlink to a
// regular file is followed), an unreadable file, one larger than
// kMaxInputFileBytes (also if it grows while read: never more is read), one
// that holds NUL bytes (binary) or is not valid UTF-8 (line and column given).
// A UTF-8 byte-order mark is dropped; CRLF is left to the parsers.
std::string ReadTextFile(const std::string& path);

// Checks that `text` (read from `path`) is text: no NUL bytes, valid UTF-8.
// Throws InputError at the first offending byte's line and column.
void CheckIsText(const std::string& text, const std::string& path);

}  // namespace dogwalk
