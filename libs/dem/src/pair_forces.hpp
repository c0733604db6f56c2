// The grain-grain force loop shared by World and PeriodicWorld, generic over how the
// separation of two centres is taken (plain difference, or minimum image on a torus).
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "gn/core/error.hpp"
#include "gn/dem/contact_law.hpp"
#include "gn/dem/pair_list.hpp"
#include "gn/dem/particles.hpp"
#include "gn/dem/world.hpp"
#include "separation.hpp"

namespace gn::dem::detail {

/// Adds the contact forces and torques of every touching pair to p.fx, p.fy, p.torque, in the
/// order of `pairs` (sorted by (i, j): the fixed summation order), advancing the springs and
/// recording fn, ft; untouching pairs are reset. Throws if two centres coincide.
template <typename Separation>
void add_pair_forces(std::vector<TrackedPair>& pairs, Particles& p, const ContactLaw& contact_law,
                     double dt, const Separation separation) {
  // Local copies: the stores into the pair records below could otherwise alias the law's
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
  for (TrackedPair& c : pairs) {
    const std::uint32_t i = c.i, j = c.j;
    double dx = x[i] - x[j], dy = y[i] - y[j];
    separation(dx, dy);
    const double reach = rad[i] + rad[j];
    const double d2 = dx * dx + dy * dy;
    if (d2 >= reach * reach) {
      if (c.touching) c = TrackedPair{i, j, 0.0, 0.0, 0.0, false};
      continue;
    }
    coincident |= static_cast<int>(d2 == 0.0);
    const double d = std::sqrt(d2);
    const double inv_d = 1.0 / d;
    const double nx = dx * inv_d, ny = dy * inv_d;
    const double dvx = vx[i] - vx[j], dvy = vy[i] - vy[j];
    const ContactKinematics kin{reach - d, dvx * nx + dvy * ny,
                                -dvx * ny + dvy * nx - (rad[i] * w[i] + rad[j] * w[j])};
    double xi = c.xi;
    const ContactForce f = law.evaluate(kin, dt, xi);
    c.xi = xi;
    c.fn = f.fn;
    c.ft = f.ft;
    c.touching = true;
    const double fxc = f.fn * nx - f.ft * ny;
    const double fyc = f.fn * ny + f.ft * nx;
    fx[i] += fxc;
    fy[i] += fyc;
    fx[j] -= fxc;
    fy[j] -= fyc;
    tq[i] -= rad[i] * f.ft;
    tq[j] -= rad[j] * f.ft;
  }
  if (coincident) {
    for (const TrackedPair& c : pairs) {
      double dx = x[c.i] - x[c.j], dy = y[c.i] - y[c.j];
      separation(dx, dy);
      if (dx * dx + dy * dy == 0.0)
        runtime_error("particles {} and {} have the same centre", c.i, c.j);
    }
  }
}

/// Appends a record of every touching pair to `out`, in the order of `pairs`. The contact
/// point is on the line of centres, in the middle of the overlap: r_i - a (r_i - r_j) with
/// the separation as the force loop takes it (not wrapped back into a periodic box).
template <typename Separation>
void append_pair_contacts(const std::vector<TrackedPair>& pairs, const Particles& p,
                          const Separation separation, std::vector<ContactRecord>& out) {
  for (const TrackedPair& c : pairs) {
    if (!c.touching) continue;
    double dx = p.x[c.i] - p.x[c.j], dy = p.y[c.i] - p.y[c.j];
    separation(dx, dy);
    const double d = std::sqrt(dx * dx + dy * dy);
    const double overlap = p.r[c.i] + p.r[c.j] - d;
    const double a = (p.r[c.i] - 0.5 * overlap) / d;
    out.push_back({static_cast<std::int32_t>(c.i), static_cast<std::int32_t>(c.j), c.fn, c.ft, c.xi,
                   p.x[c.i] - a * dx, p.y[c.i] - a * dy});
  }
}

/// Gives the stored grain-grain contact `s` back its spring and force on its tracked pair.
/// Throws if the two grains are not a tracked (neighbouring) pair.
inline void restore_pair_spring(std::vector<TrackedPair>& pairs, const ContactRecord& s) {
  TrackedPair* const c =
      find_pair(pairs, static_cast<std::uint32_t>(s.i), static_cast<std::uint32_t>(s.j));
  if (c == nullptr)
    runtime_error("stored contact ({}, {}) is not between neighbouring grains", s.i, s.j);
  c->xi = s.xi;
  c->fn = s.fn;
  c->ft = s.ft;
  c->touching = true;
}

}  // namespace gn::dem::detail
