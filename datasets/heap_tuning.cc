#include "datasets/heap_tuning.h"

#include <cstdlib>  // defines __GLIBC__ on glibc

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace gaitbench::datasets {

void keep_freed_heap_memory() {
#if defined(__GLIBC__)
  constexpr int kMmapThreshold = 32 << 20;  // glibc's maximum on 64-bit (HEAP_MAX_SIZE / 2)
  mallopt(M_MMAP_THRESHOLD, kMmapThreshold);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);  // in effect never: the process is short-lived
  mallopt(M_TOP_PAD, 16 << 20);        // grow the heap in 16 MB steps (address space, not memory)
#endif
}

}  // namespace gaitbench::datasets
