// The grain-grain force loop of pair_forces.hpp four pairs at a time with AVX2, bit-identical
// to the scalar loop.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "gn/dem/contact_law.hpp"
#include "gn/dem/pair_list.hpp"
#include "gn/dem/particles.hpp"
#include "simd.hpp"

#if GN_DEM_HAVE_AVX2

namespace gn::dem::detail {

/// The kernel works on packed copies of the grain arrays, one record per grain, so that a pair
/// loads each grain with two vector loads instead of gathering every property (gathers are
/// slow, several cycles each, on the AMD cores this runs on):
/// kinematics {x, y, vx, vy, omega, r, -, -} (one 64-byte cache line) and force
/// {fx, fy, torque, -} (half of one), into which a pair adds with one vector per grain.
inline constexpr std::size_t kKinStride = 8;
inline constexpr std::size_t kForceStride = 4;

/// Memory for the packed records of n grains, 64-byte aligned: kinematics, then forces.
struct PackedGrains {
  double* kin;
  double* force;
};
inline PackedGrains packed_grains(std::vector<double>& scratch, std::size_t n) {
  scratch.resize((kKinStride + kForceStride) * n + 8);
  auto* base = scratch.data();
  const auto misalign = reinterpret_cast<std::uintptr_t>(base) % 64;
  if (misalign != 0) base += (64 - misalign) / sizeof(double);
  return {base, base + kKinStride * n};
}

/// Transposes the 4x4 matrix whose rows are a, b, c, d.
GN_DEM_AVX2 inline void transpose4(__m256d& a, __m256d& b, __m256d& c, __m256d& d) {
  const __m256d t0 = _mm256_unpacklo_pd(a, b);  // a0 b0 a2 b2
  const __m256d t1 = _mm256_unpackhi_pd(a, b);  // a1 b1 a3 b3
  const __m256d t2 = _mm256_unpacklo_pd(c, d);  // c0 d0 c2 d2
  const __m256d t3 = _mm256_unpackhi_pd(c, d);  // c1 d1 c3 d3
  a = _mm256_permute2f128_pd(t0, t2, 0x20);     // a0 b0 c0 d0
  b = _mm256_permute2f128_pd(t1, t3, 0x20);     // a1 b1 c1 d1
  c = _mm256_permute2f128_pd(t0, t2, 0x31);     // a2 b2 c2 d2
  d = _mm256_permute2f128_pd(t1, t3, 0x31);     // a3 b3 c3 d3
}

/// Stores rows a, b, c, d at row, row + stride, row + 2 stride, row + 3 stride (aligned).
GN_DEM_AVX2 inline void store_rows(double* row, std::size_t stride, __m256d a, __m256d b, __m256d c,
                                   __m256d d) {
  _mm256_store_pd(row, a);
  _mm256_store_pd(row + stride, b);
  _mm256_store_pd(row + 2 * stride, c);
  _mm256_store_pd(row + 3 * stride, d);
}

/// Copies the forces so far of the grains into their packed records {fx, fy, torque, 0}.
GN_DEM_AVX2 inline void pack_forces(const Particles& p, PackedGrains g) {
  const std::size_t n = p.size();
  std::size_t k = 0;
  for (; k + 4 <= n; k += 4) {
    __m256d fx = _mm256_loadu_pd(&p.fx[k]), fy = _mm256_loadu_pd(&p.fy[k]);
    __m256d tq = _mm256_loadu_pd(&p.torque[k]), pad = _mm256_setzero_pd();
    transpose4(fx, fy, tq, pad);
    store_rows(g.force + kForceStride * k, kForceStride, fx, fy, tq, pad);
  }
  for (; k < n; ++k) {
    double* const f = g.force + kForceStride * k;
    f[0] = p.fx[k];
    f[1] = p.fy[k];
    f[2] = p.torque[k];
    f[3] = 0.0;
  }
}

/// Copies the kinematics and the forces so far of the grains into their packed records.
GN_DEM_AVX2 inline void pack_grains(const Particles& p, PackedGrains g) {
  const std::size_t n = p.size();
  std::size_t k = 0;
  for (; k + 4 <= n; k += 4) {
    __m256d x = _mm256_loadu_pd(&p.x[k]), y = _mm256_loadu_pd(&p.y[k]);
    __m256d vx = _mm256_loadu_pd(&p.vx[k]), vy = _mm256_loadu_pd(&p.vy[k]);
    transpose4(x, y, vx, vy);
    double* const kin = g.kin + kKinStride * k;
    store_rows(kin, kKinStride, x, y, vx, vy);
    const __m256d w = _mm256_loadu_pd(&p.omega[k]), r = _mm256_loadu_pd(&p.r[k]);
    const __m256d wr02 = _mm256_unpacklo_pd(w, r), wr13 = _mm256_unpackhi_pd(w, r);
    _mm256_storeu2_m128d(kin + 2 * kKinStride + 4, kin + 4, wr02);
    _mm256_storeu2_m128d(kin + 3 * kKinStride + 4, kin + kKinStride + 4, wr13);
  }
  for (; k < n; ++k) {
    double* const kin = g.kin + kKinStride * k;
    kin[0] = p.x[k];
    kin[1] = p.y[k];
    kin[2] = p.vx[k];
    kin[3] = p.vy[k];
    kin[4] = p.omega[k];
    kin[5] = p.r[k];
  }
  pack_forces(p, g);
}

/// Copies the packed forces back into p.fx, p.fy, p.torque.
GN_DEM_AVX2 inline void unpack_forces(PackedGrains g, Particles& p) {
  const std::size_t n = p.size();
  std::size_t k = 0;
  for (; k + 4 <= n; k += 4) {
    const double* const f = g.force + kForceStride * k;
    __m256d fx = _mm256_load_pd(f), fy = _mm256_load_pd(f + kForceStride);
    __m256d tq = _mm256_load_pd(f + 2 * kForceStride), pad = _mm256_load_pd(f + 3 * kForceStride);
    transpose4(fx, fy, tq, pad);
    _mm256_storeu_pd(&p.fx[k], fx);
    _mm256_storeu_pd(&p.fy[k], fy);
    _mm256_storeu_pd(&p.torque[k], tq);
  }
  for (; k < n; ++k) {
    const double* const f = g.force + kForceStride * k;
    p.fx[k] = f[0];
    p.fy[k] = f[1];
    p.torque[k] = f[2];
  }
}

/// The kinematics of four pairs in the contact frame (lane l: pair k + l).
struct PairKinematics4 {
  __m256d nx, ny;    ///< unit normal, from j to i
  __m256d overlap;   ///< R_i + R_j - d
  __m256d vn, vt;    ///< relative normal and tangential velocity
  __m256d ri, rj;    ///< radii
  __m256d touching;  ///< all ones where the pair touches
  int touch_mask;    ///< bit l set where lane l touches; where 0, the fields above but
                     ///< touching are not computed (the group adds nothing)
};

/// The constants of the contact law and the step, as vectors.
struct ContactLaw4 {
  __m256d kn, gamma_n, ks, minus_ks, gamma_s, mu, dt;
};

/// Geometry and kinematics of pairs k .. k + 3 (scalar_pair_forces up to ContactKinematics);
/// ORs into `coincident` the touching lanes whose centres coincide.
template <typename Separation>
GN_DEM_AVX2 inline PairKinematics4 pair_kinematics(const double* __restrict kin,
                                                   const std::uint32_t* pi, const std::uint32_t* pj,
                                                   const Separation& separation,
                                                   __m256d& coincident) {
  const __m256d sign = _mm256_set1_pd(-0.0);
  const double* const ki[4] = {kin + kKinStride * pi[0], kin + kKinStride * pi[1],
                               kin + kKinStride * pi[2], kin + kKinStride * pi[3]};
  const double* const kj[4] = {kin + kKinStride * pj[0], kin + kKinStride * pj[1],
                               kin + kKinStride * pj[2], kin + kKinStride * pj[3]};
  // {x, y, vx, vy}_i - {x, y, vx, vy}_j per pair, transposed into one vector per quantity.
  __m256d dx = _mm256_sub_pd(_mm256_load_pd(ki[0]), _mm256_load_pd(kj[0]));
  __m256d dy = _mm256_sub_pd(_mm256_load_pd(ki[1]), _mm256_load_pd(kj[1]));
  __m256d dvx = _mm256_sub_pd(_mm256_load_pd(ki[2]), _mm256_load_pd(kj[2]));
  __m256d dvy = _mm256_sub_pd(_mm256_load_pd(ki[3]), _mm256_load_pd(kj[3]));
  transpose4(dx, dy, dvx, dvy);
  // {omega, r} of lanes 0 and 2, and 1 and 3: unpacked into omega and r vectors.
  const __m256d wr_i02 = _mm256_loadu2_m128d(ki[2] + 4, ki[0] + 4);
  const __m256d wr_i13 = _mm256_loadu2_m128d(ki[3] + 4, ki[1] + 4);
  const __m256d wr_j02 = _mm256_loadu2_m128d(kj[2] + 4, kj[0] + 4);
  const __m256d wr_j13 = _mm256_loadu2_m128d(kj[3] + 4, kj[1] + 4);
  const __m256d wi = _mm256_unpacklo_pd(wr_i02, wr_i13), ri = _mm256_unpackhi_pd(wr_i02, wr_i13);
  const __m256d wj = _mm256_unpacklo_pd(wr_j02, wr_j13), rj = _mm256_unpackhi_pd(wr_j02, wr_j13);

  separation(dx, dy);
  const __m256d reach = _mm256_add_pd(ri, rj);
  const __m256d d2 = _mm256_add_pd(_mm256_mul_pd(dx, dx), _mm256_mul_pd(dy, dy));
  const __m256d touch = _mm256_cmp_pd(d2, _mm256_mul_pd(reach, reach), _CMP_NGE_UQ);
  const __m256d zero = _mm256_setzero_pd();
  const int touch_mask = _mm256_movemask_pd(touch);
  // Four pairs apart (common: more than half the tracked pairs are within the skin but not
  // touching, and the list holds a grain's pairs together): nothing more to compute.
  if (touch_mask == 0) return {zero, zero, zero, zero, zero, zero, zero, zero, 0};
  coincident = _mm256_or_pd(coincident, _mm256_and_pd(touch, _mm256_cmp_pd(d2, zero, _CMP_EQ_OQ)));
  const __m256d d = _mm256_sqrt_pd(d2);
  const __m256d inv_d = _mm256_div_pd(_mm256_set1_pd(1.0), d);
  const __m256d nx = _mm256_mul_pd(dx, inv_d), ny = _mm256_mul_pd(dy, inv_d);
  // overlap, vn, vt = -dvx ny + dvy nx - (R_i w_i + R_j w_j).
  const __m256d spin = _mm256_add_pd(_mm256_mul_pd(ri, wi), _mm256_mul_pd(rj, wj));
  const __m256d vt = _mm256_sub_pd(
      _mm256_add_pd(_mm256_mul_pd(_mm256_xor_pd(dvx, sign), ny), _mm256_mul_pd(dvy, nx)), spin);
  return {nx,
          ny,
          _mm256_sub_pd(reach, d),
          _mm256_add_pd(_mm256_mul_pd(dvx, nx), _mm256_mul_pd(dvy, ny)),
          vt,
          ri,
          rj,
          touch,
          touch_mask};
}

/// The contact law for pairs k .. k + 3 (ContactLaw::evaluate, line by line, and the rest of
/// scalar_pair_forces' loop body): updates their records and adds their forces.
GN_DEM_AVX2 inline void pair_contacts(const PairKinematics4& c, const ContactLaw4& law,
                                      PairList& pairs, std::size_t k, double* __restrict force,
                                      const std::uint32_t* pi, const std::uint32_t* pj) {
  const __m256d zero = _mm256_setzero_pd();
  if (c.touch_mask == 0) {  // four pairs apart: zero records (the scalar loop's reset), no force
    _mm256_storeu_pd(&pairs.xi[k], zero);
    _mm256_storeu_pd(&pairs.fn[k], zero);
    _mm256_storeu_pd(&pairs.ft[k], zero);
    std::memset(&pairs.touching[k], 0, 4);
    return;
  }
  const __m256d sign = _mm256_set1_pd(-0.0);  // the sign bit alone; also the additive identity
  __m256d fn = _mm256_sub_pd(_mm256_mul_pd(law.kn, c.overlap), _mm256_mul_pd(law.gamma_n, c.vn));
  fn = _mm256_blendv_pd(fn, zero, _mm256_cmp_pd(fn, zero, _CMP_LT_OQ));
  __m256d xi = _mm256_add_pd(_mm256_loadu_pd(&pairs.xi[k]), _mm256_mul_pd(c.vt, law.dt));
  __m256d ft = _mm256_sub_pd(_mm256_mul_pd(law.minus_ks, xi), _mm256_mul_pd(law.gamma_s, c.vt));
  const __m256d limit = _mm256_mul_pd(law.mu, fn);
  const __m256d slide = _mm256_cmp_pd(_mm256_andnot_pd(sign, ft), limit, _CMP_GT_OQ);
  ft = _mm256_blendv_pd(ft, _mm256_or_pd(_mm256_andnot_pd(sign, limit), _mm256_and_pd(sign, ft)),
                        slide);
  xi = _mm256_blendv_pd(xi, _mm256_div_pd(_mm256_xor_pd(ft, sign), law.ks), slide);
  // The pair records: the new state where touching, zeros elsewhere.
  const __m256d touch = c.touching;
  _mm256_storeu_pd(&pairs.xi[k], _mm256_and_pd(touch, xi));
  _mm256_storeu_pd(&pairs.fn[k], _mm256_and_pd(touch, fn));
  _mm256_storeu_pd(&pairs.ft[k], _mm256_and_pd(touch, ft));
  const auto mask = static_cast<std::uint32_t>(_mm256_movemask_pd(touch));
  const std::uint32_t flags =
      (mask & 1u) | (mask & 2u) << 7 | (mask & 4u) << 14 | (mask & 8u) << 21;  // a byte each
  std::memcpy(&pairs.touching[k], &flags, 4);
  // The force on i in the lab frame, fn n + ft t, and the torques R ft: per lane the vector
  // {fxc, fyc, -R_i ft} added to grain i, {fxc, fyc, R_j ft} subtracted from grain j, both
  // masked to the identity (-0.0, +0.0) where not touching.
  const __m256d fxc = _mm256_sub_pd(_mm256_mul_pd(fn, c.nx), _mm256_mul_pd(ft, c.ny));
  const __m256d fyc = _mm256_add_pd(_mm256_mul_pd(fn, c.ny), _mm256_mul_pd(ft, c.nx));
  __m256d add0 = _mm256_blendv_pd(sign, fxc, touch);
  __m256d add1 = _mm256_blendv_pd(sign, fyc, touch);
  __m256d add2 = _mm256_blendv_pd(sign, _mm256_xor_pd(_mm256_mul_pd(c.ri, ft), sign), touch);
  __m256d add3 = sign;
  transpose4(add0, add1, add2, add3);
  __m256d sub0 = _mm256_and_pd(touch, fxc);
  __m256d sub1 = _mm256_and_pd(touch, fyc);
  __m256d sub2 = _mm256_and_pd(touch, _mm256_mul_pd(c.rj, ft));
  __m256d sub3 = zero;
  transpose4(sub0, sub1, sub2, sub3);
  const __m256d add[4] = {add0, add1, add2, add3}, sub[4] = {sub0, sub1, sub2, sub3};
  for (std::size_t l = 0; l < 4; ++l) {
    double* const fi = force + kForceStride * pi[l];
    _mm256_store_pd(fi, _mm256_add_pd(_mm256_load_pd(fi), add[l]));
    double* const fj = force + kForceStride * pj[l];
    _mm256_store_pd(fj, _mm256_sub_pd(_mm256_load_pd(fj), sub[l]));
  }
}

/// Pairs [0, n - n % 4) of scalar_pair_forces (pair_forces.hpp), four per vector; returns
/// whether two centres of touching pairs coincide. The remaining pairs are the caller's, after
/// this returns. `scratch` is reused memory for the packed records.
///
/// The pairs go in blocks of up to kBlock groups of four: first the kinematics of the whole
/// block (the square root and the division, long-latency operations, issue back to back),
/// then its contact law and forces. One pass per group instead would leave each group's chain
/// of square root, divisions and dependent arithmetic exposed: the core's reorder window
/// holds only about two groups.
///
/// Why the results are bit-identical to the scalar loop's (and must stay so: the determinism
/// hash pins them):
/// * Every lane evaluates the scalar loop's expressions in the same order with the same
///   operands: vector add, sub, mul, div and sqrt are IEEE operations rounded like their scalar
///   forms, no FMA is used (and -ffp-contract=off forbids contraction), and negation, fabs and
///   copysign act on the sign bit only, as in the scalar code. The packed records are copies.
/// * The branches become selects with the scalar comparison's NaN behaviour: a pair is touching
///   unless d2 >= reach^2 (NGE_UQ, true for NaN), fn < 0 becomes 0 (LT_OQ: -0 and NaN stay),
///   and the Coulomb branch is taken when |ft| > mu fn (GT_OQ). Lanes that the scalar loop would
///   skip are computed too, and their results discarded.
/// * The forces are added one pair after the other, in list order, so each grain's force is
///   summed in the pair order, as before. Per grain the kernel adds {fxc, fyc, -R_i ft} on the i
///   side and subtracts {fxc, fyc, R_j ft} on the j side: the scalar loop's operations, as
///   t - R_i ft is t + (-(R_i ft)) in IEEE arithmetic. A pair that is not touching adds -0.0
///   and subtracts +0.0, which leave every double (signed zeros included) unchanged: the same
///   as the scalar loop's skip, branch-free.
/// * A pair that is not touching gets zeros, as the scalar loop's reset does; one that was not
///   touching already held zeros (PairList's invariant). A group of four in which no pair
///   touches stops after the distance test: zeros for its records and nothing added to any
///   grain, which is what the scalar loop does with each of the four.
/// (Only a NaN, i.e. a simulation already broken, may come out with another payload: the
/// compiler may order the operands of a scalar add either way.) tests/dem/pair_forces_test.cpp
/// compares the two kernels bit for bit on tapped and compressed packings.
template <typename Separation>
GN_DEM_AVX2 bool avx2_pair_forces(PairList& pairs, Particles& p, const ContactLaw& contact_law,
                                  double dt, const Separation separation,
                                  std::vector<double>& scratch) {
  const PackedGrains g = packed_grains(scratch, p.size());
  pack_grains(p, g);
  const std::uint32_t* const pi = pairs.i.data();
  const std::uint32_t* const pj = pairs.j.data();
  const ContactParams& c = contact_law.p;
  const ContactLaw4 law{_mm256_set1_pd(c.kn),  _mm256_set1_pd(c.gamma_n), _mm256_set1_pd(c.ks),
                        _mm256_set1_pd(-c.ks), _mm256_set1_pd(c.gamma_s), _mm256_set1_pd(c.mu),
                        _mm256_set1_pd(dt)};
  __m256d coincident = _mm256_setzero_pd();

  constexpr std::size_t kBlock = 16;
  PairKinematics4 block[kBlock];
  const std::size_t n4 = pairs.size() - pairs.size() % 4;
  for (std::size_t k0 = 0; k0 < n4; k0 += 4 * kBlock) {
    const std::size_t groups = std::min(kBlock, (n4 - k0) / 4);
    for (std::size_t b = 0; b < groups; ++b) {
      const std::size_t k = k0 + 4 * b;
      block[b] = pair_kinematics(g.kin, pi + k, pj + k, separation, coincident);
    }
    for (std::size_t b = 0; b < groups; ++b) {
      const std::size_t k = k0 + 4 * b;
      pair_contacts(block[b], law, pairs, k, g.force, pi + k, pj + k);
    }
  }
  unpack_forces(g, p);
  return _mm256_movemask_pd(coincident) != 0;
}

}  // namespace gn::dem::detail

#endif  // GN_DEM_HAVE_AVX2
