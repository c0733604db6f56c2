// The equilibrium detector: when it must and must not declare a packing at rest.
#include "gn/dem/equilibrium.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <utility>
#include <vector>

#include "gn/dem/tap_protocol.hpp"
#include "gn/dem/world.hpp"
#include "test_support.hpp"

namespace gn::dem {
namespace {

using test::kR;

std::set<std::pair<int, int>> contact_set(const World& w) {
  std::set<std::pair<int, int>> s;
  for (const ContactRecord& c : w.contacts()) s.emplace(c.i, c.j);
  return s;
}

double max_speed(const Particles& p) {
  double v = 0.0;
  for (std::size_t k = 0; k < p.size(); ++k)
    v = std::fmax(v, std::fmax(std::hypot(p.vx[k], p.vy[k]), std::fabs(p.r[k] * p.omega[k])));
  return v;
}

TEST(Equilibrium, SingleDroppedGrainIsDeclaredAtRestAfterItsLastBounce) {
  // Independent bookkeeping: a copy of the world is stepped by hand and the last step c at
  // which its contact set changed is recorded (every step, not sampled). The detector samples
  // every check_every = 100 steps and needs the set unchanged for stable_steps = 2000, so it
  // must stop at the first sample at or after c + 2000 and before c + 2000 + 100 + 100 (the
  // change is first seen at the next sample, at most 100 steps late).
  const World start(test::paper_config(), test::one_grain(3.0, kR + 0.2));
  World w = start, copy = start;
  const EquilibriumParams params;
  EquilibriumDetector det(params);
  const RelaxResult r = relax(w, det);
  ASSERT_FALSE(r.capped);
  std::uint64_t last_change = 0;
  auto prev = contact_set(copy);
  for (std::uint64_t s = 1; s <= r.steps; ++s) {
    copy.step(BoxState{});
    auto now = contact_set(copy);
    if (now != prev) last_change = s;
    prev = std::move(now);
  }
  EXPECT_GE(r.steps, last_change + params.stable_steps);
  EXPECT_LE(r.steps, last_change + params.stable_steps + 2 * params.check_every);
  EXPECT_EQ(r.steps % params.check_every, 0u);
  EXPECT_NEAR(r.relax_time, static_cast<double>(r.steps) * 1e-4, 1e-12);
  // At rest on the floor: one contact, the floor; slower than v_tol; counted as a free roller.
  EXPECT_EQ(contact_set(w), (std::set<std::pair<int, int>>{{0, test::code(Wall::Floor)}}));
  EXPECT_LT(max_speed(w.particles()), params.v_tol);
  EXPECT_EQ(r.rattlers, 1);
  EXPECT_EQ(det.rattlers(), 1);
}

TEST(Equilibrium, FreeRollerDoesNotPreventEquilibrium) {
  // A grain rolling without slip on the floor (vx = -R omega = 0.5, at its static overlap) has
  // constant contacts {floor} from the start; it is exempt from the speed test, so the detector
  // stops at the first sample at least stable_steps after the first one: exactly 2000 steps.
  World w(test::paper_config(), test::one_grain(3.0, kR - 1e-5, 0.5, 0.0, -0.5 / kR));
  EquilibriumDetector det(EquilibriumParams{});
  const RelaxResult r = relax(w, det);
  EXPECT_FALSE(r.capped);
  EXPECT_EQ(r.steps, 2000u);
  EXPECT_EQ(r.rattlers, 1);
  EXPECT_NEAR(w.particles().vx[0], 0.5, 1e-9);  // still rolling (friction-free, see friction_test)
}

TEST(Equilibrium, GrainInFlightPreventsEquilibriumEvenAtRest) {
  // A grain released at rest in mid-air (as at the top of its arc) has no contact: never in
  // equilibrium, so the relaxation runs into the cap max_relax = 0.3 (3000 steps; it falls
  // only 0.045 meanwhile).
  World w(test::paper_config(), test::one_grain(3.0, 5.0));
  EquilibriumParams params;
  params.max_relax = 0.3;
  EquilibriumDetector det(params);
  const RelaxResult r = relax(w, det);
  EXPECT_TRUE(r.capped);
  EXPECT_EQ(r.steps, 3000u);
  EXPECT_TRUE(w.contacts().empty());
}

TEST(Equilibrium, MovingGrainWithoutFloorOnlyContactPreventsEquilibrium) {
  // Two grains stacked exactly on top of each other, the top one nudged sideways at 0.02: it
  // rolls slowly on the bottom one (an unstable balance that takes ~1 time unit to fall), so
  // the contact set {(0, floor), (0, 1)} holds for the 0.6 time units we allow, but grain 1 is
  // not a free roller and moves faster than v_tol = 1e-3: no equilibrium (capped). With
  // v_tol = 0.1, above its speed, the same scene is in equilibrium after 2000 steps: the speed
  // test is what stopped it.
  Particles p = test::one_grain(3.0, kR - 1e-5);
  p.add(3.0, 3.0 * kR - 2e-5, kR, kUnitDensity);
  p.vx[1] = 0.02;
  for (const double v_tol : {1e-3, 0.1}) {
    World w(test::paper_config(), p);
    EquilibriumParams params;
    params.max_relax = 0.6;
    params.v_tol = v_tol;
    EquilibriumDetector det(params);
    const RelaxResult r = relax(w, det);
    EXPECT_EQ(contact_set(w),
              (std::set<std::pair<int, int>>{{0, 1}, {0, test::code(Wall::Floor)}}));
    const double v = max_speed(w.particles());
    EXPECT_GT(v, 1e-3);
    EXPECT_LT(v, 0.1);
    EXPECT_EQ(r.capped, v_tol < v) << "v_tol " << v_tol;
    if (!r.capped) {
      EXPECT_EQ(r.steps, 2000u);
    }
    EXPECT_EQ(r.rattlers, 0);
  }
}

TEST(Equilibrium, ContactChangeRestartsTheClock) {
  // A grain rolls at 1 towards the right wall, 1.0 away (its edge): it is a free roller until
  // it hits the wall at t = 1, so with stable_steps = 12000 (1.2 time units) the detector must
  // not stop before the wall contact changes the set; afterwards it must wait 12000 steps more
  // from that change. Bounds as in the first test.
  WorldConfig c = test::paper_config(5.0);
  World w(c, test::one_grain(c.width - kR - 1.0, kR - 1e-5, 1.0, 0.0, -1.0 / kR));
  World copy = w;
  EquilibriumParams params;
  params.stable_steps = 12000;
  params.max_relax = 10.0;
  EquilibriumDetector det(params);
  const RelaxResult r = relax(w, det);
  std::uint64_t last_change = 0;
  auto prev = contact_set(copy);
  for (std::uint64_t s = 1; s <= r.steps; ++s) {
    copy.step(BoxState{});
    auto now = contact_set(copy);
    if (now != prev) last_change = s;
    prev = std::move(now);
  }
  EXPECT_GT(last_change, 9000u);  // the wall was reached (t ~ 1)
  EXPECT_GE(r.steps, last_change + params.stable_steps);
  EXPECT_LE(r.steps, last_change + params.stable_steps + 2 * params.check_every);
}

}  // namespace
}  // namespace gn::dem
