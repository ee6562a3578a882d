#include "sim/render/depth_linearise.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace gaitbench::sim {

void linearise_reverse_z(float* depth, size_t count, float a, float b) {
  // depth - a >= -a > 0, so the quotient is finite even where it is discarded. Written with SSE2
  // because GCC's -O2 cost model leaves the plain loop scalar (4x slower on a 765x480 image).
  size_t i = 0;
#if defined(__SSE2__)
  const __m128 va = _mm_set1_ps(a);
  const __m128 vb = _mm_set1_ps(b);
  const __m128 zero = _mm_setzero_ps();
  for (; i + 4 <= count; i += 4) {
    const __m128 d = _mm_loadu_ps(depth + i);
    const __m128 z = _mm_div_ps(vb, _mm_sub_ps(d, va));
    _mm_storeu_ps(depth + i, _mm_and_ps(z, _mm_cmpgt_ps(d, zero)));
  }
#endif
  for (; i < count; ++i) {
    const float d = depth[i];
    depth[i] = d > 0.0f ? b / (d - a) : 0.0f;
  }
}

}  // namespace gaitbench::sim
