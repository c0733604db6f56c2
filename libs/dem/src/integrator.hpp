// The two halves of the velocity-Verlet (kick-drift-kick) step over flat particle arrays,
// shared by World and PeriodicWorld. Kept inline in this private header so that each world's
// step compiles them in place, as vectorised loops.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>

#include "simd.hpp"

namespace gn::dem::detail {

/// First half of a velocity-Verlet step for arrays of length n: v += F/m dt/2, x += v dt;
/// then the forces are reset to (0, -weight) (fused here to save a pass; weight is m g, or
/// 0 without gravity). Returns whether some grain is now farther than sqrt(limit2) from its
/// reference position (xr + ux, yr + uy): (ux, uy) is a displacement common to every grain
/// (World follows a bed that moves as a whole with it; 0 for no shift).
/// With kKickFirst, each grain first gets the second half-kick of the step before (kick(), with
/// the same forces F): kick() then kick_drift() in one pass, the same operations in the same
/// order per grain, so the same bits.
template <bool kKickFirst = false>
inline bool kick_drift(std::size_t n, double dt, double* __restrict x, double* __restrict y,
                       double* __restrict th, double* __restrict vx, double* __restrict vy,
                       double* __restrict w, double* __restrict fx, double* __restrict fy,
                       double* __restrict tq, const double* __restrict im,
                       const double* __restrict ii, const double* __restrict weight,
                       const double* __restrict xr, const double* __restrict yr, double limit2,
                       double ux = 0.0, double uy = 0.0) {
  const double half = 0.5 * dt;
  // Count of grains beyond the limit, as a 64-bit integer (the width of the doubles, so the
  // loop vectorises): a floating-point sum would be reduced in order, one lane after the
  // other, a chain of dependent adds that slowed the whole loop.
  std::int64_t far = 0;
  for (std::size_t k = 0; k < n; ++k) {
    // The half-kicks written out as in kick(), not through a shared inline function: GCC did
    // not vectorise this loop through one (BM_Step512 8.7 -> 11.1 ns per particle-step).
    if constexpr (kKickFirst) {
      vx[k] += half * fx[k] * im[k];
      vy[k] += half * fy[k] * im[k];
      w[k] += half * tq[k] * ii[k];
    }
    vx[k] += half * fx[k] * im[k];
    vy[k] += half * fy[k] * im[k];
    w[k] += half * tq[k] * ii[k];
    x[k] += dt * vx[k];
    y[k] += dt * vy[k];
    th[k] += dt * w[k];
    fx[k] = 0.0;
    fy[k] = -weight[k];
    tq[k] = 0.0;
    const double ddx = (x[k] - xr[k]) - ux, ddy = (y[k] - yr[k]) - uy;
    far += ddx * ddx + ddy * ddy > limit2 ? 1 : 0;
  }
  return far > 0;
}

/// Second half of a velocity-Verlet step: v += F/m dt/2.
inline void kick(std::size_t n, double dt, double* __restrict vx, double* __restrict vy,
                 double* __restrict w, const double* __restrict fx, const double* __restrict fy,
                 const double* __restrict tq, const double* __restrict im,
                 const double* __restrict ii) {
  const double half = 0.5 * dt;
  for (std::size_t k = 0; k < n; ++k) {
    vx[k] += half * fx[k] * im[k];
    vy[k] += half * fy[k] * im[k];
    w[k] += half * tq[k] * ii[k];
  }
}

/// The range per axis of the displacements x - xr, y - yr of n >= 1 grains since their
/// reference positions.
struct DisplacementRange {
  double lo_x, hi_x, lo_y, hi_y;
};

/// Widens r to hold the displacement (dx, dy).
inline void widen(DisplacementRange& r, double dx, double dy) {
  r.lo_x = std::min(r.lo_x, dx);
  r.hi_x = std::max(r.hi_x, dx);
  r.lo_y = std::min(r.lo_y, dy);
  r.hi_y = std::max(r.hi_y, dy);
}

/// r widened by the displacements of grains [begin, n), one at a time (any CPU).
inline DisplacementRange widened(DisplacementRange r, std::size_t begin, std::size_t n,
                                 const double* __restrict x, const double* __restrict y,
                                 const double* __restrict xr, const double* __restrict yr) {
  for (std::size_t k = begin; k < n; ++k) widen(r, x[k] - xr[k], y[k] - yr[k]);
  return r;
}

/// displacement_range one grain at a time (any CPU).
inline DisplacementRange scalar_displacement_range(std::size_t n, const double* __restrict x,
                                                   const double* __restrict y,
                                                   const double* __restrict xr,
                                                   const double* __restrict yr) {
  const double dx = x[0] - xr[0], dy = y[0] - yr[0];
  return widened({dx, dx, dy, dy}, 1, n, x, y, xr, yr);
}

#if GN_DEM_HAVE_AVX2
/// displacement_range four grains at a time. The compiler does not vectorise the scalar loop
/// (std::min and std::max order NaNs and signed zeros in a way vector min and max do not);
/// for finite positions both give the same range.
GN_DEM_AVX2 inline DisplacementRange avx2_displacement_range(std::size_t n,
                                                             const double* __restrict x,
                                                             const double* __restrict y,
                                                             const double* __restrict xr,
                                                             const double* __restrict yr) {
  if (n < 4) return scalar_displacement_range(n, x, y, xr, yr);
  __m256d lo_x = _mm256_sub_pd(_mm256_loadu_pd(x), _mm256_loadu_pd(xr)), hi_x = lo_x;
  __m256d lo_y = _mm256_sub_pd(_mm256_loadu_pd(y), _mm256_loadu_pd(yr)), hi_y = lo_y;
  std::size_t k = 4;
  for (; k + 4 <= n; k += 4) {
    const __m256d dx = _mm256_sub_pd(_mm256_loadu_pd(x + k), _mm256_loadu_pd(xr + k));
    const __m256d dy = _mm256_sub_pd(_mm256_loadu_pd(y + k), _mm256_loadu_pd(yr + k));
    lo_x = _mm256_min_pd(lo_x, dx);
    hi_x = _mm256_max_pd(hi_x, dx);
    lo_y = _mm256_min_pd(lo_y, dy);
    hi_y = _mm256_max_pd(hi_y, dy);
  }
  alignas(32) double l[4][4];
  _mm256_store_pd(l[0], lo_x);
  _mm256_store_pd(l[1], hi_x);
  _mm256_store_pd(l[2], lo_y);
  _mm256_store_pd(l[3], hi_y);
  DisplacementRange r{l[0][0], l[1][0], l[2][0], l[3][0]};
  for (int lane = 1; lane < 4; ++lane) {
    r.lo_x = std::min(r.lo_x, l[0][lane]);
    r.hi_x = std::max(r.hi_x, l[1][lane]);
    r.lo_y = std::min(r.lo_y, l[2][lane]);
    r.hi_y = std::max(r.hi_y, l[3][lane]);
  }
  return widened(r, k, n, x, y, xr, yr);
}
#endif

/// The range per axis of the displacements of n >= 1 grains since their reference positions.
inline DisplacementRange displacement_range(std::size_t n, const double* __restrict x,
                                            const double* __restrict y, const double* __restrict xr,
                                            const double* __restrict yr) {
#if GN_DEM_HAVE_AVX2
  if (cpu_has_avx2()) return avx2_displacement_range(n, x, y, xr, yr);
#endif
  return scalar_displacement_range(n, x, y, xr, yr);
}

/// Whether some grain is farther than sqrt(limit2) from its reference position shifted by
/// (ux, uy): kick_drift's test alone (counted the same way, so that the loop vectorises).
inline bool any_beyond(std::size_t n, const double* __restrict x, const double* __restrict y,
                       const double* __restrict xr, const double* __restrict yr, double limit2,
                       double ux, double uy) {
  std::int64_t far = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double ex = (x[k] - xr[k]) - ux, ey = (y[k] - yr[k]) - uy;
    far += ex * ex + ey * ey > limit2 ? 1 : 0;
  }
  return far > 0;
}

}  // namespace gn::dem::detail
