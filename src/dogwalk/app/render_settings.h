// The settings a render uses: the script's settings with the command line's
// overrides applied, every value checked. Pure (no I/O), so `render` and
// `check` refuse exactly the same scripts and it is tested from strings.
#pragma once

#include <optional>
#include <string>

#include "dogwalk/common/diagnostic.h"
#include "dogwalk/script/script.h"

namespace dogwalk {

// What the command line may override; empty / false: the script's setting.
struct RenderOverrides {
  std::optional<double> fps;          // --fps
  std::optional<std::string> size;    // --size, as typed ("1280x720")
  std::optional<std::string> output;  // --output pattern
  std::optional<ImageFormat> format;  // --format
  std::optional<CameraKind> camera;   // --camera
  bool hud = false;                   // --hud (only turns it on)
  std::optional<DrawStyle> style;     // --style
  std::optional<double> line_width_px;  // --line-width
  std::optional<std::string> background;  // --background, as typed ("#336699", "transparent")
};

struct RenderSettings {
  double fps = 30;                 // frames per second, kMinFps .. kMaxFps
  long long frame_count = 1;       // FrameCountOf(duration, fps), <= kMaxFrameCount
  int width_px = 1280;
  int height_px = 720;             // width * height <= kMaxFramePixels
  CameraKind camera = CameraKind::kFollow;
  bool hud = false;
  DrawStyle style = DrawStyle::kHull;
  ImageFormat format = ImageFormat::kPng;
  std::string pattern;             // output path pattern, ends in the format's extension
  double line_width_px = 0;        // 0: the default for the height
  Background background;           // kDefault: the opaque default colour
};

// Largest frame area, pixels (8K UHD): a frame buffer is 16-20 bytes a pixel
// per thread, so a huge size is refused up front instead of running out of memory.
inline constexpr long long kMaxFramePixels = 7680LL * 4320;
// Widest bone line, pixels.
inline constexpr double kMaxLineWidthPx = 256;

// Resolves `script`'s settings against `overrides`. Pattern and format: the
// option, else the script, else the pattern's extension, else PNG; the default
// pattern is DefaultPattern(script.path). Throws InputError at the option
// (`--fps`, `--size`, ...) or the script setting at fault.
RenderSettings ResolveRenderSettings(const Script& script, const RenderOverrides& overrides);

}  // namespace dogwalk
