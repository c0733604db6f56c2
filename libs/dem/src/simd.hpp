// What the SIMD kernels of gn::dem need from the compiler: AVX2 intrinsics on x86-64, compiled
// per function (the default x86-64 target has no AVX2; a kernel is called only after a runtime
// check of the CPU, see pair_forces.hpp), and nothing elsewhere.
#pragma once

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>
#define GN_DEM_HAVE_AVX2 1
/// Compiles a function for AVX2 (no FMA: -ffp-contract=off would forbid contraction anyway).
#define GN_DEM_AVX2 __attribute__((target("avx2")))
#else
#define GN_DEM_HAVE_AVX2 0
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
