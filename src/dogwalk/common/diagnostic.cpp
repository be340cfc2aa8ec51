#include "dogwalk/common/diagnostic.h"

#include <fmt/format.h>

namespace dogwalk {
namespace {

std::string JoinDiagnostics(const std::vector<Diagnostic>& diagnostics, size_t dropped) {
  std::string text;
  for (const Diagnostic& d : diagnostics) {
    if (!text.empty()) text += '\n';
    text += d.Format();
  }
  if (dropped > 0) text += fmt::format("\n... and {} more error(s) not shown", dropped);
  return text;
}

}  // namespace

std::string ShortenedWord(std::string_view text) {
  constexpr size_t kMaxShown = 40;
  if (text.size() <= kMaxShown) return std::string(text);
  size_t cut = kMaxShown;
  while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) --cut;
  return std::string(text.substr(0, cut)) + "...";
}

std::string Diagnostic::Format() const {
  std::string prefix = loc.file;
  if (loc.line > 0) {
    prefix += fmt::format(":{}", loc.line);
    if (loc.column > 0) prefix += fmt::format(":{}", loc.column);
  }
  return prefix.empty() ? message : prefix + ": " + message;
}

void DiagnosticList::Add(FileLoc loc, std::string message) {
  if (full()) {
    ++dropped_;
    return;
  }
  items_.push_back({std::move(loc), std::move(message)});
}

void DiagnosticList::ThrowIfAny() const {
  if (!items_.empty()) throw InputError(items_, dropped_);
}

InputError::InputError(std::vector<Diagnostic> diagnostics, size_t dropped)
    : std::runtime_error(JoinDiagnostics(diagnostics, dropped)),
      diagnostics_(std::move(diagnostics)) {}

InputError::InputError(FileLoc loc, std::string message)
    : InputError(std::vector<Diagnostic>{{std::move(loc), std::move(message)}}) {}

}  // namespace dogwalk
