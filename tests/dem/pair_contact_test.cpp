// Grain-grain contacts through World against analytic values: oblique collisions of spinning
// disks (momentum, angular momentum, energy, Coulomb impulse), disks pressed together on fixed
// axles (rolling and slipping gears), and the Coulomb threshold of the tangential force.
//
// Sign conventions (docs/model.md, world.hpp). n = (r_i - r_j) / |r_i - r_j| points from j to i and
// t = (-n_y, n_x) is n turned counter-clockwise, so n x t = +1 (z component of the 2D cross
// product). The contact point is at r_i - R_i n = r_j + R_j n (to O(delta)). The velocity of
// grain i's material point there is v_i + omega_i z x (-R_i n) = v_i - R_i omega_i t (z x n = t);
// grain j's is v_j + R_j omega_j t. Their relative velocity along t is the slip rate
//   vt = (v_i - v_j).t - (R_i omega_i + R_j omega_j).
// The force on i is fn n + ft t (on j the opposite). Applied at the contact point its torque
// about i's centre is (-R_i n) x (ft t) = -R_i ft, about j's centre (R_j n) x (-ft t) = -R_j ft.
// Hence the power of the pair force on both grains,
//   F.(v_i - v_j) + tau_i omega_i + tau_j omega_j = fn vn + ft vt,
// is the power of the spring-dashpot on the contact's own coordinates: dissipative. A wrong sign
// of either spin term, or of either torque, breaks that (energy can grow) and changes every
// analytic value below.
//
// The scene: gravity off (WorldConfig.gravity = 0 is allowed: the force loop adds -0 m), walls
// at x = 0 and x = 20, grains near (10, 10): 9 d from the floor and from either wall, so only the
// grain-grain contact acts (the tests assert that it is the only contact). Grain 0 is i and
// grain 1 is j (contact records have i < j).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
#include <vector>

#include "gn/dem/world.hpp"
#include "test_support.hpp"

namespace gn::dem {
namespace {

using test::kI;
using test::kM;
using test::kR;

constexpr ContactParams kLaw{};  // the paper's values, as World uses them by default
constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kCx = 10.0, kCy = 10.0;

WorldConfig free_space() { return test::paper_config(20.0, 0.0); }

double mass(const Particles& p, std::size_t k) { return 1.0 / p.inv_mass[k]; }
double inertia(const Particles& p, std::size_t k) { return 1.0 / p.inv_inertia[k]; }

// Overlap of grains 0 and 1 from their positions, as the force loop computes it.
double overlap(const Particles& p) {
  const double dx = p.x[0] - p.x[1], dy = p.y[0] - p.y[1];
  return p.r[0] + p.r[1] - std::sqrt(dx * dx + dy * dy);
}

// The contact between grains 0 and 1, or nullptr; fails the test if there is any other contact.
const ContactRecord* pair_contact(const std::vector<ContactRecord>& cs) {
  EXPECT_LE(cs.size(), 1u) << "a wall contact: the scene is not free";
  return test::find_contact(cs, 0, 1);
}

// ---------------------------------------------------------------------------------------------
// Oblique collisions of two unit disks.
//
// Before contact, grain i is right of grain j (n = +x, t = +y); they approach at normal speed 1
// with tangential relative velocity u and spins omega_i, omega_j, on top of a common drift
// (0.3, -0.2) (so that the momentum is not zero). The slip rate at first touch is
// vt = u - R (omega_i + omega_j). At first touch fn = kn delta + gamma_n vn ~ gamma_n = 300 and the
// trial force is ~ -gamma_s vt: the contact sticks from the start if |vt| < mu gamma_n / gamma_s
// = 0.75. While sliding, friction takes 6 |ft| / m from |vt| per unit time (2 / m through the
// centres, 2 R^2 / I = 4 / m through the spins), so over the collision at most
// 6 mu J_n / m ~ 1.8, with J_n = m_eff (1 + e) vn = 0.61: with vt = 4 the contact slides to the
// end.

struct Oblique {
  double u;                 ///< (v_i - v_j).t before contact
  double omega_i, omega_j;  ///< spins before contact
};
constexpr Oblique kSticks{0.2, 1.0, 0.2};    // vt = -0.4: sticks, slides only as fn -> 0
constexpr Oblique kSlides{1.0, -4.0, -2.0};  // vt = +4: slides at every step of the contact

// The state after each step of a collision (index 0: as constructed).
struct Sample {
  double px, py;  ///< total momentum
  double l;       ///< total angular momentum about the origin, sum m (r x v) + I omega
  double l_size;  ///< sum of the magnitudes of the terms of l (its rounding scale)
  double p_size;  ///< largest |m v| component (the rounding scale of px, py)
  double ke;      ///< kinetic energy, translational plus rotational
  bool touching;
  double delta, fn, ft, xi;  ///< overlap and contact record; 0 without contact
  double omega_i, omega_j;
};

Sample observe(const World& w) {
  const Particles& p = w.particles();
  Sample s{};
  for (std::size_t k = 0; k < 2; ++k) {
    const double m = mass(p, k), i = inertia(p, k);
    s.px += m * p.vx[k];
    s.py += m * p.vy[k];
    s.l += m * (p.x[k] * p.vy[k] - p.y[k] * p.vx[k]) + i * p.omega[k];
    s.l_size +=
        m * (std::fabs(p.x[k] * p.vy[k]) + std::fabs(p.y[k] * p.vx[k])) + i * std::fabs(p.omega[k]);
    s.p_size = std::max({s.p_size, std::fabs(m * p.vx[k]), std::fabs(m * p.vy[k])});
  }
  s.ke = w.kinetic_energy();
  const std::vector<ContactRecord> cs = w.contacts();
  if (const ContactRecord* c = pair_contact(cs)) {
    s.touching = true;
    s.delta = overlap(p);
    s.fn = c->fn;
    s.ft = c->ft;
    s.xi = c->xi;
  }
  s.omega_i = p.omega[0];
  s.omega_j = p.omega[1];
  return s;
}

// Runs the collision from 0.01 apart until the contact has ended.
std::vector<Sample> collide(const Oblique& c) {
  const double gap = 0.01;
  Particles p = test::one_grain(kCx + kR + 0.5 * gap, kCy, 0.3 - 0.5, -0.2 + 0.5 * c.u, c.omega_i);
  p.add(kCx - kR - 0.5 * gap, kCy, kR, kUnitDensity);
  p.vx[1] = 0.3 + 0.5;
  p.vy[1] = -0.2 - 0.5 * c.u;
  p.omega[1] = c.omega_j;
  World w(free_space(), p);
  std::vector<Sample> out{observe(w)};
  bool touched = false;
  for (int s = 0; s < 1000 && !(touched && !out.back().touching); ++s) {
    w.step(BoxState{});
    out.push_back(observe(w));
    touched = touched || out.back().touching;
  }
  EXPECT_TRUE(touched && !out.back().touching) << "the collision did not end";
  return out;
}

// Steps at which the contact carries a normal force and slides (|ft| = mu fn, which the law
// sets exactly) or sticks (|ft| < mu fn).
struct Regime {
  int sliding = 0, sticking = 0;
};
Regime regime(const std::vector<Sample>& samples) {
  Regime r;
  for (const Sample& s : samples) {
    if (!s.touching || s.fn == 0.0) continue;
    (std::fabs(s.ft) == kLaw.mu * s.fn ? r.sliding : r.sticking) += 1;
  }
  return r;
}

TEST(PairContact, CollisionCasesStickAndSlideAsDesigned) {
  // The two cases are what their names say (the other tests rely on it): ~48 of the ~49 loaded
  // steps stick in the first (it slides only in the last loaded step, as fn -> 0 leaves the
  // spring above the limit); every loaded step slides in the second.
  const Regime sticks = regime(collide(kSticks)), slides = regime(collide(kSlides));
  EXPECT_GT(sticks.sticking, 40);
  EXPECT_LE(sticks.sliding, 2);
  EXPECT_EQ(slides.sticking, 0);
  EXPECT_GT(slides.sliding, 40);
}

TEST(PairContact, ObliqueCollisionConservesMomentumAndAngularMomentumUpToTheOverlapTorque) {
  // Linear momentum: the pair force is applied as +F and -F (bit for bit: both grains start
  // each evaluation at 0 without gravity), so P changes only by the rounding of v += F dt/(2m):
  // at most 2 roundings of eps/2 |m v| per component, grain and step, plus that of the sum.
  //
  // Angular momentum about the origin. In continuous time
  //   dL/dt = r_i x F + r_j x (-F) + tau_i + tau_j = |r_i - r_j| (n x F) - (R_i + R_j) ft
  //         = (|r_i - r_j| - R_i - R_j) ft = -delta ft,
  // because the two contact points r_i - R_i n and r_j + R_j n are delta apart. Velocity Verlet
  // keeps this exactly: a drift x += v dt leaves r x v unchanged ((r + v dt) x v = r x v), and a
  // kick at fixed positions changes L by dt/2 times the total torque. So after step k
  //   L_k - L_0 = -sum_{s=1..k} dt/2 (delta_{s-1} ft_{s-1} + delta_s ft_s)      (identity)
  // with (delta_s, ft_s) the overlap and tangential force of the evaluation stored after step s,
  // and |L_k - L_0| <= the same sum of |delta ft| <= int delta |F_t| dt            (bound).
  // Both hold up to rounding: per step each of x, y (drift) and vx, vy, omega (two kicks) of each
  // grain is rounded once or twice, each changing L by at most eps/2 times its term of l_size;
  // with the evaluation of L (a dozen operations) that is (2k + 8) eps l_size. The overlap term
  // itself (4e-5 and 2e-4 here) is 1e6 times that rounding bound (and measured rounding stays
  // below a tenth of the bound). A torque arm other than R (the distance to the contact point,
  // R - delta/2, would conserve L exactly) breaks the identity by the whole overlap term; a
  // torque on j of the wrong sign by ~R |J_t| ~ 0.1.
  const double dt = free_space().dt;
  for (const Oblique& c : {kSticks, kSlides}) {
    const std::vector<Sample> s = collide(c);
    double bound = 0.0, torque_impulse = 0.0, l_size = 0.0, p_size = 0.0, tol_l = 0.0;
    for (std::size_t k = 1; k < s.size(); ++k) {
      const double prev = s[k - 1].delta * s[k - 1].ft, cur = s[k].delta * s[k].ft;
      bound += 0.5 * dt * (std::fabs(prev) + std::fabs(cur));
      torque_impulse += 0.5 * dt * (prev + cur);
      l_size = std::max({l_size, s[k - 1].l_size, s[k].l_size});
      p_size = std::max({p_size, s[k - 1].p_size, s[k].p_size});
      const double n = static_cast<double>(k);
      tol_l = (2.0 * n + 8.0) * kEps * l_size;
      const double tol_p = (2.0 * n + 2.0) * kEps * p_size;
      EXPECT_NEAR(s[k].px, s[0].px, tol_p) << "u " << c.u << " step " << k;
      EXPECT_NEAR(s[k].py, s[0].py, tol_p) << "u " << c.u << " step " << k;
      EXPECT_LE(std::fabs(s[k].l - s[0].l), bound + tol_l) << "u " << c.u << " step " << k;
      EXPECT_NEAR(s[k].l - s[0].l, -torque_impulse, tol_l) << "u " << c.u << " step " << k;
    }
    EXPECT_GT(bound, 1e6 * tol_l) << "u " << c.u;  // the test resolves the overlap term
  }
}

TEST(PairContact, ObliqueCollisionNeverGainsEnergy) {
  // dE/dt = fn vn + ft vt + (stored energy)' for E = kinetic + kn delta^2 / 2 + ks xi^2 / 2:
  // while sticking ft = -ks xi - gamma_s vt and xi' = vt, so dE/dt = -gamma_n vn^2 - gamma_s vt^2
  // <= 0 (or -kn delta vn <= 0 once fn is clipped at 0 while separating).
  //
  // While sliding the spring is no store of energy: the Coulomb reset sets ks |xi| = mu fn
  // without any work (at the first touch of kSlides the dashpot alone exceeds the limit and
  // ks xi^2 / 2 jumps from ~0 to (mu fn)^2 / (2 ks) ~ 0.39, a fifth of the kinetic energy). But
  // then ft = -mu fn sign(vt), whose power -mu fn |vt| is <= 0; so in a collision that slides
  // throughout, E = kinetic + kn delta^2 / 2 cannot grow.
  //
  // Tolerance: velocity Verlet does not conserve the energy of a spring exactly even undamped.
  // For m x'' = -k x it conserves exactly m v^2 / 2 + k x^2 / 2 (1 - (w h)^2 / 4), w^2 = k / m,
  // so the energy sampled at whole steps moves in a band of relative width (w h)^2 / 4 above
  // that invariant (checked: 4.998e-4 for w h = 0.0447). The stiffest mode here is the normal
  // one, w^2 = kn / (m / 2) (the stuck tangential one has 6 ks / m, lower), so a step may raise E
  // by up to (w h)^2 / 4 E_0 = 5e-4 E_0 without any energy entering. (Measured: E never rises at
  // all here. With the spin term of vt of the wrong sign, E of kSticks rises by ~4e-3 a step,
  // 16 times the band.)
  const double dt = free_space().dt;
  const double w2 = kLaw.kn / (0.5 * kM);
  const double band = 0.25 * w2 * dt * dt;
  const auto energy = [](const Sample& s, bool with_spring) {
    return s.ke + 0.5 * kLaw.kn * s.delta * s.delta +
           (with_spring ? 0.5 * kLaw.ks * s.xi * s.xi : 0.0);
  };
  for (const auto& [c, with_spring] : {std::pair{kSticks, true}, std::pair{kSlides, false}}) {
    const std::vector<Sample> s = collide(c);
    if (!with_spring) {
      ASSERT_EQ(regime(s).sticking, 0) << "kSlides must slide throughout";
    }
    const double e0 = energy(s[0], with_spring);
    for (std::size_t k = 1; k < s.size(); ++k)
      EXPECT_LE(energy(s[k], with_spring), energy(s[k - 1], with_spring) + band * e0)
          << "u " << c.u << " step " << k;
    // Before and after the contact (no stored energy at either end): strictly less, with
    // no tolerance needed: the loss is 0.25 and 1.17 here.
    EXPECT_LT(s.back().ke, s.front().ke) << "u " << c.u;
  }
}

TEST(PairContact, EveryObliqueCollisionOfAGridLosesKineticEnergy) {
  // The second law over a grid of tangential velocities and spins: 42 collisions that slide
  // throughout, 21 that stick, 21 that switch (where a Coulomb reset loads the spring without
  // work, so no step-by-step statement holds): the kinetic energy after the collision is below
  // that before. The loss is >= 0.19 (>= 5% of the 0.38-4.2 before): no tolerance is needed.
  for (const double u : {-3.0, -1.0, -0.25, 0.0, 0.5, 1.5, 3.0})
    for (const double omega_i : {-4.0, 0.0, 1.0, 4.0})
      for (const double omega_j : {-2.0, 0.0, 3.0}) {
        const std::vector<Sample> s = collide({u, omega_i, omega_j});
        EXPECT_LT(s.back().ke, s.front().ke)
            << "u " << u << " omega_i " << omega_i << " omega_j " << omega_j;
      }
}

TEST(PairContact, SlidingCollisionTurnsBothSpinsByMuTimesTheNormalImpulse) {
  // kSlides slides at every loaded step with vt > 0, so ft = -mu fn exactly (the law returns
  // copysign(mu fn, trial)), and both torques are -R ft = +R mu fn: the equal disks gain the
  // same spin, against the slip (vt falls as omega_i + omega_j rises). Every evaluation s
  // enters two half kicks (the first and the last evaluation carry no force), so
  //   omega_end - omega_0 = (R / I) mu J_n,  J_n = dt sum_s fn_s,
  // exact but for rounding: 2 kicks per step, each rounding omega (|omega| <= 4) at eps/2 and
  // its increment at ~2 eps relative, so (4 k + 4) eps max|omega| for k steps.
  const double dt = free_space().dt;
  const std::vector<Sample> s = collide(kSlides);
  double jn = 0.0, omega_max = 0.0;
  for (const Sample& x : s) {
    if (x.touching && x.fn > 0.0) {
      EXPECT_EQ(x.ft, -kLaw.mu * x.fn);
    }
    jn += dt * x.fn;
    omega_max = std::max({omega_max, std::fabs(x.omega_i), std::fabs(x.omega_j)});
  }
  const double expected = kR / kI * kLaw.mu * jn;
  const double tol = (4.0 * static_cast<double>(s.size()) + 4.0) * kEps * omega_max;
  EXPECT_NEAR(s.back().omega_i - s.front().omega_i, expected, tol);
  EXPECT_NEAR(s.back().omega_j - s.front().omega_j, expected, tol);
  // The turn is of the size the oblique-collision comment estimates ((R / I) mu J_n = 2 J_n
  // with J_n ~ 0.6), and both spins (-4 and -2) slow down.
  EXPECT_GT(expected, 1.0);
  EXPECT_LT(std::fabs(s.back().omega_i), std::fabs(s.front().omega_i));
  EXPECT_LT(std::fabs(s.back().omega_j), std::fabs(s.front().omega_j));
}

// ---------------------------------------------------------------------------------------------
// Disks on fixed axles, pressed together.
//
// A free pair in contact flies apart, so to keep a constant normal force the centres are held
// fixed, as by axles: after every step the positions are put back and the velocities set to
// v = -(dt/2) F / m with F the force just computed. The next step's first kick then gives
// exactly v = 0 (the same product, negated), the drift leaves the positions as they are, and the
// force is evaluated at the same overlap delta0 with vn = 0: the positions stay bit for bit and
// fn = kn delta0 to the ulp, step after step (both asserted). The spins are left alone: they evolve
// under the contact torques only, with
//   I_i omega_i' = -R_i ft,  I_j omega_j' = -R_j ft,  vt = -(R_i omega_i + R_j omega_j).
// Consequences: (a) gears, R_i omega_i = -R_j omega_j, roll without slip: vt = 0, ft = 0;
// (b) I_i omega_i / R_i - I_j omega_j / R_j is conserved (both change by -int ft dt);
// (c) while sliding ft = mu fn sign(R_i omega_i + R_j omega_j) is constant, the spins change
// at the constant rates -R mu fn / I (velocity Verlet integrates them exactly) until vt reaches
// 0; then the stuck spring relaxes (an overdamped mode, see below) to the rolling state.
class Axles {
 public:
  Axles(double ri, double rj, double delta0, double omega_i, double omega_j)
      : w_(free_space(), pair(ri, rj, delta0, omega_i, omega_j)),
        x0_{w_.particles().x[0], w_.particles().x[1]} {
    hold();
  }
  void step() {
    w_.step(BoxState{});
    const Particles& p = w_.particles();
    for (std::size_t k = 0; k < 2; ++k) {
      EXPECT_EQ(p.x[k], x0_[k]);
      EXPECT_EQ(p.y[k], kCy);
    }
    hold();
  }
  [[nodiscard]] const Particles& particles() const { return w_.particles(); }
  /// The pair contact; asserts that it is live and pressed at kn delta0 (to 4 ulp).
  [[nodiscard]] ContactRecord contact() const {
    const std::vector<ContactRecord> cs = w_.contacts();
    const ContactRecord* c = pair_contact(cs);
    EXPECT_NE(c, nullptr);
    if (c == nullptr) return ContactRecord{};
    EXPECT_DOUBLE_EQ(c->fn, kLaw.kn * overlap(w_.particles()));
    return *c;
  }
  [[nodiscard]] double fn() const { return kLaw.kn * overlap(w_.particles()); }

 private:
  static Particles pair(double ri, double rj, double delta0, double omega_i, double omega_j) {
    Particles p;
    p.add(kCx + ri + rj - delta0, kCy, ri, kUnitDensity);
    p.add(kCx, kCy, rj, kUnitDensity);
    p.omega = {omega_i, omega_j};
    return p;
  }
  void hold() {
    Particles& p = w_.mutable_particles();
    const double half = 0.5 * w_.config().dt;
    for (std::size_t k = 0; k < 2; ++k) {
      p.vx[k] = -(half * p.fx[k] * p.inv_mass[k]);
      p.vy[k] = -(half * p.fy[k] * p.inv_mass[k]);
    }
  }

  World w_;
  std::array<double, 2> x0_;  ///< the axles' x (both at y = kCy)
};

// delta0 = 1e-4: fn = 10, so mu fn R / I = 20 per time unit for a unit disk.
constexpr double kDelta0 = 1e-4;

TEST(PairContact, CounterRotatingDisksOnAxlesRollWithoutFriction) {
  // Gears: equal disks with omega_i = -omega_j, and unequal ones (R 0.5 and 0.7) with
  // R_i omega_i = -R_j omega_j. The values are chosen so that the products are the same double
  // (0.5 * 2.8 and 0.7 * 2 are both the double nearest 1.4: scaling by 2 is exact), so vt = 0
  // exactly: the spring never stretches, ft = 0 and the spins keep their values bit for bit,
  // while the contact is pressed at kn delta0 throughout. With a spin term of the wrong sign in
  // vt these gears would slip (vt = -2 R_i omega_i = -3) and brake at once.
  for (const auto& [ri, rj, omega_i, omega_j] :
       {std::array{kR, kR, 3.0, -3.0}, std::array{0.5, 0.7, 2.8, -2.0}}) {
    Axles a(ri, rj, kDelta0, omega_i, omega_j);
    for (int s = 0; s < 2000; ++s) {
      a.step();
      const ContactRecord c = a.contact();
      ASSERT_EQ(c.ft, 0.0) << "rj " << rj << " step " << s;
      ASSERT_EQ(c.xi, 0.0) << "rj " << rj << " step " << s;
    }
    EXPECT_EQ(a.particles().omega[0], omega_i);
    EXPECT_EQ(a.particles().omega[1], omega_j);
  }
}

TEST(PairContact, CoRotatingDisksOnAxlesSlipAndSpinDownAtMuFnROverI) {
  // Equal disks spinning the same way, omega_0 = 4 > 0: vt = -2 R omega < 0, the contact slides
  // with ft = +mu fn (against the slip), and both torques -R mu fn < 0 slow both spins at
  //   omega' = -mu fn R / I = -20,   omega(t) = omega_0 - 20 t,
  // the two spins bit-identical (same start, same increments). Sliding lasts while the slip keeps
  // its sign (with ks xi = -mu fn the trial force is mu fn + (ks dt + gamma_s)|vt|, beyond the
  // limit), i.e. until t_s = omega_0 I / (mu fn R) = 0.2; the evaluation of step k sees the spins
  // of the half step, (k - 1/2) dt, so the last sliding step is within one step of t_s. Then the
  // stuck spring (xi = -mu fn / ks) relaxes: xi'' + (2 R^2 / I)(gamma_s xi' + ks xi) = 0, i.e.
  // xi'' + 800 xi' + 1.14e5 xi = 0, overdamped with slowest rate 186 per time unit, so at t = 0.5
  // (e^{-56} later) both disks are at rest: omega = 0.
  // Tolerance: constant torques are integrated exactly; what remains is the rounding of
  // omega += increment, eps/2 |omega_0| per kick, two kicks a step: (2 k + 8) eps omega_0.
  const double omega0 = 4.0, dt = free_space().dt;
  Axles a(kR, kR, kDelta0, omega0, omega0);
  const double rate = kLaw.mu * a.fn() * kR / kI;
  const double t_s = omega0 / rate;
  ASSERT_NEAR(rate, 20.0, 1e-9);
  int last_sliding = 0;
  const int steps = 5000;
  for (int s = 1; s <= steps; ++s) {
    a.step();
    const ContactRecord c = a.contact();
    const Particles& p = a.particles();
    const double tol = (2.0 * s + 8.0) * kEps * omega0;
    if (std::fabs(c.ft) == kLaw.mu * c.fn) {
      last_sliding = s;
      EXPECT_EQ(c.ft, kLaw.mu * c.fn) << "step " << s;  // ft > 0: against vt < 0
      EXPECT_EQ(p.omega[0], p.omega[1]) << "step " << s;
      EXPECT_NEAR(p.omega[0], omega0 - rate * s * dt, tol) << "step " << s;
    }
  }
  EXPECT_NEAR(last_sliding * dt, t_s, 1.01 * dt);
  const double tol = (2.0 * steps + 8.0) * kEps * omega0;
  EXPECT_NEAR(a.particles().omega[0], 0.0, tol);
  EXPECT_NEAR(a.particles().omega[1], 0.0, tol);
}

TEST(PairContact, UnequalDisksOnAxlesSlipUntilTheyRollAsGears) {
  // R_i = 0.5 (m_i = 1), R_j = 0.7 (m_j = 1.96); omega_i = 3, omega_j = -1, so
  // vt = -(1.5 - 0.7) = -0.8: sliding, ft = +mu fn, torques -R_i mu fn and -R_j mu fn: both spins
  // fall, omega_i' = -R_i mu fn / I_i = -2 mu fn / (m_i R_i), omega_j' = -2 mu fn / (m_j R_j).
  // K = I_i omega_i / R_i - I_j omega_j / R_j is conserved; the final rolling state
  // R_i omega_i + R_j omega_j = 0 with that K is (I = m R^2 / 2)
  //   omega_i = (m_i R_i omega_i0 - m_j R_j omega_j0) / ((m_i + m_j) R_i) = 1.9405,
  //   omega_j = -R_i omega_i / R_j = -1.386:
  // the faster disk slows down and drags the slower counter-rotating one faster. Sliding ends
  // (to one step, as above) at t_s = 0.8 / (2 mu fn (1 / m_i + 1 / m_j)) = 0.053; the stuck
  // transient, xi'' + c (gamma_s xi' + ks xi) = 0 with c = R_i^2 / I_i + R_j^2 / I_j = 3.02, then
  // decays at >= 232 per time unit, gone by t = 0.5 (e^{-100}). Tolerances: rounding, as in the
  // test above, on |omega| <= 3, and for K on its terms (|I omega / R| <= 1.6).
  const double ri = 0.5, rj = 0.7, wi0 = 3.0, wj0 = -1.0, dt = free_space().dt;
  Axles a(ri, rj, kDelta0, wi0, wj0);
  const Particles& p = a.particles();
  const double mi = mass(p, 0), mj = mass(p, 1), ii = inertia(p, 0), ij = inertia(p, 1);
  const double fn = a.fn();
  const double k0 = ii * wi0 / ri - ij * wj0 / rj;
  const double k_size = ii * std::fabs(wi0) / ri + ij * std::fabs(wj0) / rj;
  const double t_s = (ri * wi0 + rj * wj0) / (2.0 * kLaw.mu * fn * (1.0 / mi + 1.0 / mj));
  int last_sliding = 0;
  const int steps = 5000;
  for (int s = 1; s <= steps; ++s) {
    a.step();
    const ContactRecord c = a.contact();
    const double tol = (2.0 * s + 8.0) * kEps * wi0;
    EXPECT_NEAR(ii * p.omega[0] / ri - ij * p.omega[1] / rj, k0, (2.0 * s + 8.0) * kEps * k_size)
        << "step " << s;
    if (std::fabs(c.ft) == kLaw.mu * c.fn) {
      last_sliding = s;
      EXPECT_EQ(c.ft, kLaw.mu * c.fn) << "step " << s;
      const double t = s * dt;
      EXPECT_NEAR(p.omega[0], wi0 - ri * kLaw.mu * fn / ii * t, tol) << "step " << s;
      EXPECT_NEAR(p.omega[1], wj0 - rj * kLaw.mu * fn / ij * t, tol) << "step " << s;
    }
  }
  EXPECT_NEAR(last_sliding * dt, t_s, 1.01 * dt);
  const double wi = (mi * ri * wi0 - mj * rj * wj0) / ((mi + mj) * ri), wj = -ri * wi / rj;
  const double tol = (2.0 * steps + 8.0) * kEps * wi0;
  EXPECT_NEAR(p.omega[0], wi, tol);
  EXPECT_NEAR(p.omega[1], wj, tol);
  EXPECT_NEAR(wi, 1.9405, 1e-4);  // the numbers quoted above
  EXPECT_NEAR(wj, -1.3861, 1e-4);
}

// ---------------------------------------------------------------------------------------------
// The Coulomb threshold, read from the first force evaluation (the World constructor's), on the
// state exactly as built: unequal disks (R_i = 0.5, R_j = 0.7) overlapping by 1e-3 along a line
// of centres at 30 degrees, approaching at vn = -0.1 (fn = kn delta + gamma_n 0.1 = 130), on a
// common drift. The slip rate u is produced three ways: by a tangential velocity of i, by the
// spin of i alone (omega_i = -u / R_i) or by that of j alone (omega_j = -u / R_j); the model
// formula gives vt = u for all three. On a fresh contact xi = vt dt, so the trial force is
// -(ks dt + gamma_s) u and the threshold is u* = mu fn / (ks dt + gamma_s) = 0.3204.
TEST(PairContact, TangentialForceIsSpringPlusDashpotBelowTheCoulombLimitAndMuFnAbove) {
  const double ri = 0.5, rj = 0.7, delta0 = 1e-3, vn = -0.1, dt = free_space().dt;
  const double angle = std::numbers::pi / 6.0;
  const double nx = std::cos(angle), ny = std::sin(angle), tx = -ny, ty = nx;
  const double fn = kLaw.kn * delta0 - kLaw.gamma_n * vn;
  const double u_star = kLaw.mu * fn / (kLaw.ks * dt + kLaw.gamma_s);
  ASSERT_NEAR(u_star, 0.3204, 1e-4);
  // Expected values are a few operations on numbers up to 1e5, from the same rounded state as
  // the world's: 1e-12 relative is ~1e4 ulp, far above rounding and far below any mistake of a
  // term or a sign. Against the nominal fn = 130, 1e-9: the centres near x = 10 are rounded at
  // ~1e-15, which moves delta by that and fn by kn * 1e-15 = 1e-10.
  constexpr double kRel = 1e-12;
  for (const int source : {0, 1, 2}) {
    for (const double factor : {-1.05, -0.95, 0.95, 1.05}) {
      const double u = factor * u_star;
      const double d = ri + rj - delta0;
      Particles p;
      p.add(kCx + 0.5 * d * nx, kCy + 0.5 * d * ny, ri, kUnitDensity);
      p.add(kCx - 0.5 * d * nx, kCy - 0.5 * d * ny, rj, kUnitDensity);
      p.vx = {0.2 + vn * nx + (source == 0 ? u * tx : 0.0), 0.2};
      p.vy = {-0.1 + vn * ny + (source == 0 ? u * ty : 0.0), -0.1};
      p.omega = {source == 1 ? -u / ri : 0.0, source == 2 ? -u / rj : 0.0};
      const World w(free_space(), p);
      const std::vector<ContactRecord> cs = w.contacts();
      const ContactRecord* c = pair_contact(cs);
      ASSERT_NE(c, nullptr);
      const auto where = [&] { return testing::Message() << "source " << source << " u " << u; };
      // The kinematics, independently from the state as built (docs/model.md).
      const double dx = p.x[0] - p.x[1], dy = p.y[0] - p.y[1], dist = std::hypot(dx, dy);
      const double mx = dx / dist, my = dy / dist, lx = -my, ly = mx;
      const double delta = ri + rj - dist;
      const double dvx = p.vx[0] - p.vx[1], dvy = p.vy[0] - p.vy[1];
      const double vn_k = dvx * mx + dvy * my;
      const double vt = dvx * lx + dvy * ly - (ri * p.omega[0] + rj * p.omega[1]);
      EXPECT_NEAR(vt, u, 1e-14) << where();  // the three sources are one slip
      const double fn_k = kLaw.kn * delta - kLaw.gamma_n * vn_k;
      EXPECT_NEAR(c->fn, fn_k, kRel * fn) << where();
      EXPECT_NEAR(c->fn, fn, 1e-9 * fn) << where();
      if (std::fabs(factor) < 1.0) {
        // Sticking: spring plus dashpot, against the slip and below the limit.
        EXPECT_NEAR(c->xi, vt * dt, kRel * std::fabs(vt * dt)) << where();
        EXPECT_NEAR(c->ft, -kLaw.ks * vt * dt - kLaw.gamma_s * vt, kRel * fn) << where();
        EXPECT_LT(std::fabs(c->ft), kLaw.mu * c->fn) << where();
      } else {
        // Sliding: exactly the Coulomb force against the slip; the spring holds it alone.
        EXPECT_EQ(c->ft, -std::copysign(kLaw.mu * c->fn, u)) << where();
        EXPECT_NEAR(c->xi, -c->ft / kLaw.ks, kRel * std::fabs(c->xi)) << where();
      }
      // The force and torques the grains received (F = fn n + ft t on i, -F on j, -R ft on each)
      // and the contact point in the middle of the overlap.
      const Particles& q = w.particles();
      const double fx = c->fn * mx + c->ft * lx, fy = c->fn * my + c->ft * ly;
      EXPECT_NEAR(q.fx[0], fx, kRel * fn) << where();
      EXPECT_NEAR(q.fy[0], fy, kRel * fn) << where();
      EXPECT_NEAR(q.fx[1], -fx, kRel * fn) << where();
      EXPECT_NEAR(q.fy[1], -fy, kRel * fn) << where();
      EXPECT_NEAR(q.torque[0], -ri * c->ft, kRel * fn) << where();
      EXPECT_NEAR(q.torque[1], -rj * c->ft, kRel * fn) << where();
      EXPECT_NEAR(c->cx, p.x[0] - (ri - 0.5 * delta) * mx, 1e-14) << where();
      EXPECT_NEAR(c->cy, p.y[0] - (ri - 0.5 * delta) * my, 1e-14) << where();
    }
  }
}

}  // namespace
}  // namespace gn::dem
