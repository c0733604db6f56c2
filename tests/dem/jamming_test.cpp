// The jamming point of a compression: frictionless bidisperse disks (50:50, ratio 1.4) jam near
// the literature's phi_J ~ 0.842 at an isostatic backbone (z ~ 2d = 4), and friction (mu = 0.5)
// lowers phi_J and the contact number. Small N, a fast rate and a coarse bracket keep it quick.
#include <gtest/gtest.h>

#include "gn/dem/compression.hpp"
#include "gn/dem/periodic_world.hpp"
#include "sanitized.hpp"
#include "test_support.hpp"

namespace gn::dem {
namespace {

// N = 256, seed 1, compressed from 0.45 at rate 1e-2 (ten times the compress default), probed
// every 0.02 from 0.76, bisected to a bracket of 2e-3. Release: ~2 s per mu.
JammingScan scan(double mu) {
  PeriodicConfig config;
  config.contact.mu = mu;
  PeriodicWorld world = test::dilute_periodic(256, 1, config);
  CompressionParams params;
  params.rate = 1e-2;
  params.probe_from = 0.76;
  params.probe_step = 0.02;
  params.phi_j_tol = 2e-3;
  return scan_jamming(world, 0.86, params);
}

/// The lowest jammed probe of a search (the bisection's, or the grid's if it made none).
const Probe& lowest_jammed(const JammingScan& s) {
  const Probe* best = &s.grid.back();
  for (const Probe& p : s.point->probes)
    if (p.jammed && p.phi < best->phi) best = &p;
  return *best;
}

TEST(JammingPoint, FrictionlessNearTheLiteratureAndLowerWithFriction) {
  // ~3 min under the sanitizers (6 s in Release) for three compressions of 256 grains.
  GN_SKIP_UNDER_SANITIZERS(
      "RelaxedPressure's probes (mu 0 and 0.5) and compress_cli_test's jamming searches");
  const JammingScan frictionless = scan(0.0);
  ASSERT_TRUE(frictionless.point.has_value());
  const JammingPoint& j0 = *frictionless.point;
  EXPECT_LE(j0.phi_hi - j0.phi_lo, 2e-3);
  // O'Hern et al. (2003): phi_J -> 0.842 for N -> infinity in 2D (50:50, ratio 1.4, slow
  // quench). A single packing of N grains jams at phi_J shifted and spread by ~N^-1/2 (their
  // finite-size widths are ~0.01 at N ~ 256; our seeds 1-3 give 0.839-0.842 here, N = 1024
  // gives the same within 0.003). Tolerance 0.02: twice that width, plus the bracket (2e-3)
  // and the fast rate (faster compression jams a little lower).
  EXPECT_NEAR(j0.phi_j(), 0.842, 0.02);
  // At jamming the frictionless backbone is isostatic: z = 2d = 4 less O(1/N), plus
  // ~3.5 sqrt(phi - phi_J) <~ 0.16 above it, so within [3.9, 4.4].
  const Probe& at0 = lowest_jammed(frictionless);
  EXPECT_GT(at0.backbone.z, 3.9);
  EXPECT_LT(at0.backbone.z, 4.4);
  EXPECT_GT(at0.pressure, 0.0);
  for (const Probe& p : frictionless.grid) EXPECT_EQ(p.jammed, p.phi >= j0.phi_hi);

  const JammingScan frictional = scan(0.5);
  ASSERT_TRUE(frictional.point.has_value());
  const JammingPoint& j5 = *frictional.point;
  // Friction lets looser packings carry load: phi_J falls from ~0.84 towards ~0.77 as mu
  // grows, ~0.80 at mu = 0.5 at such rates (measured here: 0.800 and 0.802 for seeds 1, 2;
  // 0.804 at N = 1024). Margin 0.02: twice the finite-size width above, for a difference of
  // two packings from the same start.
  EXPECT_LT(j5.phi_j(), j0.phi_j() - 0.02);
  EXPECT_GT(j5.phi_j(), 0.74);  // and not absurdly low (mu -> infinity limit ~0.77)
  // Frictional isostaticity: z = d + 1 = 3 at mu -> infinity, between 3 and 4 at mu = 0.5.
  const Probe& at5 = lowest_jammed(frictional);
  EXPECT_GT(at5.backbone.z, 3.0);
  EXPECT_LT(at5.backbone.z, 4.0);
}

}  // namespace
}  // namespace gn::dem
