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

// A unique temporary path in the same folder as `path` (so rename is atomic).
std::string TempPathBeside(const std::string& path);
// Renames `temp_path` to `path`; on failure removes the temp file and throws
// OutputError naming `path`.
void CommitTempFile(const std::string& temp_path, const std::string& path);

// Writes bytes to temp_path (which must not exist) with checked write()s,
// then renames it to path. On any failure (disk full, a file size limit, the
// folder gone) removes the temporary and throws OutputError "cannot write
// <path>: <reason>".
void WriteFileAtomically(std::span<const uint8_t> bytes, const std::string& temp_path,
                         const std::string& path);

// Removes temporaries left beside `paths` by a process that no longer runs
// (killed with SIGKILL, or the machine went down): files named
// .<file name>.tmp-<pid>-<n> for one of the paths, whose <pid> is not a live
// process on this machine. Only the given paths' temporaries are touched, so
// renders of other frames into the same folder are left alone. Returns how
// many were removed.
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
