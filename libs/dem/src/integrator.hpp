// The two halves of the velocity-Verlet (kick-drift-kick) step over flat particle arrays,
// shared by World and PeriodicWorld. Kept inline in this private header so that each world's
// step compiles them in place, as vectorised loops.
#pragma once

#include <cstddef>

namespace gn::dem::detail {

/// First half of a velocity-Verlet step for arrays of length n: v += F/m dt/2, x += v dt;
/// then the forces are reset to (0, -weight) (fused here to save a pass; weight is m g, or
/// 0 without gravity). Returns whether some grain is now farther than sqrt(limit2) from its
/// reference position (xr, yr).
inline bool kick_drift(std::size_t n, double dt, double* __restrict x, double* __restrict y,
                       double* __restrict th, double* __restrict vx, double* __restrict vy,
                       double* __restrict w, double* __restrict fx, double* __restrict fy,
                       double* __restrict tq, const double* __restrict im,
                       const double* __restrict ii, const double* __restrict weight,
                       const double* __restrict xr, const double* __restrict yr, double limit2) {
  const double half = 0.5 * dt;
  double far = 0.0;  // count of grains beyond the limit, as a double to vectorise with the rest
  for (std::size_t k = 0; k < n; ++k) {
    vx[k] += half * fx[k] * im[k];
    vy[k] += half * fy[k] * im[k];
    w[k] += half * tq[k] * ii[k];
    x[k] += dt * vx[k];
    y[k] += dt * vy[k];
    th[k] += dt * w[k];
    fx[k] = 0.0;
    fy[k] = -weight[k];
    tq[k] = 0.0;
    const double ddx = x[k] - xr[k], ddy = y[k] - yr[k];
    far += ddx * ddx + ddy * ddy > limit2 ? 1.0 : 0.0;
  }
  return far > 0.0;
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

}  // namespace gn::dem::detail
