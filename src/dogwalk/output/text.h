// Text drawn onto a frame (the HUD) with the DejaVu Sans font through
// OpenImageIO's FreeType renderer.
#pragma once

#include <string_view>

#include "dogwalk/render/image.h"

namespace dogwalk {

inline constexpr const char* kHudFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

// Draws text with its baseline starting at pixel (x, y), glyphs size_px tall,
// blended over the image. Throws OutputError if the font cannot be loaded.
void DrawText(Image& image, int x, int y, std::string_view text, int size_px, Rgba color);

}  // namespace dogwalk
