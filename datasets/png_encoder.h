#pragma once
// PNG encoding for the write path, on Intel ISA-L's igzip: the writer's hot spot (depth and label
// images of every frame). ISA-L's level 1 (isal_deflate_stateless, zlib wrapper) compresses the
// 16-bit depth of the reference scene twice as fast as libdeflate's level 1 for 10 % more bytes
// (measured on its 640x480 Kinect frames, unfiltered: 1.1 ms, 119 kB against 2.0 ms, 104 kB;
// bench/micro/png_encoder_benchmark has every filter and level),
// which libpng (zlib inside, 8 ms) cannot offer. The container is the PNG specification's
// simplest: signature, IHDR, one IDAT, IEND; reading stays with libpng.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <type_traits>
#include <vector>

#include "sim/core/image.h"

struct isal_zstream;  // isa-l/igzip_lib.h

namespace gaitbench::datasets {

// The PNG row filter, one for every row of an image (PNG's filter types 0, 1, 2). Which is best
// depends on the data; measured with ISA-L level 1 (datasets/dataset_writer.cc picks per image):
// - Kinect depth: kNone. Its depth is quantised to disparity steps, so a surface is a few exact
//   16-bit values that repeat and LZ77 matches them whole; differences of neighbours spread them
//   into noise. Reference scene, 640x480: None 119 kB, Sub 127 kB, Up 136 kB, Paeth 135 kB,
//   Average 160 kB, the deflate time alike within 10 % (None fastest, no arithmetic).
// - Time-of-flight depth and amplitude (continuous, noisy): kUp. 176x144 depth: Up 18.4 kB,
//   Paeth and Average 18.7 kB, Sub 19.5 kB, None 24.2 kB; amplitude Up 8.9 kB, None 13.6 kB.
// - 8-bit labels: kNone, half the time of Sub (0.07 against 0.14 ms for the reference frame) for
//   1 kB more (5.6 against 4.6 kB): flat regions are runs either way.
// - Colour previews: kSub (rare; the default).
enum class PngFilter : uint8_t { kNone = 0, kSub = 1, kUp = 2 };

struct PngImageView {
  const uint8_t* pixels = nullptr;  // rows top to bottom, native-endian samples
  size_t row_stride_bytes = 0;
  int width = 0;
  int height = 0;
  int bit_depth = 8;  // 8 or 16
  int channels = 1;   // 1 grey, 3 RGB
  PngFilter filter = PngFilter::kSub;
};

// The view of a whole image: 8- or 16-bit grey, or sim::Rgb8 colour.
template <typename T>
PngImageView png_view_of(const sim::Image<T>& image, PngFilter filter) {
  constexpr bool kColour = std::is_same_v<T, sim::Rgb8>;
  PngImageView view;
  view.pixels = reinterpret_cast<const uint8_t*>(image.data());
  view.row_stride_bytes = sizeof(T) * static_cast<size_t>(image.width());
  view.width = image.width();
  view.height = image.height();
  view.bit_depth = kColour ? 8 : 8 * static_cast<int>(sizeof(T));
  view.channels = kColour ? 3 : 1;
  view.filter = filter;
  return view;
}

// Reusable encoder: owns the compressor state and scratch, so encoding allocates nothing once it
// has seen the image size. One per thread.
class PngEncoder {
 public:
  // ISA-L levels 0-3 (below 0 is taken as 0, above 3 as 3): 0 is the fastest and largest, 1 is
  // 2.5x faster than 3 for 5 % more bytes on Kinect depth.
  explicit PngEncoder(int compression_level = 1);
  ~PngEncoder();
  PngEncoder(const PngEncoder&) = delete;
  PngEncoder& operator=(const PngEncoder&) = delete;

  // The level an encoder made with `requested` uses.
  static int effective_level(int requested);
  int compression_level() const { return level_; }
  // The whole PNG file; the span stays valid until the next call. Throws std::invalid_argument
  // for a bad view.
  std::span<const uint8_t> encode(const PngImageView& image);

 private:
  int level_;
  std::unique_ptr<isal_zstream> stream_;
  std::vector<uint8_t> level_buf_;  // ISA-L's per-level hash tables
  // Both only grow (depth and labels share an encoder): refilling a shrunk vector would zero it.
  std::vector<uint8_t> filtered_;  // per row: filter byte + filtered big-endian samples
  std::vector<uint8_t> file_;      // the file, at its start
};

}  // namespace gaitbench::datasets
