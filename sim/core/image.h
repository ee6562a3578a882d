#pragma once
// A row-major image that owns its pixels. Sized once and reused frame after frame, so hot paths
// allocate nothing after warm-up.

#include <algorithm>
#include <cstdint>
#include <vector>

namespace gaitbench::sim {

template <typename T>
class Image {
 public:
  Image() = default;
  Image(int width, int height, T fill = T{}) { resize(width, height, fill); }

  // Reallocates only when the pixel count grows.
  void resize(int width, int height, T fill = T{}) {
    width_ = width;
    height_ = height;
    pixels_.assign(static_cast<size_t>(width) * static_cast<size_t>(height), fill);
  }
  void fill(T value) { std::fill(pixels_.begin(), pixels_.end(), value); }

  int width() const { return width_; }
  int height() const { return height_; }
  size_t size() const { return pixels_.size(); }
  bool empty() const { return pixels_.empty(); }

  T& at(int u, int v) { return pixels_[index(u, v)]; }
  const T& at(int u, int v) const { return pixels_[index(u, v)]; }
  T* data() { return pixels_.data(); }
  const T* data() const { return pixels_.data(); }
  T* row(int v) { return pixels_.data() + static_cast<size_t>(v) * static_cast<size_t>(width_); }
  const T* row(int v) const {
    return pixels_.data() + static_cast<size_t>(v) * static_cast<size_t>(width_);
  }

  friend bool operator==(const Image&, const Image&) = default;

 private:
  size_t index(int u, int v) const {
    return static_cast<size_t>(v) * static_cast<size_t>(width_) + static_cast<size_t>(u);
  }

  int width_ = 0;
  int height_ = 0;
  std::vector<T> pixels_;
};

using DepthImageF = Image<float>;      // metres along the optical axis; 0 = nothing hit
using DepthImageMm = Image<uint16_t>;  // millimetres; 0 = no reading
using LabelImage = Image<uint8_t>;     // part label ids; 0 = background

// One 8-bit sRGB pixel, packed (an image row is r g b r g b ..., as PNG and PPM store it).
struct Rgb8 {
  uint8_t r = 0;
  uint8_t g = 0;
  uint8_t b = 0;
  friend bool operator==(const Rgb8&, const Rgb8&) = default;
};
static_assert(sizeof(Rgb8) == 3, "Rgb8 rows must be packed for PNG rows");
using ColourImage = Image<Rgb8>;  // colour previews (rgb_camera)

}  // namespace gaitbench::sim
