#pragma once
// PNG encoding for the write path, on libdeflate: the writer's hot spot (depth and label images of
// every frame). libdeflate's level 1 compresses the Sub-filtered 16-bit depth of the reference
// scene twice as fast as zlib's level 1, and 10 % smaller (measured on 640x480 frames: 4.0 ms,
// 114 kB against 8.0 ms, 127 kB), which libpng (zlib inside) cannot offer. The container is the
// PNG specification's simplest: signature, IHDR, one IDAT, IEND; reading stays with libpng.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

struct libdeflate_compressor;  // libdeflate.h

namespace gaitbench::datasets {

struct PngImageView {
  const uint8_t* pixels = nullptr;  // rows top to bottom, native-endian samples
  size_t row_stride_bytes = 0;
  int width = 0;
  int height = 0;
  int bit_depth = 8;  // 8 or 16
  int channels = 1;   // 1 grey, 3 RGB
};

// Reusable encoder: owns the compressor and scratch, so encoding allocates nothing once it has
// seen the image size. One per thread.
class PngEncoder {
 public:
  explicit PngEncoder(int compression_level = 1);  // libdeflate 1-12 (0 is taken as 1)
  ~PngEncoder();
  PngEncoder(const PngEncoder&) = delete;
  PngEncoder& operator=(const PngEncoder&) = delete;

  int compression_level() const { return level_; }
  // The whole PNG file; the span stays valid until the next call. Throws std::invalid_argument
  // for a bad view.
  std::span<const uint8_t> encode(const PngImageView& image);

 private:
  int level_;
  libdeflate_compressor* compressor_ = nullptr;
  std::vector<uint8_t> filtered_;  // filter byte + Sub-filtered big-endian row, per row
  std::vector<uint8_t> file_;
};

}  // namespace gaitbench::datasets
