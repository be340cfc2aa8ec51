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
      if (text.find('/', i) != std::string_view::npos) {
        fail(fmt::format("has its frame number in a folder name (column {}); expected the "
                         "frame number in the file name, such as out/walk/walk.####.png",
                         i + 1));
      }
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
  if (text.back() == '/') fail("ends with '/'; expected a file name after the folder");
  const size_t slash = p.prefix_.find_last_of('/');
  p.name_start_ = slash == std::string::npos ? 0 : slash + 1;
  return p;
}

std::string PathPattern::Folder() const { return prefix_.substr(0, name_start_); }

std::optional<long long> PathPattern::MatchFileName(std::string_view name) const {
  const std::string_view head = std::string_view(prefix_).substr(name_start_);
  if (padding_ < 0) {
    if (name == head) return 0;
    return std::nullopt;
  }
  if (name.size() <= head.size() + suffix_.size() || name.substr(0, head.size()) != head ||
      name.substr(name.size() - suffix_.size()) != suffix_) {
    return std::nullopt;
  }
  const std::string_view digits = name.substr(head.size(), name.size() - head.size() - suffix_.size());
  if (digits.size() > 18 || digits.find_first_not_of("0123456789") != std::string_view::npos) {
    return std::nullopt;
  }
  long long frame = 0;
  for (char c : digits) frame = frame * 10 + (c - '0');
  // Only the name Format() writes: padding as the pattern says, no extra zeros.
  if (fmt::format("{:0{}d}", frame, padding_) != digits) return std::nullopt;
  return frame;
}

void PathPattern::CheckNameLengths(long long last_frame, const FileLoc& loc) const {
  constexpr size_t kNameMax = 255, kPathMax = 4095;
  const std::string path = Format(last_frame);
  const size_t name_bytes = path.size() - name_start_;
  if (name_bytes > kNameMax) {
    throw InputError(loc, fmt::format("output pattern makes file names of {} bytes; expected at "
                                      "most {} (the file system's limit)",
                                      name_bytes, kNameMax));
  }
  if (path.size() > kPathMax) {
    throw InputError(loc, fmt::format("output pattern makes paths of {} bytes; expected at most {}",
                                      path.size(), kPathMax));
  }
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
