// User-facing errors: a position in an input file and a message, printed as
// `path:line:col: message`. Parsers collect several before they give up.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace dogwalk {

// A position in a user's file. line and column are 1-based; 0 means "unknown"
// (a whole-file problem such as a missing file has neither).
struct FileLoc {
  std::string file;
  int line = 0;
  int column = 0;
};

struct Diagnostic {
  FileLoc loc;
  std::string message;  // what is wrong and what was expected, no trailing period

  // `file:line:col: message`, leaving out the parts of loc that are unknown.
  std::string Format() const;
};

// A word of the user's input as quoted in a message: at most 40 bytes (cut on
// a UTF-8 code point boundary), then "..." - a message never echoes a line.
std::string ShortenedWord(std::string_view text);

// The most diagnostics one input reports before it stops reading.
inline constexpr size_t kMaxDiagnostics = 20;

// Collects diagnostics; Throw() raises them all as one InputError.
class DiagnosticList {
 public:
  void Add(FileLoc loc, std::string message);
  bool empty() const { return items_.empty(); }
  bool full() const { return items_.size() >= kMaxDiagnostics; }
  size_t size() const { return items_.size(); }
  const std::vector<Diagnostic>& items() const { return items_; }
  // Throws InputError if any diagnostic was added.
  void ThrowIfAny() const;

 private:
  std::vector<Diagnostic> items_;
  size_t dropped_ = 0;
};

// A problem with the user's input (bad script, missing file, bad option).
// what() is every diagnostic formatted, one per line.
class InputError : public std::runtime_error {
 public:
  explicit InputError(std::vector<Diagnostic> diagnostics, size_t dropped = 0);
  InputError(FileLoc loc, std::string message);
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

 private:
  std::vector<Diagnostic> diagnostics_;
};

// A failure writing output (unwritable folder, full disk). Exit code 3.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace dogwalk
