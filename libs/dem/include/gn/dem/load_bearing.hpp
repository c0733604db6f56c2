// The load-bearing backbone of a periodic packing: rattlers removed, then the test for a cluster
// that wraps around the box (the structural half of the jamming test).
//
// Why here and not on gn::network's Graph: the jamming test is part of the compression protocol,
// run on live PeriodicWorld copies inside the bisection, and gn::dem must not depend on the
// graph library (docs/ARCHITECTURE.md). What it needs is small and exists nowhere else: a
// repeated degree cut over the contacts with F_n > 0 and one breadth-first walk that tracks
// periodic images; no distances, components or faces. So it keeps a private adjacency list
// (CSR, built and dropped in one call) instead of a second graph type. gn::network's analyses
// of stored packings do not compute rattlers or winding clusters, so nothing is defined twice.
#pragma once

#include "gn/dem/periodic_world.hpp"

namespace gn::dem {

/// The load-bearing network of a packing: grains with fewer than `min_contacts` contacts
/// carrying F_n > 0 are removed, repeatedly (rattlers), then the rest is tested for a cluster
/// that wraps around the periodic box (follows minimum-image contact vectors and finds a loop
/// with a nonzero winding, in x or y or both).
struct Backbone {
  int n_rattlers = 0;
  double z = 0.0;  ///< mean contacts per non-rattler grain (0 if all are rattlers)
  bool percolates = false;
};
/// min_contacts: 3 for frictionless grains, 2 for frictional (mu > 0). Why: without gravity a
/// grain is in equilibrium only if its contact forces cancel. Frictionless forces are
/// central and repulsive, so they cancel only if they do not all lie in one half-plane:
/// d + 1 = 3 contacts in two dimensions. With friction each force may tilt within its
/// Coulomb cone, so two contacts (forces opposite within the cones) can already hold a grain;
/// one never can. Grains below the count are rattlers and carry no load of the packing.
Backbone load_bearing(const PeriodicWorld& world, int min_contacts);

}  // namespace gn::dem
