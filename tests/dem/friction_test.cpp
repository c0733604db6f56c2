// Coulomb friction and rolling through the world: slide-to-roll transitions of a disk on the
// floor, the no-slip threshold of a pushed disk, spin against each wall.
//
// Sign conventions (docs/model.md, world.hpp). Floor: n = +y, t = (-n_y, n_x) = -x. The velocity
// of the grain's contact point (at -R n below the centre) is v + omega x (-R n) = v - R omega t,
// so vt = v.t - R omega = -vx - R omega; the friction force is ft t, i.e. Fx = -ft, and the
// torque is -R ft = R Fx. Hence, on a flat floor, Iω - m R vx is exactly invariant
// (d(Iω)/dt = R Fx = R d(m vx)/dt), whatever the normal force does: it is the angular
// momentum about the contact point. For the other walls the same argument gives
// Iω + m R vy (left wall, t = +y) and Iω - m R vy (right wall, t = -y).
//
// We cannot tilt gravity (WorldConfig.gravity is a scalar along -y), so there is no inclined
// plane; the sliding tests use initial velocities, and the sticking test pushes the disk with a
// constant horizontal force applied as an impulse F dt / m to vx after every step through
// mutable_particles(). That is a Lie splitting of a constant external force: the momentum it
// adds is exactly F per unit time, and for a constant force it changes nothing but where in
// the step the momentum enters (an O(dt) shift of the position, not of the velocity).
#include <gtest/gtest.h>

#include <cmath>

#include "gn/dem/world.hpp"
#include "test_support.hpp"

namespace gn::dem {
namespace {

using test::kI;
using test::kM;
using test::kR;

constexpr double kMu = 0.5;
constexpr double kG = 1.0;
constexpr double kDelta = kM * kG / 1.0e5;  // static floor overlap m g / kn

// A grain resting on the floor at its static overlap, so fn = m g from the first step.
World grain_on_floor(double vx, double omega) {
  return World(test::paper_config(), test::one_grain(3.0, kR - kDelta, vx, 0.0, omega));
}

// The floor contact of grain 0, or a record with i = -1 if there is none.
ContactRecord floor_contact(const World& w) {
  const auto cs = w.contacts();
  const ContactRecord* c = test::find_contact(cs, 0, test::code(Wall::Floor));
  return c ? *c : ContactRecord{-1, 0, 0.0, 0.0, 0.0, 0.0, 0.0};
}

// Tolerances of these tests. While sliding or rolling on the floor at the static overlap all
// forces are constant (fn = m g to the rounding of delta: 1e-16 / 1e-5 = 1e-11 relative), and
// velocity Verlet integrates constant forces exactly: what remains is rounding, ~1e-16 per
// operation over <= 3e4 steps, so 1e-9 is generous yet a million times below the effects.
constexpr double kTol = 1e-9;

TEST(Friction, SlidingDiskDeceleratesAtMuGThenRollsAtTwoThirds) {
  // Analytic: with v0 > 0, omega0 = 0 the contact point slips forward (vt = -v0 < 0), kinetic
  // friction mu m g acts backwards: vx = v0 - mu g t, omega = -(mu m g R / I) t = -2 mu g t / R.
  // Slip vx + R omega = v0 - 3 mu g t ends at t_s = v0 / (3 mu g), with vx = 2 v0 / 3.
  const double v0 = 1.5;
  const double t_s = v0 / (3.0 * kMu * kG);  // 1.0
  World w = grain_on_floor(v0, 0.0);
  const double dt = w.config().dt;
  const double L0 = kI * 0.0 - kM * kR * v0;
  double t_stick = -1.0;
  for (int s = 1; s <= 15000; ++s) {
    w.step(BoxState{});
    const Particles& p = w.particles();
    const double t = s * dt;
    const ContactRecord c = floor_contact(w);
    ASSERT_EQ(c.i, 0) << "lost the floor at t = " << t;
    EXPECT_NEAR(kI * p.omega[0] - kM * kR * p.vx[0], L0, kTol);
    const bool sliding = std::fabs(c.ft) >= kMu * c.fn * (1.0 - 1e-12);
    if (t_stick < 0.0 && !sliding) t_stick = t;
    if (t_stick < 0.0) {
      // Kinetic friction: |ft| = mu fn, against the slip (ft > 0 means Fx < 0).
      EXPECT_GT(c.ft, 0.0);
      EXPECT_NEAR(p.fx[0], -kMu * kM * kG, kTol);
    }
    if (s == 5000) {  // t = 0.5, mid-slide
      EXPECT_NEAR(p.vx[0], v0 - kMu * kG * t, kTol);
      EXPECT_NEAR(p.omega[0], -2.0 * kMu * kG * t / kR, kTol);
    }
  }
  // The slip changes sign between two steps; the forces see the half-step velocities, so the
  // step at which sticking is first seen is within two steps of t_s.
  EXPECT_NEAR(t_stick, t_s, 2.0 * dt);
  // Rolling at the end (0.5 time units after t_s; the stick transient is an overdamped
  // tangential oscillator of mass m/3, decay rate >= 234 per time unit, long gone).
  const Particles& p = w.particles();
  EXPECT_NEAR(p.vx[0], 2.0 / 3.0 * v0, kTol);
  EXPECT_NEAR(p.vx[0] + kR * p.omega[0], 0.0, kTol);
  EXPECT_NEAR(floor_contact(w).ft, 0.0, kTol);
}

TEST(Friction, PureRollingIsForceFreeAndKeepsItsSpeed) {
  // vx = -R omega: the contact point is at rest, vt = 0, so xi stays 0 and ft = 0 exactly; the
  // disk rolls at constant speed. A wrong sign of R omega in vt would make it brake instead.
  World w = grain_on_floor(0.8, -0.8 / kR);
  for (int s = 0; s < 5000; ++s) w.step(BoxState{});
  const Particles& p = w.particles();
  EXPECT_NEAR(p.vx[0], 0.8, kTol);
  EXPECT_NEAR(p.omega[0], -0.8 / kR, kTol);
  EXPECT_NEAR(p.x[0], 3.0 + 0.8 * 0.5, kTol);
  EXPECT_NEAR(floor_contact(w).ft, 0.0, kTol);
  EXPECT_NEAR(floor_contact(w).xi, 0.0, kTol);
}

TEST(Friction, SpinningDiskDroppedOnTheFloorMovesBackwardAndRollsAtOneThird) {
  // omega0 > 0 (counter-clockwise), v = 0, dropped from 0.5 above the floor. The bottom point
  // moves at omega x (0, -R) = (+R omega0, 0): forward slip, so friction pushes the grain in
  // -x (Fx < 0), and the torque R Fx < 0 slows the spin. I omega - m R vx is conserved through
  // the bounces (see the file comment), so once rolling (vx = -R omega):
  //   I omega0 = -(I / R + m R) vx  =>  vx = -R omega0 / 3 (disk: I = m R^2 / 2).
  const double omega0 = 2.0;
  World w(test::paper_config(), test::one_grain(3.0, kR + 0.5, 0.0, 0.0, omega0));
  const double L0 = kI * omega0;
  double first_fx = 0.0;
  for (int s = 0; s < 40000; ++s) {
    w.step(BoxState{});
    const Particles& p = w.particles();
    if (first_fx == 0.0) first_fx = p.fx[0];
    EXPECT_NEAR(kI * p.omega[0] - kM * kR * p.vx[0], L0, kTol) << "step " << s;
  }
  EXPECT_LT(first_fx, 0.0);
  const Particles& p = w.particles();
  EXPECT_NEAR(p.vx[0], -kR * omega0 / 3.0, kTol);
  EXPECT_NEAR(p.omega[0], omega0 / 3.0, kTol);
  EXPECT_LT(p.x[0], 3.0);
}

// Pushes the grain with a constant horizontal force F from rest on the floor for one time unit;
// records the state at t = 0.5 and t = 1 and the range of |ft| / (mu fn) over [0.5, 1]. The
// first half absorbs the start-up transient (the tangential spring stretching to its load, an
// overdamped mode of mass m/3 with decay rates >= 234 per time unit: e^{-117} by t = 0.5).
struct Pushed {
  double vx_half, omega_half, vx, omega, max_ratio, min_ratio;
};
Pushed push(double force) {
  World w = grain_on_floor(0.0, 0.0);
  const double dt = w.config().dt;
  Pushed out{0.0, 0.0, 0.0, 0.0, 0.0, 1e300};
  for (int s = 1; s <= 10000; ++s) {
    w.step(BoxState{});
    w.mutable_particles().vx[0] += force * dt * w.particles().inv_mass[0];
    if (s == 5000) {
      out.vx_half = w.particles().vx[0];
      out.omega_half = w.particles().omega[0];
    }
    if (s >= 5000) {
      const ContactRecord c = floor_contact(w);
      const double ratio = std::fabs(c.ft) / (kMu * c.fn);
      out.max_ratio = std::fmax(out.max_ratio, ratio);
      out.min_ratio = std::fmin(out.min_ratio, ratio);
    }
  }
  out.vx = w.particles().vx[0];
  out.omega = w.particles().omega[0];
  return out;
}

TEST(Friction, PushedDiskRollsWithoutSlipBelowThreeMuMg) {
  // Rolling without slip under a force F at the centre: m a = F - f, I a / R = f R, so
  // a = 2F / (3m) and the friction needed is f = F / 3: it sticks while F < 3 mu m g = 1.5.
  // F = 1.4 is just below the threshold (f = 0.467 < 0.5).
  const double f = 1.4;
  const Pushed r = push(f);
  const double a = 2.0 * f / (3.0 * kM);
  // Constant forces in the steady state: exact to rounding.
  EXPECT_NEAR(r.vx - r.vx_half, a * 0.5, kTol);
  EXPECT_NEAR(r.omega - r.omega_half, -a / kR * 0.5, kTol);
  // Rolling: the slip is only the saw-tooth of the impulses, F dt / m per step, centred on 0
  // at mid-step; we sample just after an impulse, so it reads F dt / (2 m) = 7e-5 (analytic,
  // to rounding).
  EXPECT_NEAR(r.vx + kR * r.omega, 0.5 * f * 1e-4 / kM, kTol);
  // The contact never reached the Coulomb limit, and carries f / (mu m g) = 0.933 of it. The
  // force is evaluated with the half-step velocity, always at the same phase of the saw-tooth,
  // so it is steady; 1e-6 relative is rounding plus a wide margin, and 70 times below the gap
  // to the limit (1 - 0.933).
  EXPECT_LT(r.max_ratio, 1.0);
  EXPECT_NEAR(r.max_ratio, f / 3.0 / (kMu * kM * kG), 1e-6);
  EXPECT_NEAR(r.min_ratio, f / 3.0 / (kMu * kM * kG), 1e-6);
}

TEST(Friction, PushedDiskSlidesAboveThreeMuMg) {
  // F = 1.6 > 1.5: friction saturates at mu m g = 0.5, so dvx/dt = F/m - mu g = 1.1 and
  // domega/dt = -mu m g R / I = -2 mu g / R: the slip grows without end. Forces are constant
  // while sliding: exact to rounding.
  const double f = 1.6;
  const Pushed r = push(f);
  EXPECT_NEAR(r.vx - r.vx_half, (f / kM - kMu * kG) * 0.5, kTol);
  EXPECT_NEAR(r.omega - r.omega_half, -2.0 * kMu * kG / kR * 0.5, kTol);
  EXPECT_NEAR(r.min_ratio, 1.0, 1e-12);
  EXPECT_NEAR(r.max_ratio, 1.0, 1e-12);
}

TEST(Friction, SpinAgainstEachWallTransfersMomentumWithTheRightSign) {
  // Gravity off; a grain with omega0 > 0 thrown at a side wall at speed 1. Left wall (n = +x,
  // t = +y): the contact point (at x - R) moves at omega x (-R, 0) = (0, -R omega0): down, so
  // friction pushes the grain up (vy > 0); I omega + m R vy is conserved. Right wall (n = -x,
  // t = -y): the contact point moves up, friction pushes down (vy < 0); I omega - m R vy is
  // conserved. Both to rounding (kTol).
  const double omega0 = 3.0;
  for (const double side : {-1.0, 1.0}) {  // -1: left wall, +1: right wall
    WorldConfig c = test::paper_config(10.0, 0.0);
    const double x0 = side < 0.0 ? kR + 0.01 : c.width - kR - 0.01;
    World w(c, test::one_grain(x0, 5.0, side * 1.0, 0.0, omega0));
    for (int s = 0; s < 500; ++s) {
      w.step(BoxState{});
      const Particles& p = w.particles();
      EXPECT_NEAR(kI * p.omega[0] + side * -1.0 * kM * kR * p.vy[0], kI * omega0, kTol);
    }
    const Particles& p = w.particles();
    EXPECT_TRUE(w.contacts().empty());  // bounced off
    EXPECT_EQ(side<0.0, p.vy[0]> 0.0) << "side " << side;
    EXPECT_LT(p.omega[0], omega0);
  }
}

}  // namespace
}  // namespace gn::dem
