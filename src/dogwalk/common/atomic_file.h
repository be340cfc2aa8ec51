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

// A binary output file written whole or not at all, for writers that write
// as they go (the image encoders): appends are buffered, bytes already
// written can be rewritten (OpenEXR fills in its offset table last), and
// nothing throws until Commit(), so it can sit under C code that cannot
// carry an exception (libpng, inside OpenImageIO). Every write() is checked;
// the first failure (disk full, a file size limit) is kept and Commit()
// reports it with the system's reason. OpenImageIO's own PNG file writer
// ignores failed writes, which is why images are not written through it.
class AtomicFile {
 public:
  // Creates the temporary (TempPathFor; another name is taken if a leftover
  // has this one). Throws OutputError "cannot write <path>: <reason>".
  explicit AtomicFile(std::string path);
  // Removes the temporary unless committed.
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  // Writes size bytes at offset; past the end extends the file (a gap reads
  // as zeros).
  void WriteAt(const void* data, size_t size, uint64_t offset);
  void Append(std::span<const uint8_t> bytes) { WriteAt(bytes.data(), bytes.size(), size_); }
  uint64_t size() const { return size_; }
  const std::string& path() const { return path_; }
  // Writes what is buffered, closes and renames the temporary over path.
  // Throws OutputError "cannot write <path>: <reason>" for the first
  // failure, after removing the temporary.
  void Commit();

 private:
  static constexpr size_t kBufferBytes = 256 * 1024;
  bool Flush();
  std::string path_;
  std::string temp_path_;
  int fd_ = -1;
  int error_ = 0;            // errno of the first failed write, or 0
  uint64_t flushed_ = 0;     // bytes [0, flushed_) are in the file
  uint64_t size_ = 0;        // flushed_ + buffer_.size()
  std::vector<uint8_t> buffer_;
  bool done_ = false;        // committed, or the temporary is gone
};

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
