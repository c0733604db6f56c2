// A grain on the floor under gravity: static overlap, force balance, and energy decay of a drop.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "gn/dem/world.hpp"
#include "test_support.hpp"

namespace gn::dem {
namespace {

using test::kR;

// Settles a grain of radius r released touching the floor (overlap 0, at rest) for one time
// unit. The vertical motion is the floor oscillator with beta = gamma_n / (2 m) >= 150 (m <= 1),
// so after t = 1 the initial deviation (m g / kn) has decayed by e^{-150}: what remains is
// the fixed point of the discrete map.
World settle(double radius, double gravity) {
  Particles p;
  p.add(3.0, radius, radius, kUnitDensity);
  World w(test::paper_config(13.39, gravity), p);
  for (int s = 0; s < 10000; ++s) w.step(BoxState{});
  return w;
}

TEST(Floor, RestingGrainSettlesToOverlapMgOverKn) {
  const ContactParams cp;
  for (const auto& [radius, gravity] :
       {std::pair{kR, 1.0}, std::pair{0.3, 1.0}, std::pair{kR, 2.5}}) {
    const World w = settle(radius, gravity);
    const Particles& p = w.particles();
    const double m = kUnitDensity * std::numbers::pi * radius * radius;
    const double expected = m * gravity / cp.kn;  // kn delta = m g
    const double overlap = radius - p.y[0];
    // Rounding only: y ~ 0.5 carries an absolute error of a few ulp (1e-16), i.e. 1e-11 of the
    // 1e-5 overlap; 1e-8 relative leaves room and would still catch a 1e-3 relative mistake
    // (e.g. a lost factor in the force, or the overlap measured from the wrong side).
    EXPECT_NEAR(overlap, expected, 1e-8 * expected) << "r " << radius << " g " << gravity;
    // Net force: weight balanced by kn delta, so |fy| <= kn * (overlap error) = 1e-8 m g.
    EXPECT_NEAR(p.fy[0], 0.0, 1e-8 * m * gravity);
    // Nothing tangential: vx = omega = 0 stay exactly 0, so ft = 0 and no torque.
    EXPECT_EQ(p.fx[0], 0.0);
    EXPECT_EQ(p.torque[0], 0.0);
    EXPECT_EQ(p.vx[0], 0.0);
    EXPECT_NEAR(p.vy[0], 0.0, 1e-12);
    // The floor contact reports the same force, and its point in the middle of the overlap.
    const auto cs = w.contacts();
    ASSERT_EQ(cs.size(), 1u);
    EXPECT_EQ(cs[0].i, 0);
    EXPECT_EQ(cs[0].j, test::code(Wall::Floor));
    EXPECT_NEAR(cs[0].fn, m * gravity, 1e-8 * m * gravity);
    EXPECT_EQ(cs[0].ft, 0.0);
    EXPECT_NEAR(cs[0].cy, -0.5 * expected, 1e-8 * expected);
    EXPECT_EQ(cs[0].cx, p.x[0]);
  }
}

TEST(Floor, RestingGrainOnMovedFloorSettlesRelativeToIt) {
  // The floor is at y = box.y: with the box held at y = 0.25 the grain rests at 0.25 + R - mg/kn.
  Particles p = test::one_grain(3.0, 0.25 + kR);
  World w(test::paper_config(), p, BoxState{0.25, 0.0});
  for (int s = 0; s < 10000; ++s) w.step(BoxState{0.25, 0.0});
  EXPECT_NEAR(w.particles().y[0], 0.25 + kR - 1e-5, 1e-12);  // rounding, as above
}

// Total energy: kinetic (translation + rotation) + gravitational + elastic energy of the floor
// spring, 1/2 kn delta^2 while overlapping.
double energy(const World& w) {
  const Particles& p = w.particles();
  const double m = 1.0 / p.inv_mass[0];
  const double delta = std::max(0.0, p.r[0] - (p.y[0] - w.box().y));
  return w.kinetic_energy() + m * w.config().gravity * p.y[0] +
         0.5 * w.config().contact.kn * delta * delta;
}

TEST(Floor, DroppedGrainEnergyNeverIncreases) {
  // Continuous time: dE/dt = v (F_n - kn delta), which is -gamma_n v^2 while F_n > 0 and
  // -kn delta v < 0 while clipped (separating with overlap left): E never increases.
  // Discrete time: velocity Verlet is exact for the constant force of free flight (E conserved
  // to rounding, checked), and on the contact oscillator of frequency w0 = sqrt(kn/m) it
  // conserves a shadow energy from which the true energy departs by at most (w0 dt)^2 / 4 of the
  // energy in the spring (2.5e-4 for w0 dt = 0.0316); the spring holds at most the impact
  // energy m g h. So the per-step increase and the overshoot above E0 are bounded by
  // eps = (w0 dt)^2 / 4 * m g h.
  const double h = 1.0;  // drop height of the bottom of the grain above the floor
  World w(test::paper_config(), test::one_grain(3.0, kR + h));
  const double e0 = energy(w);
  const double w0dt = std::sqrt(w.config().contact.kn) * w.config().dt;
  const double eps = 0.25 * w0dt * w0dt * 1.0 * 1.0 * h;
  double prev = e0, max_e = e0, max_rise = 0.0, flight_drift = 0.0;
  bool touched = false;
  for (int s = 0; s < 30000; ++s) {
    w.step(BoxState{});
    const double e = energy(w);
    touched = touched || !w.contacts().empty();
    if (!touched) flight_drift = std::max(flight_drift, std::fabs(e - e0));
    max_rise = std::max(max_rise, e - prev);
    max_e = std::max(max_e, e);
    prev = e;
  }
  ASSERT_TRUE(touched);
  // Rounding: y ~ 1.5 has an ulp of 2.2e-16 and each of the ~1.4e4 steps of the fall rounds it
  // (and v); a linear worst case gives ~1.4e4 * 2.2e-16 * 3 = 1e-11.
  EXPECT_LT(flight_drift, 1e-11);
  EXPECT_LT(max_rise, eps);
  EXPECT_LT(max_e - e0, eps);
  // At rest after 3 time units (bounces: e = 0.31 each, the flights sum to ~0.6): the energy
  // left is that of the static state, m g (R - delta) + kn delta^2 / 2 with delta = m g / kn,
  // and all of m g h has been dissipated (to rounding).
  const double delta = 1e-5;
  EXPECT_NEAR(energy(w), kR - delta + 0.5 * 1e5 * delta * delta, 1e-10);
}

TEST(Floor, BounceHeightsFollowTheClippedOscillatorWithGravity) {
  // Apex heights of the first two bounces of a grain dropped from h0 = 1. Reference: each
  // impact at v = sqrt(2 g h) is the clipped floor oscillator *with* gravity (which lowers e by
  // ~ g t_c / v: 2% at the second impact), integrated by RK4, and h_{k+1} = v_out^2 / (2 g).
  // Tolerance: the step error of e is within 2 beta dt (restitution_test, scanned over entry
  // phases), so 4 beta dt on e^2 = h_{k+1}/h_k. Run at dt = 1e-5 (beta = 150: 0.6%) rather than
  // the paper's 1e-4 (6%, as large as the gravity effect itself), so that the check below can
  // tell the gravity-corrected reference from the zero-gravity one.
  WorldConfig config = test::paper_config();
  config.dt = 1e-5;
  World w(config, test::one_grain(3.0, kR + 1.0));
  std::vector<double> apex;
  double prev_vy = 0.0;
  for (int s = 0; s < 400000 && apex.size() < 2; ++s) {
    w.step(BoxState{});
    const double vy = w.particles().vy[0];
    if (prev_vy > 0.0 && vy <= 0.0) apex.push_back(w.particles().y[0] - kR);
    prev_vy = vy;
  }
  ASSERT_EQ(apex.size(), 2u);
  const ContactParams cp;
  const double tol = 4.0 * 150.0 * config.dt;
  double h = 1.0;
  for (const double measured : apex) {
    const double v_out = test::integrate_clipped_oscillator(1.0, cp, std::sqrt(2.0 * h), 1.0).v_out;
    const double expected = 0.5 * v_out * v_out;
    EXPECT_NEAR(measured / h, expected / h, tol * expected / h);
    h = expected;
  }
  // The gravity correction is resolved: at the second impact the zero-gravity e^2 is off by
  // more than three tolerances (so this reference, not e^2 = 0.0982, is the right one).
  const double e0 = 0.31343691708208593;
  EXPECT_GT(std::fabs(apex[1] / apex[0] - e0 * e0), 3.0 * tol * e0 * e0);
}

}  // namespace
}  // namespace gn::dem
