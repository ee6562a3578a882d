#include "datasets/png_encoder.h"

#include <isa-l/crc.h>
#include <isa-l/igzip_lib.h>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include <algorithm>
#include <array>
#include <cstring>
#include <stdexcept>

namespace gaitbench::datasets {
namespace {

constexpr std::array<uint8_t, 8> kSignature = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};

// Appends to a buffer sized beforehand (PngEncoder's file_, which only grows: a vector cleared and
// refilled would zero its bytes again for every image, half a millisecond a Kinect frame).
struct ByteWriter {
  uint8_t* data;
  size_t end = 0;

  void put(const void* bytes, size_t n) {
    std::memcpy(data + end, bytes, n);
    end += n;
  }
  void put_u32(uint32_t v) {
    const uint8_t b[4] = {static_cast<uint8_t>(v >> 24), static_cast<uint8_t>(v >> 16),
                          static_cast<uint8_t>(v >> 8), static_cast<uint8_t>(v)};
    put(b, 4);
  }
  // Length and type of a chunk; returns where its type begins.
  size_t open_chunk(const char type[4], uint32_t length) {
    put_u32(length);
    const size_t type_begin = end;
    put(type, 4);
    return type_begin;
  }
  // The CRC-32 of a chunk's type and data, at data[type_begin, end) (ISA-L's crc32_gzip_refl is
  // the CRC of zlib and the PNG specification).
  void close_chunk(size_t type_begin) {
    put_u32(crc32_gzip_refl(0, data + type_begin, end - type_begin));
  }
};

// ISA-L's hash-table memory for a level (its suggested default sizes).
uint32_t level_buf_size(int level) {
  switch (level) {
    case 1:
      return ISAL_DEF_LVL1_DEFAULT;
    case 2:
      return ISAL_DEF_LVL2_DEFAULT;
    case 3:
      return ISAL_DEF_LVL3_DEFAULT;
    default:
      return ISAL_DEF_LVL0_DEFAULT;
  }
}

// Native little-endian 16-bit samples to PNG's big-endian bytes, `count` of them: eight at a time
// with SSE2 (x86-64's baseline; GCC's -O2 left the byte-by-byte loop scalar, a tenth of the
// encoder's time on Kinect depth).
void swap_bytes16(const uint8_t* src, size_t count, uint8_t* out) {
  size_t i = 0;
#if defined(__SSE2__)
  for (; i + 8 <= count; i += 8) {
    const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(src + 2 * i));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out + 2 * i),
                     _mm_or_si128(_mm_srli_epi16(v, 8), _mm_slli_epi16(v, 8)));
  }
#endif
  for (; i < count; ++i) {
    out[2 * i] = src[2 * i + 1];
    out[2 * i + 1] = src[2 * i];
  }
}

// One row of 16-bit samples, filtered over PNG's big-endian bytes: byte 2k of the big-endian row
// is src[2k + 1], byte 2k + 1 is src[2k] (native little-endian samples). `prev` is the row above,
// null for the first (PNG takes it as zeros).
void filter_row16(const uint8_t* src, const uint8_t* prev, size_t row_bytes, size_t bpp,
                  PngFilter filter, uint8_t* out) {
  if (filter == PngFilter::kUp && prev != nullptr) {
    for (size_t i = 0; i < row_bytes; i += 2) {
      out[i] = static_cast<uint8_t>(src[i + 1] - prev[i + 1]);
      out[i + 1] = static_cast<uint8_t>(src[i] - prev[i]);
    }
    return;
  }
  if (filter == PngFilter::kSub) {
    for (size_t i = 0; i < bpp && i < row_bytes; i += 2) {
      out[i] = src[i + 1];
      out[i + 1] = src[i];
    }
    for (size_t i = bpp; i < row_bytes; i += 2) {
      out[i] = static_cast<uint8_t>(src[i + 1] - src[i + 1 - bpp]);
      out[i + 1] = static_cast<uint8_t>(src[i] - src[i - bpp]);
    }
    return;
  }
  // None, and Up on the first row.
  swap_bytes16(src, row_bytes / 2, out);
}

void filter_row8(const uint8_t* src, const uint8_t* prev, size_t row_bytes, size_t bpp,
                 PngFilter filter, uint8_t* out) {
  if (filter == PngFilter::kUp && prev != nullptr) {
    for (size_t i = 0; i < row_bytes; ++i) out[i] = static_cast<uint8_t>(src[i] - prev[i]);
    return;
  }
  if (filter == PngFilter::kSub) {
    std::memcpy(out, src, std::min(bpp, row_bytes));
    for (size_t i = bpp; i < row_bytes; ++i) out[i] = static_cast<uint8_t>(src[i] - src[i - bpp]);
    return;
  }
  std::memcpy(out, src, row_bytes);
}

}  // namespace

int PngEncoder::effective_level(int requested) { return std::clamp(requested, 0, 3); }

PngEncoder::PngEncoder(int compression_level)
    : level_(effective_level(compression_level)),
      stream_(std::make_unique<isal_zstream>()),
      level_buf_(level_buf_size(level_)) {}

PngEncoder::~PngEncoder() = default;

std::span<const uint8_t> PngEncoder::encode(const PngImageView& image) {
  if (image.pixels == nullptr || image.width <= 0 || image.height <= 0 ||
      (image.bit_depth != 8 && image.bit_depth != 16) ||
      (image.channels != 1 && image.channels != 3) ||
      (image.filter != PngFilter::kNone && image.filter != PngFilter::kSub &&
       image.filter != PngFilter::kUp)) {
    throw std::invalid_argument("PngEncoder: bad image view");
  }
  const size_t bytes_per_sample = static_cast<size_t>(image.bit_depth / 8);
  const size_t bpp = bytes_per_sample * static_cast<size_t>(image.channels);  // bytes per pixel
  const size_t row_bytes = bpp * static_cast<size_t>(image.width);
  if (image.row_stride_bytes < row_bytes) throw std::invalid_argument("PngEncoder: bad stride");
  const auto height = static_cast<size_t>(image.height);

  const size_t filtered_size = height * (row_bytes + 1);
  if (filtered_.size() < filtered_size) filtered_.resize(filtered_size);  // grows only
  for (size_t v = 0; v < height; ++v) {
    const uint8_t* src = image.pixels + v * image.row_stride_bytes;
    const uint8_t* prev = v > 0 ? src - image.row_stride_bytes : nullptr;
    uint8_t* dst = filtered_.data() + v * (row_bytes + 1);
    dst[0] = static_cast<uint8_t>(image.filter);
    if (bytes_per_sample == 2) {
      filter_row16(src, prev, row_bytes, bpp, image.filter, dst + 1);
    } else {
      filter_row8(src, prev, row_bytes, bpp, image.filter, dst + 1);
    }
  }
  if (filtered_size > UINT32_MAX / 2) throw std::invalid_argument("PngEncoder: image too big");

  // Stateless deflate needs room for all of it: at worst stored blocks (5 bytes a 64 kB block)
  // plus the zlib header, trailer and ISA-L's block header.
  const size_t bound = filtered_size + filtered_size / 1024 + 1024;
  const size_t capacity = kSignature.size() + 25 + 12 + bound + 12;
  if (file_.size() < capacity) file_.resize(capacity);  // grows only
  ByteWriter out{file_.data()};
  out.put(kSignature.data(), kSignature.size());
  size_t type_begin = out.open_chunk("IHDR", 13);
  out.put_u32(static_cast<uint32_t>(image.width));
  out.put_u32(static_cast<uint32_t>(image.height));
  const uint8_t header[5] = {static_cast<uint8_t>(image.bit_depth),
                             static_cast<uint8_t>(image.channels == 3 ? 2 : 0),  // RGB or grey
                             0, 0, 0};  // deflate, adaptive filtering, no interlace
  out.put(header, 5);
  out.close_chunk(type_begin);

  const size_t length_at = out.end;
  type_begin = out.open_chunk("IDAT", 0);
  const size_t data_begin = out.end;
  isal_zstream& s = *stream_;
  isal_deflate_stateless_init(&s);
  s.next_in = filtered_.data();
  s.avail_in = static_cast<uint32_t>(filtered_size);
  s.next_out = out.data + data_begin;
  s.avail_out = static_cast<uint32_t>(bound);
  s.level = static_cast<uint32_t>(level_);
  s.level_buf = level_buf_.empty() ? nullptr : level_buf_.data();
  s.level_buf_size = static_cast<uint32_t>(level_buf_.size());
  s.gzip_flag = IGZIP_ZLIB;
  s.end_of_stream = 1;
  s.flush = NO_FLUSH;
  if (isal_deflate_stateless(&s) != COMP_OK || s.avail_in != 0) {
    throw std::runtime_error("PngEncoder: compression failed");
  }
  const size_t compressed = s.total_out;
  out.end = data_begin + compressed;
  const auto n = static_cast<uint32_t>(compressed);
  out.data[length_at] = static_cast<uint8_t>(n >> 24);
  out.data[length_at + 1] = static_cast<uint8_t>(n >> 16);
  out.data[length_at + 2] = static_cast<uint8_t>(n >> 8);
  out.data[length_at + 3] = static_cast<uint8_t>(n);
  out.close_chunk(type_begin);

  type_begin = out.open_chunk("IEND", 0);
  out.close_chunk(type_begin);
  return {file_.data(), out.end};
}

}  // namespace gaitbench::datasets
