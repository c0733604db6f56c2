// The grain-grain force loop shared by World and PeriodicWorld, generic over how the
// separation of two centres is taken (plain difference, or minimum image on a torus).
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "gn/core/error.hpp"
#include "gn/dem/contact_law.hpp"
#include "gn/dem/pair_list.hpp"
#include "gn/dem/particles.hpp"
#include "gn/dem/world.hpp"
#include "pair_forces_avx2.hpp"
#include "pair_forces_avx512.hpp"
#include "separation.hpp"
#include "simd.hpp"

namespace gn::dem::detail {

/// Adds the contact forces and torques of pairs [begin, end) to p.fx, p.fy, p.torque, in list
/// order, advancing the springs and recording fn, ft; untouching pairs are reset. Returns
/// whether two centres of touching pairs coincide (the caller throws).
template <typename Separation>
bool scalar_pair_forces(PairList& pairs, std::size_t begin, std::size_t end, Particles& p,
                        const ContactLaw& contact_law, double dt, const Separation separation) {
  // Local copies: the stores into the pair arrays below could otherwise alias the law's
  // parameters, which the compiler would then reload for every pair.
  const ContactLaw law = contact_law;
  int coincident = 0;  // checked after the loop, so the loop needs no exception path
  double* __restrict const fx = p.fx.data();
  double* __restrict const fy = p.fy.data();
  double* __restrict const tq = p.torque.data();
  const double* __restrict const x = p.x.data();
  const double* __restrict const y = p.y.data();
  const double* __restrict const vx = p.vx.data();
  const double* __restrict const vy = p.vy.data();
  const double* __restrict const w = p.omega.data();
  const double* __restrict const rad = p.r.data();
  const std::uint32_t* __restrict const pi = pairs.i.data();
  const std::uint32_t* __restrict const pj = pairs.j.data();
  double* __restrict const pxi = pairs.xi.data();
  double* __restrict const pfn = pairs.fn.data();
  double* __restrict const pft = pairs.ft.data();
  std::uint8_t* __restrict const touching = pairs.touching.data();
  for (std::size_t k = begin; k < end; ++k) {
    const std::uint32_t i = pi[k], j = pj[k];
    double dx = x[i] - x[j], dy = y[i] - y[j];
    separation(dx, dy);
    const double reach = rad[i] + rad[j];
    const double d2 = dx * dx + dy * dy;
    if (d2 >= reach * reach) {
      if (touching[k]) {
        pxi[k] = pfn[k] = pft[k] = 0.0;
        touching[k] = 0;
      }
      continue;
    }
    coincident |= static_cast<int>(d2 == 0.0);
    const double d = std::sqrt(d2);
    const double inv_d = 1.0 / d;
    const double nx = dx * inv_d, ny = dy * inv_d;
    const double dvx = vx[i] - vx[j], dvy = vy[i] - vy[j];
    const ContactKinematics kin{reach - d, dvx * nx + dvy * ny,
                                -dvx * ny + dvy * nx - (rad[i] * w[i] + rad[j] * w[j])};
    double xi = pxi[k];
    const ContactForce f = law.evaluate(kin, dt, xi);
    pxi[k] = xi;
    pfn[k] = f.fn;
    pft[k] = f.ft;
    touching[k] = 1;
    const double fxc = f.fn * nx - f.ft * ny;
    const double fyc = f.fn * ny + f.ft * nx;
    fx[i] += fxc;
    fy[i] += fyc;
    fx[j] -= fxc;
    fy[j] -= fyc;
    tq[i] -= rad[i] * f.ft;
    tq[j] -= rad[j] * f.ft;
  }
  return coincident != 0;
}

/// Throws for the first pair whose centres coincide.
template <typename Separation>
void throw_if_coincident(const PairList& pairs, const Particles& p, const Separation separation) {
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    double dx = p.x[pairs.i[k]] - p.x[pairs.j[k]], dy = p.y[pairs.i[k]] - p.y[pairs.j[k]];
    separation(dx, dy);
    if (dx * dx + dy * dy == 0.0)
      runtime_error("particles {} and {} have the same centre", pairs.i[k], pairs.j[k]);
  }
}

/// The implementations of the pair loop; they give bit-identical results.
enum class PairKernel {
  Scalar,  ///< one pair at a time, any CPU
  Avx2,    ///< four pairs at a time (pair_forces_avx2.hpp), CPUs with AVX2
  Avx512,  ///< eight pairs at a time (pair_forces_avx512.hpp), CPUs with AVX-512
};

/// Whether this CPU runs `kernel`.
inline bool cpu_runs(PairKernel kernel) {
  switch (kernel) {
    case PairKernel::Avx2:
      return cpu_has_avx2();
    case PairKernel::Avx512:
      return cpu_has_avx512();
    case PairKernel::Scalar:
      break;
  }
  return true;
}

/// The kernel a run uses: AVX-512 on AMD CPUs that have it, else AVX2 where the CPU has it,
/// else the scalar loop. The eight-wide kernel makes a tap 6-9% faster than AVX2 on an AMD Zen 5
/// (docs/studies/tap-time.md); on Intel CPUs it is not the default, as some of them lower their
/// clock while running 512-bit instructions, which would cost about as much. All three give the
/// same bits.
inline PairKernel best_pair_kernel() {
  if (cpu_has_avx512() && cpu_is_amd()) return PairKernel::Avx512;
  return cpu_has_avx2() ? PairKernel::Avx2 : PairKernel::Scalar;
}

/// Adds the contact forces and torques of every touching pair to p.fx, p.fy, p.torque, in the
/// order of `pairs` (sorted by (i, j): the fixed summation order), advancing the springs and
/// recording fn, ft; untouching pairs are reset. Throws if two centres coincide. `scratch` is
/// the SIMD kernels' working memory, kept by the caller so that it is reused across steps.
template <typename Separation>
void add_pair_forces(PairList& pairs, Particles& p, const ContactLaw& law, double dt,
                     const Separation separation, std::vector<double>& scratch,
                     PairKernel kernel = best_pair_kernel()) {
  std::size_t done = 0;
  bool coincident = false;
#if GN_DEM_HAVE_AVX2
  GN_ASSERT(cpu_runs(kernel));
  if (kernel == PairKernel::Avx512) {
    coincident = avx512_pair_forces(pairs, p, law, dt, separation, scratch);
    done = pairs.size() - pairs.size() % 8;
  } else if (kernel == PairKernel::Avx2) {
    coincident = avx2_pair_forces(pairs, p, law, dt, separation, scratch);
    done = pairs.size() - pairs.size() % 4;
  }
#else
  GN_ASSERT(kernel == PairKernel::Scalar);
  static_cast<void>(scratch);
#endif
  coincident |= scalar_pair_forces(pairs, done, pairs.size(), p, law, dt, separation);
  if (coincident) throw_if_coincident(pairs, p, separation);
}

/// Appends a record of every touching pair to `out`, in the order of `pairs`. The contact
/// point is on the line of centres, in the middle of the overlap: r_i - a (r_i - r_j) with
/// the separation as the force loop takes it (not wrapped back into a periodic box).
template <typename Separation>
void append_pair_contacts(const PairList& pairs, const Particles& p, const Separation separation,
                          std::vector<ContactRecord>& out) {
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    if (!pairs.touching[k]) continue;
    const std::uint32_t i = pairs.i[k], j = pairs.j[k];
    double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j];
    separation(dx, dy);
    const double d = std::sqrt(dx * dx + dy * dy);
    const double overlap = p.r[i] + p.r[j] - d;
    const double a = (p.r[i] - 0.5 * overlap) / d;
    out.push_back({static_cast<std::int32_t>(i), static_cast<std::int32_t>(j), pairs.fn[k],
                   pairs.ft[k], pairs.xi[k], p.x[i] - a * dx, p.y[i] - a * dy});
  }
}

/// Gives the stored grain-grain contact `s` back its spring and force on its tracked pair.
/// Throws if the two grains are not a tracked (neighbouring) pair.
inline void restore_pair_spring(PairList& pairs, const ContactRecord& s) {
  const std::optional<std::size_t> k =
      find_pair(pairs, static_cast<std::uint32_t>(s.i), static_cast<std::uint32_t>(s.j));
  if (!k) runtime_error("stored contact ({}, {}) is not between neighbouring grains", s.i, s.j);
  pairs.xi[*k] = s.xi;
  pairs.fn[*k] = s.fn;
  pairs.ft[*k] = s.ft;
  pairs.touching[*k] = 1;
}

/// The tracked pairs of a state as its world holds them: `candidates` (sorted by (i, j)) with
/// the springs and forces of the grain-grain contacts among `live` (wall contacts are skipped).
/// For the kernels' tests and benchmarks, which evaluate the pair forces outside a world.
inline PairList tracked_pairs(const std::vector<IndexPair>& candidates,
                              const std::vector<ContactRecord>& live) {
  PairList pairs = carry_springs(PairList{}, candidates);
  for (const ContactRecord& c : live)
    if (c.j >= 0) restore_pair_spring(pairs, c);
  return pairs;
}

}  // namespace gn::dem::detail
