// A footfall (Hildebrand) diagram of a gait timeline: one bar per leg (LF, RF,
// LH, RH) over time with each stance filled, the gait intervals as coloured
// columns (connecting states hatched) and named under the bars, the speed
// curve, for a turning script the turn rate (left turns up, right turns down,
// each turn named with the heading it turns through), and a labelled time axis. Drawn with the frames' own rasterizer
// (render/raster.h, render/image.h) and the HUD's text (output/text.h), in
// linear light and encoded to 8-bit sRGB like a PNG frame; written through
// OpenImageIO (any format it writes, from the extension), so built into the
// module dogwalk-oiio.so (image_module.h), not the core.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "dogwalk/common/atomic_file.h"
#include "dogwalk/gait/gait.h"
#include "dogwalk/script/speed_curve.h"

namespace dogwalk {

class GaitTimeline;

// The font the diagram uses (fonts-dejavu-core, installed by scripts/setup.sh).
inline constexpr const char* kDiagramFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

struct FootfallDiagramOptions {
  double start_s = 0;    // first time shown
  double end_s = -1;     // last time shown; < 0: the timeline's duration
  int width_px = 1600;   // whole image, 400..20000
  std::string title;     // shown at the top, e.g. the script path
  std::string font_path = kDiagramFontPath;  // TrueType font for every label
  // A turning script's turn rate (rad/s as the curve's speeds: TurnCurve in
  // app/animation.h), drawn in a strip under the speed; null: no strip, and
  // the image is what it was before turning existed.
  const SpeedCurve* turn_radps = nullptr;
};

// Where things are in the image, for drawing and for tests.
struct FootfallLayout {
  int width_px = 0;
  int height_px = 0;
  int plot_left_px = 0;   // x of start_s
  int plot_right_px = 0;  // x of end_s
  double start_s = 0;
  double end_s = 0;
  std::array<int, kLegCount> bar_top_px{};     // stance bar of each leg, rows [top, bottom)
  std::array<int, kLegCount> bar_bottom_px{};
  int names_top_px = 0;   // row of gait names
  int speed_top_px = 0;   // speed strip
  int speed_bottom_px = 0;
  int turn_top_px = 0;    // turn strip, rows [top, bottom); both 0 without one
  int turn_bottom_px = 0;
  double turn_px_per_radps = 0;  // the strip's scale, + (left) up from its middle row
  int axis_y_px = 0;      // time axis line

  double XOfTime(double time_s) const;  // fractional pixel x
};

// Packed 8-bit RGB, row-major, top row first.
struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> rgb;
};

FootfallLayout LayoutFootfallDiagram(const GaitTimeline& timeline,
                                     const FootfallDiagramOptions& options);
// Draws the diagram. Throws OutputError if the font is missing; options out
// of range are programmer errors (DOGWALK_CHECK: the CLI validates them).
RgbImage DrawFootfallDiagram(const GaitTimeline& timeline, const FootfallDiagramOptions& options);
// Draws and writes it (format from the extension, e.g. .png) through a
// temporary file in the same folder renamed into place: no partial file on
// failure. Throws OutputError.
// `rules` say what may stand at `path` (common/atomic_file.h); "-" is
// standard output.
void WriteFootfallDiagram(const GaitTimeline& timeline, const FootfallDiagramOptions& options,
                          const std::string& path, const OutputRules& rules);

}  // namespace dogwalk
