// How the separation r_i - r_j of two centres is taken: in an open box as it is, on a periodic
// square as the minimum image. Shared by the neighbour search and the force loops; each rule
// also acts on four or eight separations at once (AVX2 or AVX-512 vectors) for the SIMD pair
// kernels, with the same result per lane as the scalar rule.
#pragma once

#include "simd.hpp"

namespace gn::dem::detail {

/// Separation of an open box: r_i - r_j as it is.
struct PlainSeparation {
  void operator()(double& /*dx*/, double& /*dy*/) const {}
#if GN_DEM_HAVE_AVX2
  GN_DEM_AVX2 void operator()(__m256d& /*dx*/, __m256d& /*dy*/) const {}
  GN_DEM_AVX512 void operator()(__m512d& /*dx*/, __m512d& /*dy*/) const {}
#endif
};

/// Separation on the periodic square of side `side`, for centres in [0, side): the minimum
/// image, r_i - r_j shifted by -side, 0 or +side per axis. The difference lies in
/// (-side, side), so one shift suffices, and the shift is exact (Sterbenz: |dx| > side/2).
struct MinimumImage {
  double side;
  double half;
  explicit MinimumImage(double s) : side(s), half(0.5 * s) {}
  void operator()(double& dx, double& dy) const {
    if (dx > half) {
      dx -= side;
    } else if (dx < -half) {
      dx += side;
    }
    if (dy > half) {
      dy -= side;
    } else if (dy < -half) {
      dy += side;
    }
  }
#if GN_DEM_HAVE_AVX2
  /// The same per lane: both shifted values are computed and the one the scalar branches
  /// would take is selected (the comparisons are on the unshifted difference, as above).
  GN_DEM_AVX2 void operator()(__m256d& dx, __m256d& dy) const {
    dx = wrap(dx);
    dy = wrap(dy);
  }
  GN_DEM_AVX2 __m256d wrap(__m256d d) const {
    const __m256d s = _mm256_set1_pd(side);
    const __m256d above = _mm256_cmp_pd(d, _mm256_set1_pd(half), _CMP_GT_OQ);
    const __m256d below = _mm256_cmp_pd(d, _mm256_set1_pd(-half), _CMP_LT_OQ);
    const __m256d shifted_down = _mm256_blendv_pd(d, _mm256_sub_pd(d, s), above);
    return _mm256_blendv_pd(shifted_down, _mm256_add_pd(d, s), below);  // (never both)
  }
  /// The same eight lanes at a time (AVX-512).
  GN_DEM_AVX512 void operator()(__m512d& dx, __m512d& dy) const {
    dx = wrap(dx);
    dy = wrap(dy);
  }
  GN_DEM_AVX512 __m512d wrap(__m512d d) const {
    const __m512d s = _mm512_set1_pd(side);
    const __mmask8 above = _mm512_cmp_pd_mask(d, _mm512_set1_pd(half), _CMP_GT_OQ);
    const __mmask8 below = _mm512_cmp_pd_mask(d, _mm512_set1_pd(-half), _CMP_LT_OQ);
    const __m512d shifted_down = _mm512_mask_sub_pd(d, above, d, s);
    return _mm512_mask_add_pd(shifted_down, below, d, s);  // (never both)
  }
#endif
};

}  // namespace gn::dem::detail
