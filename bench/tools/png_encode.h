// Plain libpng encoding of 8-bit RGB frames, shared by the PNG encode floor and
// the Cairo baseline so both write with exactly the settings they claim: the
// zlib level and the row filter are the only choices. dogwalk's own PNGs are
// level 1 (--png-compression) with no row filter (src/dogwalk/output); libpng's
// defaults, which cairo_surface_write_to_png keeps, are level 6 (zlib's
// Z_DEFAULT_COMPRESSION) with adaptive filtering (all five filters, the best
// chosen per row). Bench-only code.
#pragma once

#include <png.h>

#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>

namespace dogwalk::bench {

enum class PngFilter { kNone, kAdaptive };

inline const char* PngFilterName(PngFilter f) { return f == PngFilter::kNone ? "none" : "adaptive"; }

// "none" or "adaptive"; exits with a message on anything else.
inline PngFilter ParsePngFilter(const std::string& name) {
  if (name == "none") return PngFilter::kNone;
  if (name == "adaptive") return PngFilter::kAdaptive;
  std::fprintf(stderr, "error: --filter must be none or adaptive, got '%s'\n", name.c_str());
  std::exit(2);
}

// Writes a width x height 8-bit RGB PNG to `path`; row(y) gives row y
// (width * 3 bytes, valid until the next call). Returns the file size; exits
// with a message when the file cannot be written.
inline long EncodePngRgb(const std::string& path, int width, int height, int level,
                         PngFilter filter, const std::function<const unsigned char*(int)>& row) {
  FILE* file = std::fopen(path.c_str(), "wb");
  if (!file) {
    std::perror(path.c_str());
    std::exit(1);
  }
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  if (setjmp(png_jmpbuf(png))) {
    std::fprintf(stderr, "error: libpng failed on %s\n", path.c_str());
    std::exit(1);
  }
  png_init_io(png, file);
  png_set_compression_level(png, level);
  png_set_filter(png, PNG_FILTER_TYPE_BASE,
                 filter == PngFilter::kNone ? PNG_FILTER_NONE : PNG_ALL_FILTERS);
  png_set_IHDR(png, info, width, height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_BASE, PNG_FILTER_TYPE_BASE);
  png_write_info(png, info);
  for (int y = 0; y < height; ++y) png_write_row(png, row(y));
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  const long size = std::ftell(file);
  if (std::fclose(file) != 0) {
    std::perror(path.c_str());
    std::exit(1);
  }
  return size;
}

}  // namespace dogwalk::bench
