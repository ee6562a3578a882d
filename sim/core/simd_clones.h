#pragma once
// Function multi-versioning for the per-pixel passes: a function marked GAITBENCH_SIMD_CLONES is
// also compiled for AVX2 (eight floats a register) and AVX-512 (x86-64-v4: sixteen), and the best
// the CPU runs is chosen at load time. Helpers it calls must be GAITBENCH_SIMD_INLINE, so that they
// are compiled for each clone's target. A file using them is built with -ffp-contract=off (no FMA
// contraction in the x86-64-v4 clone), so that every clone gives the same bits: the same IEEE
// operations in the same order, only more at once.

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define GAITBENCH_SIMD_CLONES __attribute__((target_clones("arch=x86-64-v4", "avx2", "default")))
#else
#define GAITBENCH_SIMD_CLONES
#endif
#define GAITBENCH_SIMD_INLINE [[gnu::always_inline]] inline
