#include "dogwalk/output/text.h"

#include <algorithm>
#include <cstring>
#include <vector>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <fmt/format.h>

#include "dogwalk/common/diagnostic.h"

namespace dogwalk {

void DrawText(Image& image, int x, int y, std::string_view text, int size_px, Rgba color) {
  if (text.empty()) return;  // OIIO measures "" as a box starting at INT_MAX
  const OIIO::ROI box = OIIO::ImageBufAlgo::text_size(text, size_px, kHudFontPath);
  if (!box.defined()) {
    throw OutputError(fmt::format("cannot draw the HUD text: cannot load the font {}: {}",
                                  kHudFontPath, OIIO::geterror()));
  }
  if (box.width() <= 0 || box.height() <= 0) return;  // only spaces
  // The frame is sparse, so the text is drawn into a copy of the pixels
  // around it (with a margin for antialiasing the measure leaves out) and
  // copied back where it changed anything.
  const int pad = 2 + size_px / 4;
  const int x0 = std::max(0, x + box.xbegin - pad), x1 = std::min(image.width(), x + box.xend + pad);
  const int y0 = std::max(0, y + box.ybegin - pad), y1 = std::min(image.height(), y + box.yend + pad);
  if (x0 >= x1 || y0 >= y1) return;
  const int w = x1 - x0, h = y1 - y0;
  OIIO::ImageSpec spec(w, h, 4, OIIO::TypeDesc::FLOAT);
  spec.x = x0;
  spec.y = y0;
  // The box as the frame has it: background, then the drawn chunks over it.
  std::vector<float> pixels(static_cast<size_t>(w) * h * 4);
  const Rgba bg = image.background();
  for (size_t i = 0; i < pixels.size(); i += 4) {
    pixels[i] = bg.r, pixels[i + 1] = bg.g, pixels[i + 2] = bg.b, pixels[i + 3] = bg.a;
  }
  for (int py = y0; py < y1; ++py) {
    image.ForEachDrawnChunk(py, [&](const DrawnChunk& c) {
      const int from = std::max(c.span.begin_px, x0), to = std::min(c.span.end_px, x1);
      if (from >= to) return;
      std::memcpy(&pixels[(static_cast<size_t>(py - y0) * w + (from - x0)) * 4],
                  c.rgba + (from - c.span.begin_px) * 4, sizeof(float) * 4 * (to - from));
    });
  }
  const std::vector<float> before = pixels;
  OIIO::ImageBuf buf(spec, pixels.data());
  const float c[4] = {color.r, color.g, color.b, color.a};
  if (!OIIO::ImageBufAlgo::render_text(buf, x, y, text, size_px, kHudFontPath, c,
                                       OIIO::ImageBufAlgo::TextAlignX::Left,
                                       OIIO::ImageBufAlgo::TextAlignY::Baseline, 0, {}, 1)) {
    throw OutputError(fmt::format("cannot draw the HUD text: {}", buf.geterror()));
  }
  // Bitwise, so even a -0.0 written over 0.0 reaches the frame.
  for (size_t i = 0; i < pixels.size(); i += 4) {
    if (std::memcmp(&pixels[i], &before[i], sizeof(float) * 4) == 0) continue;
    const int px = x0 + static_cast<int>((i / 4) % w), py = y0 + static_cast<int>((i / 4) / w);
    image.Store(px, py, {pixels[i], pixels[i + 1], pixels[i + 2], pixels[i + 3]});
  }
}

}  // namespace dogwalk
