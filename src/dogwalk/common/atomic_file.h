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
// atomic): .<file name>.tmp-<machine>-<pid>-<n>. <machine> is the host name
// (at most 24 of its letters, digits, '.' and '_'; anything else made '_')
// and 8 hex digits of the boot id and pid namespace, so it differs between
// machines of one name and between containers, and a pid in it is one that
// this machine's kill(pid, 0) can judge. It keeps renders on several
// machines writing into one shared folder out of each other's temporaries.
std::string TempPathFor(const std::string& path);

// Writes bytes to a new temporary (TempPathFor; another name is taken if a
// leftover has this one) with checked write()s, then renames it to path. On
// any failure (disk full, a file size limit, the folder gone) removes the
// temporary and throws OutputError "cannot write <path>: <reason>".
void WriteFileAtomically(std::span<const uint8_t> bytes, const std::string& path);

// Removes temporaries left beside `paths` by a process of this machine that
// no longer runs (killed with SIGKILL, or it crashed): names as
// TempPathFor() makes them for one of the paths, with this machine's tag,
// whose <pid> is not a live process or is this process's own (a leftover of
// an earlier process with the same pid, as pid 1 in a container: call this
// before writing any of the paths). Only the given paths' temporaries are
// touched, so renders of other frames into the same folder are left alone,
// and another machine's are never touched (this one cannot tell whether
// their process still runs). Returns how many were removed.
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
