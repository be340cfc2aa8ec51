#include "dogwalk/app/data_dir.h"

#include <cstdlib>
#include <filesystem>
#include <system_error>
#include <vector>

#include <fmt/format.h>

#include "dogwalk/common/diagnostic.h"

// Compiled in for this file only (CMakeLists.txt), so moving the build tree
// recompiles one file.
#ifndef DOGWALK_BUILD_BIN_DIR
#error "DOGWALK_BUILD_BIN_DIR must be defined by the build"
#endif
#ifndef DOGWALK_INSTALLED_DATA_FROM_BIN
#error "DOGWALK_INSTALLED_DATA_FROM_BIN must be defined by the build"
#endif

namespace dogwalk {

namespace fs = std::filesystem;

namespace {

std::optional<std::string>& DataDirOption() {
  static std::optional<std::string> option;
  return option;
}

std::string DefaultDogIn(const std::string& dir) {
  return (fs::path(dir) / kDefaultDogInDataDir).generic_string();
}

bool HoldsDefaultDog(const std::string& dir) {
  std::error_code ec;
  return fs::is_regular_file(DefaultDogIn(dir), ec);
}

constexpr const char* kSuchAs = "such as an installed <prefix>/share/dogwalk or a source tree";

}  // namespace

std::string FindDataDir(const DataDirSearch& search) {
  if (search.override_dir) {
    const std::string& dir = *search.override_dir;
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) {
      throw InputError(FileLoc{search.override_name},
                       fmt::format("'{}' is not a folder; expected dogwalk's data folder, which "
                                   "holds {} ({})",
                                   dir, kDefaultDogInDataDir, kSuchAs));
    }
    if (!HoldsDefaultDog(dir)) {
      throw InputError(FileLoc{search.override_name},
                       fmt::format("'{}' holds no {}; expected dogwalk's data folder ({})", dir,
                                   kDefaultDogInDataDir, kSuchAs));
    }
    return dir;
  }
  std::vector<std::string> looked;
  if (!search.exe_dir.empty()) {
    std::error_code ec;
    if (!search.build_bin_dir.empty() && fs::equivalent(search.exe_dir, search.build_bin_dir, ec)) {
      if (HoldsDefaultDog(search.build_data_dir)) return search.build_data_dir;
      looked.push_back(fmt::format("{} (the source tree of the build in {})",
                                   DefaultDogIn(search.build_data_dir), search.build_bin_dir));
    }
    const std::string installed =
        (fs::path(search.exe_dir) / search.installed_from_bin).lexically_normal().generic_string();
    if (HoldsDefaultDog(installed)) return installed;
    looked.push_back(
        fmt::format("{} (installed beside the executable in {})", DefaultDogIn(installed),
                    search.exe_dir));
  }
  std::string where;
  for (const std::string& place : looked) where += (where.empty() ? "" : " and ") + place;
  if (where.empty()) where = "nothing, the executable's folder is unknown";
  throw InputError(
      FileLoc{"dogwalk"},
      fmt::format("cannot find the default dog: looked for {}; set DOGWALK_DATA_DIR or pass "
                  "--data-dir DIR to name dogwalk's data folder (the one holding {}), or name a "
                  "dog in the script with 'dog FILE'",
                  where, kDefaultDogInDataDir));
}

DataDirSearch ProcessDataDirSearch() {
  DataDirSearch search;
  if (DataDirOption()) {
    search.override_dir = DataDirOption();
    search.override_name = "--data-dir";
  } else if (const char* env = std::getenv("DOGWALK_DATA_DIR"); env != nullptr && *env != '\0') {
    search.override_dir = env;
    search.override_name = "DOGWALK_DATA_DIR";
  }
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) search.exe_dir = exe.parent_path().generic_string();
  search.build_bin_dir = DOGWALK_BUILD_BIN_DIR;
  search.build_data_dir = DOGWALK_SOURCE_DIR;
  search.installed_from_bin = DOGWALK_INSTALLED_DATA_FROM_BIN;
  return search;
}

void SetDataDirOption(std::string dir) { DataDirOption() = std::move(dir); }

void CheckDataDirOverride() {
  const DataDirSearch search = ProcessDataDirSearch();
  if (search.override_dir) FindDataDir(search);
}

}  // namespace dogwalk
