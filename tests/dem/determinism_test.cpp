// Determinism (STYLE §8): a seeded 64-grain deposit-and-tap run is bit-reproducible in-process,
// matches a committed hash, and resuming from a stored state continues bit-exactly.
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

// The scene: 64 grains, seed 11, dropped from a 30 d high dilute column and relaxed (capped at
// 10 time units: the top grains need ~8 to land), then two taps at Gamma = 4 with the default nu
// (20000 steps of motion each; relaxations capped at 8: the slow pulse throws the top grains
// ~4 d high, ~6 time units of flight): ~3.6e5 steps. Equilibrium is not the point here; the caps
// keep it short.
World seeded_run() {
  DepositParams d;
  d.n = 64;
  d.width = 5.0;
  d.seed = 11;
  World w(small_box(), random_column(d));
  EquilibriumParams settle;
  settle.max_relax = 10.0;
  EquilibriumDetector det(settle);
  relax(w, det);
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
  DepositParams d;
  d.n = 64;
  d.width = 5.0;
  d.seed = 5;
  World base(small_box(), random_column(d));
  EquilibriumParams settle;
  settle.max_relax = 10.0;
  EquilibriumDetector det(settle);
  relax(base, det);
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

}  // namespace
}  // namespace gn::dem
