#include "sim/sensors/kinect_v1.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <string>

#include "sim/core/errors.h"
#include "sim/core/simd_clones.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace gaitbench::sim {
namespace {

// The passes are also compiled for AVX2 and AVX-512, the best the CPU runs chosen at load time
// (sim/core/simd_clones.h; gathers for the table look-ups), with the same bits from every clone.
#define GAITBENCH_KINECT_CLONES GAITBENCH_SIMD_CLONES
// The per-chunk helpers are inlined into each clone, so that they are compiled for its target.
#define GAITBENCH_KINECT_INLINE GAITBENCH_SIMD_INLINE

// Blocks of the frame's stream: axial bits from 0 (by rows), lateral bits from kLateralBlock (by
// 16-pixel groups), holes from kHoleBlock.
constexpr uint64_t kLateralBlock = uint64_t{1} << 32;
constexpr uint64_t kHoleBlock = uint64_t{1} << 40;

// Angles are clamped below 90 deg where the angle terms are tabulated, to keep them finite.
constexpr double kMaxTabulatedAngle = deg_to_rad(89.5);

// Standard normal quantile by Newton's method on the CDF, which converges monotonically from 0.
double normal_quantile(double p) {
  double x = 0.0;
  for (int i = 0; i < 100; ++i) {
    const double cdf = 0.5 * std::erfc(-x / std::sqrt(2.0));
    const double pdf = std::exp(-0.5 * x * x) / std::sqrt(2.0 * kPi);
    const double step = (cdf - p) / pdf;
    x -= step;
    if (std::abs(step) < 1e-12) break;
  }
  return x;
}

// The 2^bits mid-point quantiles of the standard normal, scaled to unit variance, so that a
// uniform index gives a Gaussian draw (truncated at the outermost quantile: 1.9 sd for 4 bits,
// 2.9 sd for 8).
std::vector<float> normal_quantiles(int bits) {
  const size_t n = size_t{1} << bits;
  std::vector<double> q(n);
  double sum_sq = 0.0;
  for (size_t i = 0; i < n; ++i) {
    q[i] = normal_quantile((static_cast<double>(i) + 0.5) / static_cast<double>(n));
    sum_sq += q[i] * q[i];
  }
  const double scale = 1.0 / std::sqrt(sum_sq / static_cast<double>(n));
  std::vector<float> out(n);
  for (size_t i = 0; i < n; ++i) out[i] = static_cast<float>(q[i] * scale);
  return out;
}

// The 64 bits of a bit row from bit 64 (w + ws) + bs on (0 <= bs < 64), word w of the row moved
// down by 64 ws + bs bits; the caller keeps w + ws + 1 inside the row.
GAITBENCH_KINECT_INLINE uint64_t bits_from(const uint64_t* row, int w, int ws, int bs) {
  // (The high word shifted in two steps: by 64 - bs would be undefined for bs = 0.)
  return (row[w + ws] >> bs) | ((row[w + ws + 1] << 1) << (63 - bs));
}

void require(bool ok, const char* field, const std::string& rule) {
  if (!ok) throw ParamError(field, rule);
}

// The hot loops run over chunks of kChunk pixels (both widths are multiples: one bit word each)
// and are written to vectorise even at -O2 with the default flags: no branches, no libm calls, no
// gathers of 16-bit data next to 32-bit work, no float clamp right before a conversion to int, and
// no select on a float comparison (under the default -ftrapping-math GCC will not if-convert
// one). Instead they compare bit patterns, which order like the values for floats that are not
// negative, and select by integer masks (0 or -1). The file is built at -O3 with gathers enabled
// (sim/sensors/CMakeLists.txt), which changes how, not what, they compute.
constexpr int kChunk = 64;
constexpr int kMaxWords = 640 / kChunk;  // bit words of a row: validate() allows 640 or 320 wide
constexpr int kRowBlock = 16;  // rows of disparity computed before their angles (in L1 and L2)

constexpr float kTiny = 1e-6f;  // guards divisions; far below any depth or disparity of interest

GAITBENCH_KINECT_INLINE int32_t bits_of(float x) { return std::bit_cast<int32_t>(x); }
GAITBENCH_KINECT_INLINE int32_t mask_if(bool c) { return c ? -1 : 0; }
GAITBENCH_KINECT_INLINE float select(int32_t mask, float x, float y) {
  return std::bit_cast<float>((mask & bits_of(x)) | (~mask & bits_of(y)));
}
GAITBENCH_KINECT_INLINE int32_t select_int(int32_t mask, int32_t x, int32_t y) {
  return (mask & x) | (~mask & y);
}
// x > 0, for x not negative (a depth, a disparity).
GAITBENCH_KINECT_INLINE int32_t mask_positive(float x) { return mask_if(bits_of(x) > 0); }
// a < b, for a and b not negative.
GAITBENCH_KINECT_INLINE int32_t mask_less(float a, float b) {
  return mask_if(bits_of(a) < bits_of(b));
}

// floor() for x > -kFloorOffset, without the libm call that baseline x86-64 makes of std::floor.
constexpr int kFloorOffset = 1 << 16;
GAITBENCH_KINECT_INLINE int floor_int(float x) {
  return static_cast<int>(x + static_cast<float>(kFloorOffset)) - kFloorOffset;
}

// Depth rounded to the millimetre within the range (bit patterns of its limits), else 0. For
// positive z below 65.536 m, z * 1000 + 0.5 is exact in float, so the truncation rounds exactly as
// std::lround does (the first version's conversion).
GAITBENCH_KINECT_INLINE int32_t clean_mm(float z, int32_t min_bits, int32_t max_bits) {
  const int32_t in = mask_if(bits_of(z) >= min_bits) & mask_if(bits_of(z) <= max_bits);
  // (Selecting z first keeps the conversion in range without a float clamp.)
  return static_cast<int32_t>(select(in, z, 0.0f) * 1000.0f + 0.5f);
}

// Bit `bit` of 64 flag bytes into a word, bit i from byte i: on x86-64 sixteen bytes at a time,
// the bit moved to the top of its byte (a 16-bit shift: the low byte's bits that spill into the
// high byte sit below its own bit `bit`) for SSE2's byte mask; elsewhere eight bytes at a time by
// the multiplication that gathers the low bit of every byte into the top byte.
GAITBENCH_KINECT_INLINE uint64_t pack_flags(const uint8_t* flags, int bit = 0) {
  uint64_t word = 0;
#if defined(__SSE2__)
  for (int q = 0; q < 4; ++q) {
    const __m128i x = _mm_loadu_si128(reinterpret_cast<const __m128i*>(flags + 16 * q));
    const auto mask = static_cast<uint32_t>(_mm_movemask_epi8(_mm_slli_epi16(x, 7 - bit)));
    word |= uint64_t{mask & 0xFFFFu} << (16 * q);
  }
  return word;
#endif
  for (int byte = 0; byte < 8; ++byte) {
    uint64_t eight = 0;
    if constexpr (std::endian::native == std::endian::little) {
      std::memcpy(&eight, flags + 8 * byte, 8);
    } else {
      for (int k = 0; k < 8; ++k) eight |= uint64_t{flags[8 * byte + k]} << (8 * k);
    }
    eight = (eight >> bit) & 0x0101010101010101ull;
    word |= ((eight * 0x0102040810204080ull) >> 56) << (8 * byte);
  }
  return word;
}

constexpr int kGroup = 16;  // pixels of a lateral group

// Table indices widened to 32 bits in a loop of their own: GCC gathers with 32-bit indices, but
// looks up one element at a time with 8- or 16-bit ones (171 instructions instead of 46 for 64
// floats in the AVX2 clone).
template <int kCount, typename T>
GAITBENCH_KINECT_INLINE void widen(const T* __restrict in, int32_t* __restrict out) {
  for (int i = 0; i < kCount; ++i) out[i] = in[i];
}

// Random words to bytes, byte i from bits 8 (i % 4) of word i / 4, whatever the platform.
GAITBENCH_KINECT_INLINE void bytes_of_words(const uint32_t* words, size_t count, uint8_t* bytes) {
  if constexpr (std::endian::native == std::endian::little) {
    std::memcpy(bytes, words, 4 * count);
  } else {
    for (size_t i = 0; i < 4 * count; ++i) {
      bytes[i] = static_cast<uint8_t>(words[i / 4] >> (8 * (i % 4)));
    }
  }
}

// Disparity (native px, 0 = none) of a chunk of clean depth.
GAITBENCH_KINECT_INLINE void disparity_chunk(const float* __restrict z, float fb,
                                             float* __restrict d) {
  for (int i = 0; i < kChunk; ++i) {
    d[i] = select(mask_positive(z[i]), fb / std::max(z[i], kTiny), 0.0f);
  }
}

// The same with projector shadows. The point seen at (u, v) is at column u - f_px b / z, row v,
// depth z of the projector; `nearest` holds, for each column j, the larger depth seen by projector
// pixels j and j + 1 (index j + 2; columns off the image see nothing and count as lit). The point
// is shadowed when a surface is seen there and both pixels see it nearer than z * lit_ratio.
GAITBENCH_KINECT_INLINE void disparity_chunk_lit(const float* __restrict z,
                                                 const float* __restrict nearest, int u0, float fb,
                                                 float ppn, float lit_ratio, float* __restrict d) {
  for (int i = 0; i < kChunk; ++i) {
    const float zi = z[i];
    const float di = fb / std::max(zi, kTiny);
    // Clamped at -2, off the image; the float clamp keeps absurdly near points in an int.
    const int j = std::max(floor_int(static_cast<float>(u0 + i) - std::min(di * ppn, 4096.0f)), -2);
    const float seen = nearest[j + 2];
    const int32_t shadowed = mask_positive(seen) & mask_less(seen, zi * lit_ratio);
    d[i] = select(mask_positive(zi) & ~shadowed, di, 0.0f);
  }
}

// out[j] = max(p[j], p[j + 1]) over a chunk; the last pixel of the row (`left` = 1 pixel to its
// end) is left to the caller.
GAITBENCH_KINECT_INLINE void pair_max_chunk(const float* __restrict p, int left,
                                            float* __restrict out) {
  if (left > kChunk) {
    for (int j = 0; j < kChunk; ++j) out[j] = std::max(p[j], p[j + 1]);
  } else {
    for (int j = 0; j + 1 < left; ++j) out[j] = std::max(p[j], p[j + 1]);
  }
}

// The tables and values of the model that the per-chunk loops of the last pass read.
struct Tables {
  const float* lateral_of_code;
  const float* axial_angle_of_code;
  const uint64_t* normal4_pairs;  // 8 random bits -> the two 4-bit quantiles, u low, v high
  const float* normal8;
  const float* sigma_of_step;
  const float* angle_of_step;
  const uint32_t* out_of_step;  // mm | raw << 16
  int stride;                   // floats per padded disparity row
  float jump;                   // native px
  float steps;                  // per native px
  int last_step;                // the step tables' last index
  float fb;                     // px m
  int32_t min_bits;             // of the range's limits, m
  int32_t max_bits;
};

// Two neighbouring floats by one 64-bit load: in a vectorised loop one gather of 64-bit elements
// instead of two of 32-bit ones, about half the time (gathers cost by the element).
GAITBENCH_KINECT_INLINE void load_pair(const float* p, float& first, float& second) {
  if constexpr (std::endian::native == std::endian::little) {
    uint64_t pair = 0;
    std::memcpy(&pair, p, sizeof(pair));
    first = std::bit_cast<float>(static_cast<uint32_t>(pair));
    second = std::bit_cast<float>(static_cast<uint32_t>(pair >> 32));
  } else {
    first = p[0];
    second = p[1];
  }
}

// Lateral noise for a group of kGroup pixels from u0: each pixel i with bit i of `shift` set reads
// the disparity around row `d_row` (padded, so the largest shift needs no bounds check) at its
// shifted position, bilinear where the four neighbours are valid and within the jump threshold of
// each other, nearest otherwise; the others keep their own. One random block (128 bits) serves a
// group: 4 bits for u, 4 for v, a pixel.
// A row draws the lateral blocks from its first to its last group to shift at once when at least
// one in kBulkShare of them is used: cheaper than block by block from about a fifth
// (RandomStream::fill's lanes).
constexpr int kBulkShare = 5;

GAITBENCH_KINECT_INLINE void shift_group(const Tables& t, const float* __restrict d_row, int u0,
                                         uint32_t shift, const uint16_t* __restrict codes,
                                         const uint8_t* __restrict bits, float* __restrict d) {
  const float* __restrict lateral_of_code = t.lateral_of_code;
  const uint64_t* __restrict normal4_pairs = t.normal4_pairs;
  const int stride = t.stride;
  const auto stride_f = static_cast<float>(stride);
  const int32_t jump_bits = bits_of(t.jump);
  int32_t code[kGroup];
  int32_t bit[kGroup];
  widen<kGroup>(codes, code);
  widen<kGroup>(bits, bit);
  float sigma[kGroup];
  float du[kGroup];
  float dv[kGroup];
  for (int i = 0; i < kGroup; ++i) sigma[i] = lateral_of_code[code[i]];
  for (int i = 0; i < kGroup; ++i) {
    const uint64_t pair = normal4_pairs[bit[i]];
    du[i] = std::bit_cast<float>(static_cast<uint32_t>(pair));
    dv[i] = std::bit_cast<float>(static_cast<uint32_t>(pair >> 32));
  }
  for (int i = 0; i < kGroup; ++i) {
    const float x = static_cast<float>(u0 + i) + sigma[i] * du[i];
    const float y = sigma[i] * dv[i];  // relative to the row
    const int x0 = floor_int(x);
    const int y0 = floor_int(y);
    const auto x0f = static_cast<float>(x0);
    const auto y0f = static_cast<float>(y0);
    const float fx = x - x0f;
    const float fy = y - y0f;
    // (In float, exact below 2^24: SSE2 has no 32-bit integer multiply.)
    const auto at = static_cast<int>(y0f * stride_f + x0f);
    float p00;
    float p01;
    float p10;
    float p11;
    load_pair(d_row + at, p00, p01);
    load_pair(d_row + at + stride, p10, p11);
    const float lo = std::min(std::min(p00, p01), std::min(p10, p11));
    const float hi = std::max(std::max(p00, p01), std::max(p10, p11));
    const int32_t smooth = mask_positive(lo) & mask_if(bits_of(hi - lo) <= jump_bits);
    const float top = p00 + fx * (p01 - p00);
    const float bottom = p10 + fx * (p11 - p10);
    const float bilinear = top + fy * (bottom - top);
    const int32_t left = mask_less(fx, 0.5f);
    const float nearest =
        select(mask_less(fy, 0.5f), select(left, p00, p01), select(left, p10, p11));
    const int32_t shifted = mask_if(((shift >> i) & 1u) != 0);
    d[i] = select(shifted, select(smooth, bilinear, nearest), d_row[u0 + i]);
  }
}

// Axial noise for a chunk of disparities: the sd of the disparity level (narrowed for
// quantisation), plus Nguyen's angle term where `steep`.
GAITBENCH_KINECT_INLINE void axial_chunk(const Tables& t, const uint16_t* __restrict codes,
                                         const uint8_t* __restrict bits, bool steep,
                                         float* __restrict d) {
  const float* __restrict sigma_of_step = t.sigma_of_step;
  const float* __restrict normal8 = t.normal8;
  const int last = t.last_step;
  int32_t index[kChunk];
  widen<kChunk>(bits, index);
  float noise[kChunk];
  for (int i = 0; i < kChunk; ++i) noise[i] = normal8[index[i]];
  if (!steep) {
    for (int i = 0; i < kChunk; ++i) {
      const int k = std::min(static_cast<int>(d[i] * t.steps + 0.5f), last);
      d[i] += sigma_of_step[k] * noise[i];
    }
    return;
  }
  const float* __restrict angle_of_step = t.angle_of_step;
  const float* __restrict axial_angle_of_code = t.axial_angle_of_code;
  widen<kChunk>(codes, index);
  float angle[kChunk];
  for (int i = 0; i < kChunk; ++i) angle[i] = axial_angle_of_code[index[i]];
  for (int i = 0; i < kChunk; ++i) {
    const int k = std::min(static_cast<int>(d[i] * t.steps + 0.5f), last);
    d[i] += (sigma_of_step[k] + angle[i] * angle_of_step[k]) * noise[i];
  }
}

// Quantised disparity index of a disparity (0: no reading, valid disparity outside the tables or
// a negative one after noise).
GAITBENCH_KINECT_INLINE int32_t quantised_step(const Tables& t, float d) {
  const int index = static_cast<int>(d * t.steps + 0.5f);  // towards 0: negatives give 0
  return select_int(mask_if(index >= 1) & mask_if(index <= t.last_step), index, 0);
}

// Quantisation of a chunk, into mm | raw << 16.
GAITBENCH_KINECT_INLINE void quantise_chunk(const Tables& t, const float* __restrict d,
                                            uint32_t* __restrict both) {
  const uint32_t* __restrict out_of_step = t.out_of_step;
  int32_t k[kChunk];
  for (int i = 0; i < kChunk; ++i) k[i] = quantised_step(t, d[i]);
  for (int i = 0; i < kChunk; ++i) both[i] = out_of_step[k[i]];
}

// Axial noise and quantisation of a chunk in one pass, into mm | raw << 16: the operations of
// axial_chunk and then quantise_chunk, without storing the noisy disparity in between; kSteep as
// `steep` there.
template <bool kSteep>
GAITBENCH_KINECT_INLINE void axial_quantise_chunk(const Tables& t, const uint16_t* __restrict codes,
                                                  const uint8_t* __restrict bits,
                                                  const float* __restrict d,
                                                  uint32_t* __restrict both) {
  const float* __restrict sigma_of_step = t.sigma_of_step;
  const float* __restrict angle_of_step = t.angle_of_step;
  const uint32_t* __restrict out_of_step = t.out_of_step;
  const int last = t.last_step;
  int32_t index[kChunk];
  widen<kChunk>(bits, index);
  float noise[kChunk];
  for (int i = 0; i < kChunk; ++i) noise[i] = t.normal8[index[i]];
  float angle[kChunk];
  if constexpr (kSteep) {
    widen<kChunk>(codes, index);
    for (int i = 0; i < kChunk; ++i) angle[i] = t.axial_angle_of_code[index[i]];
  }
  for (int i = 0; i < kChunk; ++i) {
    const int k = std::min(static_cast<int>(d[i] * t.steps + 0.5f), last);
    float sigma = sigma_of_step[k];
    if constexpr (kSteep) sigma = sigma + angle[i] * angle_of_step[k];
    both[i] = out_of_step[quantised_step(t, d[i] + sigma * noise[i])];
  }
}

}  // namespace

// --- KinectV1Noise ---------------------------------------------------------------------------

KinectV1Noise KinectV1Noise::none() {
  KinectV1Noise n;
  for (const std::string_view name : kNames) *n.find(name) = false;
  return n;
}

bool KinectV1Noise::any() const {
  return quantisation || axial || lateral || shadows || window || holes || timing;
}

bool* KinectV1Noise::find(std::string_view name) {
  return const_cast<bool*>(static_cast<const KinectV1Noise*>(this)->find(name));
}

const bool* KinectV1Noise::find(std::string_view name) const {
  if (name == "quantisation") return &quantisation;
  if (name == "axial") return &axial;
  if (name == "lateral") return &lateral;
  if (name == "shadows") return &shadows;
  if (name == "window") return &window;
  if (name == "holes") return &holes;
  if (name == "timing") return &timing;
  return nullptr;
}

// --- Raw disparity ---------------------------------------------------------------------------

uint16_t kinect_raw_from_depth_mm(uint16_t depth_mm) {
  if (depth_mm == 0) return kKinectRawNone;
  const double inverse_depth = 1000.0 / depth_mm;
  // Inverse of z = 1 / (raw * kA + kB) (ROS/Burrus fit).
  const double raw = std::round((inverse_depth - KinectRawFit::kB) / KinectRawFit::kA);
  return static_cast<uint16_t>(std::clamp(raw, 0.0, 2046.0));
}

double kinect_depth_from_raw(uint16_t raw) {
  if (raw >= kKinectRawNone) return 0.0;
  const double inverse_depth = raw * KinectRawFit::kA + KinectRawFit::kB;
  return inverse_depth > 0.0 ? 1.0 / inverse_depth : 0.0;
}

// --- Parameters ------------------------------------------------------------------------------

void KinectV1Params::validate() const {
  const bool vga = width == 640 && height == 480;
  const bool qvga = width == 320 && height == 240;
  if (!vga && !qvga) {
    throw ParamError("resolution", "kinect_v1 supports [640, 480] and [320, 240], got [" +
                                       std::to_string(width) + ", " + std::to_string(height) + "]");
  }
  if (!(focal_px_at_640 > 0)) throw ParamError("focal_px_at_640", "must be > 0");
  if (fx_px && !(*fx_px > 0)) throw ParamError("fx_px", "must be > 0");
  if (fy_px && !(*fy_px > 0)) throw ParamError("fy_px", "must be > 0");
  if (!(rate_hz > 0 && rate_hz <= 120)) {
    throw ParamError("rate_hz", "must be in (0, 120], got " + std::to_string(rate_hz));
  }
  if (!(baseline_m > 0 && baseline_m < 1)) throw ParamError("baseline_m", "must be in (0, 1)");
  if (!(min_range() > 0.0)) throw ParamError("range_m", "minimum must be > 0");
  if (!(max_range() > min_range())) throw ParamError("range_m", "maximum must exceed minimum");
  if (max_range() > 65.535) throw ParamError("range_m", "maximum must fit uint16 mm (<= 65.535)");

  require(subpixel_steps >= 1 && subpixel_steps <= 64, "subpixel_steps", "must be in [1, 64]");
  require(axial_sigma_m >= 0 && axial_sigma_m < 1, "axial_sigma_m", "must be in [0, 1)");
  require(axial_quadratic_per_m >= 0 && axial_quadratic_per_m < 1, "axial_quadratic_per_m",
          "must be in [0, 1)");
  require(std::isfinite(axial_z0_m), "axial_z0_m", "must be finite");
  require(axial_angle_coeff >= 0 && axial_angle_coeff < 1, "axial_angle_coeff",
          "must be in [0, 1)");
  require(axial_angle_onset_rad >= 0 && axial_angle_onset_rad < 0.5 * kPi, "axial_angle_onset_rad",
          "must be in [0, pi/2)");
  require(lateral_sigma_px >= 0 && lateral_sigma_px <= 5, "lateral_sigma_px", "must be in [0, 5]");
  require(lateral_angle_coeff_px >= 0 && lateral_angle_coeff_px <= 1, "lateral_angle_coeff_px",
          "must be in [0, 1]");
  require(shadow_tolerance >= 0 && shadow_tolerance < 0.5, "shadow_tolerance",
          "must be in [0, 0.5)");
  require(window_px >= 3 && window_px <= 31 && window_px % 2 == 1, "window_px",
          "must be odd and in [3, 31], got " + std::to_string(window_px));
  require(window_jump_px > 0 && std::isfinite(window_jump_px), "window_jump_px", "must be > 0");
  require(max_incidence_rad > 0 && max_incidence_rad <= 0.5 * kPi, "max_incidence_rad",
          "must be in (0, pi/2]");
  require(holes_per_frame >= 0 && holes_per_frame <= 100, "holes_per_frame", "must be in [0, 100]");
  require(hole_radius_min_px > 0 && hole_radius_min_px <= hole_radius_max_px &&
              hole_radius_max_px <= 20,
          "hole_radius_min_px", "radii must satisfy 0 < min <= max <= 20");
  timing.validate(rate_hz);
}

double KinectV1Params::min_range() const {
  if (min_range_m) return *min_range_m;
  return mode == KinectRangeMode::kNear ? 0.4 : 0.8;  // m (Kinect SDK)
}

double KinectV1Params::max_range() const {
  if (max_range_m) return *max_range_m;
  return mode == KinectRangeMode::kNear ? 3.0 : 4.0;  // m (Kinect SDK)
}

PinholeCamera KinectV1Params::camera() const {
  const double scale = width / 640.0;
  PinholeCamera c;
  c.width = width;
  c.height = height;
  c.fx = fx_px.value_or(focal_px_at_640 * scale);
  c.fy = fy_px.value_or(focal_px_at_640 * scale);
  c.cx = cx_px.value_or(0.5 * width - 0.5);
  c.cy = cy_px.value_or(0.5 * height - 0.5);
  return c;
}

// --- The model -------------------------------------------------------------------------------

KinectV1::KinectV1(const KinectV1Params& params) : params_(params) {
  params_.validate();
  camera_ = params_.camera();
  effects_ = params_.active_effects();
  const int width = camera_.width;
  const int height = camera_.height;
  pixels_per_native_ = width / 640.0;
  native_focal_px_ = camera_.fx / pixels_per_native_;
  const double fb = native_focal_px_ * params_.baseline_m;
  fb_ = static_cast<float>(fb);
  min_z_ = static_cast<float>(params_.min_range());
  max_z_ = static_cast<float>(params_.max_range());
  window_half_ = std::max(
      1, static_cast<int>(std::lround(0.5 * (params_.window_px - 1) * pixels_per_native_)));
  words_per_row_ = width / kChunk;  // validate(): 640 or 320 wide

  ray_x_.resize(static_cast<size_t>(width));
  ray_x2_.resize(static_cast<size_t>(width));
  for (int u = 0; u < width; ++u) {
    const double x = (u - camera_.cx) / camera_.fx;
    ray_x_[static_cast<size_t>(u)] = static_cast<float>(x);
    ray_x2_[static_cast<size_t>(u)] = static_cast<float>(x * x + 1.0);
  }
  ray_y_.resize(static_cast<size_t>(height));
  for (int v = 0; v < height; ++v) {
    ray_y_[static_cast<size_t>(v)] = static_cast<float>((v - camera_.cy) / camera_.fy);
  }

  raw_of_mm_.resize(65536);
  for (size_t mm = 0; mm < raw_of_mm_.size(); ++mm) {
    raw_of_mm_[mm] = kinect_raw_from_depth_mm(static_cast<uint16_t>(mm));
  }

  // Quantised disparity k / steps (native px) -> depth, raw and axial sd. Beyond the last entry
  // the depth is below half the minimum range: no reading.
  const double steps = params_.subpixel_steps;
  const auto last_step = static_cast<size_t>(std::ceil(2.0 * steps * fb / params_.min_range()));
  out_of_step_.assign(last_step + 1, uint32_t{kKinectRawNone} << 16);
  sigma_of_step_.assign(last_step + 1, 0.0f);
  angle_of_step_.assign(last_step + 1, 0.0f);
  const double step = 1.0 / steps;
  const bool narrow = effects_.quantisation && params_.axial_sigma_includes_quantisation;
  for (size_t k = 1; k <= last_step; ++k) {
    const double d = static_cast<double>(k) * step;
    const double z = fb / d;
    if (z >= params_.min_range() && z <= params_.max_range()) {
      const auto mm = static_cast<uint32_t>(std::lround(z * 1000.0));
      out_of_step_[k] = mm | uint32_t{raw_of_mm_[mm]} << 16;
    }
    // Nguyen 2012: sigma_z = 0.0012 + 0.0019 (z - 0.4)^2 m, carried into disparity.
    const double dz = z - params_.axial_z0_m;
    const double sigma_z = params_.axial_sigma_m + params_.axial_quadratic_per_m * dz * dz;
    double sigma_d = fb * sigma_z / (z * z);
    // Uniform quantisation error adds step^2 / 12 of variance; keep at least 0.3 sd of the noise
    // (never reached inside the ranges: sigma_d >= 0.066 px there, step / sqrt(12) = 0.036 px).
    if (narrow) {
      sigma_d =
          std::sqrt(std::max(sigma_d * sigma_d - step * step / 12.0, 0.09 * sigma_d * sigma_d));
    }
    sigma_of_step_[k] = static_cast<float>(sigma_d);
    // The angle term c g(theta) / sqrt(z), in m, times fb / z^2 into px.
    angle_of_step_[k] = static_cast<float>(fb / (std::sqrt(z) * z * z));
  }

  // Angle tables by cos^2(theta). Lateral shifts stop growing at the largest angle that still
  // returns, so they stay small (pixels beyond have no reading of their own).
  const double lateral_cap = std::min(kMaxTabulatedAngle, params_.max_incidence_rad);
  lateral_of_code_.resize(kAngleCodes + 1);
  axial_angle_of_code_.resize(kAngleCodes + 1);
  float largest_lateral = 0.0f;
  steep_code_ = 0;
  for (int c = 0; c <= kAngleCodes; ++c) {
    const double cos_theta = std::sqrt(static_cast<double>(c) / kAngleCodes);
    const double theta = std::min(std::acos(cos_theta), kMaxTabulatedAngle);
    const double ratio = theta / (0.5 * kPi - theta);
    const double capped = std::min(theta, lateral_cap);
    // Nguyen 2012: sigma_L = 0.8 + 0.035 theta / (pi/2 - theta) px; the base is lateral_sigma_px.
    const double lateral =
        params_.lateral_sigma_px + params_.lateral_angle_coeff_px * capped / (0.5 * kPi - capped);
    const auto sigma = static_cast<float>(lateral * pixels_per_native_);
    lateral_of_code_[static_cast<size_t>(c)] = sigma;
    largest_lateral = std::max(largest_lateral, sigma);
    // Nguyen 2012: + 0.0001 theta^2 / (sqrt(z) (pi/2 - theta)^2) m beyond 60 deg.
    const bool steep = theta > params_.axial_angle_onset_rad;
    axial_angle_of_code_[static_cast<size_t>(c)] =
        steep ? static_cast<float>(params_.axial_angle_coeff * ratio * ratio) : 0.0f;
    if (steep) steep_code_ = c + 1;
  }

  const std::vector<float> q4 = normal_quantiles(4);
  std::copy(q4.begin(), q4.end(), normal4_.begin());
  // One look-up (and gather) for both shifts of a pixel.
  for (size_t b = 0; b < normal4_pairs_.size(); ++b) {
    normal4_pairs_[b] = uint64_t{std::bit_cast<uint32_t>(normal4_[b & 15u])} |
                        uint64_t{std::bit_cast<uint32_t>(normal4_[b >> 4])} << 32;
  }
  const std::vector<float> q8 = normal_quantiles(8);
  std::copy(q8.begin(), q8.end(), normal8_.begin());
  // Resampling reads floor(u + shift) and the pixel after it: at most floor(largest shift) + 1
  // away.
  reach_ = static_cast<int>(std::floor(largest_lateral * normal4_.back())) + 1;
  pad_ = reach_ + 1;
  stride_ = width + 2 * pad_;
}

Pose KinectV1::projector_offset() const {
  Pose X_CP = Pose::Identity();
  X_CP.translation() = Eigen::Vector3d(params_.baseline_m, 0.0, 0.0);
  return X_CP;
}

int64_t KinectV1::frame_count(double duration_s) const {
  return static_cast<int64_t>(std::ceil(duration_s * params_.rate_hz - 1e-9));
}

KinectFrameTiming KinectV1::frame_timing(int64_t i, RandomStream& rng) const {
  return kinect_frame_timing(params_.timing, params_.rate_hz, i, rng, effects_.timing);
}

void KinectV1::process(const DepthImageF& depth_m, DepthImageMm& out) const {
  if (out.width() != depth_m.width() || out.height() != depth_m.height()) {
    out.resize(depth_m.width(), depth_m.height());
  }
  const float* in = depth_m.data();
  uint16_t* dst = out.data();
  const int32_t min_bits = bits_of(min_z_);
  const int32_t max_bits = bits_of(max_z_);
  const size_t n = depth_m.size();
  for (size_t i = 0; i < n; ++i) {
    dst[i] = static_cast<uint16_t>(clean_mm(std::max(in[i], 0.0f), min_bits, max_bits));
  }
}

void KinectV1::process(const DepthImageF& camera_depth_m, const DepthImageF& projector_depth_m,
                       RandomStream& rng, KinectV1State& state, DepthImageMm& depth_mm,
                       RawDisparityImage* raw) const {
  const int width = camera_.width;
  const int height = camera_.height;
  if (camera_depth_m.width() != width || camera_depth_m.height() != height) {
    throw InputError("kinect_v1: camera depth is " + std::to_string(camera_depth_m.width()) + "x" +
                     std::to_string(camera_depth_m.height()) + ", the sensor " +
                     std::to_string(width) + "x" + std::to_string(height));
  }
  if (effects_.shadows &&
      (projector_depth_m.width() != width || projector_depth_m.height() != height)) {
    throw InputError("kinect_v1: shadows need the projector's depth at " + std::to_string(width) +
                     "x" + std::to_string(height) + ", got " +
                     std::to_string(projector_depth_m.width()) + "x" +
                     std::to_string(projector_depth_m.height()));
  }
  if (depth_mm.width() != width || depth_mm.height() != height) depth_mm.resize(width, height);
  if (raw != nullptr && (raw->width() != width || raw->height() != height)) {
    raw->resize(width, height);
  }

  const bool geometry = effects_.quantisation || effects_.axial || effects_.lateral ||
                        effects_.shadows || effects_.window;
  if (geometry) {
    const size_t padded = static_cast<size_t>(stride_) * static_cast<size_t>(height + 2 * pad_);
    if (state.width_ != width || state.height_ != height || state.disparity_.size() != padded) {
      const size_t bits = static_cast<size_t>(words_per_row_) * static_cast<size_t>(height);
      state.width_ = width;
      state.height_ = height;
      state.disparity_.assign(padded, 0.0f);
      state.angle_code_.assign(static_cast<size_t>(width) * static_cast<size_t>(height),
                               static_cast<uint16_t>(kAngleCodes));
      state.steep_.assign(bits, 0);
      state.jump_u_.assign(bits, 0);
      state.jump_v_.assign(bits, 0);
      state.none_.assign(bits, 0);
      state.invalid_.assign(bits, 0);
      state.edge_.assign(bits, 0);
      state.scratch_.assign(bits, 0);
      state.projector_max_.assign(static_cast<size_t>(width + 2), 0.0f);
      state.axial_words_.assign(static_cast<size_t>(width / 4), 0);
      state.axial_bits_.assign(static_cast<size_t>(width), 0);
      state.lateral_words_.assign(static_cast<size_t>(width / 4), 0);
    }
    // Zero the padding rows (the previous frame left edge copies there).
    for (int v = -pad_; v < 0; ++v) std::fill_n(disparity_row(state, v) - pad_, stride_, 0.0f);
    for (int v = height; v < height + pad_; ++v) {
      std::fill_n(disparity_row(state, v) - pad_, stride_, 0.0f);
    }
    // Angles of row v need the disparity of rows v - 1 .. v + 1: the two passes take the image a
    // block of rows at a time, so that the angles read disparity still in cache.
    const bool angles = effects_.lateral || effects_.axial || effects_.window;
    for (int v0 = 0; v0 < height; v0 += kRowBlock) {
      const int v1 = std::min(v0 + kRowBlock, height);
      compute_disparity(camera_depth_m, projector_depth_m, state, v0, v1);
      if (angles) compute_angles(state, std::max(v0 - 1, 0), v1 == height ? height : v1 - 1);
    }
    if (effects_.window) apply_window(state);
    if (effects_.lateral) find_edge_zone(state);
    resample_and_quantise(camera_depth_m, rng, state, depth_mm, raw);
  } else {
    process(camera_depth_m, depth_mm);
    if (raw != nullptr) {
      const uint16_t* mm = depth_mm.data();
      uint16_t* dst = raw->data();
      for (size_t i = 0; i < depth_mm.size(); ++i) dst[i] = raw_of_mm_[mm[i]];
    }
  }
  if (effects_.holes) punch_holes(rng, depth_mm, raw);
}

// Clean disparity (native px, 0 = none) with projector shadows removed, into the padded buffer
// with zero padding (nothing seen beyond the image).
GAITBENCH_KINECT_CLONES void KinectV1::compute_disparity(const DepthImageF& camera,
                                                         const DepthImageF& projector,
                                                         KinectV1State& state, int v_begin,
                                                         int v_end) const {
  const int width = camera_.width;
  const auto ppn = static_cast<float>(pixels_per_native_);
  const auto lit_ratio = static_cast<float>(1.0 - params_.shadow_tolerance);
  float* const nearest = state.projector_max_.data();  // column j at index j + 2
  for (int v = v_begin; v < v_end; ++v) {
    float* const d_row = disparity_row(state, v);
    std::fill_n(d_row - pad_, pad_, 0.0f);
    std::fill_n(d_row + width, pad_, 0.0f);
    if (effects_.shadows) {
      const float* p = projector.row(v);
      nearest[0] = 0.0f;  // j = -2: pixels -2 and -1, off the image
      nearest[1] = p[0];  // j = -1
      for (int u0 = 0; u0 < width; u0 += kChunk)
        pair_max_chunk(p + u0, width - u0, nearest + u0 + 2);
      nearest[width + 1] = p[width - 1];  // j = width - 1
    }
    for (int u0 = 0; u0 < width; u0 += kChunk) {
      if (effects_.shadows) {
        disparity_chunk_lit(camera.row(v) + u0, nearest, u0, fb_, ppn, lit_ratio, d_row + u0);
      } else {
        disparity_chunk(camera.row(v) + u0, fb_, d_row + u0);
      }
    }
  }
}

// Incidence angle codes from the disparity plane at each pixel (see the header comment), the bit
// rows of disparity jumps between neighbours, the oblique pixels and one-pixel slivers into the
// invalid bit rows, and the chunks with pixels beyond the axial onset angle. Each derivative is the
// one-sided difference of smaller magnitude (a missing neighbour's, d itself, is never smaller
// than a real one's on a surface), so a depth edge does not tilt the normal.
GAITBENCH_KINECT_CLONES void KinectV1::compute_angles(KinectV1State& state, int v_begin,
                                                      int v_end) const {
  const int width = camera_.width;
  const auto fx = static_cast<float>(camera_.fx);
  const auto fy = static_cast<float>(camera_.fy);
  const double cos_max = std::cos(params_.max_incidence_rad);
  const auto cos2_max = static_cast<float>(cos_max * cos_max);
  const int32_t jump_bits = bits_of(static_cast<float>(params_.window_jump_px));
  const int steep_code = steep_code_;
  const size_t words = static_cast<size_t>(words_per_row_);
  constexpr auto kCodes = static_cast<float>(kAngleCodes);

  for (int v = v_begin; v < v_end; ++v) {
    const float ry = ray_y_[static_cast<size_t>(v)];
    const float ry2 = ry * ry;
    for (int u0 = 0; u0 < width; u0 += kChunk) {
      const float* __restrict row = disparity_row(state, v) + u0;
      const float* __restrict above = row - stride_;
      const float* __restrict below = row + stride_;
      const float* __restrict rx = ray_x_.data() + u0;
      const float* __restrict rx2 = ray_x2_.data() + u0;
      int32_t code[kChunk];
      int32_t flags[kChunk];  // bit 0 invalid, 1 jump to the right, 2 jump down, 3 no disparity
      int32_t steep = 0;
      for (int i = 0; i < kChunk; ++i) {
        const float d = row[i];
        const float l = row[i - 1];
        const float r = row[i + 1];
        const float a = above[i];
        const float b = below[i];
        const int32_t has_d = mask_positive(d);
        const float dl = d - l;
        const float dr = r - d;
        const float da = d - a;
        const float db = b - d;
        const float du = select(mask_less(std::abs(dr), std::abs(dl)), dr, dl);
        const float dv = select(mask_less(std::abs(db), std::abs(da)), db, da);
        const float nx = fx * du;
        const float ny = fy * dv;
        const float nz = d - nx * rx[i] - ny * ry;
        const float n2 = std::max(nx * nx + ny * ny + nz * nz, kTiny * kTiny);
        // At most 1 (n . ray = d) but for rounding, hence the clamp of the code.
        const float cos2 = d * d / (n2 * (rx2[i] + ry2));
        const int32_t c = select_int(
            has_d, std::min(static_cast<int32_t>(cos2 * kCodes + 0.5f), kAngleCodes), kAngleCodes);
        code[i] = c;
        steep |= mask_if(c < steep_code);
        // A sliver one pixel wide has no normal, and no support for the correlation window.
        const int32_t has_u = mask_positive(l) | mask_positive(r);
        const int32_t has_v = mask_positive(a) | mask_positive(b);
        const int32_t invalid = mask_less(cos2, cos2_max) | ~has_u | ~has_v;
        const int32_t jump_r = mask_positive(r) & mask_if(bits_of(std::abs(dr)) > jump_bits);
        const int32_t jump_b = mask_positive(b) & mask_if(bits_of(std::abs(db)) > jump_bits);
        flags[i] = (has_d & ((invalid & 1) | (jump_r & 2) | (jump_b & 4))) | (~has_d & 8);
      }
      uint16_t* __restrict codes = state.angle_code_.data() +
                                   static_cast<size_t>(v) * static_cast<size_t>(width) +
                                   static_cast<size_t>(u0);
      for (int i = 0; i < kChunk; ++i) codes[i] = static_cast<uint16_t>(code[i]);
      // (Narrowed in a loop of their own: 32-bit data only in the main loop keeps it 4 wide.)
      uint8_t flag_bytes[kChunk];
      for (int i = 0; i < kChunk; ++i) flag_bytes[i] = static_cast<uint8_t>(flags[i]);
      const size_t word = static_cast<size_t>(v) * words + static_cast<size_t>(u0 / kChunk);
      state.steep_[word] = steep != 0;
      state.invalid_[word] = pack_flags(flag_bytes, 0);
      state.jump_u_[word] = pack_flags(flag_bytes, 1);
      state.jump_v_[word] = pack_flags(flag_bytes, 2);
      state.none_[word] = pack_flags(flag_bytes, 3);
    }
  }
}

namespace {

// Dilates bit rows: dst row v gets src rows v + v_lo .. v + v_hi (clamped to the image), each
// moved by u_lo .. u_hi bits (bit q of a source lands on q - s for s in [u_lo, u_hi], so that
// pixel p collects pixels p + u_lo .. p + u_hi). `scratch` holds the horizontal pass. Both passes
// double the span they cover at each step (ORs of 1, 2, 4, ... neighbours: 4 steps for a 9-wide
// window instead of 9), the same bits as OR-ing every neighbour.
GAITBENCH_KINECT_CLONES void dilate(const std::vector<uint64_t>& src,
                                    std::vector<uint64_t>& scratch, std::vector<uint64_t>& dst,
                                    int words, int height, int u_lo, int u_hi, int v_lo, int v_hi) {
  const auto row = [words](auto& bits, int v) {
    return bits.data() + static_cast<size_t>(v) * static_cast<size_t>(words);
  };
  // Along u, in a copy of the row with kMaxWords zero words either side, so that no bit the
  // result needs is lost before the last move (shifts beyond the row's width give nothing).
  const int width = 64 * words;
  u_lo = std::max(u_lo, -width);
  u_hi = std::min(u_hi, width);
  constexpr int kPadded = 3 * kMaxWords;
  // (Zero words beyond the padded row for the reads of the largest moves, 2 kMaxWords words.)
  std::array<uint64_t, kPadded + 2 * kMaxWords + 1> wide{};
  // Words of `wide` the result depends on: from the first one read to the last source bit.
  const int w_lo = (64 * kMaxWords + u_lo) / 64;
  const int w_hi = std::min(kPadded, (64 * kMaxWords + width + u_hi) / 64 + 1);
  std::fill(scratch.begin(), scratch.end(), 0);
  for (int v = 0; v < height && u_lo <= u_hi; ++v) {
    const uint64_t* s = row(src, v);
    bool any = false;
    for (int w = 0; w < words; ++w) any = any || s[w] != 0;
    if (!any) continue;
    std::fill_n(wide.begin(), kPadded, 0);
    std::copy_n(s, words, wide.data() + kMaxWords);
    // wide bit j = OR of the row's bits j .. j + covered - 1 (ascending w reads words not yet
    // updated).
    for (int covered = 1; covered < u_hi - u_lo + 1;) {
      const int step = std::min(covered, u_hi - u_lo + 1 - covered);
      for (int w = w_lo; w < w_hi; ++w) wide[w] |= bits_from(wide.data(), w, step / 64, step % 64);
      covered += step;
    }
    const int first_bit = 64 * kMaxWords + u_lo;  // >= 0: u_lo >= -width
    uint64_t* out = row(scratch, v);
    for (int w = 0; w < words; ++w) {
      out[w] = bits_from(wide.data(), w, first_bit / 64, first_bit % 64);
    }
  }
  // Along v: the rows whose window starts above the image directly, then the others from
  // scratch row r = OR of rows r .. r + n - 1 (rows beyond the image give nothing).
  const int n = v_hi - v_lo + 1;
  const int first = std::clamp(-v_lo, 0, height);
  for (int v = 0; v < first; ++v) {
    uint64_t* d = row(dst, v);
    for (int r = 0; r <= std::min(height - 1, v + v_hi); ++r) {
      const uint64_t* s = row(scratch, r);
      for (int w = 0; w < words; ++w) d[w] |= s[w];
    }
  }
  for (int covered = 1; covered < n;) {
    const int step = std::min(covered, n - covered);
    for (int r = 0; r + step < height; ++r) {
      uint64_t* s = row(scratch, r);
      const uint64_t* t = row(scratch, r + step);
      for (int w = 0; w < words; ++w) s[w] |= t[w];
    }
    covered += step;
  }
  for (int v = first; v < height && v + v_lo < height && n > 0; ++v) {
    uint64_t* d = row(dst, v);
    const uint64_t* s = row(scratch, v + v_lo);
    for (int w = 0; w < words; ++w) d[w] |= s[w];
  }
}

}  // namespace

// Pixels whose correlation window holds both pixels of a jumping pair join the invalid rows
// (pair (q, q+1) along u: window centres q - h + 1 .. q + h along the pair, q - h .. q + h
// across), then every invalid pixel loses its disparity.
void KinectV1::apply_window(KinectV1State& state) const {
  const int height = camera_.height;
  const int h = window_half_;
  const int words = words_per_row_;
  // Pixel p is hit by a pair at q with q in p - h .. p + h - 1 along the pair, p - h .. p + h
  // across it.
  dilate(state.jump_u_, state.scratch_, state.invalid_, words, height, -h, h - 1, -h, h);
  dilate(state.jump_v_, state.scratch_, state.invalid_, words, height, -h, h, -h, h - 1);
  for (int v = 0; v < height; ++v) {
    const uint64_t* bits = state.invalid_.data() + static_cast<size_t>(v) * words;
    float* d = disparity_row(state, v);
    for (int w = 0; w < words; ++w) {
      uint64_t word = bits[w];
      while (word != 0) {
        d[w * 64 + std::countr_zero(word)] = 0.0f;
        word &= word - 1;
      }
    }
  }
}

// The pixels lateral noise shifts: all of them with lateral_everywhere, else those within reach_
// of a pixel without disparity or of a disparity jump.
GAITBENCH_KINECT_CLONES void KinectV1::find_edge_zone(KinectV1State& state) const {
  const int height = camera_.height;
  const int words = words_per_row_;
  if (params_.lateral_everywhere) {
    std::fill(state.edge_.begin(), state.edge_.end(), ~uint64_t{0});
    return;
  }
  // Seeds: no disparity, or either pixel of a jumping pair, in invalid_ (no longer needed). A
  // pixel has no disparity when it had none to begin with (none_, from compute_angles) or the
  // window took it (invalid_, when apply_window ran).
  const bool window = effects_.window;
  for (int v = 0; v < height; ++v) {
    const size_t base = static_cast<size_t>(v) * static_cast<size_t>(words);
    for (int w = 0; w < words; ++w) {
      const size_t i = base + static_cast<size_t>(w);
      // Both pixels of a pair along u: bit q and q + 1, carried over from the word before.
      const uint64_t ju = state.jump_u_[i];
      const uint64_t before = w > 0 ? state.jump_u_[i - 1] : 0;
      uint64_t seeds =
          state.none_[i] | (window ? state.invalid_[i] : 0) | ju | (ju << 1) | (before >> 63);
      seeds |= state.jump_v_[i];
      if (v > 0) seeds |= state.jump_v_[i - static_cast<size_t>(words)];
      state.invalid_[i] = seeds;
    }
  }
  std::fill(state.edge_.begin(), state.edge_.end(), 0);
  dilate(state.invalid_, state.scratch_, state.edge_, words, height, -reach_, reach_, -reach_,
         reach_);
}

// Copies the edge pixels into the padding, so that resampling beyond the image clamps to its edge.
void KinectV1::pad_edges(KinectV1State& state) const {
  const int width = camera_.width;
  const int height = camera_.height;
  for (int v = 0; v < height; ++v) {
    float* d = disparity_row(state, v);
    std::fill_n(d - pad_, pad_, d[0]);
    std::fill_n(d + width, pad_, d[width - 1]);
  }
  const float* top = disparity_row(state, 0) - pad_;
  const float* bottom = disparity_row(state, height - 1) - pad_;
  for (int v = 1; v <= pad_; ++v) {
    std::copy_n(top, stride_, disparity_row(state, -v) - pad_);
    std::copy_n(bottom, stride_, disparity_row(state, height - 1 + v) - pad_);
  }
}

// Lateral shifts with resampling, axial noise, quantisation and the range, into millimetres and
// raw disparity, a 64-pixel chunk at a time.
GAITBENCH_KINECT_CLONES void KinectV1::resample_and_quantise(const DepthImageF& camera,
                                                             RandomStream& rng,
                                                             KinectV1State& state,
                                                             DepthImageMm& depth_mm,
                                                             RawDisparityImage* raw) const {
  const int width = camera_.width;
  const int height = camera_.height;
  const int words = words_per_row_;
  const bool lateral = effects_.lateral;
  const bool axial = effects_.axial;
  const bool quantise = effects_.quantisation;
  if (lateral) pad_edges(state);
  Tables t{};
  t.lateral_of_code = lateral_of_code_.data();
  t.axial_angle_of_code = axial_angle_of_code_.data();
  t.normal4_pairs = normal4_pairs_.data();
  t.normal8 = normal8_.data();
  t.sigma_of_step = sigma_of_step_.data();
  t.angle_of_step = angle_of_step_.data();
  t.out_of_step = out_of_step_.data();
  t.stride = stride_;
  t.jump = static_cast<float>(params_.window_jump_px);
  t.steps = static_cast<float>(params_.subpixel_steps);
  t.last_step = static_cast<int>(out_of_step_.size()) - 1;
  t.fb = fb_;
  t.min_bits = bits_of(min_z_);
  t.max_bits = bits_of(max_z_);
  const uint64_t axial_blocks_per_row = static_cast<uint64_t>(width) / 16;  // 8 bits a pixel

  uint64_t next_block = ~uint64_t{0};  // where the stream stands after lateral draws
  for (int v = 0; v < height; ++v) {
    uint16_t* const out = depth_mm.row(v);
    uint16_t* const raw_out = raw != nullptr ? raw->row(v) : nullptr;
    const float* const d_row = disparity_row(state, v);
    const uint16_t* const codes =
        state.angle_code_.data() + static_cast<size_t>(v) * static_cast<size_t>(width);
    if (axial) {
      next_block = ~uint64_t{0};
      rng.seek(static_cast<uint64_t>(v) * axial_blocks_per_row);
      rng.fill(state.axial_words_.data(), state.axial_words_.size());
      bytes_of_words(state.axial_words_.data(), state.axial_words_.size(),
                     state.axial_bits_.data());
    }
    // The lateral blocks of a row follow each other: with many groups to shift, draw those from
    // the first to the last at once (the same words as group by group).
    const uint32_t* row_lateral = nullptr;
    if (lateral) {
      const uint64_t* edge =
          state.edge_.data() + static_cast<size_t>(v) * static_cast<size_t>(words);
      int groups = 0;
      int first = -1;
      int last = -1;
      for (int w = 0; w < words; ++w) {
        for (int g = 0; g < kChunk / kGroup; ++g) {
          if (((edge[w] >> (kGroup * g)) & 0xFFFFu) == 0) continue;
          ++groups;
          last = (kChunk / kGroup) * w + g;
          if (first < 0) first = last;
        }
      }
      if (groups > 1 && kBulkShare * groups >= last - first + 1) {
        rng.seek(kLateralBlock +
                 static_cast<uint64_t>(kChunk / kGroup) * static_cast<uint64_t>(v) *
                     static_cast<uint64_t>(words) +
                 static_cast<uint64_t>(first));
        rng.fill(state.lateral_words_.data() + 4 * first,
                 4 * static_cast<size_t>(last - first + 1));
        row_lateral = state.lateral_words_.data();
        next_block = ~uint64_t{0};
      }
    }
    for (int w = 0; w < words; ++w) {
      const int u0 = w * kChunk;
      const size_t word =
          static_cast<size_t>(v) * static_cast<size_t>(words) + static_cast<size_t>(w);
      float d[kChunk];
      const uint64_t shifted = lateral ? state.edge_[word] : 0;
      std::copy_n(d_row + u0, kChunk, d);
      for (int g = 0; shifted != 0 && g < kChunk / kGroup; ++g) {
        const uint64_t group = (shifted >> (kGroup * g)) & 0xFFFFu;
        if (group == 0) continue;
        // 8 bits a pixel, from the group's own block.
        uint32_t lateral_words[4];
        const int group_in_row = (kChunk / kGroup) * w + g;
        if (row_lateral != nullptr) {
          std::copy_n(row_lateral + 4 * group_in_row, 4, lateral_words);
        } else {
          const uint64_t block =
              kLateralBlock + (kChunk / kGroup) * word + static_cast<uint64_t>(g);
          if (block != next_block) rng.seek(block);  // the groups' blocks follow each other
          for (uint32_t& lateral_word : lateral_words) lateral_word = rng.next_u32();
          next_block = block + 1;
        }
        uint8_t lateral_bits[kGroup];
        bytes_of_words(lateral_words, 4, lateral_bits);
        const int g0 = u0 + kGroup * g;
        shift_group(t, d_row, g0, static_cast<uint32_t>(group), codes + g0, lateral_bits,
                    d + kGroup * g);
      }
      uint16_t* __restrict o = out + u0;
      if (quantise) {
        // One look-up for both outputs.
        uint32_t both[kChunk];
        const uint8_t* bits = state.axial_bits_.data() + u0;
        if (!axial) {
          quantise_chunk(t, d, both);
        } else if (state.steep_[word] != 0) {
          axial_quantise_chunk<true>(t, codes + u0, bits, d, both);
        } else {
          axial_quantise_chunk<false>(t, codes + u0, bits, d, both);
        }
        for (int i = 0; i < kChunk; ++i) o[i] = static_cast<uint16_t>(both[i]);
        if (raw_out != nullptr) {
          uint16_t* __restrict r = raw_out + u0;
          for (int i = 0; i < kChunk; ++i) r[i] = static_cast<uint16_t>(both[i] >> 16);
        }
        continue;
      }
      if (axial) axial_chunk(t, codes + u0, state.axial_bits_.data() + u0, state.steep_[word], d);
      if (!axial && !lateral) {
        // Only shadows and the window: the clean depth where they leave a reading.
        const float* __restrict z = camera.row(v) + u0;
        for (int i = 0; i < kChunk; ++i) {
          o[i] = static_cast<uint16_t>(
              select_int(mask_positive(d[i]), clean_mm(z[i], t.min_bits, t.max_bits), 0));
        }
      } else {
        for (int i = 0; i < kChunk; ++i) {
          const int32_t mm = clean_mm(t.fb / std::max(d[i], kTiny), t.min_bits, t.max_bits);
          o[i] = static_cast<uint16_t>(select_int(mask_positive(d[i]), mm, 0));
        }
      }
      if (raw_out != nullptr) {
        for (int i = 0; i < kChunk; ++i) raw_out[u0 + i] = raw_of_mm_[o[i]];
      }
    }
  }
}

// A Poisson number of small discs with no reading, from the frame stream's hole blocks.
void KinectV1::punch_holes(RandomStream& rng, DepthImageMm& depth_mm,
                           RawDisparityImage* raw) const {
  const int width = camera_.width;
  const int height = camera_.height;
  rng.seek(kHoleBlock);
  // Knuth's product of uniforms; holes_per_frame <= 100 keeps exp(-lambda) representable.
  const double limit = std::exp(-params_.holes_per_frame);
  int count = 0;
  for (double p = rng.uniform(); p > limit && count < 1000; p *= rng.uniform()) ++count;
  for (int i = 0; i < count; ++i) {
    const double cu = rng.uniform(-0.5, width - 0.5);
    const double cv = rng.uniform(-0.5, height - 0.5);
    const double radius =
        rng.uniform(params_.hole_radius_min_px, params_.hole_radius_max_px) * pixels_per_native_;
    const int u0 = std::max(0, static_cast<int>(std::ceil(cu - radius)));
    const int u1 = std::min(width - 1, static_cast<int>(std::floor(cu + radius)));
    const int v0 = std::max(0, static_cast<int>(std::ceil(cv - radius)));
    const int v1 = std::min(height - 1, static_cast<int>(std::floor(cv + radius)));
    for (int v = v0; v <= v1; ++v) {
      uint16_t* row = depth_mm.row(v);
      uint16_t* raw_row = raw != nullptr ? raw->row(v) : nullptr;
      for (int u = u0; u <= u1; ++u) {
        const double du = u - cu;
        const double dv = v - cv;
        if (du * du + dv * dv > radius * radius) continue;
        row[u] = 0;
        if (raw_row != nullptr) raw_row[u] = kKinectRawNone;
      }
    }
  }
}

}  // namespace gaitbench::sim
