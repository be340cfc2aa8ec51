// Writing an output file all at once or not at all: data goes to a temporary
// file in the same folder, which is renamed over the target only when
// complete, so a failure or an interruption never leaves a partial file.
#pragma once

#include <cstdint>
#include <fstream>
#include <span>
#include <string>
#include <vector>

namespace dogwalk {

// A unique hidden temporary beside `path` (the same folder, so the rename is
// atomic): .<file name>.tmp-<host>-<pid>-<n>, the host name with anything but
// letters, digits, '.' and '_' made '_'. The host keeps renders on several
// machines writing into one shared folder out of each other's temporaries.
std::string TempPathFor(const std::string& path);

// Writes bytes to temp_path (which must not exist) with checked write()s,
// then renames it to path. On any failure (disk full, a file size limit, the
// folder gone) removes the temporary and throws OutputError "cannot write
// <path>: <reason>".
void WriteFileAtomically(std::span<const uint8_t> bytes, const std::string& temp_path,
                         const std::string& path);

// Removes temporaries left beside `paths` by a process of this machine that
// no longer runs (killed with SIGKILL, or the machine went down): names as
// TempPathFor() makes them for one of the paths, with this host, whose <pid>
// is not a live process. Only the given paths' temporaries are touched, so
// renders of other frames into the same folder are left alone, and another
// machine's are never touched (this one cannot tell whether their process
// still runs). Returns how many were removed.
int RemoveStaleTemporaries(const std::vector<std::string>& paths);

// A text output file: write to stream(), then Commit(). Destroyed without a
// Commit(), it removes the temporary file. Throws OutputError when the
// temporary file cannot be created (e.g. the folder is missing).
class AtomicTextFile {
 public:
  explicit AtomicTextFile(std::string path);
  ~AtomicTextFile();
  AtomicTextFile(const AtomicTextFile&) = delete;
  AtomicTextFile& operator=(const AtomicTextFile&) = delete;

  std::ostream& stream() { return stream_; }
  // Flushes, checks for write errors and renames into place.
  void Commit();

 private:
  std::string path_;
  std::string temp_path_;
  std::ofstream stream_;
  bool committed_ = false;
};

}  // namespace dogwalk
