#pragma once
// glibc's allocator tuned for generate: keep the heap memory a frame frees for the next frame.
// By default glibc gives the top of the heap back to the kernel (brk) whenever more than 128 kB
// is free there; llvmpipe frees and reallocates buffers of that size every render, so the
// rendering thread, the pipeline's critical path, shrank and regrew the heap about five times a
// frame on the reference scene (strace: 541 brk calls in 144 frames), each shrink a TLB
// shootdown to the other core and each regrowth fresh zeroed pages to fault in.

namespace gaitbench::datasets {

// Process-wide, once, idempotent: freed heap memory stays with the process (no trimming), and
// blocks up to 32 MB come from the heap rather than from a mmap of their own (setting either
// threshold ends glibc's adaptive mmap threshold, so both are set). Memory use: the process
// keeps its peak heap (tens of MB for a Kinect scene) until it exits.
void keep_freed_heap_memory();

}  // namespace gaitbench::datasets
