// Determinism: a seeded 64-grain deposit-and-tap run is bit-reproducible in-process, matches a
// committed hash, resuming from a stored state continues bit-exactly, and World::advance gives
// the trajectory of World::step.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "gn/dem/deposit.hpp"
#include "gn/dem/equilibrium.hpp"
#include "gn/dem/tap_protocol.hpp"
#include "gn/dem/world.hpp"
#include "test_support.hpp"

namespace gn::dem {
namespace {

using test::expect_bit_identical;
using test::state_hash;
using test::tap_box;

WorldConfig small_box() {
  WorldConfig c;
  c.width = 5.0;
  return c;
}

// 64 grains dropped from a 30 d high dilute column and relaxed (capped at 10 time units: the top
// grains need ~8 to land): a settled pile.
World settled_pile(std::uint64_t seed) {
  DepositParams d;
  d.n = 64;
  d.width = 5.0;
  d.seed = seed;
  World w(small_box(), random_column(d));
  EquilibriumParams settle;
  settle.max_relax = 10.0;
  EquilibriumDetector det(settle);
  relax(w, det);
  return w;
}

// The scene: the pile of seed 11, then two taps at Gamma = 4 with the default nu (20000 steps
// of motion each; relaxations capped at 8: the slow pulse throws the top grains ~4 d high, ~6
// time units of flight): ~3.6e5 steps. Equilibrium is not the point here; the caps keep it
// short.
World seeded_run() {
  World w = settled_pile(11);
  EquilibriumParams quick;
  quick.max_relax = 8.0;
  EquilibriumDetector tap_det(quick);
  for (int k = 0; k < 2; ++k) tap(w, TapParams{4.0}, tap_det);  // tapsim's default nu
  return w;
}

TEST(Determinism, SameSeedGivesBitIdenticalRunsInProcess) {
  const World a = seeded_run();
  const World b = seeded_run();
  expect_bit_identical(a, b);
  EXPECT_GT(a.contacts().size(), 64u);  // a real packing, not a dilute gas
}

// The committed hash of seeded_run(). It is the one number in this suite taken from the
// program's own output: it changes, on purpose, whenever the physics, the integration order,
// the summation order or the deposit changes -- and also when an optimisation changes any
// floating-point rounding (e.g. dx * (1/d) instead of dx / d), which is what it is there to
// catch. If such a change is intended, regenerate: build dem_test, run
//   dem_test --gtest_filter=Determinism.MatchesCommittedHash
// and copy the "actual" value printed in the failure into kCommittedHash (and say why in the
// commit message). Computed with the libs/dem of the commit that made nu = 0.25 tapsim's
// default (the scene with that nu and relaxations capped at 8), x86-64, GCC. History:
// 0x6d2c394132030b42 was the scene with the literal nu = pi/2 and caps of 1.5 (libs/dem of d913169,
// Release and ASan+UBSan Debug agreeing); 0xe531e9b99515d11e before that (e9bb1d7: the contact
// normal as dx / d instead of dx * (1/d)).
constexpr std::uint64_t kCommittedHash = 0x7cafc62e9452f2e1ull;

TEST(Determinism, MatchesCommittedHash) {
  const std::uint64_t h = state_hash(seeded_run());
  EXPECT_EQ(h, kCommittedHash) << "actual: 0x" << std::hex << h << "ull";
}

// Resume invariant: a World rebuilt from a stored state (particles with their forces, the
// springs via restore_springs, the box, the step count; forces_valid = true) continues
// bit-identically to the original. The cut is at several points of a tap on a settled pile:
// mid-rise, mid-fall (box moving, grains in flight and colliding) and after it.
TEST(Determinism, ResumeFromStoredStateIsBitExact) {
  World base = settled_pile(5);
  ASSERT_GT(base.contacts().size(), 64u);  // a settled pile
  const double dt = base.config().dt;
  for (const std::uint64_t cut : {1000u, 2500u, 4000u}) {
    World original = base;
    const std::uint64_t t0 = original.steps();
    for (std::uint64_t k = 1; k <= cut; ++k) original.step(tap_box(k, dt));
    // The stored state, as a snapshot would hold it.
    const Particles stored = original.particles();
    const std::vector<ContactRecord> springs = original.contacts();
    World resumed(original.config(), stored, original.box(), /*forces_valid=*/true);
    resumed.restore_springs(springs);
    resumed.set_steps(original.steps());
    expect_bit_identical(original, resumed);
    for (std::uint64_t k = cut + 1; k <= cut + 3000; ++k) {
      original.step(tap_box(k, dt));
      resumed.step(tap_box(k, dt));
    }
    expect_bit_identical(original, resumed);
    EXPECT_EQ(original.steps(), t0 + cut + 3000);
  }
}

// World::advance takes the closing half-kick of one step and the opening one of the next in one
// pass; it must give the trajectory of one World::step per call, bit for bit. Runs of several
// lengths (1, 7, 100, 2500 steps: a run of one step has no fused kick, the others have many)
// through a tap on a settled pile: the box rising and falling, grains in flight and landing,
// the neighbour lists rebuilt on the way.
TEST(Determinism, AdvanceInRunsIsStepByStep) {
  const World base = settled_pile(5);
  const double dt = base.config().dt;
  for (const std::uint64_t run : {1u, 7u, 100u, 2500u}) {
    World stepped = base, advanced = base;
    const std::uint64_t rebuilds = stepped.rebuilds();
    for (std::uint64_t k = 1; k <= 5000; ++k) stepped.step(tap_box(k, dt));
    for (std::uint64_t k0 = 1; k0 <= 5000; k0 += run)
      advanced.advance([&](const auto& step) {
        for (std::uint64_t k = k0; k < k0 + run && k <= 5000; ++k) step(tap_box(k, dt));
      });
    expect_bit_identical(stepped, advanced);
    EXPECT_GT(stepped.rebuilds(), rebuilds);  // the lists were rebuilt within the runs
  }
}

// Inside a run the velocities are half a kick behind: reading the state there is a bug, and
// aborts instead of giving wrong numbers.
TEST(DeterminismDeathTest, ReadingTheStateInsideARunAborts) {
  DepositParams d;
  d.n = 16;
  d.width = 5.0;
  World w(small_box(), random_column(d));
  EXPECT_DEATH(w.advance([&](const auto& step) {
    step(BoxState{});
    static_cast<void>(w.particles());
  }),
               "kick_pending_");
  EXPECT_DEATH(w.advance([&](const auto& step) {
    step(BoxState{});
    static_cast<void>(w.kinetic_energy());
  }),
               "kick_pending_");
}

}  // namespace
}  // namespace gn::dem
