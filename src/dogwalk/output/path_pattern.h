// Output path patterns: one frame-number token, either a run of `#` (the number
// zero-padded to the run's length: `walk.####.png` -> walk.0007.png) or printf's
// `%d` / `%0Nd` (`walk.%04d.png`); `%%` is a literal `%`. A number longer than
// its padding is written in full (frame 12345 in `####` -> 12345).
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "dogwalk/common/diagnostic.h"

namespace dogwalk {

class PathPattern {
 public:
  // Throws InputError at `loc` for two tokens, an empty pattern, a `%` that
  // is not `%d`, `%0Nd` or `%%`, a frame number in a folder's name (frames
  // of one pattern share one folder), or a pattern ending in '/'.
  static PathPattern Parse(std::string_view text, const FileLoc& loc);

  // The path of a frame (frame >= 0); the pattern itself when it has no token.
  std::string Format(long long frame) const;
  bool has_frame_number() const { return padding_ >= 0; }
  const std::string& text() const { return text_; }
  // Lower-case extension of the pattern without the dot ("png"), or "".
  std::string Extension() const;
  // The folder every frame goes to ("" for the current folder).
  std::string Folder() const;
  // The frame whose file name (without the folder) is `name`, exactly as
  // Format() writes it; nullopt for any other name.
  std::optional<long long> MatchFileName(std::string_view name) const;
  // Refuses (InputError at `loc`) names the file system cannot hold: a file
  // name of frame `last_frame` (the longest) over 255 bytes, a path over 4095.
  void CheckNameLengths(long long last_frame, const FileLoc& loc) const;

 private:
  std::string text_, prefix_, suffix_;
  size_t name_start_ = 0;  // where the file name begins in prefix_ (after the last '/')
  int padding_ = -1;  // digits; -1 when there is no token
};

// The default pattern for a script: out/<stem>/<stem>.####.<ext>, stem the
// script's file name without folder and extension.
std::string DefaultPattern(std::string_view script_path, std::string_view extension);

}  // namespace dogwalk
