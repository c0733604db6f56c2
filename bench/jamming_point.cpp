// Measures the jamming point of one compression: random periodic start, compression
// at the given rate along the probe grid, bisection; prints phi_J, the probes and the times.
//
//   jamming_point [N] [MU] [RATE] [SEED] [PHI_MAX] [PHI_START] [PROBE_FROM] [PROBE_STEP] [TOL]
//   defaults:      1024  0.5  1e-3   1      0.86      0.45        0.70         0.01      1e-3
//   (the CompressionParams and BidisperseParams defaults)
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "gn/dem/compression.hpp"
#include "gn/dem/periodic_world.hpp"

namespace {
double arg(int argc, char** argv, int k, double fallback) {
  return argc > k ? std::strtod(argv[k], nullptr) : fallback;
}
}  // namespace

int main(int argc, char** argv) {
  namespace dem = gn::dem;
  dem::BidisperseParams grains;
  grains.n = static_cast<int>(arg(argc, argv, 1, 1024));
  grains.seed = static_cast<std::uint64_t>(arg(argc, argv, 4, 1));
  grains.phi_start = arg(argc, argv, 6, 0.45);
  dem::PeriodicConfig config;
  config.contact.mu = arg(argc, argv, 2, 0.5);
  dem::CompressionParams params;
  params.rate = arg(argc, argv, 3, 1e-3);
  params.probe_from = arg(argc, argv, 7, params.probe_from);
  params.probe_step = arg(argc, argv, 8, params.probe_step);
  params.phi_j_tol = arg(argc, argv, 9, params.phi_j_tol);
  const double phi_max = arg(argc, argv, 5, 0.86);

  const auto t0 = std::chrono::steady_clock::now();
  const auto seconds = [&t0] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  const dem::PeriodicState start = dem::random_periodic(grains);
  dem::PeriodicWorld world(config, start.particles, start.side);
  const dem::JammingScan scan = dem::scan_jamming(world, phi_max, params);
  std::printf("N %d mu %g rate %g seed %llu: %.1f s, %llu steps of the main compression\n",
              grains.n, config.contact.mu, params.rate,
              static_cast<unsigned long long>(grains.seed), seconds(),
              static_cast<unsigned long long>(world.steps()));
  const auto show = [](const char* what, const dem::Probe& p) {
    std::printf(
        "  %s phi %.5f P/kn %.3e z %.3f backbone z %.3f rattlers %d percolates %d "
        "jammed %d relax %.2f%s\n",
        what, p.phi, p.pressure / 1e5, p.z, p.backbone.z, p.backbone.n_rattlers,
        p.backbone.percolates ? 1 : 0, p.jammed ? 1 : 0, p.relax.relax_time,
        p.relax.capped ? " CAPPED" : "");
  };
  for (const auto& p : scan.grid) show("grid  ", p);
  if (!scan.point) {
    std::printf("no jammed probe up to %g\n", phi_max);
    return 1;
  }
  for (const auto& p : scan.point->probes) show("bisect", p);
  std::printf("phi_J %.5f in [%.5f, %.5f]\n", scan.point->phi_j(), scan.point->phi_lo,
              scan.point->phi_hi);
  return 0;
}
