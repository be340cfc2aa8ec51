// Text drawn onto a frame (the HUD, joint labels) or the footfall diagram with
// the DejaVu Sans font, rasterized by FreeType. The pixels are those
// OpenImageIO's render_text gives (the renderer the HUD used before;
// tests/output/text_test.cpp compares the two), without loading OpenImageIO.
#pragma once

#include <string_view>

#include "dogwalk/render/image.h"

namespace dogwalk {

inline constexpr const char* kHudFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

// Draws text with its baseline starting at pixel (x, y), glyphs size_px tall,
// blended over the image. Throws OutputError if the font cannot be loaded.
// Thread-safe: each thread keeps its own FreeType face and rendered glyphs.
void DrawText(Image& image, int x, int y, std::string_view text, int size_px, Rgba color,
              const char* font_path = kHudFontPath);

// The pixels DrawText(image, x, y, text, ...) may touch, relative to (x, y):
// columns [x0, x1) and rows [y0, y1) (y0 < 0 above the baseline). All zero
// for text with nothing to draw. Throws OutputError like DrawText.
struct TextBox {
  int x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  int width() const { return x1 - x0; }
  int height() const { return y1 - y0; }
};
TextBox MeasureText(std::string_view text, int size_px, const char* font_path = kHudFontPath);

// Where DrawText starts a text so that it is aligned at pen_x: kLeft starts
// there, kCenter centres its box on it, kRight ends its box there.
enum class TextAlign { kLeft, kCenter, kRight };
int AlignedTextX(std::string_view text, int size_px, int pen_x, TextAlign align,
                 const char* font_path = kHudFontPath);

}  // namespace dogwalk
