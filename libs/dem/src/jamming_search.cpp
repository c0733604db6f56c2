// Relaxed jamming probes, the bisection of a bracket and the grid scan.
#include "gn/dem/jamming_search.hpp"

#include <utility>
#include <vector>

#include "gn/core/error.hpp"
#include "gn/dem/contact_summary.hpp"

namespace gn::dem {

Probe relax_and_test(PeriodicWorld& world, const CompressionParams& params) {
  Probe probe;
  probe.phi = world.phi();
  probe.relax = relax(world, params.relax);
  probe.pressure = world.stress().pressure();
  probe.z = mean_contact_number(world.contacts(), world.particles().size());
  probe.backbone = load_bearing(world, world.config().contact.mu > 0.0 ? 2 : 3);
  probe.jammed =
      probe.pressure > params.p_tol * world.config().contact.kn && probe.backbone.percolates;
  return probe;
}

JammingPoint bisect_jamming(PeriodicWorld jammed, double phi_lo, double phi_hi,
                            const CompressionParams& params) {
  if (!(phi_lo < phi_hi)) usage_error("jamming bracket [{}, {}] is empty", phi_lo, phi_hi);
  if (!(params.phi_j_tol > 0.0))
    usage_error("phi_J tolerance must be positive, got {}", params.phi_j_tol);
  JammingPoint out;
  out.phi_lo = phi_lo;
  out.phi_hi = phi_hi;
  while (out.phi_hi - out.phi_lo > params.phi_j_tol) {
    const double mid = 0.5 * (out.phi_lo + out.phi_hi);
    change_phi(jammed, mid, params.rate);
    const Probe probe = relax_and_test(jammed, params);
    (probe.jammed ? out.phi_hi : out.phi_lo) = mid;
    out.probes.push_back(probe);
  }
  return out;
}

JammingScan scan_jamming(PeriodicWorld& world, double phi_max, const CompressionParams& params,
                         const PhiProgress& progress) {
  if (!(params.probe_step > 0.0))
    usage_error("probe grid step must be positive, got {}", params.probe_step);
  JammingScan scan;
  double previous = world.phi();  // the bracket's low end if the first probe is jammed
  for (int k = 0;; ++k) {
    const double phi = params.probe_from + k * params.probe_step;
    if (phi > phi_max) break;
    if (phi <= world.phi()) continue;
    change_phi(world, phi, params.rate, progress);
    PeriodicWorld probed = world;
    scan.grid.push_back(relax_and_test(probed, params));
    if (scan.grid.back().jammed) {
      scan.point = bisect_jamming(std::move(probed), previous, phi, params);
      break;
    }
    previous = phi;
  }
  if (phi_max > world.phi()) change_phi(world, phi_max, params.rate, progress);
  return scan;
}

}  // namespace gn::dem
