// The speed script: plain data filled by the parser (docs/script-format.md).
// The parser knows nothing of gaits or rendering.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "dogwalk/common/diagnostic.h"

namespace dogwalk {

// How speed goes from one keyframe to the next.
enum class Segment {
  kLinear,  // straight line (default)
  kEase,    // smoothstep: zero acceleration at both keys
  kHold,    // keep this key's speed until the next key, then step
};

struct SpeedKey {
  double time_s = 0;     // >= 0, strictly increasing along the script
  double speed_mps = 0;  // 0 .. the dog's top speed
  Segment to_next = Segment::kLinear;
  FileLoc loc;           // where the key was written
};

enum class CameraKind { kFollow, kFixed, kThreeQuarter };
enum class ImageFormat { kPng, kExr };

// A setting that was written in the script, with where it was written.
template <typename T>
struct Setting {
  T value{};
  FileLoc loc;  // empty file when the default was used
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
  Setting<std::string> output_pattern;  // e.g. "out/walk/walk.####.png"; default from path
  Setting<std::string> dog_path;        // dog definition file, relative to the script
  Setting<bool> hud{false, {}};         // draw time, speed and gait on the frames
  std::vector<SpeedKey> keys;           // sorted by time_s

  // The length of the animation in seconds.
  double DurationS() const;
  // Number of frames: ceil(duration * fps), at least 1. Frame k shows
  // t = k / fps, so the frames cover [0, duration) and a video of them lasts
  // exactly `duration` seconds.
  long long FrameCount() const;
};

// Highest speed a script may ask for, m/s, when no dog limit is known.
inline constexpr double kMaxScriptSpeedMps = 20.0;

// Parses script text. `path` is only used in messages. Throws InputError with
// every problem found (up to kMaxDiagnostics), each with line and column.
Script ParseScript(std::string_view text, const std::string& path);

}  // namespace dogwalk
