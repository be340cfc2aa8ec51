#include "dogwalk/output/exr_chunk_writer.h"

#include <algorithm>
#include <bit>
#include <cstring>

#include <OpenEXR/ImfIO.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfThreading.h>
#include <OpenEXR/ImfVersion.h>

#include "dogwalk/common/check.h"

namespace dogwalk {
namespace {

// Blocks go to OpenEXR at most this many rows at a time (a multiple of every
// block height), so its pool has blocks to compress in parallel per call
// (with 32 rows a call an EXR frame took 1.6x as long: docs/performance.md).
constexpr int kMaxRowsPerCall = 256;

// An Imf::OStream into a buffer that only grows (so it is not zero-filled
// again for every file); OpenEXR seeks back to fill in its offset table
// last, so writes may land before the end. size() is what was written.
class MemoryStream final : public Imf::OStream {
 public:
  explicit MemoryStream(UninitializedVector<char>& bytes) : Imf::OStream("memory"), bytes_(bytes) {}
  void write(const char c[], int n) override {
    const size_t end = pos_ + static_cast<size_t>(n);
    if (end > bytes_.size()) bytes_.resize(std::max(end, bytes_.size() * 2));
    std::memcpy(bytes_.data() + pos_, c, static_cast<size_t>(n));
    pos_ = end;
    size_ = std::max(size_, end);
  }
  uint64_t tellp() override { return pos_; }
  void seekp(uint64_t pos) override { pos_ = pos; }
  size_t size() const { return size_; }

 private:
  UninitializedVector<char>& bytes_;
  size_t pos_ = 0, size_ = 0;
};

// OpenEXR's files are little-endian (Imf::Xdr).
void PutLe(char* p, uint64_t v, int bytes) {
  for (int i = 0; i < bytes; ++i) p[i] = static_cast<char>(v >> (8 * i));
}
uint64_t GetLe(const char* p, int bytes) {
  uint64_t v = 0;
  for (int i = 0; i < bytes; ++i) v |= static_cast<uint64_t>(static_cast<unsigned char>(p[i])) << (8 * i);
  return v;
}

// The version field's long-names flag, as OpenEXR sets it: a name or type
// name of an attribute, or a channel name, longer than 31 characters.
bool UsesLongNames(const Imf::Header& header) {
  for (auto it = header.begin(); it != header.end(); ++it) {
    if (std::strlen(it.name()) >= 32 || std::strlen(it.attribute().typeName()) >= 32) return true;
  }
  for (auto it = header.channels().begin(); it != header.channels().end(); ++it) {
    if (std::strlen(it.name()) >= 32) return true;
  }
  return false;
}

}  // namespace

int ExrLinesPerBlock(Imf::Compression c) {
  switch (c) {
    case Imf::NO_COMPRESSION:
    case Imf::RLE_COMPRESSION:
    case Imf::ZIPS_COMPRESSION: return 1;
    case Imf::ZIP_COMPRESSION:
    case Imf::PXR24_COMPRESSION: return 16;
    case Imf::PIZ_COMPRESSION:
    case Imf::B44_COMPRESSION:
    case Imf::B44A_COMPRESSION:
    case Imf::DWAA_COMPRESSION: return 32;
    case Imf::DWAB_COMPRESSION: return 256;
    default: break;
  }
  DOGWALK_CHECK(!"an OpenEXR compression dogwalk does not write");
  return 1;
}

ExrChunkWriter::ExrChunkWriter() = default;
ExrChunkWriter::~ExrChunkWriter() = default;

void ExrChunkWriter::Write(const Imf::Header& header, const Image& image, const ExrRows& rows,
                           AtomicFile& file) {
  header.sanityCheck();  // as Imf::OutputFile does; throws on a bad header
  const Imath::Box2i dw = header.dataWindow();
  const int w = image.width(), h = image.height();
  DOGWALK_CHECK(dw.min.x == 0 && dw.min.y == 0 && dw.max.x == w - 1 && dw.max.y == h - 1);
  DOGWALK_CHECK(header.lineOrder() == Imf::INCREASING_Y && !header.hasType() &&
                !header.hasTileDescription());
  if (!cache_valid_ || compression_ != header.compression() ||
      zip_level_ != header.zipCompressionLevel() || dwa_level_ != header.dwaCompressionLevel() ||
      width_ != w || !(background_ == image.background()) || !(channels_ == header.channels())) {
    background_blocks_.clear();
    compression_ = header.compression();
    zip_level_ = header.zipCompressionLevel();
    dwa_level_ = header.dwaCompressionLevel();
    width_ = w;
    background_ = image.background();
    channels_ = header.channels();
    cache_valid_ = true;
  }

  // Magic number, version and header, then the offset table (filled in last),
  // as Imf::OutputFile writes them.
  {
    MemoryStream stream(mini_);
    char field[8];
    PutLe(field, static_cast<uint32_t>(Imf::MAGIC), 4);
    PutLe(field + 4, static_cast<uint32_t>(Imf::EXR_VERSION | (UsesLongNames(header) ? Imf::LONG_NAMES_FLAG : 0)), 4);
    stream.write(field, 8);
    header.writeTo(stream);
    file.Append({reinterpret_cast<const uint8_t*>(mini_.data()), stream.size()});
  }
  const int lines = ExrLinesPerBlock(header.compression());
  const int blocks = (h + lines - 1) / lines;
  const uint64_t table_at = file.size();
  offsets_.assign(static_cast<size_t>(blocks), 0);
  std::vector<char> table(static_cast<size_t>(blocks) * 8, 0);
  file.Append({reinterpret_cast<const uint8_t*>(table.data()), table.size()});

  auto block_rows = [&](int b) { return std::min(lines, h - b * lines); };
  auto drawn = [&](int b) {
    for (int y = b * lines, end = y + block_rows(b); y < end; ++y) {
      if (image.RowHasDrawing(y)) return true;
    }
    return false;
  };
  std::vector<bool> store;
  for (int b = 0; b < blocks;) {
    if (!drawn(b)) {
      const auto cached = background_blocks_.find(block_rows(b));
      if (cached != background_blocks_.end()) {
        offsets_[b] = file.size();
        AppendChunk(b * lines, cached->second.data(), cached->second.size(), file);
        ++cached_blocks_;
        ++b;
        continue;
      }
    }
    // A run of blocks to compress: drawn ones and background ones not cached
    // yet, up to the next cached one.
    store.clear();
    int e = b;
    while (e < blocks && (e - b + 1) * lines <= kMaxRowsPerCall) {
      const bool background = !drawn(e);
      if (background && e > b && background_blocks_.count(block_rows(e))) break;
      store.push_back(background);
      ++e;
    }
    CompressRows(header, b * lines, std::min(h, e * lines), rows, store, b, file);
    b = e;
  }
  for (int b = 0; b < blocks; ++b) PutLe(table.data() + b * 8, offsets_[b], 8);
  file.WriteAt(table.data(), table.size(), table_at);
}

// Without compression a line's block is its channels one after another, in
// the channel list's (alphabetical) order, each the line's values as the
// file stores them (little-endian): what Imf::OutputFile writes, so the
// slices can be copied straight into it when each is of its channel's type
// and sampled 1:1. False when they are not (the caller uses OpenEXR).
bool ExrChunkWriter::WriteUncompressedRows(const Imf::Header& header, int y0, int y1,
                                           const ExrRows& rows, const std::vector<bool>& store,
                                           int first_block, AtomicFile& file) {
  if constexpr (std::endian::native != std::endian::little) return false;
  Imf::FrameBuffer fb;
  rows(y0, y1, fb);
  const int w = header.dataWindow().max.x - header.dataWindow().min.x + 1;
  struct Source {
    const char* base;
    size_t x_stride, y_stride, bytes;
  };
  std::vector<Source> sources;
  size_t line_bytes = 0;
  for (auto it = header.channels().begin(); it != header.channels().end(); ++it) {
    const Imf::Slice* slice = fb.findSlice(it.name());
    if (!slice || slice->type != it.channel().type || slice->xSampling != 1 || slice->ySampling != 1 ||
        it.channel().xSampling != 1 || it.channel().ySampling != 1) {
      return false;
    }
    const size_t bytes = it.channel().type == Imf::HALF ? 2 : 4;
    sources.push_back({slice->base, slice->xStride, slice->yStride, bytes});
    line_bytes += bytes * static_cast<size_t>(w);
  }
  line_.resize(8 + line_bytes);
  for (int y = y0; y < y1; ++y) {
    char* out = line_.data();
    PutLe(out, static_cast<uint32_t>(y), 4);
    PutLe(out + 4, line_bytes, 4);
    out += 8;
    for (const Source& src : sources) {
      const char* in = src.base + static_cast<ptrdiff_t>(y) * static_cast<ptrdiff_t>(src.y_stride);
      if (src.x_stride == src.bytes) {  // the line's values one after another: one copy
        std::memcpy(out, in, src.bytes * static_cast<size_t>(w));
        out += src.bytes * static_cast<size_t>(w);
      } else if (src.bytes == 2) {
        for (int x = 0; x < w; ++x, out += 2, in += src.x_stride) std::memcpy(out, in, 2);
      } else {
        for (int x = 0; x < w; ++x, out += 4, in += src.x_stride) std::memcpy(out, in, 4);
      }
    }
    const int k = y - y0;
    offsets_[first_block + k] = file.size();
    if (store[k]) background_blocks_.try_emplace(1, line_.begin() + 8, line_.end());
    ++compressed_blocks_;
    file.Append({reinterpret_cast<const uint8_t*>(line_.data()), line_.size()});
  }
  return true;
}

void ExrChunkWriter::CompressRows(const Imf::Header& header, int y0, int y1, const ExrRows& rows,
                                  const std::vector<bool>& store, int first_block, AtomicFile& file) {
  if (header.compression() == Imf::NO_COMPRESSION &&
      WriteUncompressedRows(header, y0, y1, rows, store, first_block, file)) {
    return;
  }
  // The same header over rows [y0, y1): OpenEXR numbers blocks from the data
  // window's top, so with y0 on a block boundary its blocks are the frame's.
  Imf::Header part(header);
  part.dataWindow() = Imath::Box2i(Imath::V2i(0, y0), Imath::V2i(header.dataWindow().max.x, y1 - 1));
  MemoryStream stream(mini_);
  size_t at = 0;
  {
    Imf::OutputFile out(stream, part, Imf::globalThreadCount());
    at = static_cast<size_t>(stream.tellp());  // past its header and offset table
    Imf::FrameBuffer fb;
    rows(y0, y1, fb);
    out.setFrameBuffer(fb);
    out.writePixels(y1 - y0);
  }
  // Its blocks, in order and each as the frame's file holds it (y, size,
  // bytes), go to the file in one piece.
  const int lines = ExrLinesPerBlock(header.compression());
  const size_t begin = at;
  const uint64_t file_at = file.size();
  for (size_t k = 0; k < store.size(); ++k) {
    DOGWALK_CHECK_LE(at + 8, stream.size());
    const int y = static_cast<int>(static_cast<int32_t>(GetLe(&mini_[at], 4)));
    const size_t size = static_cast<size_t>(GetLe(&mini_[at + 4], 4));
    DOGWALK_CHECK_EQ(y, y0 + static_cast<int>(k) * lines);
    DOGWALK_CHECK_LE(at + 8 + size, stream.size());
    offsets_[first_block + k] = file_at + (at - begin);
    if (store[k]) {
      background_blocks_.try_emplace(std::min(lines, y1 - y), mini_.begin() + at + 8,
                                     mini_.begin() + at + 8 + size);
    }
    ++compressed_blocks_;
    at += 8 + size;
  }
  DOGWALK_CHECK_EQ(at, stream.size());
  file.Append({reinterpret_cast<const uint8_t*>(mini_.data() + begin), at - begin});
}

void ExrChunkWriter::AppendChunk(int y, const char* data, size_t size, AtomicFile& file) {
  char head[8];
  PutLe(head, static_cast<uint32_t>(y), 4);
  PutLe(head + 4, size, 4);
  file.Append({reinterpret_cast<const uint8_t*>(head), 8});
  file.Append({reinterpret_cast<const uint8_t*>(data), size});
}

}  // namespace dogwalk
