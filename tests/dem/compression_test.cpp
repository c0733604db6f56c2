// Compression protocol: the random periodic start, change_phi (exact target, true strain rate,
// both directions), relaxed pressure well above and well below jamming, and the load-bearing
// backbone (rattlers, wrapping) on hand-made packings whose answers are known by construction.
#include "gn/dem/compression.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>
#include <vector>

#include "gn/core/error.hpp"
#include "gn/dem/periodic_world.hpp"
#include "test_support.hpp"

namespace gn::dem {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

TEST(RandomPeriodic, PlacesBidisperseGrainsWithoutOverlapAtPhiStart) {
  BidisperseParams q;
  q.n = 300;
  q.seed = 4;
  const PeriodicState s = random_periodic(q);
  const Particles& p = s.particles;
  ASSERT_EQ(p.size(), 300u);
  int small = 0, large_in_first_half = 0;
  double area = 0.0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    ASSERT_TRUE(p.r[k] == 0.5 || p.r[k] == 0.7) << p.r[k];
    small += p.r[k] == 0.5 ? 1 : 0;
    large_in_first_half += (k < 150 && p.r[k] == 0.7) ? 1 : 0;
    // Mass from kUnitDensity: 1 for the unit diameter, ratio^2 = 1.96 for the large grains.
    EXPECT_NEAR(1.0 / p.inv_mass[k], p.r[k] == 0.5 ? 1.0 : 1.96, 1e-14);
    EXPECT_GE(p.x[k], 0.0);
    EXPECT_LT(p.x[k], s.side);
    EXPECT_GE(p.y[k], 0.0);
    EXPECT_LT(p.y[k], s.side);
    EXPECT_EQ(p.vx[k], 0.0);
    area += std::numbers::pi * p.r[k] * p.r[k];
  }
  EXPECT_EQ(small, 150);
  // Sizes interleaved in index order: ~75 of the first 150 are large (binomial sd ~6).
  EXPECT_GT(large_in_first_half, 45);
  EXPECT_LT(large_in_first_half, 105);
  // phi_start = A / L^2 with L = sqrt(A / phi_start): two roundings, a few eps.
  EXPECT_NEAR(area / (s.side * s.side), 0.45, 4 * kEps);
  // No overlaps, minimum image (nine images tried).
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j)
      for (int a = -1; a <= 1; ++a)
        for (int b = -1; b <= 1; ++b) {
          const double dx = p.x[i] - p.x[j] - a * s.side, dy = p.y[i] - p.y[j] - b * s.side;
          ASSERT_GE(std::hypot(dx, dy), p.r[i] + p.r[j]) << i << " " << j;
        }
  // Deterministic by seed; another seed gives another packing; ratio 1 is monodisperse.
  const PeriodicState again = random_periodic(q);
  EXPECT_EQ(std::memcmp(again.particles.x.data(), p.x.data(), p.size() * sizeof(double)), 0);
  q.seed = 5;
  EXPECT_NE(random_periodic(q).particles.x, p.x);
  q.ratio = 1.0;
  for (const double r : random_periodic(q).particles.r) EXPECT_EQ(r, 0.5);
}

TEST(RandomPeriodic, RejectsBadParameters) {
  BidisperseParams q;
  q.n = 1;
  EXPECT_THROW(random_periodic(q), UsageError);
  q.n = 10;
  q.ratio = 0.9;
  EXPECT_THROW(random_periodic(q), UsageError);
  q.ratio = 1.4;
  q.phi_start = 0.7;  // beyond random sequential addition
  EXPECT_THROW(random_periodic(q), UsageError);
}

PeriodicWorld dilute_world(int n, double mu, std::uint64_t seed) {
  PeriodicConfig config;
  config.contact.mu = mu;
  return test::dilute_periodic(n, seed, config);
}

// Steps of a change from side l0 to l1 at factor f = 1 -+ rate dt per step, the last step
// clamped: the smallest k with l0 f^k beyond l1.
std::uint64_t expected_steps(double l0, double l1, double f) {
  return static_cast<std::uint64_t>(std::ceil(std::log(l1 / l0) / std::log(f)));
}

TEST(ChangePhi, ReachesTheTargetExactlyInBothDirectionsAtTheTrueStrainRate) {
  PeriodicWorld world = dilute_world(128, 0.5, 2);
  const double dt = world.config().dt, rate = 0.05;
  std::vector<double> seen;
  for (const double target : {0.62, 0.55, 0.7}) {
    const double l0 = world.side(), phi_before = world.phi();
    const std::uint64_t s0 = world.steps();
    change_phi(world, target, rate, [&seen](double phi) { seen.push_back(phi); });
    // phi = A / L^2 with L = sqrt(A' / target), A' = phi L0^2 (A to 2 eps): each of the
    // sqrt, the divisions and the squaring rounds once, so phi is the target to < 8 eps.
    EXPECT_NEAR(world.phi(), target, 8 * kEps * target) << "target " << target;
    EXPECT_EQ(world.side() < l0, target > phi_before);  // compressed or decompressed
    const double f = world.side() < l0 ? 1.0 - rate * dt : 1.0 + rate * dt;
    // Each step multiplies the side by f (rounding: k eps relative after k steps, ~3e-12
    // here against the 5e-6 of one step), so the count is the analytic one up to a step
    // that would land within rounding of the target.
    const std::uint64_t k = expected_steps(l0, world.side(), f);
    EXPECT_LE(world.steps() - s0, k + 1);
    EXPECT_GE(world.steps() - s0 + 1, k);
    EXPECT_GT(world.steps() - s0, 1000u);
  }
  // Progress came every 10^4 steps, with the phi of the moment (0.45 -> 0.62 -> 0.55 -> 0.7).
  ASSERT_GE(seen.size(), 5u);
  for (const double phi : seen) {
    EXPECT_GT(phi, 0.45);
    EXPECT_LT(phi, 0.7);
  }
  // Already there: nothing to do.
  const std::uint64_t s = world.steps();
  change_phi(world, world.phi(), rate);
  EXPECT_EQ(world.steps(), s);
  EXPECT_THROW(change_phi(world, 0.8, 0.0), UsageError);
  EXPECT_THROW(change_phi(world, 1.2, rate), UsageError);
}

// Pressure of relaxed packings (mu = 0 and 0.5; N = 128) well below jamming (phi 0.75, jamming
// near 0.84 and 0.80) and well above (0.88). Estimate of the jammed pressure with linear
// springs: overlaps delta ~ d (phi - phi_J) / (2 phi) ~ 0.02 d, z ~ 4.5 contacts per grain
// of mean diameter 1.2: P = (1/2A) sum l F ~ (z/2) N (1.2) k_n delta / (2 N 1.32) ~ 2000 mg/d
// = 0.02 k_n, so "large" is tested as P > 100 p_tol k_n = 1e-3 k_n (a factor 20 of margin).
// Below jamming a relaxed packing has no load-bearing network: an unbalanced contact force F
// drives its grains at ~F / (m drag), so once every grain is slower than v_tol = 1e-3 no
// contact pushes harder than ~1e-3 mg, and P < (z/2) (1.2 d) 1e-3 mg / (2 x 1.32 d^2) ~ 1e-3
// mg/d, far below p_tol k_n = 1 mg/d.
TEST(RelaxedPressure, VanishesWellBelowJammingAndIsLargeWellAbove) {
  for (const double mu : {0.0, 0.5}) {
    PeriodicWorld world = dilute_world(128, mu, 6);
    const CompressionParams params;  // p_tol 1e-5, the default relaxation
    const double kn = world.config().contact.kn;
    change_phi(world, 0.75, 0.05);
    PeriodicWorld below = world;
    const Probe loose = relax_and_test(below, params);
    EXPECT_FALSE(loose.relax.capped);
    EXPECT_LT(loose.pressure, params.p_tol * kn) << "mu " << mu;
    EXPECT_FALSE(loose.backbone.percolates);
    EXPECT_FALSE(loose.jammed);
    EXPECT_EQ(below.config().drag, 0.0);  // relax() switched the drag back off

    change_phi(world, 0.88, 0.05);
    const Probe tight = relax_and_test(world, params);
    EXPECT_FALSE(tight.relax.capped);
    EXPECT_GT(tight.pressure, 100 * params.p_tol * kn) << "mu " << mu;
    EXPECT_LT(tight.pressure, 0.2 * kn);  // and not absurd (10x the estimate)
    EXPECT_TRUE(tight.backbone.percolates);
    EXPECT_TRUE(tight.jammed);
    // Isostaticity: a frictionless backbone needs z >= 2d = 4 (a bit more above jamming),
    // a frictional one z >= d + 1 = 3; most grains are in it.
    EXPECT_GT(tight.backbone.z, mu == 0.0 ? 4.0 : 3.0) << "mu " << mu;
    EXPECT_LT(tight.backbone.n_rattlers, 128 / 5);
    // Relaxed: grains at rest; stress isotropic to finite-size fluctuations (~N^-1/2 ~ 10 %).
    EXPECT_LT(world.max_speed(), params.relax.v_tol);
    const Stress st = world.stress();
    EXPECT_NEAR(st.xx, st.yy, 0.3 * st.pressure());
  }
}

// --- load_bearing on hand-made packings. Grains overlap by 0.01 d at rest, so every contact
// carries F_n = k_n 0.01 = 1000 mg > 0 unless said otherwise.

/// A square lattice n x n of unit grains, spacing 0.99, filling the periodic box exactly:
/// every grain has 4 contacts (the diagonals are 1.4 apart).
Particles square_lattice(int n) {
  Particles p;
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) p.add(0.99 * c + 0.3, 0.99 * r + 0.3, 0.5, kUnitDensity);
  return p;
}

TEST(LoadBearing, RemovesARattlerFromItsCage) {
  // A vacancy in the 8 x 8 lattice at (row 3, col 4), holding a small grain (r 0.4) pushed
  // towards its left and lower neighbours: it touches exactly those two (0.896 < 0.9 apart),
  // not the right and upper ones (1.09).
  const int n = 8;
  Particles p = square_lattice(n);
  const std::size_t hole = 3 * n + 4;
  const double hx = p.x[hole], hy = p.y[hole];
  Particles caged;
  for (std::size_t k = 0; k < p.size(); ++k)
    if (k != hole) caged.add(p.x[k], p.y[k], 0.5, kUnitDensity);
  caged.add(hx - 0.1, hy - 0.1, 0.4, kUnitDensity);
  const PeriodicWorld world(PeriodicConfig{}, caged, 0.99 * n);
  ASSERT_EQ(world.contacts().size(), 2u * 64 - 4 + 2);  // lattice bonds, less the hole's 4, + 2

  // Frictionless: 2 < 3 contacts, the small grain is a rattler; its two neighbours keep 3.
  const Backbone frictionless = load_bearing(world, 3);
  EXPECT_EQ(frictionless.n_rattlers, 1);
  EXPECT_TRUE(frictionless.percolates);
  EXPECT_DOUBLE_EQ(frictionless.z, 2.0 * (2 * 64 - 4) / 63.0);
  // Frictional: two contacts can hold a grain, it stays.
  const Backbone frictional = load_bearing(world, 2);
  EXPECT_EQ(frictional.n_rattlers, 0);
  EXPECT_DOUBLE_EQ(frictional.z, 2.0 * (2 * 64 - 4 + 2) / 64.0);
}

/// n unit grains in a row along x at spacing 0.99, at height 5.
Particles row(int n) {
  Particles p;
  for (int k = 0; k < n; ++k) p.add(0.99 * k + 0.2, 5.0, 0.5, kUnitDensity);
  return p;
}

TEST(LoadBearing, AChainAroundTheBoxPercolatesAndABrokenOneDoesNot) {
  // 10 grains at spacing 0.99 in a box of side 9.9: the last touches the first through the
  // boundary, a ring winding once around x.
  const PeriodicWorld ring(PeriodicConfig{}, row(10), 9.9);
  ASSERT_EQ(ring.contacts().size(), 10u);
  const Backbone chain = load_bearing(ring, 2);
  EXPECT_TRUE(chain.percolates);
  EXPECT_EQ(chain.n_rattlers, 0);
  EXPECT_DOUBLE_EQ(chain.z, 2.0);
  // Frictionless grains need 3 contacts: the whole chain goes.
  const Backbone strict = load_bearing(ring, 3);
  EXPECT_FALSE(strict.percolates);
  EXPECT_EQ(strict.n_rattlers, 10);
  EXPECT_EQ(strict.z, 0.0);

  // 9 grains in the same box: a gap of 1.98 - 1 between the last and the first. The ends
  // have one contact, and removing them exposes the next: the whole chain erodes.
  const PeriodicWorld open_chain(PeriodicConfig{}, row(9), 9.9);
  ASSERT_EQ(open_chain.contacts().size(), 8u);
  const Backbone broken = load_bearing(open_chain, 2);
  EXPECT_FALSE(broken.percolates);
  EXPECT_EQ(broken.n_rattlers, 9);

  // The ring again, but grain 0 leaves grain 1 at speed 5: F_n = k_n 0.01 - gamma_n 5 < 0 is
  // clipped to 0, the contact is live but carries nothing, and the ring is broken there.
  Particles leaving = row(10);
  leaving.vx[0] = -5.0;
  const PeriodicWorld cut(PeriodicConfig{}, leaving, 9.9);
  ASSERT_EQ(cut.contacts().size(), 10u);
  ASSERT_EQ(cut.contacts()[0].fn, 0.0);  // (0, 1) first in (i, j) order
  EXPECT_FALSE(load_bearing(cut, 2).percolates);
  EXPECT_EQ(load_bearing(cut, 2).n_rattlers, 10);
}

TEST(LoadBearing, ALoopAcrossTheBoundaryThatDoesNotWindDoesNotPercolate) {
  // A hexagon of 6 unit grains (side = circumradius = 0.99: neighbours overlap by 0.01, the
  // others are 1.71 apart) centred on the corner of a 10 x 10 box, so that its grains sit in
  // all four corners and its bonds cross both boundaries; but it does not wind around.
  Particles p;
  for (int k = 0; k < 6; ++k) {
    const double a = std::numbers::pi / 3 * k + 0.1;
    p.add(0.99 * std::cos(a), 0.99 * std::sin(a), 0.5, kUnitDensity);  // wrapped by the world
  }
  const PeriodicWorld hexagon(PeriodicConfig{}, p, 10.0);
  ASSERT_EQ(hexagon.contacts().size(), 6u);
  const Backbone b = load_bearing(hexagon, 2);
  EXPECT_EQ(b.n_rattlers, 0);  // a closed loop: every grain keeps 2 contacts
  EXPECT_DOUBLE_EQ(b.z, 2.0);
  EXPECT_FALSE(b.percolates);
  // The full lattice wraps both ways and percolates.
  const PeriodicWorld lattice(PeriodicConfig{}, square_lattice(6), 0.99 * 6);
  EXPECT_TRUE(load_bearing(lattice, 3).percolates);
  EXPECT_DOUBLE_EQ(load_bearing(lattice, 3).z, 4.0);
}

}  // namespace
}  // namespace gn::dem
