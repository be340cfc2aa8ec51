// Text drawn onto a frame (the HUD) with the DejaVu Sans font, rasterized by
// FreeType. The pixels are those OpenImageIO's render_text gives (the
// renderer the HUD used before; tests/output/text_test.cpp compares the two),
// without loading OpenImageIO.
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

}  // namespace dogwalk
