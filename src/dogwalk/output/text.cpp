#include "dogwalk/output/text.h"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <climits>
#include <cstdint>
#include <cstring>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include <fmt/format.h>

#include "dogwalk/common/diagnostic.h"

namespace dogwalk {
namespace {

// A glyph as FreeType renders it (FT_Load_Char with FT_LOAD_RENDER): an 8-bit
// coverage bitmap placed at (pen + left, baseline - top), then the pen moves
// by advance_px (26.6 fixed point >> 6, as OpenImageIO does).
struct Glyph {
  bool loaded = false;  // false: FreeType could not load it; it is skipped
  int left = 0, top = 0, width = 0, rows = 0, advance_px = 0;
  std::vector<uint8_t> coverage;  // rows * width
};

// One FreeType library and face per thread (a face is not thread-safe), with
// the glyphs rendered so far for each size: the HUD draws the same few
// characters at one size on every frame.
class Font {
 public:
  ~Font() {
    if (face_) FT_Done_Face(face_);
    if (library_) FT_Done_FreeType(library_);
  }
  // "" when ready, else why the font cannot be used.
  std::string Open(const std::string& path) {
    if (face_ && path == path_) return "";
    if (face_) FT_Done_Face(face_), face_ = nullptr;
    glyphs_.clear();
    if (!library_ && FT_Init_FreeType(&library_) != 0) {
      library_ = nullptr;
      return "FreeType could not be initialised";
    }
    if (FT_New_Face(library_, path.c_str(), 0, &face_) != 0) {
      face_ = nullptr;
      return "it is missing or not a font FreeType can read (Debian package fonts-dejavu-core)";
    }
    path_ = path;
    size_px_ = -1;
    return "";
  }
  const Glyph& Get(uint32_t code, int size_px) {
    auto& by_code = glyphs_[size_px];
    auto it = by_code.find(code);
    if (it != by_code.end()) return it->second;
    Glyph g;
    if (size_px != size_px_) {
      size_px_ = FT_Set_Pixel_Sizes(face_, 0, static_cast<FT_UInt>(size_px)) == 0 ? size_px : -1;
    }
    if (size_px_ == size_px && FT_Load_Char(face_, code, FT_LOAD_RENDER) == 0) {
      const FT_GlyphSlot slot = face_->glyph;
      g.loaded = true;
      g.left = slot->bitmap_left;
      g.top = slot->bitmap_top;
      g.width = static_cast<int>(slot->bitmap.width);
      g.rows = static_cast<int>(slot->bitmap.rows);
      g.advance_px = static_cast<int>(slot->advance.x >> 6);
      g.coverage.resize(static_cast<size_t>(g.width) * g.rows);
      for (int j = 0; j < g.rows; ++j) {
        std::memcpy(&g.coverage[static_cast<size_t>(j) * g.width],
                    slot->bitmap.buffer + static_cast<ptrdiff_t>(slot->bitmap.pitch) * j,
                    static_cast<size_t>(g.width));
      }
    }
    return by_code.emplace(code, std::move(g)).first->second;
  }

 private:
  FT_Library library_ = nullptr;
  FT_Face face_ = nullptr;
  std::string path_;
  int size_px_ = -1;
  std::unordered_map<int, std::unordered_map<uint32_t, Glyph>> glyphs_;
};

// UTF-8 to code points; a malformed byte stands for itself (Latin-1).
std::vector<uint32_t> CodePoints(std::string_view text) {
  std::vector<uint32_t> out;
  out.reserve(text.size());
  for (size_t i = 0; i < text.size();) {
    const auto b = static_cast<uint8_t>(text[i]);
    const int extra = b < 0x80 ? 0 : (b >> 5) == 6 ? 1 : (b >> 4) == 14 ? 2 : (b >> 3) == 30 ? 3 : -1;
    uint32_t cp = extra == 0 ? b : extra == 1 ? (b & 0x1F) : extra == 2 ? (b & 0x0F) : (b & 0x07);
    bool ok = extra >= 0 && i + extra < text.size();
    for (int k = 1; ok && k <= extra; ++k) {
      const auto c = static_cast<uint8_t>(text[i + k]);
      ok = (c >> 6) == 2;
      cp = (cp << 6) | (c & 0x3F);
    }
    if (!ok) {
      out.push_back(b);
      ++i;
      continue;
    }
    out.push_back(cp);
    i += 1 + extra;
  }
  return out;
}

// The thread's font, open at font_path; throws OutputError when it cannot be.
Font& OpenFont(const char* font_path) {
  thread_local Font font;
  if (std::string why = font.Open(font_path); !why.empty()) {
    throw OutputError(
        fmt::format("cannot draw the HUD text: cannot load the font {}: {}", font_path, why));
  }
  return font;
}

// The text's box relative to the pen's start, as OpenImageIO's text_size
// measures it (one pixel more to the right and below than the bitmaps).
TextBox BoxOf(Font& font, const std::vector<uint32_t>& codes, int size_px) {
  int bx0 = INT_MAX, bx1 = INT_MIN, by0 = INT_MAX, by1 = INT_MIN;
  int pen = 0;
  for (uint32_t code : codes) {
    const Glyph& g = font.Get(code, size_px);
    if (!g.loaded) continue;
    by0 = std::min(by0, -g.top);
    by1 = std::max(by1, g.rows - g.top + 1);
    bx0 = std::min(bx0, pen + g.left);
    bx1 = std::max(bx1, pen + g.width + g.left + 1);
    pen += g.advance_px;
  }
  if (bx1 <= bx0 || by1 <= by0) return {};  // nothing that renders
  return {bx0, bx1, by0, by1};
}

}  // namespace

TextBox MeasureText(std::string_view text, int size_px, const char* font_path) {
  if (text.empty()) return {};
  return BoxOf(OpenFont(font_path), CodePoints(text), size_px);
}

int AlignedTextX(std::string_view text, int size_px, int pen_x, TextAlign align,
                 const char* font_path) {
  if (align == TextAlign::kLeft) return pen_x;
  const TextBox box = MeasureText(text, size_px, font_path);
  return align == TextAlign::kRight ? pen_x - box.x1 : pen_x - (box.x0 + box.x1) / 2;
}

void DrawText(Image& image, int x, int y, std::string_view text, int size_px, Rgba color,
              const char* font_path) {
  if (text.empty()) return;
  Font& font = OpenFont(font_path);
  const std::vector<uint32_t> codes = CodePoints(text);
  const TextBox box = BoxOf(font, codes, size_px);
  if (box.width() <= 0) return;
  const int bx0 = box.x0, bx1 = box.x1, by0 = box.y0, by1 = box.y1;
  // Coverage over the box, each glyph's bitmap written over what the glyphs
  // before it left (not added), as render_text does.
  const int w = bx1 - bx0, h = by1 - by0;
  std::vector<float> coverage(static_cast<size_t>(w) * h, 0.0f);
  int pen = 0;
  for (uint32_t code : codes) {
    const Glyph& g = font.Get(code, size_px);
    if (!g.loaded) continue;
    for (int j = 0; j < g.rows; ++j) {
      const int cy = j - g.top - by0;
      for (int i = 0; i < g.width; ++i) {
        const int cx = pen + i + g.left - bx0;
        coverage[static_cast<size_t>(cy) * w + cx] = g.coverage[static_cast<size_t>(j) * g.width + i] / 255.0f;
      }
    }
    pen += g.advance_px;
  }
  // Composited over the frame where the box and the frame meet:
  // p = coverage * colour + (1 - coverage * alpha) * p, alpha included.
  const float rgba[4] = {color.r, color.g, color.b, color.a};
  const int x0 = std::max(0, x + bx0), x1 = std::min(image.width(), x + bx1);
  const int y0 = std::max(0, y + by0), y1 = std::min(image.height(), y + by1);
  for (int py = y0; py < y1; ++py) {
    for (int px = x0; px < x1; ++px) {
      const float val = coverage[static_cast<size_t>(py - y - by0) * w + (px - x - bx0)];
      const float alpha = val * color.a;
      if (alpha == 0.0f) continue;
      const Rgba before = image.Pixel(px, py);
      float p[4] = {before.r, before.g, before.b, before.a};
      for (int c = 0; c < 4; ++c) p[c] = val * rgba[c] + (1.0f - alpha) * p[c];
      const Rgba after{p[0], p[1], p[2], p[3]};
      // Bitwise, so even a -0.0 written over 0.0 reaches the frame.
      if (std::memcmp(&after, &before, sizeof after) != 0) image.Store(px, py, after);
    }
  }
}

}  // namespace dogwalk
