#include "dogwalk/output/run_deflate.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "dogwalk/common/check.h"
#include "dogwalk/output/deflate_bands.h"

namespace dogwalk {
namespace {

constexpr int kCodeLengthSymbols = 19;
constexpr int kEndOfBlock = 256;
constexpr size_t kMinMatch = 3, kMaxMatch = 258, kWindow = 32768;
// A hashed match must be this long: a 3-byte match far back costs about
// what its three literals do.
constexpr size_t kMinHashedMatch = 4;
// A run (or a match with the row above) at least this long is taken without
// looking in the hash table.
constexpr size_t kGoodRun = 16;
constexpr int kHashBits = 15;
// Tokens per block: each block has its own codes, so a block follows what
// its part of the frame holds; its header is about 60-80 bytes.
constexpr size_t kBlockTokens = 16384;
constexpr size_t kMaxStored = 65535;
uint32_t Load32(const uint8_t* p) {
  uint32_t v;
  std::memcpy(&v, p, 4);
  return v;
}
uint64_t Load64(const uint8_t* p) {
  uint64_t v;
  std::memcpy(&v, p, 8);
  return v;
}

// How many bytes from a and b are equal, at most max (a and b readable that
// far). Most of a frame is runs, so this is most of the work: 16 bytes at a
// time where SSE2 is there (every x86-64), then 8.
size_t MatchLength(const uint8_t* a, const uint8_t* b, size_t max) {
  size_t n = 0;
#if defined(__SSE2__)
  for (; n + 16 <= max; n += 16) {
    const __m128i x = _mm_loadu_si128(reinterpret_cast<const __m128i*>(a + n));
    const __m128i y = _mm_loadu_si128(reinterpret_cast<const __m128i*>(b + n));
    const unsigned equal = static_cast<unsigned>(_mm_movemask_epi8(_mm_cmpeq_epi8(x, y)));
    if (equal != 0xFFFFu) return n + static_cast<size_t>(std::countr_zero(~equal));
  }
#endif
  if constexpr (std::endian::native == std::endian::little) {
    for (; n + 8 <= max; n += 8) {
      const uint64_t x = Load64(a + n) ^ Load64(b + n);
      if (x) return n + static_cast<size_t>(std::countr_zero(x)) / 8;
    }
  }
  while (n < max && a[n] == b[n]) ++n;
  return n;
}

uint32_t Hash4(const uint8_t* p) { return (Load32(p) * 0x9E3779B1u) >> (32 - kHashBits); }

// Length 3..258 -> symbol 257..285, extra bits and their value (RFC 1951, 3.2.5).
struct Coded {
  int symbol;
  int extra_bits;
  uint32_t extra;
};
Coded LengthCode(size_t length) {
  if (length == kMaxMatch) return {285, 0, 0};
  const uint32_t v = static_cast<uint32_t>(length - 3);
  if (v < 8) return {257 + static_cast<int>(v), 0, 0};
  const int l = std::bit_width(v) - 1;  // 3..7
  return {257 + 4 * (l - 1) + static_cast<int>((v >> (l - 2)) & 3), l - 2, v & ((1u << (l - 2)) - 1)};
}
Coded DistanceCode(size_t distance) {
  const uint32_t v = static_cast<uint32_t>(distance - 1);
  if (v < 4) return {static_cast<int>(v), 0, 0};
  const int l = std::bit_width(v) - 1;  // 2..14
  return {2 * l + static_cast<int>((v >> (l - 1)) & 1), l - 1, v & ((1u << (l - 1)) - 1)};
}
// A block's tokens, coded as they are made, with its symbol counts. A
// token is a literal byte, or a match: bit 31 set, then the length symbol
// less 257 (bits 0-4), its extra bits' value (5-9), the distance symbol
// (10-14) and its extra bits' value (15-27).
constexpr uint32_t kMatchFlag = 1u << 31;

}  // namespace

struct RunDeflate::Tokens {
  std::vector<uint32_t> list;
  std::array<uint32_t, kDeflateLitLenSymbols> lit_counts{};
  std::array<uint32_t, kDeflateDistanceSymbols> dist_counts{};
  size_t extra_bits = 0;

  void Literal(uint8_t v) {
    list.push_back(v);
    ++lit_counts[v];
  }
  void Match(size_t length, size_t distance) {
    const Coded l = LengthCode(length), d = DistanceCode(distance);
    list.push_back(kMatchFlag | static_cast<uint32_t>(l.symbol - 257) | l.extra << 5 |
                   static_cast<uint32_t>(d.symbol) << 10 | d.extra << 15);
    ++lit_counts[l.symbol], ++dist_counts[d.symbol];
    extra_bits += static_cast<size_t>(l.extra_bits + d.extra_bits);
  }
  void Clear() {
    list.clear();
    lit_counts.fill(0);
    dist_counts.fill(0);
    extra_bits = 0;
  }
};

namespace {

// Bits LSB-first into a buffer the caller sized, 32 at a time.
class BitSink {
 public:
  explicit BitSink(uint8_t* out) : out_(out), next_(out) {}
  void Put(uint32_t bits, int count) {  // count <= 32
    acc_ |= static_cast<uint64_t>(bits) << count_;
    count_ += count;
    if (count_ >= 32) {
      const uint32_t low = static_cast<uint32_t>(acc_);
      for (int i = 0; i < 4; ++i) next_[i] = static_cast<uint8_t>(low >> (8 * i));
      next_ += 4;
      acc_ >>= 32;
      count_ -= 32;
    }
  }
  // Pads to a byte boundary with zeros and writes out what is held.
  void Align() {
    while (count_ > 0) {
      *next_++ = static_cast<uint8_t>(acc_);
      acc_ >>= 8;
      count_ = count_ > 8 ? count_ - 8 : 0;
    }
    acc_ = 0;
  }
  void Bytes(const uint8_t* data, size_t n) {  // after Align()
    if (n) std::memcpy(next_, data, n);
    next_ += n;
  }
  size_t size() const { return static_cast<size_t>(next_ - out_); }
  // Bits written past the last byte boundary.
  int pending_bits() const { return count_ % 8; }

 private:
  uint8_t* out_;
  uint8_t* next_;
  uint64_t acc_ = 0;
  int count_ = 0;
};

// Stored blocks of data[0, n), the last final if `final`.
void StoredBlocks(BitSink& out, const uint8_t* data, size_t n, bool final) {
  size_t at = 0;
  do {
    const size_t k = std::min(kMaxStored, n - at);
    const bool last = at + k == n;
    out.Put(final && last ? 1 : 0, 3);  // BFINAL, BTYPE 00
    out.Align();
    const uint8_t len[4] = {static_cast<uint8_t>(k), static_cast<uint8_t>(k >> 8),
                            static_cast<uint8_t>(~k), static_cast<uint8_t>(~k >> 8)};
    out.Bytes(len, 4);
    out.Bytes(data + at, k);
    at += k;
  } while (at < n);
}

size_t StoredBits(size_t n, int pending_bits) {
  const size_t chunks = std::max<size_t>(1, (n + kMaxStored - 1) / kMaxStored);
  // The first header's 3 bits and the padding after them, then each other
  // chunk's header on a byte boundary (3 bits padded to 8), LEN and NLEN.
  const size_t first = (static_cast<size_t>(pending_bits) + 3 + 7) / 8 * 8 - static_cast<size_t>(pending_bits);
  return first + (chunks - 1) * 8 + chunks * 32 + 8 * n;
}

// One block's codes and header (RFC 1951, 3.2.7).
struct BlockCode {
  std::array<uint8_t, kDeflateLitLenSymbols> lit_len{};
  std::array<uint8_t, kDeflateDistanceSymbols> dist_len{};
  std::array<uint16_t, kDeflateLitLenSymbols> lit_code{};
  std::array<uint16_t, kDeflateDistanceSymbols> dist_code{};
  std::array<uint8_t, kCodeLengthSymbols> cl_len{};
  std::array<uint16_t, kCodeLengthSymbols> cl_code{};
  // The code lengths as code-length symbols, with their extra bits' value.
  std::array<std::pair<uint8_t, uint8_t>, kDeflateLitLenSymbols + kDeflateDistanceSymbols> cl_items{};
  int cl_item_count = 0;
  int hlit = 0, hdist = 0, hclen = 0;
  size_t header_bits = 0;  // after BFINAL and BTYPE

  void Build(const std::array<uint32_t, kDeflateLitLenSymbols>& lit_counts,
             const std::array<uint32_t, kDeflateDistanceSymbols>& dist_counts) {
    LimitedHuffmanLengths(lit_counts.data(), kDeflateLitLenSymbols, 15, lit_len.data());
    LimitedHuffmanLengths(dist_counts.data(), kDeflateDistanceSymbols, 15, dist_len.data());
    CanonicalCodes(lit_len.data(), kDeflateLitLenSymbols, lit_code.data());
    CanonicalCodes(dist_len.data(), kDeflateDistanceSymbols, dist_code.data());
    hlit = kDeflateLitLenSymbols;
    while (hlit > 257 && lit_len[hlit - 1] == 0) --hlit;
    hdist = kDeflateDistanceSymbols;
    while (hdist > 1 && dist_len[hdist - 1] == 0) --hdist;
    std::array<uint8_t, kDeflateLitLenSymbols + kDeflateDistanceSymbols> all{};
    std::copy_n(lit_len.begin(), hlit, all.begin());
    std::copy_n(dist_len.begin(), hdist, all.begin() + hlit);
    const int total = hlit + hdist;
    std::array<uint32_t, kCodeLengthSymbols> cl_counts{};
    cl_item_count = 0;
    const auto item = [&](int symbol, int extra) {
      cl_items[cl_item_count++] = {static_cast<uint8_t>(symbol), static_cast<uint8_t>(extra)};
      ++cl_counts[symbol];
    };
    for (int i = 0; i < total;) {
      const uint8_t v = all[i];
      int run = 1;
      while (i + run < total && all[i + run] == v) ++run;
      i += run;
      if (v == 0) {
        while (run >= 11) {
          const int k = std::min(run, 138);
          item(18, k - 11), run -= k;
        }
        if (run >= 3) item(17, run - 3), run = 0;
      } else {
        item(v, 0), --run;
        while (run >= 3) {
          const int k = std::min(run, 6);
          item(16, k - 3), run -= k;
        }
      }
      for (; run > 0; --run) item(v, 0);
    }
    LimitedHuffmanLengths(cl_counts.data(), kCodeLengthSymbols, 7, cl_len.data());
    CanonicalCodes(cl_len.data(), kCodeLengthSymbols, cl_code.data());
    hclen = kCodeLengthSymbols;
    while (hclen > 4 && cl_len[kDeflateCodeLengthOrder[hclen - 1]] == 0) --hclen;
    header_bits = 5 + 5 + 4 + 3 * static_cast<size_t>(hclen);
    for (int i = 0; i < cl_item_count; ++i) {
      const int s = cl_items[i].first;
      header_bits += cl_len[s] + (s == 16 ? 2 : s == 17 ? 3 : s == 18 ? 7 : 0);
    }
  }

  void WriteHeader(BitSink& out) const {
    out.Put(static_cast<uint32_t>(hlit - 257), 5);
    out.Put(static_cast<uint32_t>(hdist - 1), 5);
    out.Put(static_cast<uint32_t>(hclen - 4), 4);
    for (int i = 0; i < hclen; ++i) out.Put(cl_len[kDeflateCodeLengthOrder[i]], 3);
    for (int i = 0; i < cl_item_count; ++i) {
      const auto [s, extra] = cl_items[i];
      out.Put(cl_code[s], cl_len[s]);
      if (s >= 16) out.Put(extra, s == 16 ? 2 : s == 17 ? 3 : 7);
    }
  }
};

// Writes the tokens as one block (dynamic, or stored where that is smaller)
// covering data[begin, end).
void WriteBlock(BitSink& out, RunDeflate::Tokens& tokens, const uint8_t* data, size_t begin, size_t end,
                bool final) {
  ++tokens.lit_counts[kEndOfBlock];
  BlockCode code;
  code.Build(tokens.lit_counts, tokens.dist_counts);
  size_t bits = 3 + code.header_bits + tokens.extra_bits;
  for (int s = 0; s < kDeflateLitLenSymbols; ++s) bits += static_cast<size_t>(tokens.lit_counts[s]) * code.lit_len[s];
  for (int s = 0; s < kDeflateDistanceSymbols; ++s) bits += static_cast<size_t>(tokens.dist_counts[s]) * code.dist_len[s];
  if (bits >= StoredBits(end - begin, out.pending_bits())) {
    StoredBlocks(out, data + begin, end - begin, final);
    return;
  }
  out.Put(final ? 1 : 0, 1);
  out.Put(2, 2);  // BTYPE 10: dynamic Huffman codes
  code.WriteHeader(out);
  // A match's length code and extra bits in one Put (at most 20 bits), its
  // distance's in another (at most 28).
  for (const uint32_t t : tokens.list) {
    if (!(t & kMatchFlag)) {
      out.Put(code.lit_code[t], code.lit_len[t]);
      continue;
    }
    const int l = 257 + static_cast<int>(t & 31), d = static_cast<int>((t >> 10) & 31);
    const int l_bits = code.lit_len[l], d_bits = code.dist_len[d];
    out.Put(code.lit_code[l] | ((t >> 5) & 31) << l_bits, l_bits + kDeflateLengthExtraBits[l - 257]);
    out.Put(code.dist_code[d] | ((t >> 15) & 0x1FFF) << d_bits, d_bits + kDeflateDistanceExtraBits[d]);
  }
  out.Put(code.lit_code[kEndOfBlock], code.lit_len[kEndOfBlock]);
}

}  // namespace

size_t StoredDeflateSize(size_t size) { return StoredBits(size, 0) / 8; }

void StoredDeflate(const uint8_t* data, size_t size, uint8_t* out) {
  BitSink sink(out);
  StoredBlocks(sink, data, size, true);
}

void LimitedHuffmanLengths(const uint32_t* counts, int n, int max_bits, uint8_t* lengths) {
  DOGWALK_CHECK(n >= 2 && n <= 320 && max_bits >= 1 && max_bits <= 15);
  std::fill_n(lengths, n, 0);
  std::array<uint16_t, 320> leaf{};  // the counted symbols, fewest first
  int m = 0;
  for (int s = 0; s < n; ++s) {
    if (counts[s]) leaf[m++] = static_cast<uint16_t>(s);
  }
  if (m < 2) {
    const int s = m == 1 ? leaf[0] : 0;
    lengths[s] = 1;
    lengths[s == 0 ? 1 : 0] = 1;
    return;
  }
  DOGWALK_CHECK((1 << max_bits) >= m);
  std::stable_sort(leaf.begin(), leaf.begin() + m,
                   [&](uint16_t a, uint16_t b) { return counts[a] < counts[b]; });
  // Huffman's merge with two queues: the leaves by count, the merged nodes
  // in the order made (their weights never decrease). Nodes 0..m-1 are the
  // leaves, m..2m-2 the merged ones; parent[] links them.
  std::array<uint64_t, 640> weight{};
  std::array<uint16_t, 640> parent{};
  for (int i = 0; i < m; ++i) weight[i] = counts[leaf[i]];
  int next_leaf = 0, next_node = m;
  const auto take = [&](int made) {
    if (next_leaf < m && (next_node >= made || weight[next_leaf] <= weight[next_node])) return next_leaf++;
    return next_node++;
  };
  for (int k = m; k < 2 * m - 1; ++k) {
    const int a = take(k), b = take(k);
    weight[k] = weight[a] + weight[b];
    parent[a] = parent[b] = static_cast<uint16_t>(k);
  }
  std::array<uint8_t, 640> depth{};
  depth[2 * m - 2] = 0;
  for (int k = 2 * m - 3; k >= 0; --k) depth[k] = static_cast<uint8_t>(depth[parent[k]] + 1);
  // Limit: clamp, then restore the Kraft sum (in units of 2^-max_bits) to
  // exactly 2^max_bits. Over it, the longest code still shorter than the
  // limit (the rarest such symbol) is lengthened; under it, the longest code
  // whose shortening fits is shortened (the commonest such symbol).
  std::array<int, 320> len{};
  int64_t kraft = 0;
  const int64_t full = int64_t{1} << max_bits;
  for (int i = 0; i < m; ++i) {
    len[i] = std::min<int>(depth[i], max_bits);
    kraft += int64_t{1} << (max_bits - len[i]);
  }
  while (kraft > full) {
    int pick = -1;
    for (int i = 0; i < m; ++i) {
      if (len[i] < max_bits && (pick < 0 || len[i] > len[pick])) pick = i;
    }
    kraft -= int64_t{1} << (max_bits - len[pick] - 1);
    ++len[pick];
  }
  while (kraft < full) {
    int pick = -1;
    for (int i = m - 1; i >= 0; --i) {
      if (len[i] > 1 && (int64_t{1} << (max_bits - len[i])) <= full - kraft &&
          (pick < 0 || len[i] > len[pick])) {
        pick = i;
      }
    }
    kraft += int64_t{1} << (max_bits - len[pick]);
    --len[pick];
  }
  for (int i = 0; i < m; ++i) lengths[leaf[i]] = static_cast<uint8_t>(len[i]);
}

RunDeflate::RunDeflate() : head_(size_t{1} << kHashBits), tokens_(std::make_unique<Tokens>()) {
  tokens_->list.reserve(kBlockTokens + 1);
}

RunDeflate::~RunDeflate() = default;

size_t RunDeflate::Bound(size_t size) {
  // Every block is at most its stored size: 5 bytes per 65535 and a byte of
  // padding; a block covers at least kBlockTokens bytes, but the last.
  const size_t blocks = size / kBlockTokens + 1;
  return size + 6 * (blocks + size / kMaxStored + 1) + 8;
}

size_t RunDeflate::Compress(const uint8_t* data, size_t size, size_t pixel_bytes,
                            size_t row_bytes, uint8_t* out) {
  DOGWALK_CHECK(pixel_bytes >= 1 && size < (size_t{1} << 31));
  std::fill(head_.begin(), head_.end(), 0u);
  Tokens& tokens = *tokens_;
  tokens.Clear();
  BitSink sink(out);
  size_t block_start = 0;
  size_t i = 0;
  while (i < size) {
    const size_t max = std::min(kMaxMatch, size - i);
    size_t best = 0, best_distance = 0;
    // A run of the pixel before, or the row above.
    if (i >= pixel_bytes) {
      best = MatchLength(data + i, data + i - pixel_bytes, max);
      best_distance = pixel_bytes;
    }
    if (row_bytes && i >= row_bytes && best < max && row_bytes <= kWindow) {
      const size_t up = MatchLength(data + i, data + i - row_bytes, max);
      if (up > best) best = up, best_distance = row_bytes;
    }
    if (best < kGoodRun && i + 4 <= size) {
      uint32_t& slot = head_[Hash4(data + i)];
      const size_t candidate = slot;  // position + 1
      slot = static_cast<uint32_t>(i + 1);
      if (candidate && i + 1 - candidate <= kWindow) {
        const size_t from = candidate - 1;
        const size_t n = MatchLength(data + i, data + from, max);
        if (n >= kMinHashedMatch && n > best) best = n, best_distance = i - from;
      }
    }
    if (best >= kMinMatch) {
      tokens.Match(best, best_distance);
      i += best;
    } else {
      tokens.Literal(data[i]);
      ++i;
    }
    if (tokens.list.size() >= kBlockTokens && i < size) {
      WriteBlock(sink, tokens, data, block_start, i, false);
      tokens.Clear();
      block_start = i;
    }
  }
  WriteBlock(sink, tokens, data, block_start, size, true);
  sink.Align();
  return sink.size();
}

}  // namespace dogwalk
