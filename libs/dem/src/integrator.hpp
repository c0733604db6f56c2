// The two halves of the velocity-Verlet (kick-drift-kick) step over flat particle arrays,
// shared by World and PeriodicWorld. Kept inline in this private header so that each world's
// step compiles them in place, as vectorised loops.
#pragma once

#include <cstddef>
#include <cstdint>

namespace gn::dem::detail {

/// First half of a velocity-Verlet step for arrays of length n: v += F/m dt/2, x += v dt;
/// then the forces are reset to (0, -weight) (fused here to save a pass; weight is m g, or
/// 0 without gravity). Returns whether some grain is now farther than sqrt(limit2) from its
/// reference position (xr + ux, yr + uy): (ux, uy) is a displacement common to every grain
/// (World follows a bed that moves as a whole with it; 0 for no shift).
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

}  // namespace gn::dem::detail
