// Helpers every kind of test shares: reading a file whole, a temporary folder,
// what a folder holds, and the demo scene. Header-only: only *_test.cpp files
// are compiled into the test binary. Tests run with the repo root as cwd.
#pragma once

#include <stdlib.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "dogwalk/common/text_file.h"
#include "dogwalk/script/script.h"

namespace dogwalk::testing {

// Every byte of a file, as it is on disk; "" if it cannot be opened.
inline std::string ReadAll(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A fresh empty folder under the system temp folder, removed with its
// contents when this object goes out of scope.
class TempDir {
 public:
  TempDir() {
    std::string pattern = (std::filesystem::temp_directory_path() / "dogwalk-test-XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr) {
      throw std::runtime_error(std::string("mkdtemp: ") + std::strerror(errno));
    }
    path_ = pattern;
  }
  ~TempDir() {
    std::error_code ec;
    // A test may have taken write or search permission away inside.
    for (auto it = std::filesystem::recursive_directory_iterator(path_, ec);
         !ec && it != std::filesystem::recursive_directory_iterator(); it.increment(ec)) {
      if (it->is_directory(ec)) std::filesystem::permissions(it->path(), std::filesystem::perms::owner_all,
                                                             std::filesystem::perm_options::add, ec);
    }
    std::filesystem::permissions(path_, std::filesystem::perms::owner_all, std::filesystem::perm_options::add, ec);
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  // Writes `bytes` verbatim to `name` inside the folder; returns the full path.
  std::string Write(const std::string& name, const std::string& bytes) const {
    const std::filesystem::path file = path_ / name;
    std::filesystem::create_directories(file.parent_path());
    std::ofstream(file, std::ios::binary) << bytes;
    return file.string();
  }

 private:
  std::filesystem::path path_;
};

// Names in `folder` (hidden ones included), sorted.
inline std::vector<std::string> Names(const std::filesystem::path& folder) {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(folder)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// Every file and folder under `root`, relative, folders with a trailing '/', sorted.
inline std::vector<std::string> Listing(const std::filesystem::path& root) {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::recursive_directory_iterator(root)) {
    names.push_back(std::filesystem::relative(e.path(), root).string() + (e.is_directory() ? "/" : ""));
  }
  std::sort(names.begin(), names.end());
  return names;
}

// name -> bytes of every file in `folder` (hidden temporaries included).
inline std::map<std::string, std::string> Contents(const std::filesystem::path& folder) {
  std::map<std::string, std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(folder)) {
    files[e.path().filename().string()] = ReadAll(e.path());
  }
  return files;
}

// The demo (scenes/demo.txt) as users get it: stand, walk, trot, gallop,
// walk, stop over 16 s. Tests that want "the demo" load this file rather than
// copy its keys, so they follow it when it changes.
inline constexpr const char* kDemoScript = DOGWALK_SOURCE_DIR "/scenes/demo.txt";

inline const Script& DemoScript() {
  static const Script script = ParseScript(ReadTextFile(kDemoScript), kDemoScript);
  return script;
}

}  // namespace dogwalk::testing
