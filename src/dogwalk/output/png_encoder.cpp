#include "dogwalk/output/png_encoder.h"

#include <libdeflate.h>

#include <algorithm>
#include <cstring>
#include <new>

#include "dogwalk/common/check.h"
#include "dogwalk/output/deflate_bands.h"
#include "dogwalk/output/run_deflate.h"

namespace dogwalk {
namespace {

void PutBe32(uint8_t* p, uint32_t v) {
  p[0] = static_cast<uint8_t>(v >> 24);
  p[1] = static_cast<uint8_t>(v >> 16);
  p[2] = static_cast<uint8_t>(v >> 8);
  p[3] = static_cast<uint8_t>(v);
}

// A zlib stream's header: deflate, 32 KB window, fastest, no dictionary
// (0x7801 % 31 == 0).
constexpr uint8_t kZlibHeader[2] = {0x78, 0x01};

// A zlib stream of stored (uncompressed) deflate blocks: --png-compression 0.
// libdeflate 1.14 (Debian 12) has no level 0; its adler32 is used.
size_t StoredZlibSize(size_t size) { return 2 + StoredDeflateSize(size) + 4; }
void StoredZlib(const uint8_t* data, size_t size, uint8_t* o) {
  o[0] = kZlibHeader[0], o[1] = kZlibHeader[1];
  StoredDeflate(data, size, o + 2);
  PutBe32(o + 2 + StoredDeflateSize(size), libdeflate_adler32(1, data, size));
}

// Runs of at least this many rows of one colour each are written by
// FlatRowsBlock; shorter ones stay in libdeflate's stream with their
// neighbours (a band costs a libdeflate call and the matches across it).
constexpr int kMinFlatRun = 8;
// Level 1 is RunDeflate's (run_deflate.h). Flat bands are for the other
// fast levels: at 4 and above libdeflate's own code for a run of background
// is smaller than FlatRowsBlock's (a few bytes a row), and whoever asks for
// those levels asks for small files.
constexpr int kRunLevel = 1;
constexpr int kMaxBandedLevel = 3;
size_t RunZlibBound(size_t size) { return 2 + RunDeflate::Bound(size) + 4; }

}  // namespace

constexpr size_t kHead = 8 + 25 + 8;  // signature, IHDR chunk, IDAT length and type
constexpr size_t kTail = 4 + 12;      // IDAT CRC, IEND chunk
constexpr uint64_t kCompressorBytes = 1u << 20;

// What splitting the rows into bands may add to libdeflate's bound of the
// whole image: at most 2 * height / kMinFlatRun + 1 bands, each with its own
// libdeflate call (its bound's constant part) and an empty stored block (5
// bytes); a flat band is only made when its block is smaller than its rows.
static uint64_t BandSlackBytes(int height) {
  const uint64_t bands = 2 * static_cast<uint64_t>(height) / kMinFlatRun + 1;
  return bands * (libdeflate_deflate_compress_bound(nullptr, 0) + 5);
}

uint64_t PngEncoder::MaxBytes(int width, int height) {
  const uint64_t raw = (1 + static_cast<uint64_t>(width) * 3) * static_cast<uint64_t>(height);
  const uint64_t file = kHead + std::max<uint64_t>({libdeflate_zlib_compress_bound(nullptr, raw) + BandSlackBytes(height), StoredZlibSize(raw), RunZlibBound(raw)}) + kTail;
  return raw + file + kCompressorBytes;
}

PngEncoder::PngEncoder(int level) : level_(level) {
  DOGWALK_CHECK(level >= 0 && level <= 9);
  if (level_ == kRunLevel) {
    run_ = std::make_unique<RunDeflate>();
  } else if (level_ > 0) {
    compressor_ = libdeflate_alloc_compressor(level_);
    if (!compressor_) throw std::bad_alloc();
  }
}

PngEncoder::~PngEncoder() {
  if (compressor_) libdeflate_free_compressor(compressor_);
}

void PngEncoder::Begin(int width, int height, int channels) {
  DOGWALK_CHECK(width > 0 && height > 0 && (channels == 3 || channels == 4));
  width_ = width, height_ = height, channels_ = channels;
  stride_ = 1 + static_cast<size_t>(width) * channels;
  // resize keeps the filter bytes (0) of a same-sized image; set them all anyway.
  raw_.resize(stride_ * height);
  for (int y = 0; y < height; ++y) raw_[y * stride_] = 0;
}

std::span<const uint8_t> PngEncoder::Finish() {
  static constexpr uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  const bool banded = compressor_ && level_ <= kMaxBandedLevel && FindBands();
  if (compressor_ || run_) {
    const size_t need = kHead +
                        (run_      ? RunZlibBound(raw_.size())
                         : banded ? BandedBound()
                                  : libdeflate_zlib_compress_bound(compressor_, raw_.size())) +
                        kTail;
    if (need > file_capacity_) {
      file_.reset(new uint8_t[need]);
      file_capacity_ = need;
    }
  }
  size_t zlib_size = 0;
  if (run_) {
    uint8_t* const z = file_.get() + kHead;
    z[0] = kZlibHeader[0], z[1] = kZlibHeader[1];
    const size_t n = run_->Compress(raw_.data(), raw_.size(), static_cast<size_t>(channels_), stride_, z + 2);
    PutBe32(z + 2 + n, libdeflate_adler32(1, raw_.data(), raw_.size()));
    zlib_size = 2 + n + 4;
  } else if (banded) {
    zlib_size = BandedZlib();
  } else if (compressor_) {
    zlib_size = libdeflate_zlib_compress(compressor_, raw_.data(), raw_.size(), file_.get() + kHead,
                                         file_capacity_ - kHead - kTail);
    DOGWALK_CHECK(zlib_size > 0);  // the bound always fits
  } else {
    zlib_size = StoredZlibSize(raw_.size());
    if (kHead + zlib_size + kTail > file_capacity_) {
      file_capacity_ = kHead + zlib_size + kTail;
      file_.reset(new uint8_t[file_capacity_]);
    }
    StoredZlib(raw_.data(), raw_.size(), file_.get() + kHead);
  }
  DOGWALK_CHECK(zlib_size <= 0x7FFFFFFFu);
  uint8_t* p = file_.get();
  std::memcpy(p, kSignature, 8);
  uint8_t* ihdr = p + 8;
  PutBe32(ihdr, 13);
  std::memcpy(ihdr + 4, "IHDR", 4);
  PutBe32(ihdr + 8, static_cast<uint32_t>(width_));
  PutBe32(ihdr + 12, static_cast<uint32_t>(height_));
  ihdr[16] = 8;   // bit depth
  ihdr[17] = channels_ == 4 ? 6 : 2;  // colour type: RGBA or RGB
  ihdr[18] = 0;   // compression: deflate
  ihdr[19] = 0;   // filter method 0
  ihdr[20] = 0;   // not interlaced
  PutBe32(ihdr + 21, libdeflate_crc32(0, ihdr + 4, 17));
  uint8_t* idat = p + 33;
  PutBe32(idat, static_cast<uint32_t>(zlib_size));
  std::memcpy(idat + 4, "IDAT", 4);
  uint8_t* tail = p + kHead + zlib_size;
  PutBe32(tail, libdeflate_crc32(0, idat + 4, zlib_size + 4));
  PutBe32(tail + 4, 0);
  std::memcpy(tail + 8, "IEND", 4);
  PutBe32(tail + 12, libdeflate_crc32(0, tail + 8, 4));
  return {p, kHead + zlib_size + kTail};
}

bool PngEncoder::FindBands() {
  bands_.clear();
  const size_t pixels = static_cast<size_t>(width_) * channels_;
  int run = 0;  // flat rows ending at y
  int band_start = 0;
  const auto close_flat_run = [&](int end) {  // rows [end - run, end) are flat
    if (run < kMinFlatRun || FlatRowsBlockBound(run, stride_) >= run * stride_) return;
    const int flat_start = end - run;
    if (flat_start > band_start) bands_.push_back({band_start, flat_start, false});
    bands_.push_back({flat_start, end, true});
    band_start = end;
  };
  for (int y = 0; y < height_; ++y) {
    const uint8_t* px = raw_.data() + static_cast<size_t>(y) * stride_ + 1;
    if (width_ > 1 && std::memcmp(px, px + channels_, pixels - channels_) == 0) {
      ++run;
    } else {
      close_flat_run(y);
      run = 0;
    }
  }
  close_flat_run(height_);
  if (band_start < height_) bands_.push_back({band_start, height_, false});
  return std::any_of(bands_.begin(), bands_.end(), [](const Band& b) { return b.flat; });
}

size_t PngEncoder::BandedBound() const {
  size_t bytes = 2 + 4;  // zlib header, Adler-32
  for (const Band& b : bands_) {
    const size_t count = static_cast<size_t>(b.end - b.begin);
    bytes += b.flat ? FlatRowsBlockBound(count, stride_)
                    : 5 + libdeflate_deflate_compress_bound(compressor_, count * stride_);
  }
  return bytes;
}

// The zlib stream of the bands: a flat band is one FlatRowsBlock; a band of
// other rows is libdeflate's raw deflate stream, started on a byte boundary
// (after an empty stored block) and with its final block's BFINAL cleared
// unless it is the last band, so the next block follows its end-of-block code.
// BandedBound() holds it.
size_t PngEncoder::BandedZlib() {
  uint8_t* const z = file_.get() + kHead;
  const size_t capacity = file_capacity_ - kHead - kTail;
  z[0] = kZlibHeader[0], z[1] = kZlibHeader[1];
  DeflateBitWriter out(z + 2);
  uint32_t adler = 1;  // of the rows so far
  for (size_t i = 0; i < bands_.size(); ++i) {
    const Band& b = bands_[i];
    const bool last = i + 1 == bands_.size();
    const uint8_t* rows = raw_.data() + static_cast<size_t>(b.begin) * stride_;
    const size_t count = static_cast<size_t>(b.end - b.begin);
    if (b.flat) {
      DOGWALK_CHECK_LE(2 + out.bytes() + FlatRowsBlockBound(count, stride_), capacity);
      FlatRowsBlock(out, rows, stride_, channels_, count, last);
      adler = AdlerOfFlatRows(adler, rows, stride_, channels_, count);
      continue;
    }
    adler = libdeflate_adler32(adler, rows, count * stride_);
    if (out.bit() > 0) out.EmptyStoredBlock();
    const size_t at = out.bytes();
    const size_t n = libdeflate_deflate_compress(compressor_, rows, count * stride_, z + 2 + at,
                                                 capacity - 2 - at - 4);
    DOGWALK_CHECK(n > 0);  // within BandedBound()
    DeflateEnd end;
    DOGWALK_CHECK(FindDeflateEnd(z + 2 + at, n, end));
    if (!last) z[2 + at + end.final_flag_bit / 8] &= static_cast<uint8_t>(~(1u << (end.final_flag_bit % 8)));
    // The next block starts in the bits after its end-of-block code, which
    // libdeflate pads with zeros; cleared here so nothing depends on that.
    if (end.end_bit % 8) z[2 + at + end.end_bit / 8] &= static_cast<uint8_t>((1u << (end.end_bit % 8)) - 1);
    out.SkipTo(8 * at + end.end_bit);
  }
  out.Align();
  size_t size = 2 + out.bytes();
  DOGWALK_CHECK_LE(size + 4, capacity);
  PutBe32(z + size, adler);
  return size + 4;
}

}  // namespace dogwalk
