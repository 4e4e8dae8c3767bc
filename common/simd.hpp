#pragma once
/// Runtime dispatch for hot kernels. The library builds for the portable x86-64 baseline (or
/// KINSIM_MARCH); a function marked KINSIM_SIMD_CLONES is also compiled for AVX2 and AVX-512,
/// and the loader picks the best clone the CPU supports (GCC function multiversioning).
///
/// core/ compiles with -ffp-contract=off, so no clone fuses a multiply and an add that another
/// would round separately: every clone gives the same bits, on every machine.

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && !defined(KINSIM_NO_CLONES)
#define KINSIM_SIMD_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define KINSIM_SIMD_CLONES
#endif
