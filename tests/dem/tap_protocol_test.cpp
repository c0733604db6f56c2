// The tap: amplitude formula, duration of the half-sine, the box trajectory it imposes, and
// the response of a single grain (following the floor for Gamma < 1, thrown for Gamma > 1).
#include "gn/dem/tap_protocol.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <numbers>
#include <ostream>
#include <string>
#include <vector>

#include "gn/dem/equilibrium.hpp"
#include "gn/dem/world.hpp"
#include "test_support.hpp"

namespace gn::dem {
namespace {

using test::kR;
constexpr double kPi = std::numbers::pi;

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}
bool same_state(const Particles& a, const Particles& b) {
  return same_bits(a.x, b.x) && same_bits(a.y, b.y) && same_bits(a.vx, b.vx) &&
         same_bits(a.vy, b.vy) && same_bits(a.theta, b.theta) && same_bits(a.omega, b.omega) &&
         same_bits(a.fx, b.fx) && same_bits(a.fy, b.fy) && same_bits(a.torque, b.torque);
}

// The box position and velocity of the tap, written from docs/model.md: y_b(t) = A sin(2 pi nu t)
// for 0 <= t <= 1/(2 nu), then 0.
BoxState box_at(const TapParams& tap, double g, double t) {
  if (t >= 0.5 / tap.nu) return BoxState{0.0, 0.0};
  const double a = tap.amplitude(g), w = 2.0 * kPi * tap.nu;
  return BoxState{a * std::sin(w * t), a * w * std::cos(w * t)};
}

// A grain at rest on the floor at its static overlap m g / kn.
World resting_grain() { return World(test::paper_config(), test::one_grain(3.0, kR - 1e-5)); }

EquilibriumParams quick_equilibrium() {
  EquilibriumParams e;
  e.max_relax = 0.5;
  return e;
}

// The two readings of the paper's "nu = pi/2 (g/d)^1/2": tapsim's default (angular frequency,
// 2 pi nu = pi/2) and the literal one (2 pi nu = pi^2). Every tap test runs both.
struct NuCase {
  const char* name;
  double nu;
  /// (2 pi nu)^2 written out by hand: pi^2 / 4 and pi^4.
  double w2;
  /// Steps before the relaxation starts, counted by hand for dt = 1e-4: the motion covers box
  /// times k dt < 1/(2 nu), then one step brings the box to rest.
  ///   nu = 0.25: 1/(2 nu) = 2, k = 1..19999 (20000 dt rounds to 2.0 exactly), + 1 = 20000;
  ///   nu = pi/2: 1/(2 nu) = 1/pi = 0.318310, k = 1..3183 (3183 dt = 0.3183 < 1/pi), + 1 = 3184.
  std::uint64_t motion_steps;
};
void PrintTo(const NuCase& c, std::ostream* os) { *os << c.name; }

class TapNu : public ::testing::TestWithParam<NuCase> {
 protected:
  [[nodiscard]] TapParams tap_at(double gamma) const { return TapParams{gamma, GetParam().nu}; }
};

INSTANTIATE_TEST_SUITE_P(BothReadings, TapNu,
                         ::testing::Values(NuCase{"AngularDefault", 0.25, kPi* kPi / 4.0, 20000},
                                           NuCase{"Literal", kPi / 2.0, kPi* kPi* kPi* kPi, 3184}),
                         [](const ::testing::TestParamInfo<NuCase>& p) {
                           return std::string(p.param.name);
                         });

TEST(TapParams, DefaultIsTheAngularFrequencyReading) {
  // 2 pi nu = pi/2: A = 4 Gamma / pi^2. Rounding only (1e-15 relative).
  const TapParams t;
  EXPECT_EQ(t.nu, 0.25);
  EXPECT_EQ(kLiteralPaperNu, kPi / 2.0);
  EXPECT_NEAR(t.amplitude(1.0), 4.0 * t.gamma / (kPi * kPi), 1e-15 * t.gamma);
}

TEST_P(TapNu, AmplitudeIsGammaGOverTheAngularFrequencySquared) {
  // Gamma = A (2 pi nu)^2 / g with (2 pi nu)^2 written by hand. Rounding only (1e-15 rel).
  for (const double gamma : {0.5, 1.0, 4.0, 7.5}) {
    const TapParams t = tap_at(gamma);
    EXPECT_NEAR(t.amplitude(1.0), gamma / GetParam().w2, 1e-15 * gamma);
    EXPECT_NEAR(t.amplitude(2.0), 2.0 * gamma / GetParam().w2, 1e-15 * gamma);
  }
}

TEST_P(TapNu, MotionLastsHalfAPeriod) {
  // RelaxResult.steps counts motion + relaxation; relax_time the latter.
  World w = resting_grain();
  EquilibriumDetector det(quick_equilibrium());
  const RelaxResult r = tap(w, tap_at(4.0), det);
  const double dt = w.config().dt;
  ASSERT_EQ(dt, 1e-4);
  EXPECT_EQ(r.steps - static_cast<std::uint64_t>(std::llround(r.relax_time / dt)),
            GetParam().motion_steps);
  EXPECT_EQ(w.steps(), r.steps);
  EXPECT_EQ(w.box().y, 0.0);
  EXPECT_EQ(w.box().v, 0.0);
}

TEST_P(TapNu, TheHandWrittenBoxFollowsTheHalfSine) {
  // The reference trajectory itself: y = A at the quarter period (t = 1/(4 nu)), back to 0 with
  // velocity -A w at the end, v = A w at the start, at rest after. Rounding only.
  const TapParams tp = tap_at(4.0);
  const double a = 4.0 / GetParam().w2, w = std::sqrt(GetParam().w2);
  const double quarter = 0.25 / tp.nu, half = 0.5 / tp.nu;
  EXPECT_NEAR(box_at(tp, 1.0, quarter).y, a, 1e-15);
  EXPECT_NEAR(box_at(tp, 1.0, quarter).v, 0.0, 1e-12 * a * w);
  EXPECT_NEAR(box_at(tp, 1.0, 0.0).v, a * w, 1e-14 * a * w);
  EXPECT_NEAR(box_at(tp, 1.0, half * (1.0 - 1e-12)).v, -a * w, 1e-9 * a * w);
  EXPECT_EQ(box_at(tp, 1.0, half).y, 0.0);
  EXPECT_EQ(box_at(tp, 1.0, half + 1.0).v, 0.0);
}

TEST_P(TapNu, DrivesTheBoxAlongTheHalfSine) {
  // Same world tapped by tap() and by stepping the box along box_at() by hand for the hand-
  // counted motion steps, then relaxed: bit-identical, so tap() imposes exactly this box
  // trajectory (any other would change the floor force on a grain resting on it).
  for (const double gamma : {0.0, 0.5, 4.0}) {
    const TapParams tp = tap_at(gamma);
    World a = resting_grain();
    World b = resting_grain();
    EquilibriumDetector da(quick_equilibrium()), db(quick_equilibrium());
    const RelaxResult ra = tap(a, tp, da);
    for (std::uint64_t k = 1; k <= GetParam().motion_steps; ++k)
      b.step(box_at(tp, 1.0, static_cast<double>(k) * b.config().dt));
    const RelaxResult rb = relax(b, db);
    EXPECT_TRUE(same_state(a.particles(), b.particles())) << "Gamma " << gamma;
    EXPECT_EQ(ra.relax_time, rb.relax_time);
  }
}

TEST_P(TapNu, GammaZeroNeverMovesTheBox) {
  // Gamma = 0: A = 0, so every box state is (0, 0) (or -0): the tap must be bit-identical to
  // holding the box still for the same number of steps, on a small settled pile.
  Particles p;
  for (int k = 0; k < 4; ++k) p.add(0.6 + 1.05 * k, kR, kR, kUnitDensity);
  p.add(1.1, kR + 0.95, kR, kUnitDensity);
  World a(test::paper_config(5.0), p), b(test::paper_config(5.0), p);
  for (int s = 0; s < 5000; ++s) {
    a.step(BoxState{});
    b.step(BoxState{});
  }
  EquilibriumDetector da(quick_equilibrium()), db(quick_equilibrium());
  const RelaxResult ra = tap(a, tap_at(0.0), da);
  for (std::uint64_t k = 0; k < GetParam().motion_steps; ++k) b.step(BoxState{});
  const RelaxResult rb = relax(b, db);
  EXPECT_TRUE(same_state(a.particles(), b.particles()));
  EXPECT_EQ(ra.steps, rb.steps + GetParam().motion_steps);
}

// Reference for one grain on the tapped floor, independent of World: RK4 with step h (100
// times finer than the world's) of
//   m y'' = -m g + F,  F = max(0, kn delta - gamma_n (y' - v_b(t))) while delta = R - (y - y_b) >
//   0,
// with y_b, v_b the analytic half-sine (the integration is split at its end, where v_b jumps).
// Returns the first time the overlap opens and the highest point of the grain above its rest
// height during [0, t_end].
struct GrainOnTappedFloor {
  double t_detach, apex;
};
GrainOnTappedFloor tapped_grain_reference(const TapParams& tp, double t_end, double h = 1e-6) {
  const ContactParams cp;
  const double y_rest = kR - 1e-5;
  const auto acc = [&](double t, double y, double v) {
    const BoxState b = box_at(tp, 1.0, t);
    const double delta = kR - (y - b.y);
    if (delta <= 0.0) return -1.0;
    return -1.0 + std::fmax(0.0, cp.kn * delta - cp.gamma_n * (v - b.v));
  };
  double y = y_rest, v = 0.0, t = 0.0;
  GrainOnTappedFloor out{-1.0, 0.0};
  const double t_motion = 0.5 / tp.nu;
  const auto advance = [&](double t1) {
    const auto n = static_cast<long>(std::ceil((t1 - t) / h));
    const double step = (t1 - t) / static_cast<double>(n);
    // Evaluate just inside the interval so the box state on this side of a jump is used.
    for (long k = 0; k < n; ++k) {
      const double t0 = t + static_cast<double>(k) * step;
      const double k1y = v, k1v = acc(t0, y, v);
      const double k2y = v + 0.5 * step * k1v,
                   k2v = acc(t0 + 0.5 * step, y + 0.5 * step * k1y, v + 0.5 * step * k1v);
      const double k3y = v + 0.5 * step * k2v,
                   k3v = acc(t0 + 0.5 * step, y + 0.5 * step * k2y, v + 0.5 * step * k2v);
      const double k4y = v + step * k3v,
                   k4v = acc(std::fmin(t0 + step, t1 - 1e-12), y + step * k3y, v + step * k3v);
      y += step / 6.0 * (k1y + 2.0 * k2y + 2.0 * k3y + k4y);
      v += step / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
      const double tn = t0 + step;
      if (out.t_detach < 0.0 && kR - (y - box_at(tp, 1.0, tn).y) <= 0.0) out.t_detach = tn;
      out.apex = std::fmax(out.apex, y - y_rest);
    }
    t = t1;
  };
  advance(t_motion);
  advance(t_end);
  return out;
}

// Tolerances of the tapped-grain comparisons. The tap starts with a jump of the box velocity
// from 0 to A w = Gamma g / (2 pi nu) (the half-sine has a non-zero slope at t = 0), so the
// floor strikes the grain: a floor collision at relative speed A w (Gamma = 4: 0.405 for the
// literal nu, 2.55 for the default; Gamma = 0.5: 0.051 and 0.318). The world resolves it with
// the errors measured in restitution_test: relative velocity error within 2 beta dt = 3%
// (beta = 150, dt = 1e-4), so the launch speed is good to ~3% and the apex (~ v^2) to 6%; the
// contact opens within 2 dt + 2 beta dt t_c (5.2e-4) of the reference time. The comparison runs
// to the end of the motion and 2 time units beyond (past the apex for both nu).
void expect_matches_reference(const TapParams& tp) {
  const double t_end = 0.5 / tp.nu + 2.0;
  const GrainOnTappedFloor ref = tapped_grain_reference(tp, t_end);
  World w = resting_grain();
  double apex = 0.0, t_detach = -1.0;
  const double dt = w.config().dt;
  for (int k = 1; k <= static_cast<int>(std::lround(t_end / dt)); ++k) {
    const double t = k * dt;
    w.step(box_at(tp, 1.0, t));
    if (t_detach < 0.0 && w.contacts().empty()) t_detach = t;
    apex = std::fmax(apex, w.particles().y[0] - (kR - 1e-5));
  }
  ASSERT_GT(ref.t_detach, 0.0);
  EXPECT_NEAR(apex, ref.apex, 0.06 * ref.apex) << "Gamma " << tp.gamma << ", nu " << tp.nu;
  EXPECT_NEAR(t_detach, ref.t_detach, 2.0 * dt + 0.03 * 0.0107)
      << "Gamma " << tp.gamma << ", nu " << tp.nu;
}

TEST_P(TapNu, GrainOnTheFloorMatchesAReferenceIntegrationGammaFour) {
  const TapParams tp = tap_at(4.0);
  expect_matches_reference(tp);
  // The impulsive start matters: a grain released only when the box decelerates faster than g
  // (smooth lift-off at sin(w t) = 1/Gamma) would rise to (Gamma^2 + 1) g / (2 w^2) (0.087 for
  // the literal nu, 3.45 for the default); the strike at A w throws it higher (the reference,
  // and the world above, give 0.144 and 4.5: launched at ~(1 + e) A w with the wall restitution
  // e = 0.18, it is never caught by the box again).
  const double smooth = 17.0 / (2.0 * GetParam().w2);
  EXPECT_GT(tapped_grain_reference(tp, 0.5 / tp.nu + 2.0).apex, 1.25 * smooth);
}

TEST_P(TapNu, GrainOnTheFloorMatchesAReferenceIntegrationGammaHalf) {
  // Even below Gamma = 1 the velocity jump at the start throws the grain off the floor.
  expect_matches_reference(tap_at(0.5));
}

}  // namespace
}  // namespace gn::dem
