// What the SIMD kernels of gn::dem need from the compiler: AVX2 intrinsics on x86-64, compiled
// per function (the default x86-64 target has no AVX2; a kernel is called only after a runtime
// check of the CPU, see pair_forces.hpp), and nothing elsewhere.
#pragma once

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>
#define GN_DEM_HAVE_AVX2 1
/// Compiles a function for AVX2 (no FMA: -ffp-contract=off would forbid contraction anyway).
#define GN_DEM_AVX2 __attribute__((target("avx2")))
/// Compiles a function twice, for AVX2 and for the default target, and picks one when the
/// program loads (by the CPU): for the loops over grains that GCC vectorises by itself, which
/// it then does four doubles at a time instead of two. Element-wise loops give the same bits
/// either way (no FMA, no reassociation without -ffast-math).
#define GN_DEM_AVX2_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define GN_DEM_HAVE_AVX2 0
#define GN_DEM_AVX2_CLONES
#endif

namespace gn::dem::detail {

/// Whether this CPU can run the AVX2 kernels (checked once).
inline bool cpu_has_avx2() {
#if GN_DEM_HAVE_AVX2
  static const bool has = __builtin_cpu_supports("avx2");
  return has;
#else
  return false;
#endif
}

}  // namespace gn::dem::detail
