#include "datasets/png_encoder.h"

#include <libdeflate.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <new>
#include <stdexcept>

namespace gaitbench::datasets {
namespace {

constexpr std::array<uint8_t, 8> kSignature = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
constexpr uint8_t kFilterSub = 1;

void put_u32(std::vector<uint8_t>& out, uint32_t v) {
  const uint8_t b[4] = {static_cast<uint8_t>(v >> 24), static_cast<uint8_t>(v >> 16),
                        static_cast<uint8_t>(v >> 8), static_cast<uint8_t>(v)};
  out.insert(out.end(), b, b + 4);
}

// A chunk whose data already sits at out[data_begin..): its length went before it, the type at
// data_begin - 4; appends the CRC of type and data.
void close_chunk(std::vector<uint8_t>& out, size_t type_begin) {
  const uint32_t crc = libdeflate_crc32(0, out.data() + type_begin, out.size() - type_begin);
  put_u32(out, crc);
}

void open_chunk(std::vector<uint8_t>& out, const char type[4], uint32_t length,
                size_t& type_begin) {
  put_u32(out, length);
  type_begin = out.size();
  out.insert(out.end(), type, type + 4);
}

}  // namespace

PngEncoder::PngEncoder(int compression_level)
    : level_(std::clamp(compression_level, 1, 12)),
      compressor_(libdeflate_alloc_compressor(level_)) {
  if (compressor_ == nullptr) throw std::bad_alloc();
}

PngEncoder::~PngEncoder() { libdeflate_free_compressor(compressor_); }

std::span<const uint8_t> PngEncoder::encode(const PngImageView& image) {
  if (image.pixels == nullptr || image.width <= 0 || image.height <= 0 ||
      (image.bit_depth != 8 && image.bit_depth != 16) ||
      (image.channels != 1 && image.channels != 3)) {
    throw std::invalid_argument("PngEncoder: bad image view");
  }
  const size_t bytes_per_sample = static_cast<size_t>(image.bit_depth / 8);
  const size_t bpp = bytes_per_sample * static_cast<size_t>(image.channels);  // bytes per pixel
  const size_t row_bytes = bpp * static_cast<size_t>(image.width);
  if (image.row_stride_bytes < row_bytes) throw std::invalid_argument("PngEncoder: bad stride");
  const auto height = static_cast<size_t>(image.height);

  // Filter: each row gets the Sub filter (the byte bpp to the left subtracted), over PNG's
  // big-endian samples.
  filtered_.resize(height * (row_bytes + 1));
  for (size_t v = 0; v < height; ++v) {
    const uint8_t* src = image.pixels + v * image.row_stride_bytes;
    uint8_t* dst = filtered_.data() + v * (row_bytes + 1);
    dst[0] = kFilterSub;
    uint8_t* out = dst + 1;
    if (bytes_per_sample == 2) {
      // Big-endian bytes of native little-endian samples: byte 2k is src[2k + 1], 2k + 1 is
      // src[2k]; each minus the same byte of the pixel to its left.
      for (size_t i = 0; i < bpp; i += 2) {
        out[i] = src[i + 1];
        out[i + 1] = src[i];
      }
      for (size_t i = bpp; i < row_bytes; i += 2) {
        out[i] = static_cast<uint8_t>(src[i + 1] - src[i + 1 - bpp]);
        out[i + 1] = static_cast<uint8_t>(src[i] - src[i - bpp]);
      }
    } else {
      for (size_t i = 0; i < bpp; ++i) out[i] = src[i];
      for (size_t i = bpp; i < row_bytes; ++i) out[i] = static_cast<uint8_t>(src[i] - src[i - bpp]);
    }
  }

  const size_t bound = libdeflate_zlib_compress_bound(compressor_, filtered_.size());
  file_.clear();
  file_.reserve(kSignature.size() + 25 + 12 + bound + 12);
  file_.insert(file_.end(), kSignature.begin(), kSignature.end());
  size_t type_begin = 0;
  open_chunk(file_, "IHDR", 13, type_begin);
  put_u32(file_, static_cast<uint32_t>(image.width));
  put_u32(file_, static_cast<uint32_t>(image.height));
  const uint8_t header[5] = {static_cast<uint8_t>(image.bit_depth),
                             static_cast<uint8_t>(image.channels == 3 ? 2 : 0),  // RGB or grey
                             0, 0, 0};  // deflate, adaptive filtering, no interlace
  file_.insert(file_.end(), header, header + 5);
  close_chunk(file_, type_begin);

  const size_t length_at = file_.size();
  open_chunk(file_, "IDAT", 0, type_begin);
  const size_t data_begin = file_.size();
  file_.resize(data_begin + bound);
  const size_t compressed = libdeflate_zlib_compress(
      compressor_, filtered_.data(), filtered_.size(), file_.data() + data_begin, bound);
  if (compressed == 0) throw std::runtime_error("PngEncoder: compression failed");
  file_.resize(data_begin + compressed);
  const auto n = static_cast<uint32_t>(compressed);
  file_[length_at] = static_cast<uint8_t>(n >> 24);
  file_[length_at + 1] = static_cast<uint8_t>(n >> 16);
  file_[length_at + 2] = static_cast<uint8_t>(n >> 8);
  file_[length_at + 3] = static_cast<uint8_t>(n);
  close_chunk(file_, type_begin);

  open_chunk(file_, "IEND", 0, type_begin);
  close_chunk(file_, type_begin);
  return file_;
}

}  // namespace gaitbench::datasets
