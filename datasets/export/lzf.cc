#include "datasets/export/lzf.h"

#include <algorithm>
#include <bit>
#include <cstring>
#include <stdexcept>

namespace gaitbench::datasets {
namespace {

constexpr int kHashBits = 14;             // 64 KB of table: fits L2, ample for 8 KB windows
constexpr size_t kMaxDistance = 1 << 13;  // offsets are 13 bits (o + 1)
constexpr size_t kMinMatch = 3;
constexpr size_t kMaxMatch = 7 + 255 + 2;  // length code 7 plus an extension byte, plus 2
constexpr size_t kMaxLiterals = 32;

uint32_t hash3(const uint8_t* p) {
  const uint32_t v = static_cast<uint32_t>(p[0]) | static_cast<uint32_t>(p[1]) << 8 |
                     static_cast<uint32_t>(p[2]) << 16;
  return (v * 2654435761u) >> (32 - kHashBits);  // Knuth's multiplicative hash
}

// How many bytes from a and b agree, at most `limit`; eight at a time where the order of bytes
// in a word is known.
size_t common_length(const uint8_t* a, const uint8_t* b, size_t limit) {
  size_t n = 0;
  if constexpr (std::endian::native == std::endian::little) {
    while (n + 8 <= limit) {
      uint64_t x;
      uint64_t y;
      std::memcpy(&x, a + n, 8);
      std::memcpy(&y, b + n, 8);
      if (x != y) return n + static_cast<size_t>(std::countr_zero(x ^ y) / 8);
      n += 8;
    }
  }
  while (n < limit && a[n] == b[n]) ++n;
  return n;
}

// Literal runs of up to 32 bytes, each behind its control byte.
uint8_t* put_literals(const uint8_t* from, size_t count, uint8_t* op) {
  while (count > 0) {
    const size_t run = std::min(count, kMaxLiterals);
    *op++ = static_cast<uint8_t>(run - 1);
    std::memcpy(op, from, run);
    op += run;
    from += run;
    count -= run;
  }
  return op;
}

}  // namespace

LzfCompressor::LzfCompressor() : last_seen_(size_t{1} << kHashBits) {}

size_t LzfCompressor::compress(std::span<const uint8_t> in, std::span<uint8_t> out) {
  const size_t n = in.size();
  if (out.size() < lzf_max_compressed_size(n)) {
    throw std::length_error("LzfCompressor: output buffer below lzf_max_compressed_size");
  }
  // Forget the last input: its positions would be checked against this one's bytes and be
  // harmless, but the output would depend on it.
  std::fill(last_seen_.begin(), last_seen_.end(), 0u);
  const uint8_t* const p = in.data();
  uint8_t* op = out.data();
  size_t literal_start = 0;
  size_t i = 0;
  while (i + kMinMatch <= n) {
    uint32_t& slot = last_seen_[hash3(p + i)];
    const size_t candidate = slot;
    slot = static_cast<uint32_t>(i);
    if (candidate >= i || i - candidate > kMaxDistance ||
        std::memcmp(p + candidate, p + i, kMinMatch) != 0) {
      ++i;
      continue;
    }
    const size_t length = kMinMatch + common_length(p + candidate + kMinMatch, p + i + kMinMatch,
                                                    std::min(kMaxMatch, n - i) - kMinMatch);
    op = put_literals(p + literal_start, i - literal_start, op);
    const size_t offset = i - candidate - 1;
    const size_t code = length - 2;
    if (code < 7) {
      *op++ = static_cast<uint8_t>(code << 5 | offset >> 8);
    } else {
      *op++ = static_cast<uint8_t>(7 << 5 | offset >> 8);
      *op++ = static_cast<uint8_t>(code - 7);
    }
    *op++ = static_cast<uint8_t>(offset & 0xff);
    // The match's last two positions are remembered (not all of them: hashing every byte of
    // the long NaN and zero runs took 30 % more time for 0.5 % of size): a run then goes on
    // matching 264 bytes at a time from one byte back.
    const size_t end = i + length;
    for (size_t j = std::max(i + 1, end - 2); j < end && j + kMinMatch <= n; ++j) {
      last_seen_[hash3(p + j)] = static_cast<uint32_t>(j);
    }
    i = end;
    literal_start = i;
  }
  op = put_literals(p + literal_start, n - literal_start, op);
  return static_cast<size_t>(op - out.data());
}

}  // namespace gaitbench::datasets
