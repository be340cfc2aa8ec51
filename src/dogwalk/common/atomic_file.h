// Writing an output file all at once or not at all: data goes to a temporary
// file in the same folder, which is renamed over the target only when
// complete, so a failure or an interruption never leaves a partial file.
// Every writer of dogwalk (frames, diagram, trace, BVH) goes through here, so
// the rules below hold for every output (docs/robustness.md, "Outputs").
#pragma once

#include <sys/types.h>

#include <cstdint>
#include <functional>
#include <ostream>
#include <span>
#include <streambuf>
#include <string>
#include <string_view>
#include <vector>

namespace dogwalk {

// What may stand at an output's path, and what to do about it.
struct OutputRules {
  // A regular file (or a symbolic link) at the path is replaced; without
  // this it is refused with "<path> already exists; pass --overwrite ...".
  // A link is replaced by the new file, never written through.
  bool overwrite = false;
  // A character device or a FIFO at the path (/dev/null, a named pipe), and
  // "-", /dev/stdout, /dev/stderr, /dev/fd/N and /proc/self/fd/N, are
  // written directly, in order, with every write checked. Without this they
  // are refused: frames are files.
  bool streams = false;
  // Files this run reads (the script, the dog definition): never written,
  // whatever the path that names them (a link, another name, a hard link).
  std::vector<std::string> inputs;
};

// The temporary's name beside `path` (the same folder, so the rename is
// atomic): .<file name>.tmp-<machine>-<pid>-<16 random hex digits>. <machine>
// is the host name (at most 24 of its letters, digits, '.' and '_'; anything
// else made '_') and 8 hex digits of the boot id and pid namespace, so it
// differs between machines of one name and between containers, and a pid in
// it is one that this machine's kill(pid, 0) can judge. The random part makes
// the name unguessable. A file name too long for a temporary within
// NAME_MAX (255 bytes) is cut and given a hash: TempStem().
std::string TempPathFor(const std::string& path);
// The <file name> part of a temporary's name for `file_name`.
std::string TempStem(std::string_view file_name);

// Checks what stands at `path` against `rules` without writing anything:
// throws OutputError ("cannot write <path>: ...", or "<path> already exists;
// ...") for what the rules refuse. Returns true when the path will be written
// directly (a stream), false when a temporary is renamed over it.
bool CheckOutputPath(const std::string& path, const OutputRules& rules);

// A binary output file written whole or not at all, for writers that write
// as they go (the image encoders): appends are buffered, bytes already
// written can be rewritten (OpenEXR fills in its offset table last), and
// nothing throws until Commit(), so it can sit under C code that cannot
// carry an exception (libpng, inside OpenImageIO). Every write() is checked;
// the first failure (disk full, a file size limit) is kept and Commit()
// reports it with the system's reason. OpenImageIO's own PNG file writer
// ignores failed writes, which is why images are not written through it.
//
// The temporary is created with O_EXCL | O_NOFOLLOW under an unguessable
// name, so nothing placed in the folder beforehand (a link, a file) is ever
// written through. A stream target (OutputRules::streams) is written directly
// and in order: rewriting bytes already sent fails with "Illegal seek".
class AtomicFile {
 public:
  // Checks the path (CheckOutputPath) and creates the temporary or opens the
  // stream. Throws OutputError "cannot write <path>: <reason>". "-" is
  // standard output, named so in messages.
  AtomicFile(std::string path, const OutputRules& rules);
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
  // How messages name the output: the path, or "standard output".
  const std::string& name() const { return name_; }
  // Writes what is buffered, closes and renames the temporary over path
  // (without OutputRules::overwrite, only if nothing has appeared there
  // meanwhile: "<path> already exists; ..."). Throws OutputError "cannot
  // write <path>: <reason>" for the first failure, after removing the temporary.
  void Commit();

 private:
  static constexpr size_t kBufferBytes = 256 * 1024;
  bool Flush();
  std::string path_;
  std::string name_;
  std::string temp_path_;    // empty for a stream
  int fd_ = -1;
  int error_ = 0;            // errno of the first failed write, or 0
  uint64_t flushed_ = 0;     // bytes [0, flushed_) are in the file
  uint64_t size_ = 0;        // flushed_ + buffer_.size()
  std::vector<uint8_t> buffer_;
  bool done_ = false;        // committed, or the temporary is gone
  bool replace_ = false;     // OutputRules::overwrite
};

// Removes temporaries in `folder` left by a process of this machine that no
// longer runs (killed with SIGKILL, or it crashed): names as TempPathFor()
// makes them, with this machine's tag, whose <pid> is not a live process or
// is this process's own (a leftover of an earlier process with the same pid,
// as pid 1 in a container: call this before writing), and whose <file name>
// part `is_ours` accepts (a frame of this render's pattern, the trace file).
// Another machine's are never touched (this one cannot tell whether their
// process still runs). Returns how many were removed.
int RemoveStaleTemporaries(const std::string& folder,
                           const std::function<bool(std::string_view stem)>& is_ours);

// A text output file: write to stream(), then Commit(). The bytes go through
// an AtomicFile, with its rules and its checked writes. Destroyed without a
// Commit(), it removes the temporary file. Its constructor also removes this
// path's stale temporaries (RemoveStaleTemporaries).
class AtomicTextFile {
 public:
  AtomicTextFile(std::string path, const OutputRules& rules);
  ~AtomicTextFile();
  AtomicTextFile(const AtomicTextFile&) = delete;
  AtomicTextFile& operator=(const AtomicTextFile&) = delete;

  std::ostream& stream() { return stream_; }
  // Flushes, checks for write errors and renames into place (or, for a
  // stream, checks that everything was written). Throws OutputError with
  // the system's reason.
  void Commit();

 private:
  class Buffer : public std::streambuf {
   public:
    explicit Buffer(AtomicFile& file);
   protected:
    int_type overflow(int_type c) override;
    int sync() override;
   private:
    AtomicFile& file_;
    std::vector<char> bytes_;
  };
  AtomicFile file_;
  Buffer buffer_;
  std::ostream stream_;
};

}  // namespace dogwalk
