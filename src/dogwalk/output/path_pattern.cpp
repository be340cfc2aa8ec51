#include "dogwalk/output/path_pattern.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include <fmt/format.h>

namespace dogwalk {

PathPattern PathPattern::Parse(std::string_view text, const FileLoc& loc) {
  auto fail = [&](const std::string& what) {
    throw InputError(loc, fmt::format("output pattern '{}' {}", text, what));
  };
  if (text.empty()) fail("is empty; expected a path such as out/walk/walk.####.png");
  PathPattern p;
  p.text_ = std::string(text);
  std::string* out = &p.prefix_;
  const char* kExpected = "; expected one frame number written as #### or %04d";
  for (size_t i = 0; i < text.size();) {
    const char c = text[i];
    if (c == '#' || (c == '%' && i + 1 < text.size() && text[i + 1] != '%')) {
      if (p.padding_ >= 0) fail(fmt::format("has a second frame number at column {}{}", i + 1, kExpected));
      if (c == '#') {
        size_t j = i;
        while (j < text.size() && text[j] == '#') ++j;
        p.padding_ = static_cast<int>(j - i);
        i = j;
      } else {
        size_t j = i + 1;
        int width = 0;
        bool zero = j < text.size() && text[j] == '0';
        while (j < text.size() && std::isdigit(static_cast<unsigned char>(text[j]))) {
          width = std::min(width * 10 + (text[j] - '0'), 99);
          ++j;
        }
        if (j >= text.size() || text[j] != 'd' || (width > 0 && !zero && width > 1)) {
          fail(fmt::format("has '%' at column {} that is not %d, %0Nd or %%{}", i + 1, kExpected));
        }
        p.padding_ = std::max(width, 1);
        i = j + 1;
      }
      out = &p.suffix_;
      continue;
    }
    if (c == '%') {
      if (i + 1 >= text.size()) fail(fmt::format("ends with a lone '%'{}", kExpected));
      out->push_back('%');  // "%%"
      i += 2;
      continue;
    }
    out->push_back(c);
    ++i;
  }
  return p;
}

std::string PathPattern::Format(long long frame) const {
  if (padding_ < 0) return prefix_;
  return fmt::format("{}{:0{}d}{}", prefix_, frame, padding_, suffix_);
}

std::string PathPattern::Extension() const {
  const std::string& last = has_frame_number() ? suffix_ : prefix_;
  const size_t slash = last.find_last_of('/');
  const size_t dot = last.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = last.substr(dot + 1);
  for (char& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return ext;
}

std::string DefaultPattern(std::string_view script_path, std::string_view extension) {
  std::string stem = std::filesystem::path(script_path).stem().string();
  if (stem.empty()) stem = "frames";
  std::string escaped;  // a '#' or '%' in the script's name is not a token
  for (char c : stem) {
    if (c == '#' || c == '%') escaped += "_";
    else escaped += c;
  }
  return fmt::format("out/{0}/{0}.####.{1}", escaped, extension);
}

}  // namespace dogwalk
