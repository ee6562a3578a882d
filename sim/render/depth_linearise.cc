#include "sim/render/depth_linearise.h"

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define GAITBENCH_LINEARISE_X86 1
#endif

namespace gaitbench::sim {

namespace {

// depth - a >= -a > 0, so the quotient is finite even where it is discarded. Written with
// intrinsics because GCC's -O2 cost model leaves the plain loop scalar (4x slower on a 765x480
// image). Every path does the same IEEE subtraction and division per pixel: the same bits.
void linearise_scalar(float* depth, size_t begin, size_t count, float a, float b) {
  for (size_t i = begin; i < count; ++i) {
    const float d = depth[i];
    depth[i] = d > 0.0f ? b / (d - a) : 0.0f;
  }
}

#if defined(GAITBENCH_LINEARISE_X86)
size_t linearise_sse2(float* depth, size_t count, float a, float b) {
  const __m128 va = _mm_set1_ps(a);
  const __m128 vb = _mm_set1_ps(b);
  const __m128 zero = _mm_setzero_ps();
  size_t i = 0;
  for (; i + 4 <= count; i += 4) {
    const __m128 d = _mm_loadu_ps(depth + i);
    const __m128 z = _mm_div_ps(vb, _mm_sub_ps(d, va));
    _mm_storeu_ps(depth + i, _mm_and_ps(z, _mm_cmpgt_ps(d, zero)));
  }
  return i;
}

__attribute__((target("avx"))) size_t linearise_avx(float* depth, size_t count, float a, float b) {
  const __m256 va = _mm256_set1_ps(a);
  const __m256 vb = _mm256_set1_ps(b);
  const __m256 zero = _mm256_setzero_ps();
  size_t i = 0;
  for (; i + 8 <= count; i += 8) {
    const __m256 d = _mm256_loadu_ps(depth + i);
    const __m256 z = _mm256_div_ps(vb, _mm256_sub_ps(d, va));
    _mm256_storeu_ps(depth + i, _mm256_and_ps(z, _mm256_cmp_ps(d, zero, _CMP_GT_OQ)));
  }
  return i;
}
#endif

}  // namespace

void linearise_reverse_z(float* depth, size_t count, float a, float b) {
  size_t done = 0;
#if defined(GAITBENCH_LINEARISE_X86)
  static const bool avx = __builtin_cpu_supports("avx");
  done = avx ? linearise_avx(depth, count, a, b) : linearise_sse2(depth, count, a, b);
#endif
  linearise_scalar(depth, done, count, a, b);
}

}  // namespace gaitbench::sim
