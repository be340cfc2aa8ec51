// Is a file already at a frame's path a whole frame? `render --skip-existing`
// keeps only frames that pass, so a truncated file, a 0-byte file, a text
// file or a frame of another size is rendered again instead of being kept.
// A structural check, not a decode: every PNG chunk and its CRC, or every
// EXR scanline block the offset table lists, must be there.
#pragma once

#include <string>

#include "dogwalk/common/vocabulary.h"  // ImageFormat

namespace dogwalk {

// "" when `path` holds a complete `format` frame of width x height as
// dogwalk writes them (PNG: 8-bit RGB, or RGBA with `alpha`; EXR:
// single-part scanlines, always RGBA), else
// what is wrong with it: "it is empty", "it is not a PNG file", "it is
// 640x360, expected 1280x720", "it is truncated", "a chunk's checksum is
// wrong", "it is not an 8-bit RGBA PNG", "cannot read it: <reason>".
std::string FrameFileProblem(const std::string& path, ImageFormat format, int width, int height,
                             bool alpha = false);

}  // namespace dogwalk
