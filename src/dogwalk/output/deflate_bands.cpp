#include "dogwalk/output/deflate_bands.h"

#include <array>
#include <bit>
#include <cstring>

#include "dogwalk/common/check.h"

namespace dogwalk {
namespace {

// The low `length` bits of `code` (length <= 16) in reverse order.
uint32_t Reverse(uint32_t code, int length) {
  static constexpr std::array<uint8_t, 256> kByte = [] {
    std::array<uint8_t, 256> r{};
    for (int v = 0; v < 256; ++v) {
      for (int i = 0; i < 8; ++i) r[v] = static_cast<uint8_t>(r[v] | (((v >> i) & 1) << (7 - i)));
    }
    return r;
  }();
  const uint32_t r16 = uint32_t{kByte[code & 0xFF]} << 8 | kByte[(code >> 8) & 0xFF];
  return r16 >> (16 - length);
}

template <size_t N>
std::array<uint16_t, N> CanonicalCodes(const std::array<uint8_t, N>& lengths) {
  std::array<uint16_t, N> codes;
  dogwalk::CanonicalCodes(lengths.data(), N, codes.data());
  return codes;
}

// The flat-row block's fixed code. Literal/length: the 258-byte copy
// (symbol 285) 1 bit; literals 0..226 9 bits; literals 227..255, end of block
// and the other lengths 10 bits (1/2 + 227/512 + 58/1024 = 1: complete).
// Distance: 3 and 4 (symbols 2, 3, RGB and RGBA pixels) 2 bits, symbols
// 0, 1, 4, 5 5 bits, the rest 6 (2/4 + 4/32 + 24/64 = 1).
struct FlatCode {
  std::array<uint8_t, kDeflateLitLenSymbols> lit_len{};
  std::array<uint16_t, kDeflateLitLenSymbols> lit_code{};
  std::array<uint8_t, kDeflateDistanceSymbols> dist_len{};
  std::array<uint16_t, kDeflateDistanceSymbols> dist_code{};
  // The block header after BFINAL and BTYPE: (bits, count) pairs.
  std::array<std::pair<uint32_t, int>, 160> header{};
  int header_items = 0;
  size_t header_bits = 0;

  FlatCode() {
    for (int s = 0; s < kDeflateLitLenSymbols; ++s) lit_len[s] = s <= 226 ? 9 : 10;
    lit_len[285] = 1;
    for (int s = 0; s < kDeflateDistanceSymbols; ++s) dist_len[s] = 6;
    dist_len[2] = dist_len[3] = 2;
    dist_len[0] = dist_len[1] = dist_len[4] = dist_len[5] = 5;
    lit_code = CanonicalCodes(lit_len);
    dist_code = CanonicalCodes(dist_len);
    // The code-length code: 16 (repeat the previous length 3-6 times) 1 bit,
    // 9 and 10 3 bits, 1, 2, 5, 6 4 bits (1/2 + 2/8 + 4/16 = 1).
    std::array<uint8_t, 19> cl_len{};
    cl_len[16] = 1;
    cl_len[9] = cl_len[10] = 3;
    cl_len[1] = cl_len[2] = cl_len[5] = cl_len[6] = 4;
    const std::array<uint16_t, 19> cl_code = CanonicalCodes(cl_len);
    int sent = 19;  // code-length code lengths sent: up to the last non-zero in kDeflateCodeLengthOrder
    while (cl_len[kDeflateCodeLengthOrder[sent - 1]] == 0) --sent;
    Add(kDeflateLitLenSymbols - 257, 5);
    Add(kDeflateDistanceSymbols - 1, 5);
    Add(static_cast<uint32_t>(sent - 4), 4);
    for (int i = 0; i < sent; ++i) Add(cl_len[kDeflateCodeLengthOrder[i]], 3);
    std::array<uint8_t, kDeflateLitLenSymbols + kDeflateDistanceSymbols> all{};
    std::memcpy(all.data(), lit_len.data(), kDeflateLitLenSymbols);
    std::memcpy(all.data() + kDeflateLitLenSymbols, dist_len.data(), kDeflateDistanceSymbols);
    for (size_t i = 0; i < all.size();) {
      const uint8_t v = all[i];
      Add(cl_code[v], cl_len[v]);
      size_t run = 1;
      while (i + run < all.size() && all[i + run] == v) ++run;
      size_t left = run - 1;  // copies after the literal one
      while (left >= 3) {
        const size_t n = left < 6 ? left : 6;
        Add(cl_code[16], cl_len[16]);
        Add(static_cast<uint32_t>(n - 3), 2);
        left -= n;
      }
      for (; left > 0; --left) Add(cl_code[v], cl_len[v]);
      i += run;
    }
  }
  void Add(uint32_t bits, int count) {
    DOGWALK_CHECK_LT(header_items, static_cast<int>(header.size()));
    header[header_items++] = {bits, count};
    header_bits += static_cast<size_t>(count);
  }
};

const FlatCode& Flat() {
  static const FlatCode code;
  return code;
}

// Reads a deflate stream LSB-first from a 64-bit buffer; reading more than
// 64 bits past its end sets `bad` (the bits there read as 0).
class BitReader {
 public:
  BitReader(const uint8_t* data, size_t size) : data_(data), next_(data), end_(data + size) {
    Refill();
  }
  bool bad() const { return bad_; }
  // Bits read from the start.
  size_t pos() const { return static_cast<size_t>(next_ - data_) * 8 + past_end_ - static_cast<size_t>(count_); }
  bool past_end() const { return pos() > static_cast<size_t>(end_ - data_) * 8; }
  // The next 32 bits (at least; the buffer is refilled to 56 or more).
  uint64_t Peek() const { return buf_; }
  void Drop(int n) {
    buf_ >>= n;
    count_ -= n;
    if (count_ < 32) Refill();
  }
  // Away from the end: fills the buffer to 56 bits or more with one 8-byte
  // load and returns true, so up to 56 bits can be Consume()d without a
  // refill (a length's code and extra bits and its distance's take at most
  // 48). Near the end: false, and nothing is read.
  bool RefillFast() {
    if constexpr (std::endian::native == std::endian::little) {
      if (end_ - next_ >= 8) {
        uint64_t v;
        std::memcpy(&v, next_, 8);
        buf_ |= v << count_;
        next_ += (63 - count_) >> 3;
        count_ |= 56;
        return true;
      }
    }
    return false;
  }
  void Consume(int n) {
    buf_ >>= n;
    count_ -= n;
  }
  // At least 32 bits in the buffer (zeros past the end).
  void Ensure() {
    if (count_ < 32) Refill();
  }
  uint32_t Take(int n) {
    const uint32_t v = static_cast<uint32_t>(buf_ & ((uint64_t{1} << n) - 1));
    Drop(n);
    return v;
  }
  // Skips to the next byte boundary, then `bytes` whole bytes.
  void SkipBytes(size_t bytes) {
    const size_t at = (pos() + 7) / 8 + bytes;
    if (at > static_cast<size_t>(end_ - data_)) {
      bad_ = true;
      return;
    }
    next_ = data_ + at, buf_ = 0, count_ = 0, past_end_ = 0;
    Refill();
  }

 private:
  void Refill() {
    if (RefillFast()) return;
    while (count_ <= 56) {
      if (next_ < end_) {
        buf_ |= static_cast<uint64_t>(*next_++) << count_;
      } else {  // zeros past the end
        past_end_ += 8;
        if (past_end_ > 64) bad_ = true;
      }
      count_ += 8;
    }
  }

  const uint8_t* data_;
  const uint8_t* next_;
  const uint8_t* end_;
  uint64_t buf_ = 0;
  int count_ = 0;        // bits in buf_
  size_t past_end_ = 0;  // zero bits put in past the end
  bool bad_ = false;
};

// A Huffman code for decoding: a table on the next kFast bits, and for longer
// codes canonical decoding of the next 15 bits read most significant first:
// the codes of one length are consecutive numbers from that length's first.
// A dynamic block builds its own tables, so they are small: the bench
// frame's libdeflate bands (level 1, when that level used them) held about
// 25 blocks of about 2,000 codes each,
// and in render_bench's BM_FindDeflateEnd 9 bits for literals and lengths
// (8 for distances) walked as fast as 10 and faster than 11 or 12.
template <int kFast>
struct Decoder {
  // symbol << 5 | the bits it takes (its code and its extra bits); 0: a code
  // longer than kFast bits.
  std::array<uint16_t, 1 << kFast> fast{};
  std::array<uint16_t, 16> count{};   // codes of each length
  std::array<uint16_t, 16> first{};   // the first code of each length
  std::array<uint16_t, 16> offset{};  // where each length's symbols start in `symbol`
  std::array<uint16_t, 320> symbol{};  // by length, then by symbol
  std::array<uint8_t, 320> extra{};    // the extra bits after each symbol's code

  // `extra_bits`, if given, holds how many extra bits follow each symbol's
  // code (lengths and distances): Decode skips them too, since only where
  // the stream ends is wanted, not what it says.
  bool Build(const uint8_t* lengths, int n, const uint8_t* extra_bits = nullptr) {
    for (int s = 0; s < n; ++s) extra[s] = extra_bits ? extra_bits[s] : 0;
    count.fill(0);
    for (int s = 0; s < n; ++s) ++count[lengths[s]];
    count[0] = 0;
    int left = 1;
    for (int l = 1; l < 16; ++l) {
      left = 2 * left - count[l];
      if (left < 0) return false;  // over-subscribed
    }
    offset.fill(0);
    uint32_t code = 0;
    for (int l = 1; l < 16; ++l) {
      code = (code + count[l - 1]) << 1;
      first[l] = static_cast<uint16_t>(code);
      if (l < 15) offset[l + 1] = static_cast<uint16_t>(offset[l] + count[l]);
    }
    std::array<uint16_t, 16> next = offset;
    for (int s = 0; s < n; ++s) {
      if (lengths[s]) symbol[next[lengths[s]]++] = static_cast<uint16_t>(s);
    }
    fast.fill(0);
    for (int l = 1; l <= kFast; ++l) {
      for (int i = 0; i < count[l]; ++i) {
        const int s = symbol[offset[l] + i];
        const uint16_t entry = static_cast<uint16_t>(s << 5 | (l + extra[s]));
        for (uint32_t r = Reverse(first[l] + static_cast<uint32_t>(i), l); r < fast.size(); r += 1u << l) {
          fast[r] = entry;
        }
      }
    }
    return true;
  }

  int Decode(BitReader& in) const { return Decode<true>(in, in.Peek()); }
  // The symbol whose code starts `bits` (the reader's Peek(), taken before a
  // RefillFast() so the lookup need not wait for it); kRefill false: the
  // caller has RefillFast()ed the reader since.
  template <bool kRefill>
  int Decode(BitReader& in, uint64_t bits) const {
    const auto drop = [&](int n) {
      if constexpr (kRefill) {
        in.Drop(n);
      } else {
        in.Consume(n);
      }
    };
    const uint16_t e = fast[bits & (fast.size() - 1)];
    if (e) {
      drop(e & 31);
      return e >> 5;
    }
    // Longer than kFast bits (or no code at all).
    const uint32_t msb_first = Reverse(static_cast<uint32_t>(bits & 0x7FFF), 15);
    for (int l = kFast + 1; l < 16; ++l) {
      const uint32_t i = (msb_first >> (15 - l)) - first[l];
      if (i < count[l]) {
        const int s = symbol[offset[l] + i];
        drop(l + extra[s]);
        return s;
      }
    }
    return -1;
  }
};

}  // namespace

void CanonicalCodes(const uint8_t* lengths, size_t n, uint16_t* codes) {
  std::array<int, 16> count{};
  for (size_t s = 0; s < n; ++s) ++count[lengths[s]];
  count[0] = 0;
  std::array<uint32_t, 16> next{};
  uint32_t code = 0;
  for (int l = 1; l < 16; ++l) {
    code = (code + static_cast<uint32_t>(count[l - 1])) << 1;
    next[l] = code;
  }
  for (size_t s = 0; s < n; ++s) {
    codes[s] = lengths[s] ? static_cast<uint16_t>(Reverse(next[lengths[s]]++, lengths[s])) : 0;
  }
}

void DeflateBitWriter::Put(uint32_t bits, int count) {
  while (count > 0) {
    const size_t byte = bit_ >> 3;
    const int off = static_cast<int>(bit_ & 7);
    if (off == 0) out_[byte] = 0;
    const int take = count < 8 - off ? count : 8 - off;
    out_[byte] = static_cast<uint8_t>(out_[byte] | ((bits & ((1u << take) - 1)) << off));
    bits >>= take;
    count -= take;
    bit_ += static_cast<size_t>(take);
  }
}

void DeflateBitWriter::Align() { bit_ = (bit_ + 7) & ~size_t{7}; }

void DeflateBitWriter::EmptyStoredBlock() {
  Put(0, 3);  // BFINAL 0, BTYPE 00
  Align();
  Put(0x0000, 16);  // LEN
  Put(0xFFFF, 16);  // NLEN
}

void DeflateBitWriter::SkipTo(size_t bit) { bit_ = bit; }

size_t FlatRowsBlockBound(size_t rows, size_t row_bytes) {
  // Per row: the filter byte and a pixel as literals (10 bits each, at most
  // 4 bytes), a 3-bit copy per 258 bytes, and the rest (a 17-bit copy or two
  // 10-bit literals).
  const size_t row_bits = 10 * 5 + 3 * (row_bytes / 258 + 1) + 20;
  return (3 + Flat().header_bits + rows * row_bits + 10) / 8 + 2;
}

void FlatRowsBlock(DeflateBitWriter& out, const uint8_t* rows, size_t row_bytes, int channels,
                   size_t count, bool final) {
  DOGWALK_CHECK(channels == 3 || channels == 4);
  DOGWALK_CHECK(row_bytes >= 1 + static_cast<size_t>(channels));
  const FlatCode& f = Flat();
  const auto literal = [&](uint8_t v) { out.Put(f.lit_code[v], f.lit_len[v]); };
  out.Put(final ? 1 : 0, 1);
  out.Put(2, 2);  // BTYPE 10: dynamic Huffman codes
  for (int i = 0; i < f.header_items; ++i) out.Put(f.header[i].first, f.header[i].second);
  const int dist_symbol = channels - 1;  // distances 3 and 4
  for (size_t r = 0; r < count; ++r) {
    const uint8_t* row = rows + r * row_bytes;
    for (int i = 0; i <= channels; ++i) literal(row[i]);  // filter byte, first pixel
    size_t left = row_bytes - 1 - static_cast<size_t>(channels);
    for (; left >= 258; left -= 258) {
      out.Put(f.lit_code[285], f.lit_len[285]);
      out.Put(f.dist_code[dist_symbol], f.dist_len[dist_symbol]);
    }
    if (left >= 3) {
      int k = 27;  // the length symbol 257 + k whose base is the largest <= left (< 258)
      while (kDeflateLengthBase[k] > left) --k;
      out.Put(f.lit_code[257 + k], f.lit_len[257 + k]);
      out.Put(static_cast<uint32_t>(left - kDeflateLengthBase[k]), kDeflateLengthExtraBits[k]);
      out.Put(f.dist_code[dist_symbol], f.dist_len[dist_symbol]);
    } else {
      for (size_t i = row_bytes - left; i < row_bytes; ++i) literal(row[i]);
    }
  }
  out.Put(f.lit_code[256], f.lit_len[256]);  // end of block
}

uint32_t AdlerOfFlatRows(uint32_t adler, const uint8_t* rows, size_t row_bytes, int channels,
                         size_t count) {
  constexpr uint64_t kMod = 65521;
  DOGWALK_CHECK(channels == 3 || channels == 4);
  const uint64_t c = static_cast<uint64_t>(channels);
  DOGWALK_CHECK_EQ((row_bytes - 1) % c, 0u);
  const uint64_t n = row_bytes, w = (row_bytes - 1) / c;
  uint64_t a = adler & 0xFFFF, b = adler >> 16;
  for (size_t r = 0; r < count; ++r) {
    const uint8_t* row = rows + r * row_bytes;
    // The filter byte (weight n), then pixel byte j of repeat k at 1-based
    // position 2 + k c + j, weight n - 1 - k c - j: summed over k, w (c (w + 1) / 2 - j)
    // times the byte, which is whole since c w (w + 1) / 2 = c * (w (w + 1) / 2).
    uint64_t sum = row[0], weighted = n * row[0];
    for (uint64_t j = 0; j < c; ++j) {
      const uint64_t v = row[1 + j];
      sum += w * v;
      weighted += v * (c * (w * (w + 1) / 2) - w * j);
    }
    b = (b + n % kMod * a + weighted) % kMod;
    a = (a + sum) % kMod;
  }
  return static_cast<uint32_t>(b << 16 | a);
}

// Extra bits after each literal/length symbol and each distance symbol.
const std::array<uint8_t, 320>& LitLenExtra() {
  static const std::array<uint8_t, 320> extra = [] {
    std::array<uint8_t, 320> e{};
    for (int s = 257; s <= 285; ++s) e[s] = kDeflateLengthExtraBits[s - 257];
    return e;
  }();
  return extra;
}
const std::array<uint8_t, 32>& DistanceExtra() {
  static const std::array<uint8_t, 32> extra = [] {
    std::array<uint8_t, 32> e{};
    for (int s = 0; s < kDeflateDistanceSymbols; ++s) e[s] = kDeflateDistanceExtraBits[s];
    return e;
  }();
  return extra;
}

bool FindDeflateEnd(const uint8_t* data, size_t size, DeflateEnd& end) {
  using LitLenDecoder = Decoder<9>;
  using DistanceDecoder = Decoder<8>;
  static const LitLenDecoder kFixedLitLen = [] {
    std::array<uint8_t, 288> l{};
    for (int s = 0; s < 288; ++s) l[s] = s < 144 ? 8 : s < 256 ? 9 : s < 280 ? 7 : 8;
    LitLenDecoder d;
    d.Build(l.data(), 288, LitLenExtra().data());
    return d;
  }();
  static const DistanceDecoder kFixedDistance = [] {
    std::array<uint8_t, 30> l;
    l.fill(5);
    DistanceDecoder d;
    d.Build(l.data(), 30, DistanceExtra().data());
    return d;
  }();
  BitReader in(data, size);
  LitLenDecoder lit_len;  // a dynamic block's
  DistanceDecoder distance;
  for (;;) {
    const size_t header = in.pos();
    const bool final = in.Take(1) != 0;
    const uint32_t type = in.Take(2);
    if (type == 0) {
      in.Take(static_cast<int>((8 - in.pos() % 8) % 8));
      const uint32_t len = in.Take(16), nlen = in.Take(16);
      if (len != (~nlen & 0xFFFFu)) return false;
      in.SkipBytes(len);
      if (in.bad()) return false;
    } else if (type == 1 || type == 2) {
      const LitLenDecoder* ll = &kFixedLitLen;
      const DistanceDecoder* dd = &kFixedDistance;
      if (type == 2) {
        const int hlit = static_cast<int>(in.Take(5)) + 257;
        const int hdist = static_cast<int>(in.Take(5)) + 1;
        const int hclen = static_cast<int>(in.Take(4)) + 4;
        std::array<uint8_t, 19> cl{};
        for (int i = 0; i < hclen; ++i) cl[kDeflateCodeLengthOrder[i]] = static_cast<uint8_t>(in.Take(3));
        Decoder<7> cl_code;  // code-length codes are at most 7 bits
        if (hlit > 286 || hdist > 30 || !cl_code.Build(cl.data(), 19)) return false;
        std::array<uint8_t, 320> lengths{};
        for (int i = 0; i < hlit + hdist;) {
          const int s = cl_code.Decode(in);
          int repeat = 1;
          uint8_t value = 0;
          if (s < 0 || in.bad()) return false;
          if (s < 16) {
            value = static_cast<uint8_t>(s);
          } else if (s == 16) {
            if (i == 0) return false;
            value = lengths[i - 1];
            repeat = 3 + static_cast<int>(in.Take(2));
          } else if (s == 17) {
            repeat = 3 + static_cast<int>(in.Take(3));
          } else {
            repeat = 11 + static_cast<int>(in.Take(7));
          }
          if (i + repeat > hlit + hdist) return false;
          for (; repeat > 0; --repeat) lengths[i++] = value;
        }
        if (lengths[256] == 0) return false;  // no end-of-block code
        if (!lit_len.Build(lengths.data(), hlit, LitLenExtra().data()) ||
            !distance.Build(lengths.data() + hlit, hdist, DistanceExtra().data())) {
          return false;
        }
        ll = &lit_len, dd = &distance;
      }
      for (;;) {
        // The buffer holds 32 bits or more here, so the next code is in it:
        // it is looked up while the buffer refills. One refill for a symbol
        // and its distance, away from the end (where a stream cannot read
        // past it); near the end each read refills and checks.
        const uint64_t bits = in.Peek();
        const bool buffered = in.RefillFast();
        const int s = buffered ? ll->Decode<false>(in, bits) : ll->Decode<true>(in, bits);
        if (s >= 0 && s < 256) {
          if (!buffered && in.bad()) return false;
          continue;
        }
        if (s < 0 || (!buffered && in.bad())) return false;
        if (s == 256) break;
        if (s > 285) return false;  // its extra bits are taken with its code
        const int d = buffered ? dd->Decode<false>(in, in.Peek()) : dd->Decode(in);
        if (d < 0 || d >= kDeflateDistanceSymbols) return false;
        in.Ensure();
      }
    } else {
      return false;
    }
    if (in.bad() || in.past_end()) return false;
    if (final) {
      end.final_flag_bit = header;
      end.end_bit = in.pos();
      return true;
    }
    if (in.pos() >= size * 8) return false;
  }
}

}  // namespace dogwalk
