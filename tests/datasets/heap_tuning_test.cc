// keep_freed_heap_memory: memory freed at the top of the heap stays with the process, where
// glibc's default gives anything over 128 kB back to the kernel at once.

#include "datasets/heap_tuning.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>

namespace gaitbench::datasets {
namespace {

#if defined(__GLIBC__)
TEST(HeapTuningTest, FreedTopOfTheHeapIsNotGivenBack) {
  keep_freed_heap_memory();
  keep_freed_heap_memory();  // idempotent
  for (int round = 0; round < 3; ++round) {
    // Two blocks of 300 kB (below the 32 MB mmap threshold: from the heap, at its top).
    auto* a = static_cast<char*>(std::malloc(300 << 10));
    auto* b = static_cast<char*>(std::malloc(300 << 10));
    ASSERT_NE(a, nullptr);
    ASSERT_NE(b, nullptr);
    std::memset(a, 1, 300 << 10);
    std::memset(b, 2, 300 << 10);
    const void* grown = sbrk(0);
    EXPECT_EQ(a[100] + b[100], 3);
    std::free(b);
    std::free(a);
    EXPECT_EQ(sbrk(0), grown) << "round " << round << ": the heap was trimmed";
  }
}
#endif

}  // namespace
}  // namespace gaitbench::datasets
