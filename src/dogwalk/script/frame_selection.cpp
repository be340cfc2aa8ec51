#include "dogwalk/script/frame_selection.h"

#include <algorithm>

#include <fmt/format.h>

#include "dogwalk/common/check.h"
#include "dogwalk/common/diagnostic.h"

namespace dogwalk {
namespace {

constexpr const char* kOptionName = "--frames";
// Larger numbers are refused before they could overflow.
constexpr long long kMaxFrameNumber = 1'000'000'000'000'000'000LL;

bool IsBlank(char c) { return c == ' ' || c == '\t'; }
bool IsDigit(char c) { return c >= '0' && c <= '9'; }

class SelectionParser {
 public:
  SelectionParser(std::string_view spec, long long frame_count)
      : spec_(spec), frame_count_(frame_count), chosen_(static_cast<size_t>(frame_count)) {}

  std::vector<long long> Run() {
    SkipBlanks();
    if (pos_ >= spec_.size()) {
      Error(pos_, "expected frames such as '0-99', '0-99x10' or '0,5,9', got nothing");
      errors_.ThrowIfAny();
    }
    for (;;) {
      if (!Item()) SkipToComma();
      SkipBlanks();
      if (pos_ >= spec_.size()) break;
      if (spec_[pos_] != ',') {
        Error(pos_, "expected ',' or the end after a frame range, got '{}'", WordAt(pos_));
        SkipToComma();
        if (pos_ >= spec_.size()) break;
      }
      ++pos_;  // the comma
      SkipBlanks();
    }
    errors_.ThrowIfAny();
    std::vector<long long> frames;
    frames.reserve(static_cast<size_t>(count_));
    for (long long f = 0; f < frame_count_; ++f) {
      if (chosen_[static_cast<size_t>(f)]) frames.push_back(f);
    }
    return frames;
  }

 private:
  // One N, A-B, A-BxS or A-B:S. Returns false after reporting a problem.
  bool Item() {
    const size_t start = pos_;
    long long first = 0;
    if (!Number(&first)) return false;
    long long last = first;
    long long step = 1;
    const bool is_range = pos_ < spec_.size() && spec_[pos_] == '-';
    if (is_range) {
      ++pos_;
      if (!Number(&last)) return false;
      if (pos_ < spec_.size() && (spec_[pos_] == 'x' || spec_[pos_] == ':')) {
        const char separator = spec_[pos_];
        ++pos_;
        const size_t step_pos = pos_;
        if (pos_ >= spec_.size() || !IsDigit(spec_[pos_])) {
          Error(pos_, "expected a step after '{}', got {}", separator, Got(pos_));
          return false;
        }
        if (!Number(&step)) return false;
        if (step < 1) {
          Error(step_pos, "step must be a whole number of at least 1, got '{}'", step);
          return false;
        }
      }
    }
    if (pos_ < spec_.size() && !IsBlank(spec_[pos_]) && spec_[pos_] != ',') {
      Error(pos_, "expected ',' or the end after a frame range, got '{}'", WordAt(pos_));
      return false;
    }
    const long long last_frame = frame_count_ - 1;
    if (!is_range && first > last_frame) {
      Error(start, "frame {} is past the last frame {} (the script has {} frames, numbered from 0)",
            first, last_frame, frame_count_);
      return false;
    }
    if (last < first) {
      Error(start, "range {}-{} is reversed, expected FIRST-LAST with FIRST <= LAST", first, last);
      return false;
    }
    if (first > last_frame) {
      Error(start,
            "range {}-{} starts past the last frame {} (the script has {} frames, numbered from 0)",
            first, last, last_frame, frame_count_);
      return false;
    }
    last = std::min(last, last_frame);  // farms chunk by a fixed size: cut the overshoot
    for (long long f = first; f <= last; f += step) {
      auto bit = chosen_[static_cast<size_t>(f)];
      if (!bit) {
        bit = true;
        ++count_;
      }
      if (last - f < step) break;  // no overflow past last
    }
    return true;
  }

  bool Number(long long* value) {
    const size_t start = pos_;
    if (pos_ >= spec_.size() || !IsDigit(spec_[pos_])) {
      Error(pos_, "expected a frame number (0 or more), got {}", Got(pos_));
      return false;
    }
    long long v = 0;
    bool too_large = false;
    while (pos_ < spec_.size() && IsDigit(spec_[pos_])) {
      const int digit = spec_[pos_] - '0';
      if (too_large || v > (kMaxFrameNumber - digit) / 10) {
        too_large = true;
      } else {
        v = v * 10 + digit;
      }
      ++pos_;
    }
    if (too_large) {
      Error(start, "number '{}' is too large", spec_.substr(start, pos_ - start));
      return false;
    }
    *value = v;
    return true;
  }

  // The text at pos up to the next blank or comma, for messages.
  std::string_view WordAt(size_t pos) const {
    size_t end = pos;
    while (end < spec_.size() && !IsBlank(spec_[end]) && spec_[end] != ',') ++end;
    if (end == pos && pos < spec_.size()) end = pos + 1;  // a lone ',' or blank
    return spec_.substr(pos, std::min<size_t>(end - pos, 40));
  }
  std::string Got(size_t pos) const {
    if (pos >= spec_.size()) return "the end";
    return fmt::format("'{}'", WordAt(pos));
  }

  void SkipBlanks() {
    while (pos_ < spec_.size() && IsBlank(spec_[pos_])) ++pos_;
  }
  void SkipToComma() {
    while (pos_ < spec_.size() && spec_[pos_] != ',') ++pos_;
  }

  template <typename... Args>
  void Error(size_t pos, fmt::format_string<Args...> format, Args&&... args) {
    errors_.Add({kOptionName, 1, static_cast<int>(pos) + 1},
                fmt::format(format, std::forward<Args>(args)...));
  }

  std::string_view spec_;
  long long frame_count_;
  std::vector<bool> chosen_;  // one bit per frame: sorts and deduplicates for free
  long long count_ = 0;
  size_t pos_ = 0;
  DiagnosticList errors_;
};

}  // namespace

std::vector<long long> ParseFrameSelection(std::string_view spec, long long frame_count) {
  DOGWALK_CHECK_GE(frame_count, 1);
  return SelectionParser(spec, frame_count).Run();
}

}  // namespace dogwalk
