// PeriodicWorld: a contact through the periodic boundary acts as the same contact inside the box
// (and as in the walled World), momentum is conserved without drag, the live contacts are
// exactly the overlaps while the box shrinks and grows, set_side maps affinely, and the stress
// tensor matches a recomputation from the contact records and, on a square lattice, the
// analytic value (compression positive).
#include "gn/dem/periodic_world.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <utility>
#include <vector>

#include "gn/core/rng.hpp"
#include "gn/dem/compression.hpp"
#include "gn/dem/world.hpp"
#include "test_support.hpp"

namespace gn::dem {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

/// Minimum-image vector r_i - r_j found by trying the nine images (independent of the library's
/// shift arithmetic).
std::pair<double, double> nearest_image(const Particles& p, std::size_t i, std::size_t j,
                                        double side) {
  double best_x = 0.0, best_y = 0.0, best = std::numeric_limits<double>::infinity();
  for (int a = -1; a <= 1; ++a)
    for (int b = -1; b <= 1; ++b) {
      const double dx = p.x[i] - (p.x[j] + a * side), dy = p.y[i] - (p.y[j] + b * side);
      if (dx * dx + dy * dy < best) {
        best = dx * dx + dy * dy;
        best_x = dx;
        best_y = dy;
      }
    }
  return {best_x, best_y};
}

/// Two unit grains, i at (x0, y0) and j at (x0, y0) + (0.75, 0.625) (all dyadic, so every
/// difference below is exact), overlapping by 1 - |(0.75, 0.625)| = 0.0237; approaching,
/// sliding and spinning: the spring grows and the contact slides part of the time.
Particles two_grains(double x0, double y0, double x1, double y1) {
  Particles p;
  p.add(x0, y0, 0.5, kUnitDensity);
  p.add(x1, y1, 0.5, kUnitDensity);
  p.vx = {0.5, -0.25};
  p.vy = {0.125, 0.25};
  p.omega = {3.0, -1.0};
  return p;
}

// Box of side 16: the interior pair at (8.75, 8.75), (9.5, 9.375); the same relative vector
// through the corner with i at (15.75, 15.75) and j at (0.5, 0.375): r_j - r_i =
// (-15.25, -15.375) + 16 = (0.75, 0.625) exactly. The contact point (r_i + ~0.49 (r_j - r_i))
// lies outside [0, 16)^2 and must be wrapped.
constexpr double kSide = 16.0;

TEST(PeriodicContact, ThroughTheCornerGivesTheInteriorForceExactly) {
  PeriodicConfig config;
  const PeriodicWorld inside(config, two_grains(8.75, 8.75, 9.5, 9.375), kSide);
  const PeriodicWorld across(config, two_grains(15.75, 15.75, 0.5, 0.375), kSide);
  // The walled world far from its walls, without gravity: the tapsim force of the same pair.
  WorldConfig open;
  open.gravity = 0.0;
  open.width = 30.0;
  const World walled(open, two_grains(8.75, 8.75, 9.5, 9.375));

  // The force by hand: n from j to i, t = (-n_y, n_x); v_n, v_t as in docs/model.md. The periodic
  // world evaluates the initial state without advancing the spring (no time has passed), so
  // xi = 0 and F_t = -gamma_s v_t, capped at mu F_n.
  const ContactParams c;
  const double lx = -0.75, ly = -0.625, d = std::sqrt(lx * lx + ly * ly);
  const double nx = lx / d, ny = ly / d;
  const double dvx = 0.75, dvy = -0.125;
  const double vn = dvx * nx + dvy * ny;
  const double vt = -dvx * ny + dvy * nx - (0.5 * 3.0 + 0.5 * -1.0);
  const double fn = c.kn * (1.0 - d) - c.gamma_n * vn;
  const double ft = std::clamp(-c.gamma_s * vt, -c.mu * fn, c.mu * fn);
  ASSERT_GT(fn, 0.0);
  ASSERT_NE(ft, 0.0);

  for (const PeriodicWorld* w : {&inside, &across}) {
    const auto cs = w->contacts();
    ASSERT_EQ(cs.size(), 1u);
    // Same expressions as the law, so equal to rounding; 1e-12 relative is a few ulps.
    EXPECT_NEAR(cs[0].fn, fn, 1e-12 * fn);
    EXPECT_NEAR(cs[0].ft, ft, 1e-12 * std::fabs(fn));
    EXPECT_GE(cs[0].cx, 0.0);
    EXPECT_LT(cs[0].cx, kSide);
    EXPECT_GE(cs[0].cy, 0.0);
    EXPECT_LT(cs[0].cy, kSide);
  }
  // Bit for bit: the separation through the corner is the interior one exactly.
  const Particles &a = inside.particles(), &b = across.particles();
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(a.fx[k], b.fx[k]);
    EXPECT_EQ(a.fy[k], b.fy[k]);
    EXPECT_EQ(a.torque[k], b.torque[k]);
  }
  // The contact point: the interior one moved by (7, 7) with the pair, wrapped into the box.
  const ContactRecord ci = inside.contacts()[0], cb = across.contacts()[0];
  EXPECT_NEAR(cb.cx, std::fmod(ci.cx + 7.0, kSide), 1e-13);
  EXPECT_NEAR(cb.cy, std::fmod(ci.cy + 7.0, kSide), 1e-13);
  EXPECT_LT(cb.cx, 1.0);  // it was wrapped: r_i + 0.49 (0.75, 0.625) is beyond 16
  // The walled World evaluates its first force with the spring advanced by one step
  // (xi = v_t dt), so only F_n is the same there.
  EXPECT_EQ(walled.contacts()[0].fn, inside.contacts()[0].fn);
}

TEST(PeriodicContact, ThroughTheCornerEvolvesAsInTheInterior) {
  PeriodicConfig config;
  PeriodicWorld inside(config, two_grains(8.75, 8.75, 9.5, 9.375), kSide);
  PeriodicWorld across(config, two_grains(15.75, 15.75, 0.5, 0.375), kSide);
  // After the first drift the positions round differently (grain j sits near 9 in one box and
  // near 0.5 in the other): each step adds at most an ulp of 16 (3.6e-15) to the difference
  // of the separations; over the ~150 steps of the contact that is < 1e-12 d, so F_n differs
  // by < k_n 1e-12 = 1e-7 and the spring xi (~v_t t < 1e-2) by < 1e-12 plus the force
  // difference times dt / k_s. Tolerances: 1e-10 d, 1e-5 mg, 1e-10 d (100x those bounds).
  int touching_steps = 0, sliding_steps = 0;
  for (int s = 0; s < 400; ++s) {
    inside.step();
    across.step();
    const auto ci = inside.contacts(), cb = across.contacts();
    ASSERT_EQ(ci.size(), cb.size()) << "step " << s;
    if (ci.empty()) continue;
    ++touching_steps;
    sliding_steps += std::fabs(ci[0].ft) >= config.contact.mu * ci[0].fn * (1 - 1e-12) ? 1 : 0;
    EXPECT_NEAR(cb[0].fn, ci[0].fn, 1e-5);
    EXPECT_NEAR(cb[0].ft, ci[0].ft, 1e-5);
    EXPECT_NEAR(cb[0].xi, ci[0].xi, 1e-10);
    const auto li = nearest_image(inside.particles(), 0, 1, kSide);
    const auto lb = nearest_image(across.particles(), 0, 1, kSide);
    EXPECT_NEAR(lb.first, li.first, 1e-10);
    EXPECT_NEAR(lb.second, li.second, 1e-10);
  }
  EXPECT_GT(touching_steps, 20);  // the contact lived for a while and then ended
  EXPECT_LT(touching_steps, 400);
  EXPECT_GT(sliding_steps, 0);  // both regimes of the spring were exercised
  EXPECT_LT(sliding_steps, touching_steps);
}

/// A dense random packing: 256 bidisperse grains compressed fast to phi = 0.75 (not the
/// subject here; below jamming for either mu), then given random velocities ~1 and spins.
PeriodicWorld hot_packing(const ContactParams& law) {
  PeriodicConfig config;
  config.contact = law;
  PeriodicWorld world = test::dilute_periodic(256, 3, config);
  change_phi(world, 0.75, 0.1);
  Particles p = world.particles();
  Rng rng(8);
  for (std::size_t k = 0; k < p.size(); ++k) {
    p.vx[k] = rng.uniform(-1.0, 1.0);
    p.vy[k] = rng.uniform(-1.0, 1.0);
    p.omega[k] = rng.uniform(-2.0, 2.0);
  }
  return PeriodicWorld(config, p, world.side());
}

/// The paper's law without damping: collisions are elastic (friction still dissipates when
/// contacts slide), so a dense gas keeps colliding for the whole run. With the paper's
/// damping (restitution 0.06) it cools within ~2000 steps.
ContactParams elastic_law() {
  ContactParams c;
  c.gamma_n = 0.0;
  c.gamma_s = 0.0;
  return c;
}

TEST(PeriodicWorld, ConservesMomentumWithoutDrag) {
  for (const ContactParams& law : {ContactParams{}, elastic_law()}) {
    PeriodicWorld world = hot_packing(law);
    const Vec2 p0 = world.momentum();
    // Rounding bound, accumulated along the run. Per step and grain, each of the two kicks
    // v += (dt/2) F/m rounds three times (|error| <= eps (|m v| + 2 (dt/2)|F|)), and m (1/m)
    // differs from 1 by an ulp; the forces of a pair cancel exactly in value but each grain's
    // force sum rounds once per term (<= eps n_i sum_c |F_c|). With n_i <= 8 contacts this
    // is at most 4 eps (sum |m v| + dt sum |F_i|) + 8 eps dt sum_c 2 |F_c| per step and axis.
    double bound = 0.0, mv0 = 0.0;
    std::set<std::pair<int, int>> seen;
    for (int s = 0; s < 20000; ++s) {
      world.step();
      const Particles& p = world.particles();
      double mv = 0.0, f = 0.0, fc = 0.0;
      for (std::size_t k = 0; k < p.size(); ++k) {
        mv += (std::fabs(p.vx[k]) + std::fabs(p.vy[k])) / p.inv_mass[k];
        f += std::fabs(p.fx[k]) + std::fabs(p.fy[k]);
      }
      for (const ContactRecord& c : world.contacts()) {
        fc += std::fabs(c.fn) + std::fabs(c.ft);
        seen.emplace(c.i, c.j);
      }
      if (s == 0) mv0 = mv;
      bound += 4.0 * kEps * (mv + world.config().dt * f) + 16.0 * kEps * world.config().dt * fc;
    }
    const Vec2 drift = world.momentum() - p0;
    EXPECT_LE(std::fabs(drift.x()), bound) << "gamma_n " << law.gamma_n;
    EXPECT_LE(std::fabs(drift.y()), bound) << "gamma_n " << law.gamma_n;
    // Not vacuous: the bound is tiny against the momenta involved (sum |m v| ~ 300), and the
    // grains collided: many more distinct contacts over the run than grains.
    EXPECT_LT(bound, 1e-10 * mv0);
    EXPECT_GT(seen.size(), 2 * world.particles().size());
  }
}

// Live contacts vs an independent overlap test (nine images), while the box is compressed
// and decompressed fast: at rate 1 the box shrinks by 1e-4 per step, so pairs 1.5 d apart
// close in by the skin's half (0.01 for skin 0.02) in ~70 steps. The list must be rebuilt
// for the box's shrinking, not only for the grains' own motion.
TEST(PeriodicWorld, ContactsAreExactlyTheOverlapsWhileTheBoxChanges) {
  for (const double skin : {0.02, 0.1}) {
    PeriodicConfig config;
    config.skin = skin;
    PeriodicWorld world = test::dilute_periodic(200, 5, config);
    std::size_t checked = 0;
    const double rate_dt = 1.0 * config.dt;
    // 3200 steps in (phi 0.45 -> 0.45 (1 - 1e-4)^-6400 = 0.85), then 1600 out (-> 0.62).
    for (int s = 1; s <= 4800; ++s) {
      const double factor = s <= 3200 ? 1.0 - rate_dt : 1.0 + rate_dt;
      world.step(world.side() * factor);
      if (s % 50 != 0) continue;
      const Particles& p = world.particles();
      std::set<std::pair<std::int32_t, std::int32_t>> expected, live;
      for (std::size_t i = 0; i < p.size(); ++i)
        for (std::size_t j = i + 1; j < p.size(); ++j) {
          const auto [dx, dy] = nearest_image(p, i, j, world.side());
          const double reach = p.r[i] + p.r[j];
          if (dx * dx + dy * dy < reach * reach)
            expected.emplace(static_cast<std::int32_t>(i), static_cast<std::int32_t>(j));
        }
      for (const ContactRecord& c : world.contacts()) live.emplace(c.i, c.j);
      EXPECT_EQ(live, expected) << "skin " << skin << " step " << s;
      checked += live.size();
      for (std::size_t k = 0; k < p.size(); ++k) {
        ASSERT_GE(p.x[k], 0.0);
        ASSERT_LT(p.x[k], world.side());
        ASSERT_GE(p.y[k], 0.0);
        ASSERT_LT(p.y[k], world.side());
      }
    }
    EXPECT_GT(checked, 2000u);  // the packing did get dense: the comparison was not vacuous
  }
}

TEST(PeriodicWorld, SetSideMapsAffinelyAndRecomputesTheForces) {
  PeriodicConfig config;
  config.contact.mu = 0.0;  // frictionless: no spring history, so a fresh world must agree
  PeriodicWorld world = test::dilute_periodic(128, 9, config);
  change_phi(world, 0.84, 0.1);
  const Particles before = world.particles();
  const double l0 = world.side(), l1 = 0.99 * l0;
  world.set_side(l1);
  const Particles& after = world.particles();
  const double scale = l1 / l0;
  for (std::size_t k = 0; k < before.size(); ++k) {
    // x scale is exact up to one rounding (and no wrap is needed when shrinking).
    EXPECT_NEAR(after.x[k], before.x[k] * scale, 2 * kEps * l0);
    EXPECT_NEAR(after.y[k], before.y[k] * scale, 2 * kEps * l0);
    EXPECT_EQ(after.vx[k], before.vx[k]);  // peculiar velocities unchanged
    EXPECT_EQ(after.omega[k], before.omega[k]);
  }
  EXPECT_NEAR(world.phi(), 0.84 / (scale * scale), 1e-13);
  // The forces are those of the new state: a world built from it computes the same bits.
  Particles mapped = after;
  const PeriodicWorld fresh(config, mapped, l1);
  EXPECT_EQ(fresh.particles().fx, after.fx);
  EXPECT_EQ(fresh.particles().fy, after.fy);
  EXPECT_GT(world.contacts().size(), before.size());  // compressed 2 %: many contacts
}

TEST(PeriodicWorld, StressMatchesARecomputationFromTheContacts) {
  PeriodicWorld world = hot_packing(ContactParams{});
  for (int s = 0; s < 500; ++s) world.step();  // frictional contacts with springs and sliding
  const Particles& p = world.particles();
  const double side = world.side();
  double xx = 0.0, xy = 0.0, yx = 0.0, yy = 0.0;
  const auto contacts = world.contacts();
  ASSERT_GT(contacts.size(), 100u);
  for (const ContactRecord& c : contacts) {
    const auto [lx, ly] =
        nearest_image(p, static_cast<std::size_t>(c.i), static_cast<std::size_t>(c.j), side);
    const double d = std::hypot(lx, ly);
    const double nx = lx / d, ny = ly / d;
    const double fx = c.fn * nx - c.ft * ny, fy = c.fn * ny + c.ft * nx;  // F = fn n + ft t
    xx += lx * fx;
    xy += lx * fy;
    yx += ly * fx;
    yy += ly * fy;
  }
  const double area = side * side;
  const Stress st = world.stress();
  // Same sums in the same order up to the division and hypot: a few ulps of the largest term;
  // 1e-12 of the trace is far above that and far below any real discrepancy.
  const double tol = 1e-12 * (std::fabs(xx) + std::fabs(yy)) / area;
  EXPECT_NEAR(st.xx, xx / area, tol);
  EXPECT_NEAR(st.xy, xy / area, tol);
  EXPECT_NEAR(st.yx, yx / area, tol);
  EXPECT_NEAR(st.yy, yy / area, tol);
  EXPECT_NEAR(st.pressure(), 0.5 * (xx + yy) / area, tol);
  EXPECT_GT(st.pressure(), 0.0);  // repulsive contacts
}

TEST(PeriodicWorld, SquareLatticePressureIsTheAnalyticValue) {
  // An n x n square lattice of disks of diameter d at spacing s < d in a periodic box of side
  // n s, at rest: every grain has four contacts of overlap delta = d - s, each carrying
  // F_n = kn delta (no damping at rest, no tangential spring yet). Per grain, two contacts
  // (one along x, one along y), each with |l| = s: sigma_xx = sigma_yy = N s kn delta / (n s)^2,
  // so P = kn delta (d - delta) / s^2 (positive under compression) and sigma_xy = sigma_yx = 0
  // (every l is along x or y with the force along it). This is the pressure compress stores.
  const ContactParams cp;
  for (const auto& [d, s] : {std::pair{1.0, 0.98}, {1.0, 0.9}, {1.4, 1.39}}) {
    const int n = 5;
    Particles p;
    for (int k = 0; k < n * n; ++k)
      p.add((k % n + 0.5) * s, (k / n + 0.5) * s, 0.5 * d, kUnitDensity);
    PeriodicConfig config;
    config.contact = cp;
    const PeriodicWorld world(config, p, n * s);
    ASSERT_EQ(world.contacts().size(), 2u * n * n) << "s " << s;
    const double delta = d - s;
    const double expected = cp.kn * delta * (d - delta) / (s * s);
    const Stress st = world.stress();
    // Rounding only: delta = d - |l| loses ~1e-16 / delta relative (1e-14 at delta = 0.01).
    EXPECT_NEAR(st.pressure(), expected, 1e-12 * expected) << "d " << d << " s " << s;
    EXPECT_NEAR(st.xx, expected, 1e-12 * expected) << "d " << d << " s " << s;
    EXPECT_NEAR(st.yy, expected, 1e-12 * expected) << "d " << d << " s " << s;
    EXPECT_EQ(st.xy, 0.0);
    EXPECT_EQ(st.yx, 0.0);
  }
}

}  // namespace
}  // namespace gn::dem
