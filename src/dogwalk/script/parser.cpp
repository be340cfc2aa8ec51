// The speed-script parser (docs/script-format.md). One pass over the text,
// line by line; each line is split into words lazily, so the cost is linear
// in the input and a million keyframes take one push_back each.
#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <system_error>

#include <fmt/format.h>

#include "dogwalk/common/number.h"
#include "dogwalk/script/script.h"

namespace dogwalk {
namespace {

bool IsSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }
bool IsDigit(char c) { return c >= '0' && c <= '9'; }
// UTF-8 continuation bytes do not start a column: columns count code points,
// like CheckIsText does.
bool StartsColumn(char c) { return (static_cast<unsigned char>(c) & 0xC0) != 0x80; }

struct Word {
  std::string_view text;
  int column = 0;  // 1-based, in code points
};

// Splits one line into words separated by blanks. A word that starts with '#'
// starts a comment that runs to the end of the line, unless the caller asks
// for a raw word (the output pattern, which may start with ####).
class LineWords {
 public:
  explicit LineWords(std::string_view line) : line_(line) {}

  bool Next(Word* word, bool raw = false) {
    while (pos_ < line_.size() && IsSpace(line_[pos_])) Advance();
    if (pos_ >= line_.size()) return false;
    if (line_[pos_] == '#' && !raw) {
      pos_ = line_.size();
      return false;
    }
    const size_t start = pos_;
    word->column = column_ + 1;
    while (pos_ < line_.size() && !IsSpace(line_[pos_])) Advance();
    word->text = line_.substr(start, pos_ - start);
    end_column_ = column_;
    return true;
  }
  // Column just after the last word returned: where a missing word belongs.
  int EndColumn() const { return end_column_ + 1; }

 private:
  void Advance() {
    if (StartsColumn(line_[pos_])) ++column_;
    ++pos_;
  }
  std::string_view line_;
  size_t pos_ = 0;
  int column_ = 0;  // code points before pos_
  int end_column_ = 0;
};

// A word as shown in a message (diagnostic.h).
std::string Shown(std::string_view text) { return ShortenedWord(text); }
size_t NumberLength(std::string_view text) { return DecimalNumberLength(text); }
double NumberValue(std::string_view number) { return DecimalNumberValue(number); }

struct Unit {
  std::string_view name;
  double to_si;  // multiply by this to get seconds or m/s
};
constexpr std::array<Unit, 3> kTimeUnits{{{"s", 1.0}, {"ms", 0.001}, {"min", 60.0}}};
constexpr std::array<Unit, 3> kSpeedUnits{{{"m/s", 1.0}, {"km/h", 1.0 / 3.6}, {"mph", 0.44704}}};
// Turn rates, to radians per second.
constexpr std::array<Unit, 2> kTurnUnits{{{"deg/s", 3.14159265358979323846 / 180}, {"rad/s", 1.0}}};

template <size_t N>
const Unit* FindUnit(const std::array<Unit, N>& units, std::string_view name) {
  for (const Unit& u : units) {
    if (u.name == name) return &u;
  }
  return nullptr;
}

enum class SettingId {
  kDuration, kFps, kSize, kCamera, kFormat, kOutput, kDog, kHud, kStyle, kBackground, kCount
};

struct SettingInfo {
  std::string_view name;
  std::string_view example;  // the value in "e.g. 'name example'"
};
constexpr std::array<SettingInfo, static_cast<size_t>(SettingId::kCount)> kSettings{{
    {"duration", "12"},
    {"fps", "30"},
    {"size", "1280x720"},
    {"camera", "follow"},
    {"format", "png"},
    {"output", "out/walk/walk.####.png"},
    {"dog", "dogs/default.dog"},
    {"hud", "on"},
    {"style", "hull"},
    {"background", "transparent"},
}};

const char* ExtensionOf(ImageFormat f) { return f == ImageFormat::kExr ? ".exr" : ".png"; }
const char* NameOf(ImageFormat f) { return f == ImageFormat::kExr ? "exr" : "png"; }

// Number of frame-number placeholders in an output pattern: runs of '#' and
// printf forms %d / %0Nd.
int CountPlaceholders(std::string_view pattern) {
  int count = 0;
  for (size_t i = 0; i < pattern.size();) {
    if (pattern[i] == '#') {
      ++count;
      while (i < pattern.size() && pattern[i] == '#') ++i;
      continue;
    }
    if (pattern[i] == '%') {
      size_t j = i + 1;
      while (j < pattern.size() && IsDigit(pattern[j])) ++j;
      if (j < pattern.size() && pattern[j] == 'd' && j - i <= 3) {
        ++count;
        i = j + 1;
        continue;
      }
    }
    ++i;
  }
  return count;
}

bool EndsWith(std::string_view s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

class Parser {
 public:
  Parser(std::string_view text, const std::string& path) : text_(text), path_(path) {
    script_.path = path;
    first_line_.fill(0);
  }

  Script Run() {
    bool any_word = false;
    size_t start = 0;
    int line_number = 0;
    while (start < text_.size()) {
      const void* nl = std::memchr(text_.data() + start, '\n', text_.size() - start);
      const size_t end = nl ? static_cast<size_t>(static_cast<const char*>(nl) - text_.data())
                            : text_.size();
      std::string_view line = text_.substr(start, end - start);
      start = end + 1;
      ++line_number;
      if (!line.empty() && line.back() == '\r') line.remove_suffix(1);  // CRLF
      line_ = line_number;
      if (line.size() > kMaxLineBytes) {
        int column = 1;
        for (size_t i = 0; i < kMaxLineBytes; ++i) column += StartsColumn(line[i]) ? 1 : 0;
        Error(column, "line is longer than the {}-byte limit", kMaxLineBytes);
        any_word = true;
        continue;
      }
      LineWords words(line);
      Word first;
      if (!words.Next(&first)) continue;
      any_word = true;
      const char c = first.text[0];
      if (IsDigit(c) || c == '.' || c == '+' || c == '-') {
        ParseKey(first, words);
      } else {
        ParseSetting(first, words);
      }
    }
    if (!any_word) {
      errors_.Add({path_, 0, 0},
                  "the script is empty, expected 'duration SECONDS' and/or keyframe lines "
                  "'TIME SPEED'");
      errors_.ThrowIfAny();
    }
    CheckWhole();
    errors_.ThrowIfAny();
    return std::move(script_);
  }

 private:
  FileLoc Loc(int column) const { return {path_, line_, column}; }

  template <typename... Args>
  void Error(int column, fmt::format_string<Args...> format, Args&&... args) {
    ErrorAt(Loc(column), format, std::forward<Args>(args)...);
  }
  template <typename... Args>
  void ErrorAt(FileLoc loc, fmt::format_string<Args...> format, Args&&... args) {
    if (errors_.full()) {
      errors_.Add({}, {});  // only counted; skip formatting a message nobody sees
      return;
    }
    errors_.Add(std::move(loc), fmt::format(format, std::forward<Args>(args)...));
  }

  // Reads a number with an optional unit, written attached ("1.5s") or as the
  // next word ("1.5 s"). `what` names the quantity in messages. Returns false
  // (after reporting) when the word is not a number with a known unit.
  template <size_t N>
  bool Quantity(const Word& word, LineWords& words, const std::array<Unit, N>& units,
                std::string_view what, std::string_view expected, double* value_si) {
    const size_t length = NumberLength(word.text);
    if (length == 0) {
      Error(word.column, "{} must be a number {}, got '{}'", what, expected, Shown(word.text));
      return false;
    }
    const double number = NumberValue(word.text.substr(0, length));
    std::string_view unit_name = word.text.substr(length);
    const Unit* unit = &units[0];
    if (!unit_name.empty()) {
      unit = FindUnit(units, unit_name);
      if (unit == nullptr) {
        Error(word.column + static_cast<int>(length), "unknown {} unit '{}' in '{}', expected {}",
              what, Shown(unit_name), Shown(word.text), UnitList(units));
        return false;
      }
    } else {
      // A unit written as a separate word.
      LineWords peek = words;
      Word next;
      if (peek.Next(&next)) {
        if (const Unit* u = FindUnit(units, next.text)) {
          unit = u;
          words = peek;
        }
      }
    }
    *value_si = number * unit->to_si;
    return true;
  }

  template <size_t N>
  static std::string UnitList(const std::array<Unit, N>& units) {
    std::string list;
    for (size_t i = 0; i < N; ++i) {
      if (i > 0) list += i + 1 == N ? " or " : ", ";
      list += units[i].name;
    }
    return list;
  }

  // " (7200 s)" after a time written in another unit, so the limit compares
  // with what was written; nothing for plain seconds.
  static std::string InSeconds(const Word& word, double seconds) {
    const double written = NumberValue(word.text.substr(0, NumberLength(word.text)));
    if (written == seconds) return {};
    return fmt::format(" ({:g} s)", seconds);
  }

  // Reports a word left over at the end of a line.
  void ExpectEnd(LineWords& words, std::string_view after) {
    Word extra;
    if (words.Next(&extra)) {
      Error(extra.column, "unexpected '{}' after {}, expected the end of the line or a '#' comment",
            Shown(extra.text), after);
    }
  }

  void ParseKey(const Word& time_word, LineWords& words) {
    ++key_lines_;
    const TextPos at{line_, time_word.column};
    double time_s = 0;
    bool ok = Quantity(time_word, words, kTimeUnits, "time", "of seconds (s, ms or min)", &time_s);
    if (ok && !(time_s >= 0)) {
      Error(time_word.column, "time must not be negative, got '{}'", Shown(time_word.text));
      ok = false;
    } else if (ok && std::isinf(time_s)) {
      Error(time_word.column, "time is too large, got '{}'", Shown(time_word.text));
      ok = false;
    } else if (ok && time_s > kMaxDurationS) {
      Error(time_word.column, "time must be at most {} s (4 h), got '{}'{}", kMaxDurationS,
            Shown(time_word.text), InSeconds(time_word, time_s));
      ok = false;
    }
    if (ok) {
      if (have_previous_key_ && !(time_s > previous_time_s_)) {
        Error(time_word.column,
              "time must be later than the previous keyframe's {} s (line {}), got '{}'",
              previous_time_s_, previous_line_, Shown(time_word.text));
      }
      // Later keys are compared with this one even if it was out of order, so
      // one misplaced key gives one message, not one per following key.
      have_previous_key_ = true;
      previous_time_s_ = time_s;
      previous_line_ = line_;
    }

    Word speed_word;
    if (!words.Next(&speed_word)) {
      Error(words.EndColumn(), "keyframe needs a speed after the time, e.g. '1.5 1.0'");
      return;
    }
    double speed_mps = 0;
    bool speed_ok = Quantity(speed_word, words, kSpeedUnits, "speed", "in m/s", &speed_mps);
    if (speed_ok && !(speed_mps >= 0)) {
      Error(speed_word.column, "speed must not be negative, got '{}'", Shown(speed_word.text));
      speed_ok = false;
    } else if (speed_ok && speed_mps > kMaxScriptSpeedMps) {
      if (NumberLength(speed_word.text) == speed_word.text.size()) {
        Error(speed_word.column, "speed must be at most {} m/s, got '{}'", kMaxScriptSpeedMps,
              Shown(speed_word.text));
      } else {
        Error(speed_word.column, "speed must be at most {} m/s, got '{}' ({:.4g} m/s)",
              kMaxScriptSpeedMps, Shown(speed_word.text), speed_mps);
      }
      speed_ok = false;
    }

    // `turn RATE [UNIT]`, optional, before the segment word.
    bool turn_ok = true, has_turn = false;
    double turn_radps = 0;
    TextPos turn_at{};
    Word segment_word;
    bool more = words.Next(&segment_word);
    if (more && segment_word.text == "turn") {
      Word rate_word;
      if (!words.Next(&rate_word)) {
        Error(words.EndColumn(), "turn needs a rate after it, e.g. 'turn 30 deg/s'");
        return;
      }
      turn_ok = Quantity(rate_word, words, kTurnUnits, "turn rate", "in deg/s", &turn_radps);
      const double turn_degps = turn_radps * 180 / 3.14159265358979323846;
      if (turn_ok && !(std::abs(turn_degps) <= kMaxTurnRateDegps)) {
        Error(rate_word.column, "turn rate must be between -{} and {} deg/s, got '{}'",
              kMaxTurnRateDegps, kMaxTurnRateDegps, Shown(rate_word.text));
        turn_ok = false;
      }
      has_turn = true;
      turn_at = {line_, rate_word.column};
      more = words.Next(&segment_word);
    }
    Segment segment = Segment::kLinear;
    if (more) {
      if (segment_word.text == "linear") {
        segment = Segment::kLinear;
      } else if (segment_word.text == "ease") {
        segment = Segment::kEase;
      } else if (segment_word.text == "hold") {
        segment = Segment::kHold;
      } else {
        Error(segment_word.column,
              "unexpected '{}' after the keyframe, expected {}ease, hold, linear or the end of "
              "the line",
              Shown(segment_word.text), has_turn ? "" : "turn, ");
        return;
      }
      ExpectEnd(words, "the keyframe");
    }
    if (ok && speed_ok && turn_ok) {
      if (has_turn && turn_radps != 0) {
        script_.turns.push_back({script_.keys.size(), turn_radps, turn_at});
      }
      script_.keys.push_back({time_s, speed_mps, segment, at, {line_, speed_word.column}});
    }
  }

  void ParseSetting(const Word& name, LineWords& words) {
    size_t index = 0;
    while (index < kSettings.size() && kSettings[index].name != name.text) ++index;
    if (index == kSettings.size()) {
      Error(name.column,
            "unknown setting '{}', expected duration, fps, size, camera, format, output, dog, "
            "hud, style, background or a keyframe 'TIME SPEED'",
            Shown(name.text));
      return;
    }
    const SettingInfo& info = kSettings[index];
    if (first_line_[index] != 0) {
      Error(name.column, "duplicate setting '{}', first set at line {}", info.name,
            first_line_[index]);
      return;
    }
    first_line_[index] = line_;
    const auto id = static_cast<SettingId>(index);
    Word value;
    // Raw words: a pattern may start with ####, a colour is #rrggbb.
    if (!words.Next(&value, /*raw=*/id == SettingId::kOutput || id == SettingId::kBackground)) {
      Error(words.EndColumn(), "{} needs a value, e.g. '{} {}'", info.name, info.name,
            info.example);
      return;
    }
    const FileLoc loc = Loc(value.column);
    const std::string after = fmt::format("the {} value", info.name);
    switch (id) {
      case SettingId::kDuration: {
        double duration_s = 0;
        if (!Quantity(value, words, kTimeUnits, "duration", "of seconds (s, ms or min)",
                      &duration_s)) {
          return;
        }
        if (!(duration_s > 0) || std::isinf(duration_s)) {
          Error(value.column, "duration must be greater than 0 s and finite, got '{}'",
                Shown(value.text));
          return;
        }
        if (duration_s > kMaxDurationS) {
          Error(value.column, "duration must be at most {} s (4 h), got '{}'{}", kMaxDurationS,
                Shown(value.text), InSeconds(value, duration_s));
          return;
        }
        script_.duration_s = {duration_s, loc, true};
        break;
      }
      case SettingId::kFps: {
        const size_t length = NumberLength(value.text);
        if (length == 0 || length != value.text.size()) {
          Error(value.column, "fps must be a number of frames per second, got '{}'",
                Shown(value.text));
          return;
        }
        const double fps = NumberValue(value.text);
        if (!(fps >= kMinFps && fps <= kMaxFps)) {
          Error(value.column, "fps must be at least {} and at most {}, got '{}'", kMinFps,
                kMaxFps, Shown(value.text));
          return;
        }
        script_.fps = {fps, loc, true};
        break;
      }
      case SettingId::kSize: {
        int width = 0;
        int height = 0;
        const SizeParse parsed = ParseImageSize(value.text, &width, &height);
        if (parsed == SizeParse::kMalformed) {
          Error(value.column, "size must be WIDTHxHEIGHT in pixels, e.g. 1280x720, got '{}'",
                Shown(value.text));
          return;
        }
        if (parsed == SizeParse::kOutOfRange) {
          Error(value.column, "size must be 1 to {} pixels on each side, got '{}'", kMaxImageSide,
                Shown(value.text));
          return;
        }
        script_.width = {width, loc, true};
        script_.height = {height, loc, true};
        break;
      }
      case SettingId::kCamera: {
        CameraKind camera;
        if (!CameraKindFromName(value.text, &camera)) {
          Error(value.column, "camera must be {}, got '{}'", kCameraNameList, Shown(value.text));
          return;
        }
        script_.camera = {camera, loc, true};
        break;
      }
      case SettingId::kFormat: {
        ImageFormat format;
        if (value.text == "png") {
          format = ImageFormat::kPng;
        } else if (value.text == "exr") {
          format = ImageFormat::kExr;
        } else {
          Error(value.column, "format must be png or exr, got '{}'", Shown(value.text));
          return;
        }
        script_.format = {format, loc, true};
        break;
      }
      case SettingId::kOutput: {
        const int placeholders = CountPlaceholders(value.text);
        if (placeholders != 1) {
          Error(value.column,
                "output must be a path pattern with one frame-number placeholder (#### or %04d), "
                "got '{}'",
                Shown(value.text));
          return;
        }
        script_.output_pattern = {std::string(value.text), loc, true};
        break;
      }
      case SettingId::kDog: {
        namespace fs = std::filesystem;
        const fs::path written{std::string(value.text)};
        const fs::path folder = fs::path(path_).parent_path();
        const fs::path resolved =
            written.is_absolute() || folder.empty() ? written : (folder / written).lexically_normal();
        script_.dog_path = {resolved.generic_string(), loc, true};
        break;
      }
      case SettingId::kHud: {
        if (value.text != "on" && value.text != "off") {
          Error(value.column, "hud must be on or off, got '{}'", Shown(value.text));
          return;
        }
        script_.hud = {value.text == "on", loc, true};
        break;
      }
      case SettingId::kStyle: {
        DrawStyle style;
        if (!DrawStyleFromName(value.text, &style)) {
          Error(value.column, "style must be hull, skeleton or both, got '{}'", Shown(value.text));
          return;
        }
        script_.style = {style, loc, true};
        break;
      }
      case SettingId::kBackground: {
        Background background;
        if (!ParseBackground(value.text, &background)) {
          Error(value.column,
                "background must be #rrggbb (an sRGB colour in hex, e.g. #336699), transparent "
                "or default, got '{}'",
                Shown(value.text));
          return;
        }
        script_.background = {background, loc, true};
        break;
      }
      case SettingId::kCount:
        break;
    }
    ExpectEnd(words, after);
  }

  // Rules that need the whole file: length, keys within the duration, the
  // frame limit, output extension against format.
  void CheckWhole() {
    const bool have_duration = script_.duration_s.set;
    const bool duration_written = first_line_[static_cast<size_t>(SettingId::kDuration)] != 0;
    if (!duration_written && key_lines_ == 0) {
      // After other errors this is likely their consequence (a misspelt
      // 'duration'), so it is only reported alone.
      if (!errors_.empty()) return;
      errors_.Add({path_, 0, 0},
                  "the script has no duration and no keyframes, expected 'duration SECONDS' or "
                  "keyframe lines 'TIME SPEED'");
      return;
    }
    if (have_duration) {
      const double duration_s = script_.duration_s.value;
      // Keys are sorted when there were no errors; report only the first key
      // past the end, the rest follow from it.
      for (const SpeedKey& key : script_.keys) {
        if (key.time_s > duration_s) {
          ErrorAt(script_.Loc(key.at),
                  "keyframe at {} s is after the end of the animation (duration {} s at line {}), "
                  "expected times up to the duration",
                  key.time_s, duration_s, script_.duration_s.loc.line);
          break;
        }
      }
    } else if (!duration_written && !script_.keys.empty() && errors_.empty()) {
      const SpeedKey& last = script_.keys.back();
      if (last.time_s <= 0) {
        ErrorAt(script_.Loc(last.at),
                "the animation has no length: no duration is set and the last keyframe is at 0 s, "
                "expected 'duration SECONDS'");
        return;
      }
    }
    const bool fps_valid =
        script_.fps.set || first_line_[static_cast<size_t>(SettingId::kFps)] == 0;
    const bool length_known = have_duration || (!duration_written && !script_.keys.empty());
    if (length_known && fps_valid) {
      const double frames = script_.DurationS() * script_.fps.value;
      if (frames > static_cast<double>(kMaxFrameCount)) {
        const FileLoc loc = have_duration ? script_.duration_s.loc : script_.Loc(script_.keys.back().at);
        ErrorAt(loc, "duration {} s at {} fps is {:.0f} frames, more than the {}-frame limit",
                script_.DurationS(), script_.fps.value, std::ceil(frames), kMaxFrameCount);
      }
    }
    if (script_.output_pattern.set && script_.format.set) {
      const std::string& pattern = script_.output_pattern.value;
      const ImageFormat format = script_.format.value;
      const ImageFormat other = format == ImageFormat::kPng ? ImageFormat::kExr : ImageFormat::kPng;
      if (EndsWith(pattern, ExtensionOf(other))) {
        ErrorAt(script_.output_pattern.loc,
                "output ends in '{}' but format is {} (line {}), expected a '{}' pattern",
                ExtensionOf(other), NameOf(format), script_.format.loc.line, ExtensionOf(format));
      }
    }
  }

  std::string_view text_;
  const std::string& path_;
  Script script_;
  DiagnosticList errors_;
  int line_ = 0;
  std::array<int, static_cast<size_t>(SettingId::kCount)> first_line_;  // 0: not written
  long long key_lines_ = 0;  // keyframe lines, valid or not
  bool have_previous_key_ = false;
  double previous_time_s_ = 0;
  int previous_line_ = 0;
};

}  // namespace

double Script::DurationS() const {
  if (duration_s.set) return duration_s.value;
  return keys.empty() ? 0.0 : keys.back().time_s;
}

long long Script::FrameCount() const { return FrameCountOf(DurationS(), fps.value); }

namespace {
// One side of a size: digits only; values above the limit saturate, so a
// number of any length is out of range and never wraps.
bool ParseDimension(std::string_view text, int* value) {
  if (text.empty()) return false;
  long long v = 0;
  for (char c : text) {
    if (!IsDigit(c)) return false;
    v = std::min<long long>(v * 10 + (c - '0'), kMaxImageSide + 1LL);
  }
  *value = static_cast<int>(v);
  return true;
}
}  // namespace

SizeParse ParseImageSize(std::string_view text, int* width_px, int* height_px) {
  const size_t x = text.find('x');
  if (x == std::string_view::npos) return SizeParse::kMalformed;
  int w = 0, h = 0;
  if (!ParseDimension(text.substr(0, x), &w) || !ParseDimension(text.substr(x + 1), &h)) {
    return SizeParse::kMalformed;
  }
  if (w < 1 || h < 1 || w > kMaxImageSide || h > kMaxImageSide) return SizeParse::kOutOfRange;
  *width_px = w;
  *height_px = h;
  return SizeParse::kOk;
}

bool ParseBackground(std::string_view text, Background* out) {
  if (text == "transparent" || text == "default") {
    *out = {text == "default" ? Background::Kind::kDefault : Background::Kind::kTransparent, {}};
    return true;
  }
  if (text.size() != 7 || text[0] != '#') return false;
  Background b{Background::Kind::kColor, {}};
  for (size_t i = 0; i < 3; ++i) {
    const char* first = text.data() + 1 + 2 * i;
    unsigned value = 0;
    const auto [end, ec] = std::from_chars(first, first + 2, value, 16);
    if (ec != std::errc() || end != first + 2) return false;
    b.srgb[i] = static_cast<uint8_t>(value);
  }
  *out = b;
  return true;
}

std::string BackgroundName(const Background& b) {
  switch (b.kind) {
    case Background::Kind::kDefault: return "default";
    case Background::Kind::kTransparent: return "transparent";
    case Background::Kind::kColor: break;
  }
  return fmt::format("#{:02x}{:02x}{:02x}", b.srgb[0], b.srgb[1], b.srgb[2]);
}

long long FrameCountOf(double duration_s, double fps) {
  const double frames = duration_s * fps;
  // 12 s at 30 fps is exactly 360 frames, but 0.1 s * 30 fps is
  // 3.0000000000000004 in doubles: a product within a few ulps of a whole
  // number is that number, not one frame more.
  const double nearest = std::round(frames);
  const double tolerance = 1e-9 * std::max(1.0, std::fabs(nearest));
  const double count = std::fabs(frames - nearest) <= tolerance ? nearest : std::ceil(frames);
  return std::max(1LL, static_cast<long long>(count));
}

Script ParseScript(std::string_view text, const std::string& path) {
  return Parser(text, path).Run();
}

}  // namespace dogwalk
