// OpenImageIO writing into an AtomicFile (common/atomic_file.h): the encoders
// write through this proxy instead of opening the file themselves, so every
// write is checked and a failure is reported when the file is committed.
// Internal to the output stage, the only one that includes OpenImageIO.
#pragma once

#include <OpenImageIO/filesystem.h>

#include "dogwalk/common/atomic_file.h"

namespace dogwalk {

class AtomicFileProxy final : public OIIO::Filesystem::IOProxy {
 public:
  explicit AtomicFileProxy(AtomicFile& file) : IOProxy(file.path(), Write), file_(file) {}
  const char* proxytype() const override { return "dogwalk::AtomicFile"; }
  // Always "all written": a failure is kept by the file and reported by
  // AtomicFile::Commit() with the system's reason.
  size_t write(const void* data, size_t size) override {
    file_.WriteAt(data, size, static_cast<uint64_t>(m_pos));
    m_pos += static_cast<int64_t>(size);
    return size;
  }
  size_t pwrite(const void* data, size_t size, int64_t offset) override {
    file_.WriteAt(data, size, static_cast<uint64_t>(offset));
    return size;
  }
  size_t size() const override { return static_cast<size_t>(file_.size()); }

 private:
  AtomicFile& file_;
};

}  // namespace dogwalk
