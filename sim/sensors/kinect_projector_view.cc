#include "sim/sensors/kinect_projector_view.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "sim/core/errors.h"
#include "sim/core/simd_clones.h"

namespace gaitbench::sim {

void ProjectorWarpParams::validate() const {
  if (!(fx_px > 0.0) || !std::isfinite(fx_px)) throw ParamError("fx_px", "must be finite and > 0");
  if (!(baseline_m > 0.0 && baseline_m < 1.0)) throw ParamError("baseline_m", "must be in (0, 1)");
  // Linked neighbours then land at most 3 columns apart, which the warp's fixed four-column
  // fill relies on.
  if (!(connect_px >= 0.0 && connect_px <= 2.0))
    throw ParamError("connect_px", "must be in [0, 2]");
  if (width_px < 0) throw ParamError("width_px", "must be >= 0");
}

int projector_margin_px(double fx_px, double baseline_m, double min_depth_m) {
  if (!(min_depth_m > 0.0)) throw ParamError("min_depth_m", "must be > 0");
  return static_cast<int>(std::ceil(fx_px * baseline_m / min_depth_m));
}

namespace {

// floor(x) for x > -4096 without the libm call that baseline x86-64 makes of std::floor.
GAITBENCH_SIMD_INLINE int floor_int(float x) { return static_cast<int>(x + 4096.0f) - 4096; }
// ceil(x) for x >= 0, likewise.
GAITBENCH_SIMD_INLINE int ceil_int(float x) {
  const int i = static_cast<int>(x);
  return static_cast<float>(i) < x ? i + 1 : i;
}

// Block passes over kBlock pixels with a fixed trip count and unaliased pointers, which GCC's
// default (-O2) vectoriser takes.
constexpr int kBlock = 16;
constexpr int kWarpBlock = 64;

constexpr float kTiny = 1e-6f;  // m: guards divisions, far below any depth of interest

// y where x > 0, else 0, for x not negative; by bits, without a branch.
GAITBENCH_SIMD_INLINE float masked(float x, float y) {
  const int32_t mask = -static_cast<int32_t>(std::bit_cast<int32_t>(x) > 0);
  return std::bit_cast<float>(mask & std::bit_cast<int32_t>(y));
}

// Inverse depth q (0 where nothing was hit) and projector column x = u - shift q, for pixels
// u0 .. u0 + count - 1.
template <int kCount>
GAITBENCH_SIMD_INLINE void warp_block(const float* __restrict z, int u0, float shift,
                                      float* __restrict q, float* __restrict x) {
  for (int i = 0; i < kCount; ++i) {
    // Dividing unconditionally (z + kTiny: std::max is a branch under NaN rules), then masking by
    // bits, keeps the loop free of branches, which the vectoriser needs. The guard moves q by a
    // millionth of itself at 1 m.
    const float qi = masked(z[i], 1.0f / (z[i] + kTiny));
    q[i] = qi;
    x[i] = static_cast<float>(u0 + i) - shift * qi;
  }
}
// The same for the row's last pixels, fewer than a block (the same q as in a block).
GAITBENCH_SIMD_INLINE void warp_tail(const float* z, int u0, int count, float shift, float* q,
                                     float* x) {
  for (int i = 0; i < count; ++i) {
    q[i] = masked(z[i], 1.0f / (z[i] + kTiny));
    x[i] = static_cast<float>(u0 + i) - shift * q[i];
  }
}

// The flags of the pairs (p, p + 1) of a block starting at p0: both seen and within `connect` of
// each other in inverse depth (one surface), and both seen with the second landing right of the
// first. As bytes, without branches, so that the vectoriser takes the loop.
template <int kCount>
GAITBENCH_SIMD_INLINE void pair_flags(const float* __restrict q, const float* __restrict x,
                                      float connect, uint8_t* __restrict linked,
                                      uint8_t* __restrict steps_right) {
  for (int i = 0; i < kCount; ++i) {
    const bool seen = (q[i] > 0.0f) & (q[i + 1] > 0.0f);
    linked[i] = static_cast<uint8_t>(seen & (std::abs(q[i + 1] - q[i]) <= connect));
    steps_right[i] = static_cast<uint8_t>(seen & (x[i + 1] > x[i]));
  }
}

// Whether all kBlock flags from `flags` are set (flags are 0 or 1).
GAITBENCH_SIMD_INLINE bool all_set(const uint8_t* flags) {
  static_assert(kBlock == 16);
  uint64_t a = 0;
  uint64_t b = 0;
  std::memcpy(&a, flags, 8);
  std::memcpy(&b, flags + 8, 8);
  constexpr uint64_t kOnes = 0x0101010101010101ull;
  return (a & b) == kOnes;
}

// `count` copies of +infinity from `row`, in fixed blocks the -O2 vectoriser takes (std::fill_n's
// loop of unknown trip count stays scalar there: a tenth of the warp on the reference scene).
GAITBENCH_SIMD_INLINE void fill_infinity(float* __restrict row, int count) {
  constexpr float kInfinity = std::numeric_limits<float>::infinity();
  int i = 0;
  for (; i + kWarpBlock <= count; i += kWarpBlock) {
    for (int k = 0; k < kWarpBlock; ++k) row[i + k] = kInfinity;
  }
  for (; i < count; ++i) row[i] = kInfinity;
}

// An isolated pixel: its footprint is about one projector pixel wide, so it fills its nearest
// column.
GAITBENCH_SIMD_INLINE void fill_own_column(float* p_row, int width, float x, float q) {
  const int own = floor_int(x + 0.5f);
  if (own >= 0 && own < width) p_row[own] = std::min(p_row[own], 1.0f / q);
}

}  // namespace

GAITBENCH_SIMD_CLONES void warp_to_projector(const DepthImageF& camera_depth_m,
                                             const ProjectorWarpParams& params,
                                             ProjectorWarpScratch& scratch,
                                             DepthImageF& projector_depth_m,
                                             DepthImageF* camera_cropped_m) {
  params.validate();
  const int camera_width = camera_depth_m.width();
  const int width = params.width_px > 0 ? params.width_px : camera_width;
  const int height = camera_depth_m.height();
  if (projector_depth_m.width() != width || projector_depth_m.height() != height) {
    projector_depth_m.resize(width, height, 0.0f);
  }
  const int cropped_width = std::min(width, camera_width);
  if (camera_cropped_m != nullptr &&
      (camera_cropped_m->width() != cropped_width || camera_cropped_m->height() != height)) {
    camera_cropped_m->resize(cropped_width, height, 0.0f);
  }
  const auto n = static_cast<size_t>(camera_width);
  if (scratch.q.size() != n) {
    scratch.q.assign(n, 0.0f);
    scratch.x.assign(n, 0.0f);
    // Padded so that a block test near the row's end reads flags that are 0.
    scratch.linked.assign(n + kBlock, 0);
    scratch.steps_right.assign(n + kBlock, 0);
  }
  float* const q = scratch.q.data();
  float* const x = scratch.x.data();
  uint8_t* const linked_pair = scratch.linked.data();
  uint8_t* const right_pair = scratch.steps_right.data();
  const auto shift = static_cast<float>(params.fx_px * params.baseline_m);  // px m: x = u - shift q
  const auto connect = static_cast<float>(params.connect_px) / shift;       // in inverse depth
  const float last = static_cast<float>(width - 1);
  constexpr float kInfinity = std::numeric_limits<float>::infinity();
  for (int v = 0; v < height; ++v) {
    const float* z_row = camera_depth_m.row(v);
    float* p_row = projector_depth_m.row(v);
    if (camera_cropped_m != nullptr) std::copy_n(z_row, cropped_width, camera_cropped_m->row(v));
    fill_infinity(p_row, width);  // no surface that could shadow anything
    int u0 = 0;
    for (; u0 + kWarpBlock <= camera_width; u0 += kWarpBlock) {
      warp_block<kWarpBlock>(z_row + u0, u0, shift, q + u0, x + u0);
    }
    warp_tail(z_row + u0, u0, camera_width - u0, shift, q + u0, x + u0);
    const int pairs = camera_width - 1;
    int p0 = 0;
    for (; p0 + kWarpBlock <= pairs; p0 += kWarpBlock) {
      pair_flags<kWarpBlock>(q + p0, x + p0, connect, linked_pair + p0, right_pair + p0);
    }
    for (; p0 < pairs; ++p0)
      pair_flags<1>(q + p0, x + p0, connect, linked_pair + p0, right_pair + p0);
    // Only surfaces that fold back over what the row has already mapped can shadow anything: a
    // pixel landing left of the farthest column so far (it is then nearer than the pixels that
    // landed there). The lit test reads the two columns around a point, so a fold writes every
    // column up to one past that farthest column: pairs of linked neighbours fill the columns
    // between their warped positions (usually one, at most four: linked pairs step by less than
    // 3), a pixel linked to neither neighbour its own column.
    float reach = -kInfinity;  // farthest column mapped so far
    float until = -kInfinity;  // columns below this are written
    bool prev_linked = false;
    if (camera_width > 0 && q[0] > 0.0f) reach = x[0];  // the first pixel: no pair yet
    for (int u = 1; u < camera_width;) {
      // Most runs step right all along from beyond the reach: nothing to write there. (The pairs
      // (u - 1, u) .. (u + kBlock - 2, u + kBlock - 1) step right, by the flags.) One branch on
      // all the tests, which change together at a fold's ends.
      if ((x[u] > reach) & (x[u - 1] >= until) & all_set(right_pair + u - 1)) {
        u += kBlock;
        reach = x[u - 1];
        prev_linked = linked_pair[u - 2] != 0;
        continue;
      }
      // Inside a fold (a tenth of the reference scene's pixels, most of what is not skipped): a
      // surface stepping right, still left of the reach. The reach stays, `until` stays past it,
      // and each pair fills the columns it spans, as the general step below would.
      if ((x[u] < reach) & (right_pair[u - 1] != 0) & (linked_pair[u - 1] != 0)) {
        until = std::max(until, reach + 1.0f);
        do {
          const float x0 = x[u - 1];
          const float x1 = x[u];
          const float q0 = q[u - 1];
          const float dx = x1 - x0;
          const float slope = std::abs(dx) > 1e-6f ? (q[u] - q0) / dx : 0.0f;
          const float hi = std::min(x1, last);
          for (int j = ceil_int(std::max(x0, 0.0f)); static_cast<float>(j) <= hi; ++j) {
            p_row[j] = std::min(p_row[j], 1.0f / (q0 + slope * (static_cast<float>(j) - x0)));
          }
          ++u;
        } while (u < camera_width &&
                 (x[u] < reach) & (right_pair[u - 1] != 0) & (linked_pair[u - 1] != 0));
        prev_linked = true;
        continue;
      }
      const float qu = q[u];
      if (qu > 0.0f) {
        if (x[u] < reach) until = std::max(until, reach + 1.0f);
        reach = std::max(reach, x[u]);
      }
      const int p = u - 1;  // the pair (p, u)
      const bool linked = linked_pair[p] != 0;
      const float x0 = x[p];
      if (linked) {
        const float lo = std::min(x0, x[u]);
        if (lo < until) {
          const float hi = std::min(std::max(x0, x[u]), last);
          const float dx = x[u] - x0;
          const float slope = std::abs(dx) > 1e-6f ? (qu - q[p]) / dx : 0.0f;
          for (int j = ceil_int(std::max(lo, 0.0f)); static_cast<float>(j) <= hi; ++j) {
            p_row[j] = std::min(p_row[j], 1.0f / (q[p] + slope * (static_cast<float>(j) - x0)));
          }
        }
      } else if (!prev_linked && q[p] > 0.0f && x0 < until) {
        fill_own_column(p_row, width, x0, q[p]);  // a surface one pixel wide
      }
      prev_linked = linked;
      ++u;
    }
    const int end = camera_width - 1;
    if (end >= 0 && !prev_linked && q[end] > 0.0f && x[end] < until) {
      fill_own_column(p_row, width, x[end], q[end]);
    }
  }
}

}  // namespace gaitbench::sim
