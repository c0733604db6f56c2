// Restitution coefficient and contact duration of binary collisions (grain-grain and each of the
// three walls) against the analytic damped oscillator with the normal force clipped at F_n >= 0.
//
// Analytic solution. During a head-on collision the overlap x obeys
//   m_eff x'' = -(kn x + gamma_n x'),   x(0) = 0, x'(0) = v0 > 0,
// with m_eff = m/2 for two equal grains and m_eff = m against a wall (infinite mass). With
// beta = gamma_n / (2 m_eff), w0^2 = kn / m_eff, w_d = sqrt(w0^2 - beta^2):
//   x(t) = (v0 / w_d) e^{-beta t} sin(w_d t),
//   x'(t) = v0 e^{-beta t} (cos(w_d t) - (beta / w_d) sin(w_d t)).
// The force kn x + gamma_n x' starts at gamma_n v0 > 0 and first vanishes at t* with
//   tan(w_d t*) = -2 beta w_d / (w_d^2 - beta^2) = -tan(2 phi),  phi = atan(beta / w_d),
// i.e. t* = (pi - 2 phi) / w_d. There
//   x'(t*) = v0 e^{-beta t*} (-cos 2phi - tan(phi) sin 2phi) = -v0 e^{-beta t*},
// so the clipped restitution coefficient is e = exp(-beta t*). After t* the force stays 0
// (x decreases while x' is constant, so kn x + gamma_n x' < 0): the grains coast apart and the
// overlap ends at t* + x(t*) / |x'(t*)| = t* + gamma_n / kn (since kn x(t*) = -gamma_n x'(t*)).
// Without clipping one would get e = exp(-beta pi / w_d) and a duration pi / w_d instead.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "gn/dem/world.hpp"
#include "test_support.hpp"

namespace gn::dem {
namespace {

using test::kM;
using test::kR;

struct Oscillator {
  double beta, wd;
  double e;            ///< clipped restitution coefficient
  double t_star;       ///< time at which the clipped force vanishes
  double duration;     ///< time with overlap > 0
  double e_unclipped;  ///< exp(-beta pi / w_d)
};

Oscillator clipped_oscillator(double m_eff, const ContactParams& p) {
  Oscillator o{};
  o.beta = p.gamma_n / (2.0 * m_eff);
  o.wd = std::sqrt(p.kn / m_eff - o.beta * o.beta);
  const double phi = std::atan(o.beta / o.wd);
  o.t_star = (std::numbers::pi - 2.0 * phi) / o.wd;
  o.e = std::exp(-o.beta * o.t_star);
  o.duration = o.t_star + p.gamma_n / p.kn;
  o.e_unclipped = std::exp(-o.beta * std::numbers::pi / o.wd);
  return o;
}

// An independent check of the closed form: RK4 of the clipped oscillator (test_support.hpp) with
// h = 1e-7 (1e5 steps per collision) and no gravity.
TEST(Restitution, ClosedFormAgreesWithDirectIntegrationOfTheClippedOscillator) {
  const ContactParams p;
  for (const double m_eff : {0.5 * kM, kM}) {
    const Oscillator o = clipped_oscillator(m_eff, p);
    const test::OscillatorRun r = test::integrate_clipped_oscillator(m_eff, p, 1.0, 0.0);
    // RK4 with h = 1e-7 = 3e-5 / w_d: the kink of the clipped force at t* limits it to O(h)
    // locally there, i.e. ~ (w_d h) ~ 3e-5 relative at worst; duration is resolved to h.
    EXPECT_NEAR(r.v_out, o.e, 1e-4 * o.e) << "m_eff = " << m_eff;
    EXPECT_NEAR(r.duration, o.duration, 2e-7) << "m_eff = " << m_eff;
  }
  // Paper values, worked by hand as a sanity check of the formula: grain-grain beta = 300,
  // w_d = sqrt(2e5 - 9e4) = 331.66, e = 0.2206; wall beta = 150, w_d = 278.39, e = 0.3134.
  EXPECT_NEAR(clipped_oscillator(0.5, p).e, 0.2206, 1e-4);
  EXPECT_NEAR(clipped_oscillator(1.0, p).e, 0.3134, 1e-4);
}

enum class Partner { Grain, Floor, Left, Right };

struct Measured {
  double e;         ///< -v_out / v_in along the normal
  double duration;  ///< steps with a live contact, times dt
  double momentum;  ///< total x-momentum after (grain-grain only)
  double spin;      ///< largest |omega| after
};

// Head-on collision at normal speed v0 with gravity switched off (WorldConfig.gravity = 0 is
// allowed: the force loop just adds -0 m), so gravity does not bias e. The grains start a gap
// (0.01 + phase dt) v0 apart, so `phase` sets where inside a step the contact begins.
Measured collide(Partner partner, double dt, double phase, double v0 = 1.0) {
  WorldConfig c = test::paper_config(20.0, 0.0);
  c.dt = dt;
  const double gap = (0.01 + phase * dt) * v0;
  Particles p;
  switch (partner) {
    case Partner::Grain:
      p = test::one_grain(5.0, 5.0, 0.5 * v0);
      p.add(5.0 + 2.0 * kR + gap, 5.0, kR, kUnitDensity);
      p.vx[1] = -0.5 * v0;
      break;
    case Partner::Floor:
      p = test::one_grain(5.0, kR + gap, 0.0, -v0);
      break;
    case Partner::Left:
      p = test::one_grain(kR + gap, 5.0, -v0);
      break;
    case Partner::Right:
      p = test::one_grain(c.width - kR - gap, 5.0, v0);
      break;
  }
  World w(c, p);
  int touching = 0;
  bool ended = false;
  const auto max_steps = static_cast<int>(0.1 / dt);
  for (int s = 0; s < max_steps && !ended; ++s) {
    w.step(BoxState{});
    const bool live = !w.contacts().empty();
    touching += live ? 1 : 0;
    ended = touching > 0 && !live;
  }
  EXPECT_TRUE(ended) << "the collision did not end";
  const Particles& q = w.particles();
  Measured m{};
  switch (partner) {
    case Partner::Grain:
      m.e = (q.vx[1] - q.vx[0]) / v0;
      m.momentum = q.vx[0] + q.vx[1];
      break;
    case Partner::Floor:
      m.e = q.vy[0] / v0;
      break;
    case Partner::Left:
      m.e = q.vx[0] / v0;
      break;
    case Partner::Right:
      m.e = -q.vx[0] / v0;
      break;
  }
  m.duration = touching * dt;
  for (const double om : q.omega) m.spin = std::fmax(m.spin, std::fabs(om));
  return m;
}

// Tolerance from the time discretisation. The kick-drift-kick scheme is second order for
// position-dependent forces but only first order for the dashpot: the damping force is
// evaluated with the half-step velocity, and it jumps from 0 to gamma_n v0 when the contact
// opens at a point inside a step. Both give a relative error of e of order beta dt
// (beta dt = 0.03 grain-grain, 0.015 wall at dt = 1e-4); over all entry phases it stays within
// 2 beta dt (scanned: grain-grain -4.4% .. +1.4%, wall -2.0% .. +0.8% at dt = 1e-4, and ten times
// less at dt = 1e-5, i.e. first-order convergence). The duration is counted in whole steps
// (+-1 step at each end) plus the same O(beta dt) relative error.
double e_tolerance(const Oscillator& o, double dt) { return 2.0 * o.beta * dt * o.e; }
double duration_tolerance(const Oscillator& o, double dt) {
  return 2.0 * dt + 2.0 * o.beta * dt * o.duration;
}

void expect_matches(Partner partner, double m_eff, double dt) {
  const Oscillator o = clipped_oscillator(m_eff, ContactParams{});
  const double tol_e = e_tolerance(o, dt), tol_t = duration_tolerance(o, dt);
  // The test discriminates: the unclipped answer is far outside the tolerance.
  ASSERT_GT(std::fabs(o.e - o.e_unclipped), 5.0 * tol_e);
  for (const double phase : {0.1, 0.45, 0.8}) {
    const Measured m = collide(partner, dt, phase);
    EXPECT_NEAR(m.e, o.e, tol_e) << "dt " << dt << " phase " << phase;
    EXPECT_NEAR(m.duration, o.duration, tol_t) << "dt " << dt << " phase " << phase;
    // Head-on, no tangential velocity: no spin may appear (exactly: vt = 0, so ft = 0).
    EXPECT_EQ(m.spin, 0.0);
  }
}

TEST(Restitution, GrainGrainMatchesClippedOscillatorWithHalfMass) {
  expect_matches(Partner::Grain, 0.5 * kM, 1e-4);
}

TEST(Restitution, GrainGrainConvergesAtFirstOrderInDt) {
  expect_matches(Partner::Grain, 0.5 * kM, 1e-5);
}

TEST(Restitution, FloorMatchesClippedOscillatorWithFullMass) {
  expect_matches(Partner::Floor, kM, 1e-4);
  expect_matches(Partner::Floor, kM, 1e-5);
}

TEST(Restitution, SideWallsMatchClippedOscillatorWithFullMass) {
  expect_matches(Partner::Left, kM, 1e-4);
  expect_matches(Partner::Right, kM, 1e-4);
}

TEST(Restitution, ClippedDurationDiffersFromUnclippedHalfPeriod) {
  // At dt = 1e-5 the duration tolerance (~5e-5) is far below the gap between the clipped
  // duration t* + gamma_n/kn and the unclipped pi / w_d (5.5e-4 wall, 1.4e-3 grain-grain).
  for (const auto& [partner, m_eff] :
       {std::pair{Partner::Floor, kM}, std::pair{Partner::Grain, 0.5 * kM}}) {
    const Oscillator o = clipped_oscillator(m_eff, ContactParams{});
    const Measured m = collide(partner, 1e-5, 0.3);
    const double unclipped = std::numbers::pi / o.wd;
    EXPECT_GT(std::fabs(m.duration - unclipped), 5.0 * duration_tolerance(o, 1e-5));
  }
}

TEST(Restitution, GrainGrainConservesMomentum) {
  // Equal and opposite pair forces: the total momentum (0 initially) stays 0 up to rounding of
  // velocities of order 1 (a few ulp over ~100 steps).
  const Measured m = collide(Partner::Grain, 1e-4, 0.45);
  EXPECT_NEAR(m.momentum, 0.0, 1e-14);
}

TEST(Restitution, IndependentOfImpactSpeedForALinearLaw) {
  // The linear spring-dashpot has no velocity scale, so e and the duration do not depend on
  // v0. Same tolerances as above (they are relative to v0).
  const Oscillator o = clipped_oscillator(kM, ContactParams{});
  for (const double v0 : {0.1, 3.0}) {
    const Measured m = collide(Partner::Floor, 1e-4, 0.45, v0);
    EXPECT_NEAR(m.e, o.e, e_tolerance(o, 1e-4)) << "v0 " << v0;
    EXPECT_NEAR(m.duration, o.duration, duration_tolerance(o, 1e-4)) << "v0 " << v0;
  }
}

}  // namespace
}  // namespace gn::dem
