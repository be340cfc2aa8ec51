#include "dogwalk/app/render_settings.h"

#include <cmath>

#include <fmt/format.h>

#include "dogwalk/output/path_pattern.h"

namespace dogwalk {

RenderSettings ResolveRenderSettings(const Script& script, const RenderOverrides& o) {
  RenderSettings r;
  r.fps = script.fps.value;
  if (o.fps) {
    if (!(*o.fps >= kMinFps && *o.fps <= kMaxFps)) {
      throw InputError(FileLoc{"--fps"}, fmt::format("{:g} is not a frame rate; expected a "
                                                     "number from {} to {}",
                                                     *o.fps, kMinFps, kMaxFps));
    }
    r.fps = *o.fps;
  }
  r.width_px = script.width.value;
  r.height_px = script.height.value;
  if (o.size) {
    if (ParseImageSize(*o.size, &r.width_px, &r.height_px) != SizeParse::kOk) {
      throw InputError(FileLoc{"--size"},
                       fmt::format("'{}' is not an image size; expected WIDTHxHEIGHT such as "
                                   "1280x720, each side 1 to {} pixels",
                                   ShortenedWord(*o.size), kMaxImageSide));
    }
  }
  const long long pixels = static_cast<long long>(r.width_px) * r.height_px;
  if (pixels > kMaxFramePixels) {
    throw InputError(o.size ? FileLoc{"--size"} : script.width.loc,
                     fmt::format("{}x{} is {} pixels; expected at most {} (7680x4320)",
                                 r.width_px, r.height_px, pixels, kMaxFramePixels));
  }
  r.camera = o.camera.value_or(script.camera.value);
  r.hud = o.hud || script.hud.value;
  r.style = o.style.value_or(script.style.value);
  if (o.line_width_px) {
    const double w = *o.line_width_px;
    if (!(w > 0 && w <= kMaxLineWidthPx)) {
      throw InputError(FileLoc{"--line-width"},
                       fmt::format("{:g} is not a line width; expected a number of pixels above "
                                   "0 and at most {}",
                                   w, kMaxLineWidthPx));
    }
    r.line_width_px = w;
  }
  r.background = script.background.value;
  if (o.background && !ParseBackground(*o.background, &r.background)) {
    throw InputError(FileLoc{"--background"},
                     fmt::format("'{}' is not a background; expected #rrggbb (an sRGB colour in "
                                 "hex, e.g. '#336699'), transparent or default",
                                 ShortenedWord(*o.background)));
  }

  // Pattern and format: the option, else the script, else the pattern's
  // extension, else PNG.
  std::string pattern_text;
  FileLoc pattern_loc{"--output"};
  if (o.output) {
    pattern_text = *o.output;
  } else if (script.output_pattern.set) {
    pattern_text = script.output_pattern.value;
    pattern_loc = script.output_pattern.loc;
  }
  std::string ext;
  if (!pattern_text.empty()) ext = PathPattern::Parse(pattern_text, pattern_loc).Extension();
  if (o.format) {
    r.format = *o.format;
  } else if (script.format.set) {
    r.format = script.format.value;
  } else if (ext == "exr") {
    r.format = ImageFormat::kExr;
  }
  const char* format_ext = r.format == ImageFormat::kExr ? "exr" : "png";
  if (pattern_text.empty()) pattern_text = DefaultPattern(script.path, format_ext);
  if (ext == "png" || ext == "exr") {
    if (ext != format_ext) {
      throw InputError(pattern_loc, fmt::format("output pattern '{}' ends in .{} but the format "
                                                "is {}; expected a pattern ending in .{}",
                                                pattern_text, ext, format_ext, format_ext));
    }
  } else if (!ext.empty() || o.output || script.output_pattern.set) {
    // Other names would hold PNG or EXR bytes under a misleading extension.
    throw InputError(pattern_loc,
                     fmt::format("output pattern '{}' {}; expected a pattern ending in .{} "
                                 "(dogwalk writes .png and .exr frames)",
                                 pattern_text,
                                 ext.empty() ? "has no extension" : "ends in ." + ext,
                                 format_ext));
  }
  r.pattern = pattern_text;

  // The frame limit, after --fps: the script alone was checked by the parser.
  const double duration_s = script.DurationS();
  const double frames = duration_s * r.fps;
  if (frames > static_cast<double>(kMaxFrameCount)) {
    const FileLoc loc = o.fps ? FileLoc{"--fps"}
                        : script.duration_s.set ? script.duration_s.loc
                        : script.keys.empty()   ? FileLoc{script.path}
                                                : script.Loc(script.keys.back().at);
    throw InputError(loc, fmt::format("duration {} s at {} fps is {:.0f} frames, more than "
                                      "the {}-frame limit",
                                      duration_s, r.fps, std::ceil(frames), kMaxFrameCount));
  }
  r.frame_count = FrameCountOf(duration_s, r.fps);
  return r;
}

}  // namespace dogwalk
