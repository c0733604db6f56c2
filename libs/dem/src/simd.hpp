// What the SIMD kernels of gn::dem need from the compiler: AVX2 and AVX-512 intrinsics on
// x86-64, compiled per function (the default x86-64 target has neither; a kernel is called only
// after a runtime check of the CPU, see pair_forces.hpp), and nothing elsewhere.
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
/// Compiles a function for AVX-512 (foundation, doubleword/quadword, byte/word and 128/256-bit
/// forms) and BMI2: the eight-pair kernel. The same remark on FMA holds.
#define GN_DEM_AVX512 __attribute__((target("avx512f,avx512dq,avx512bw,avx512vl,bmi2")))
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

/// Whether this CPU is an AMD one (checked once).
inline bool cpu_is_amd() {
#if GN_DEM_HAVE_AVX2
  static const bool is = __builtin_cpu_is("amd");
  return is;
#else
  return false;
#endif
}

/// Whether this CPU can run the AVX-512 kernel (checked once).
inline bool cpu_has_avx512() {
#if GN_DEM_HAVE_AVX2
  static const bool has = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
                          __builtin_cpu_supports("avx512bw") &&
                          __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("bmi2");
  return has;
#else
  return false;
#endif
}

}  // namespace gn::dem::detail
