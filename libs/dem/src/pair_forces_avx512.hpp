// The grain-grain force loop of pair_forces.hpp eight pairs at a time with AVX-512,
// bit-identical to the scalar loop; the AVX2 kernel (pair_forces_avx2.hpp) with twice the lanes
// and one grain record per vector.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "gn/dem/contact_law.hpp"
#include "gn/dem/pair_list.hpp"
#include "gn/dem/particles.hpp"
#include "pair_forces_avx2.hpp"
#include "simd.hpp"

#if GN_DEM_HAVE_AVX2

namespace gn::dem::detail {

// Shuffles, inserts, extracts and square roots are written in their zero-masked forms with every
// lane kept: the same instructions as the plain forms, whose "undefined" pass-through operand GCC
// 12 warns about (maybe-uninitialized).
inline constexpr __mmask8 kAllLanes = 0xff;

/// Transposes the 8x8 matrix whose rows are m[0] .. m[7] in three rounds of 8 instructions:
/// in-lane unpacks, permutes within 256-bit halves merged by masks, then the halves joined.
/// (Moving 128-bit pairs between vectors with vshuff64x2 in both of the last two rounds instead
/// made the kernel 7% slower on this machine's AMD Zen 5: BM_PairForces512/2, 3.84 against
/// 3.58 us.)
GN_DEM_AVX512 inline void transpose8(__m512d m[8]) {
  __m512d t[8];
  for (int k = 0; k < 8; k += 2) {  // t[k]: columns 0 2 4 6 of rows k, k + 1; t[k + 1]: 1 3 5 7
    t[k] = _mm512_maskz_unpacklo_pd(kAllLanes, m[k], m[k + 1]);
    t[k + 1] = _mm512_maskz_unpackhi_pd(kAllLanes, m[k], m[k + 1]);
  }
  // u[k]: per 256-bit half, the first 128 bits of t[k] then those of t[k + 2]; u[k + 1]: the
  // second 128 bits of each (the other's halves swapped into place by a merging permute).
  constexpr int kSwapPairs = _MM_SHUFFLE(1, 0, 3, 2);
  __m512d u[8];
  for (int k = 0; k < 8; k += 4) {                                             // rows k .. k + 3
    u[k] = _mm512_mask_permutex_pd(t[k], 0xcc, t[k + 2], kSwapPairs);          // columns 0 | 4
    u[k + 1] = _mm512_mask_permutex_pd(t[k + 2], 0x33, t[k], kSwapPairs);      // columns 2 | 6
    u[k + 2] = _mm512_mask_permutex_pd(t[k + 1], 0xcc, t[k + 3], kSwapPairs);  // columns 1 | 5
    u[k + 3] = _mm512_mask_permutex_pd(t[k + 3], 0x33, t[k + 1], kSwapPairs);  // columns 3 | 7
  }
  const int column[4] = {0, 2, 1, 3};  // u[c] holds columns column[c] and column[c] + 4
  for (int c = 0; c < 4; ++c) {
    const __m512d lo = u[c], hi = u[c + 4];
    m[column[c]] =
        _mm512_maskz_insertf64x4(kAllLanes, lo, _mm512_maskz_extractf64x4_pd(0xf, hi, 0), 1);
    m[column[c] + 4] = _mm512_maskz_shuffle_f64x2(kAllLanes, lo, hi, _MM_SHUFFLE(3, 2, 3, 2));
  }
}

/// Copies the grains into the packed records of this kernel: kinematics
/// {x, y, vx, vy, R omega, R, R, R} (one vector, one cache line) and the forces so far as the
/// AVX2 kernel packs them. R omega is the product the scalar loop takes for the spin.
GN_DEM_AVX512 inline void pack_grains8(const Particles& p, PackedGrains g) {
  const std::size_t n = p.size();
  std::size_t k = 0;
  for (; k + 8 <= n; k += 8) {
    const __m512d r = _mm512_loadu_pd(&p.r[k]);
    __m512d m[8] = {_mm512_loadu_pd(&p.x[k]),
                    _mm512_loadu_pd(&p.y[k]),
                    _mm512_loadu_pd(&p.vx[k]),
                    _mm512_loadu_pd(&p.vy[k]),
                    _mm512_mul_pd(r, _mm512_loadu_pd(&p.omega[k])),
                    r,
                    r,
                    r};
    transpose8(m);
    for (std::size_t l = 0; l < 8; ++l) _mm512_store_pd(g.kin + kKinStride * (k + l), m[l]);
  }
  for (; k < n; ++k) {
    double* const kin = g.kin + kKinStride * k;
    kin[0] = p.x[k];
    kin[1] = p.y[k];
    kin[2] = p.vx[k];
    kin[3] = p.vy[k];
    kin[4] = p.r[k] * p.omega[k];
    kin[5] = kin[6] = kin[7] = p.r[k];
  }
  pack_forces(p, g);
}

/// The kinematics of eight pairs in the contact frame (lane l: pair k + l), as PairKinematics4.
struct PairKinematics8 {
  __m512d nx, ny;       ///< unit normal, from j to i
  __m512d overlap;      ///< R_i + R_j - d
  __m512d vn, vt;       ///< relative normal and tangential velocity
  __m512d ri, rj;       ///< radii
  __mmask8 touch_mask;  ///< bit l set where lane l touches; where 0, the rest is not computed
};

/// The constants of the contact law and the step, as vectors.
struct ContactLaw8 {
  __m512d kn, gamma_n, ks, minus_ks, gamma_s, mu, dt;
};

/// Geometry and kinematics of pairs k .. k + 7; ORs into `coincident` the touching lanes whose
/// centres coincide.
///
/// Per pair, one vector from the two grain records a and b gives everything: a - b in fields
/// 0-3 (dx, dy, dvx, dvy), a + b in 4 and 5 (the spin R_i w_i + R_j w_j and the reach
/// R_i + R_j, the scalar loop's sums in its order), a's R in 6 and b's in 7. Transposed, these
/// are the eight vectors of the pair quantities.
template <typename Separation>
GN_DEM_AVX512 inline PairKinematics8 pair_kinematics8(const double* __restrict kin,
                                                      const std::uint32_t* pi,
                                                      const std::uint32_t* pj,
                                                      const Separation& separation,
                                                      __mmask8& coincident) {
  __m512d m[8];
  for (std::size_t l = 0; l < 8; ++l) {
    const __m512d a = _mm512_load_pd(kin + kKinStride * pi[l]);
    const __m512d b = _mm512_load_pd(kin + kKinStride * pj[l]);
    const __m512d ab = _mm512_mask_blend_pd(0x80, a, b);  // a, but b's R in field 7
    m[l] = _mm512_mask_add_pd(_mm512_mask_sub_pd(ab, 0x0f, a, b), 0x30, a, b);
  }
  transpose8(m);
  __m512d dx = m[0], dy = m[1];
  const __m512d dvx = m[2], dvy = m[3], spin = m[4], reach = m[5];
  separation(dx, dy);
  const __m512d d2 = _mm512_add_pd(_mm512_mul_pd(dx, dx), _mm512_mul_pd(dy, dy));
  const __mmask8 touch = _mm512_cmp_pd_mask(d2, _mm512_mul_pd(reach, reach), _CMP_NGE_UQ);
  const __m512d zero = _mm512_setzero_pd();
  if (touch == 0) return {zero, zero, zero, zero, zero, zero, zero, 0};
  coincident |= _mm512_mask_cmp_pd_mask(touch, d2, zero, _CMP_EQ_OQ);
  const __m512d d = _mm512_maskz_sqrt_pd(kAllLanes, d2);
  const __m512d inv_d = _mm512_div_pd(_mm512_set1_pd(1.0), d);
  const __m512d nx = _mm512_mul_pd(dx, inv_d), ny = _mm512_mul_pd(dy, inv_d);
  const __m512d sign = _mm512_set1_pd(-0.0);
  const __m512d vt = _mm512_sub_pd(
      _mm512_add_pd(_mm512_mul_pd(_mm512_xor_pd(dvx, sign), ny), _mm512_mul_pd(dvy, nx)), spin);
  return {nx,
          ny,
          _mm512_sub_pd(reach, d),
          _mm512_add_pd(_mm512_mul_pd(dvx, nx), _mm512_mul_pd(dvy, ny)),
          vt,
          m[6],
          m[7],
          touch};
}

/// The contact law for pairs k .. k + 7 (pair_contacts of the AVX2 kernel, line by line, with
/// masks for the selects): updates their records and adds their forces.
GN_DEM_AVX512 inline void pair_contacts8(const PairKinematics8& c, const ContactLaw8& law,
                                         PairList& pairs, std::size_t k, double* __restrict force,
                                         const std::uint32_t* pi, const std::uint32_t* pj) {
  const __m512d zero = _mm512_setzero_pd();
  const __mmask8 touch = c.touch_mask;
  if (touch == 0) {  // eight pairs apart: zero records, no force
    _mm512_storeu_pd(&pairs.xi[k], zero);
    _mm512_storeu_pd(&pairs.fn[k], zero);
    _mm512_storeu_pd(&pairs.ft[k], zero);
    std::memset(&pairs.touching[k], 0, 8);
    return;
  }
  const __m512d sign = _mm512_set1_pd(-0.0);
  __m512d fn = _mm512_sub_pd(_mm512_mul_pd(law.kn, c.overlap), _mm512_mul_pd(law.gamma_n, c.vn));
  fn = _mm512_mask_mov_pd(fn, _mm512_cmp_pd_mask(fn, zero, _CMP_LT_OQ), zero);
  __m512d xi = _mm512_add_pd(_mm512_loadu_pd(&pairs.xi[k]), _mm512_mul_pd(c.vt, law.dt));
  __m512d ft = _mm512_sub_pd(_mm512_mul_pd(law.minus_ks, xi), _mm512_mul_pd(law.gamma_s, c.vt));
  const __m512d limit = _mm512_mul_pd(law.mu, fn);
  const __mmask8 slide = _mm512_cmp_pd_mask(_mm512_andnot_pd(sign, ft), limit, _CMP_GT_OQ);
  ft = _mm512_mask_mov_pd(ft, slide,
                          _mm512_or_pd(_mm512_andnot_pd(sign, limit), _mm512_and_pd(sign, ft)));
  xi = _mm512_mask_mov_pd(xi, slide, _mm512_div_pd(_mm512_xor_pd(ft, sign), law.ks));
  _mm512_storeu_pd(&pairs.xi[k], _mm512_maskz_mov_pd(touch, xi));
  _mm512_storeu_pd(&pairs.fn[k], _mm512_maskz_mov_pd(touch, fn));
  _mm512_storeu_pd(&pairs.ft[k], _mm512_maskz_mov_pd(touch, ft));
  const std::uint64_t flags = _pdep_u64(touch, 0x0101010101010101ull);  // a byte per bit
  std::memcpy(&pairs.touching[k], &flags, 8);
  // Per pair the vector {fxc, fyc, -R_i ft, -0 | -fxc, -fyc, -R_j ft, -0}: its lower half is
  // added to grain i's record, its upper half to grain j's, the scalar loop's subtractions
  // (x - y is x + (-y) in IEEE arithmetic). -0.0 everywhere where the pair does not touch: the
  // identity of addition for every double, signed zeros included.
  const __m512d fxc = _mm512_sub_pd(_mm512_mul_pd(fn, c.nx), _mm512_mul_pd(ft, c.ny));
  const __m512d fyc = _mm512_add_pd(_mm512_mul_pd(fn, c.ny), _mm512_mul_pd(ft, c.nx));
  __m512d m[8] = {_mm512_mask_mov_pd(sign, touch, fxc),
                  _mm512_mask_mov_pd(sign, touch, fyc),
                  _mm512_mask_xor_pd(sign, touch, _mm512_mul_pd(c.ri, ft), sign),
                  sign,
                  _mm512_mask_xor_pd(sign, touch, fxc, sign),
                  _mm512_mask_xor_pd(sign, touch, fyc, sign),
                  _mm512_mask_xor_pd(sign, touch, _mm512_mul_pd(c.rj, ft), sign),
                  sign};
  transpose8(m);
  for (std::size_t l = 0; l < 8; ++l) {
    double* const fi = force + kForceStride * pi[l];
    _mm256_store_pd(fi,
                    _mm256_add_pd(_mm256_load_pd(fi), _mm512_maskz_extractf64x4_pd(0xf, m[l], 0)));
    double* const fj = force + kForceStride * pj[l];
    _mm256_store_pd(fj,
                    _mm256_add_pd(_mm256_load_pd(fj), _mm512_maskz_extractf64x4_pd(0xf, m[l], 1)));
  }
}

/// Pairs [0, n - n % 8) of scalar_pair_forces (pair_forces.hpp), eight per vector; returns
/// whether two centres of touching pairs coincide. The remaining pairs are the caller's, after
/// this returns. Blocks of groups as in avx2_pair_forces, and bit-identical to the scalar loop
/// for the reasons given there; the selects are masked moves with the same comparisons.
template <typename Separation>
GN_DEM_AVX512 bool avx512_pair_forces(PairList& pairs, Particles& p, const ContactLaw& contact_law,
                                      double dt, const Separation separation,
                                      std::vector<double>& scratch) {
  const PackedGrains g = packed_grains(scratch, p.size());
  pack_grains8(p, g);
  const std::uint32_t* const pi = pairs.i.data();
  const std::uint32_t* const pj = pairs.j.data();
  const ContactParams& c = contact_law.p;
  const ContactLaw8 law{_mm512_set1_pd(c.kn),  _mm512_set1_pd(c.gamma_n), _mm512_set1_pd(c.ks),
                        _mm512_set1_pd(-c.ks), _mm512_set1_pd(c.gamma_s), _mm512_set1_pd(c.mu),
                        _mm512_set1_pd(dt)};
  __mmask8 coincident = 0;

  constexpr std::size_t kBlock = 8;
  PairKinematics8 block[kBlock];
  const std::size_t n8 = pairs.size() - pairs.size() % 8;
  for (std::size_t k0 = 0; k0 < n8; k0 += 8 * kBlock) {
    const std::size_t groups = std::min(kBlock, (n8 - k0) / 8);
    for (std::size_t b = 0; b < groups; ++b) {
      const std::size_t k = k0 + 8 * b;
      block[b] = pair_kinematics8(g.kin, pi + k, pj + k, separation, coincident);
    }
    for (std::size_t b = 0; b < groups; ++b) {
      const std::size_t k = k0 + 8 * b;
      pair_contacts8(block[b], law, pairs, k, g.force, pi + k, pj + k);
    }
  }
  unpack_forces(g, p);
  return coincident != 0;
}

}  // namespace gn::dem::detail

#endif  // GN_DEM_HAVE_AVX2
