#include "dogwalk/output/text.h"

#include <algorithm>
#include <vector>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <fmt/format.h>

#include "dogwalk/common/diagnostic.h"

namespace dogwalk {

void DrawText(Image& image, int x, int y, std::string_view text, int size_px, Rgba color) {
  const OIIO::ROI box = OIIO::ImageBufAlgo::text_size(text, size_px, kHudFontPath);
  if (!box.defined()) {
    throw OutputError(fmt::format("cannot draw the HUD text: cannot load the font {}: {}",
                                  kHudFontPath, OIIO::geterror()));
  }
  // The frame is sparse, so the text is drawn into a copy of the pixels
  // around it (with a margin for antialiasing the measure leaves out) and
  // copied back where it changed anything.
  const int pad = 2 + size_px / 4;
  const int x0 = std::max(0, x + box.xbegin - pad), x1 = std::min(image.width(), x + box.xend + pad);
  const int y0 = std::max(0, y + box.ybegin - pad), y1 = std::min(image.height(), y + box.yend + pad);
  if (x0 >= x1 || y0 >= y1) return;
  OIIO::ImageSpec spec(x1 - x0, y1 - y0, 4, OIIO::TypeDesc::FLOAT);
  spec.x = x0;
  spec.y = y0;
  std::vector<float> pixels(spec.image_pixels() * 4);
  for (int py = y0; py < y1; ++py) {
    for (int px = x0; px < x1; ++px) {
      const Rgba p = image.Pixel(px, py);
      float* o = &pixels[(static_cast<size_t>(py - y0) * (x1 - x0) + (px - x0)) * 4];
      o[0] = p.r, o[1] = p.g, o[2] = p.b, o[3] = p.a;
    }
  }
  OIIO::ImageBuf buf(spec, pixels.data());
  const float c[4] = {color.r, color.g, color.b, color.a};
  if (!OIIO::ImageBufAlgo::render_text(buf, x, y, text, size_px, kHudFontPath, c,
                                       OIIO::ImageBufAlgo::TextAlignX::Left,
                                       OIIO::ImageBufAlgo::TextAlignY::Baseline, 0, {}, 1)) {
    throw OutputError(fmt::format("cannot draw the HUD text: {}", buf.geterror()));
  }
  for (int py = y0; py < y1; ++py) {
    for (int px = x0; px < x1; ++px) {
      const float* p = &pixels[(static_cast<size_t>(py - y0) * (x1 - x0) + (px - x0)) * 4];
      const Rgba drawn{p[0], p[1], p[2], p[3]};
      if (!(drawn == image.Pixel(px, py))) image.Store(px, py, drawn);
    }
  }
}

}  // namespace dogwalk
