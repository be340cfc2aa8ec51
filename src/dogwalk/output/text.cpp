#include "dogwalk/output/text.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <fmt/format.h>

#include "dogwalk/common/diagnostic.h"

namespace dogwalk {

void DrawText(Image& image, int x, int y, std::string_view text, int size_px, Rgba color) {
  // Wrap the frame's own floats: no copy.
  OIIO::ImageBuf buf(OIIO::ImageSpec(image.width(), image.height(), 4, OIIO::TypeDesc::FLOAT),
                     image.rgba().data());
  const float c[4] = {color.r, color.g, color.b, color.a};
  if (!OIIO::ImageBufAlgo::render_text(buf, x, y, text, size_px, kHudFontPath, c,
                                       OIIO::ImageBufAlgo::TextAlignX::Left,
                                       OIIO::ImageBufAlgo::TextAlignY::Baseline, 0, {}, 1)) {
    throw OutputError(fmt::format("cannot draw the HUD text: {}", buf.geterror()));
  }
}

}  // namespace dogwalk
