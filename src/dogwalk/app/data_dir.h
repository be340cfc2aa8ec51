// Where dogwalk finds its data folder: the default dog and the example scenes,
// laid out as in the source tree (scenes/*.txt, scenes/dogs/default.dog), so a
// source checkout and an installed <prefix>/share/dogwalk are both data folders
// and the example scripts' relative `dog` lines work from either.
#pragma once

#include <optional>
#include <string>

namespace dogwalk {

// The default dog definition, relative to a data folder.
inline constexpr const char* kDefaultDogInDataDir = "scenes/dogs/default.dog";

// Everything the search looks at. ProcessDataDirSearch() fills it for the
// running process; tests fill it by hand over a fake folder layout.
struct DataDirSearch {
  std::optional<std::string> override_dir;  // --data-dir or DOGWALK_DATA_DIR, as given
  std::string override_name;                // "--data-dir" or "DOGWALK_DATA_DIR", for messages
  std::string exe_dir;         // folder of the running executable; empty if unknown
  std::string build_bin_dir;   // the build tree's executables folder (compiled in)
  std::string build_data_dir;  // the source tree (compiled in): used only from build_bin_dir
  std::string installed_from_bin;  // bin folder -> data folder, e.g. "../share/dogwalk"
};

// The data folder, first of:
//  1. the override: used as given; InputError (at override_name) if it is not
//     a folder or holds no kDefaultDogInDataDir, even when no default dog is
//     needed, since the user asked for it;
//  2. build_data_dir, verbatim, if the executable runs from build_bin_dir (the
//     same folder, by identity) and the source tree holds the default dog, so
//     a binary copied or installed elsewhere never reads the source tree;
//  3. exe_dir/installed_from_bin (lexically normalized) if it holds the dog.
// Otherwise InputError naming every place looked at and how to override.
std::string FindDataDir(const DataDirSearch& search);

// The running process's search: the --data-dir option (SetDataDirOption) over
// DOGWALK_DATA_DIR (an empty value counts as unset), /proc/self/exe, and the
// build-tree and install locations compiled in by CMake.
DataDirSearch ProcessDataDirSearch();

// Records --data-dir for this process. The CLI calls it once, after parsing
// the command line and before running the command.
void SetDataDirOption(std::string dir);

// FindDataDir(ProcessDataDirSearch()) when an override is set, so a wrong
// override fails (exit 2) before any command runs; no-op otherwise.
void CheckDataDirOverride();

}  // namespace dogwalk
