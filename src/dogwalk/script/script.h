// The speed script: plain data filled by the parser (docs/script-format.md).
// The parser knows nothing of gaits or rendering.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "dogwalk/common/diagnostic.h"
#include "dogwalk/common/vocabulary.h"  // CameraKind, ImageFormat

namespace dogwalk {

// How speed goes from one keyframe to the next.
enum class Segment {
  kLinear,  // straight line (default)
  kEase,    // smoothstep: zero acceleration at both keys
  kHold,    // keep this key's speed until the next key, then step
};

// A line and column of the script; the file is the Script's path (a
// million-key script keeps no million copies of it: Script::Loc()).
struct TextPos {
  int line = 0;
  int column = 0;
};

struct SpeedKey {
  double time_s = 0;     // >= 0, strictly increasing along the script
  double speed_mps = 0;  // 0 .. the dog's top speed
  Segment to_next = Segment::kLinear;
  TextPos at;            // where the key was written (its time)
  TextPos speed_at{};    // where its speed was written
};

// A keyframe's turn rate (`TIME SPEED turn RATE`, docs/script-format.md):
// the heading's rate at that key, radians per second, + turning the dog to its
// left (counter-clockwise seen from above), - to its right. Kept apart from
// SpeedKey because most keys have none: a key without `turn` has rate 0, so
// scripts without any turn keep their meaning (a straight line along +x).
struct TurnKey {
  size_t key_index = 0;   // the SpeedKey it belongs to (Script::keys)
  double rate_radps = 0;  // |rate| <= kMaxTurnRateDegps
  TextPos at;             // where the rate was written
};

// What is behind the dog (script `background`, `render --background`;
// docs/render.md, "Background and alpha").
struct Background {
  enum class Kind {
    kDefault,      // the opaque default colour (FrameStyle, render/frame_painter.h)
    kColor,        // an opaque colour, `srgb`
    kTransparent,  // nothing: premultiplied RGBA with A = 0 where nothing is drawn
  };
  Kind kind = Kind::kDefault;
  std::array<uint8_t, 3> srgb{};  // kColor: R, G, B as written, 8-bit sRGB codes
  bool operator==(const Background&) const = default;
};

// A setting that was written in the script, with where it was written.
template <typename T>
struct Setting {
  T value{};
  FileLoc loc;  // the value's position; empty file when the default was used
  bool set = false;
};

struct Script {
  std::string path;                     // as given on the command line
  Setting<double> duration_s;           // default: time of the last key
  Setting<double> fps{30.0, {}};            // frames per second, default 30
  Setting<int> width{1280, {}};             // pixels
  Setting<int> height{720, {}};             // pixels
  Setting<CameraKind> camera{CameraKind::kFollow, {}};
  Setting<ImageFormat> format{ImageFormat::kPng, {}};
  // e.g. "out/walk/walk.####.png": one run of '#' or one %d / %0Nd; as written,
  // relative to the current folder like the command-line option; default from path.
  Setting<std::string> output_pattern;
  // Dog definition file. Written relative to the script's folder; stored
  // resolved (script folder joined with it), so it opens from the current folder.
  Setting<std::string> dog_path;
  Setting<bool> hud{false, {}};         // draw time, speed and gait on the frames
  Setting<DrawStyle> style{DrawStyle::kHull, {}};  // hull, skeleton or both
  Setting<Background> background;       // default: the opaque default colour
  std::vector<SpeedKey> keys;           // sorted by time_s
  std::vector<TurnKey> turns;           // keys with `turn`, in key order; empty: straight

  // A position in this script's file, for messages.
  FileLoc Loc(TextPos pos) const { return {path, pos.line, pos.column}; }

  // The length of the animation in seconds.
  double DurationS() const;
  // Number of frames: ceil(duration * fps), at least 1. Frame k shows
  // t = k / fps, so the frames cover [0, duration) and a video of them lasts
  // exactly `duration` seconds.
  long long FrameCount() const;
  // Time shown by frame `frame_index` (0-based), seconds.
  double FrameTimeS(long long frame_index) const {
    return static_cast<double>(frame_index) / fps.value;
  }
};

// Highest speed a script may ask for, m/s, when no dog limit is known.
inline constexpr double kMaxScriptSpeedMps = 20.0;
// Fastest turn rate a key may ask for, degrees per second either way (two
// turns a second); the dog's own limit is its minimum radius (motion/path.h).
inline constexpr double kMaxTurnRateDegps = 720.0;
// Longest line accepted, in bytes (line ending excluded).
inline constexpr size_t kMaxLineBytes = 4096;
// Highest and lowest fps accepted (script or --fps). The floor keeps a frame
// at most 100 s long, so frame times and frame rates written to files (BVH,
// EXR) stay small, positive numbers.
inline constexpr double kMaxFps = 1000.0;
inline constexpr double kMinFps = 0.01;
// Longest animation, seconds (4 h): the gait timeline is built over the whole
// duration whatever the fps, so its cost is bounded by this, not by frames.
inline constexpr double kMaxDurationS = 14400.0;
// Largest image side accepted, pixels.
inline constexpr int kMaxImageSide = 16384;
// Most frames a script may make (duration * fps): keeps frame lists bounded.
inline constexpr long long kMaxFrameCount = 10'000'000;

// Number of frames of `duration_s` at `fps`: ceil(duration * fps), at least
// 1, a product within 1e-9 (relative) of a whole number counting as that number.
long long FrameCountOf(double duration_s, double fps);

// How a WIDTHxHEIGHT word parsed.
enum class SizeParse { kOk, kMalformed, kOutOfRange };
// The one image-size syntax, for the script's `size` and `--size`: digits
// only on both sides of one lowercase 'x' (no sign, blank or point), each side
// 1 to kMaxImageSide. Sets the sides only on kOk; huge numbers are
// kOutOfRange (never wrapped).
SizeParse ParseImageSize(std::string_view text, int* width_px, int* height_px);

// The one background syntax, for the script's `background` and
// `--background`: `#rrggbb` (six hex digits, either case, an sRGB colour),
// `transparent` or `default`. False (and *out untouched) for anything else.
bool ParseBackground(std::string_view text, Background* out);
// The background as ParseBackground reads it ("#336699", "transparent", "default").
std::string BackgroundName(const Background& background);

// Parses script text (docs/script-format.md). `path` names the file in
// messages and is the folder `dog FILE` is relative to; nothing is read from
// disk. Throws InputError with every problem found (up to kMaxDiagnostics),
// each `path:line:col: what is wrong, expected what`.
Script ParseScript(std::string_view text, const std::string& path);

}  // namespace dogwalk
