// Determinism of the periodic world (STYLE §8): a seeded compression, relaxation and
// decompression is bit-reproducible and matches a committed hash, and a PeriodicWorld rebuilt
// from a copy of its state (particles with forces, side, springs, steps) mid-compression or
// mid-relaxation continues bit-identically.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "gn/dem/compression.hpp"
#include "gn/dem/periodic_world.hpp"
#include "test_support.hpp"

namespace gn::dem {
namespace {

using test::expect_bit_identical;
using test::state_hash;

// The scene: 64 grains (mu 0.5), seed 11, compressed from 0.45 to 0.85 at rate 0.05 (6.4e4
// steps), relaxed with the default RelaxParams, decompressed to 0.80.
PeriodicWorld seeded_run() {
  PeriodicWorld w = test::dilute_periodic(64, 11);
  change_phi(w, 0.85, 0.05);
  relax(w, RelaxParams{});
  change_phi(w, 0.80, 0.05);
  return w;
}

TEST(PeriodicDeterminism, SameSeedGivesBitIdenticalRunsInProcess) {
  const PeriodicWorld a = seeded_run();
  const PeriodicWorld b = seeded_run();
  expect_bit_identical(a, b);
  EXPECT_GT(a.contacts().size(), 64u);  // a packing, not a gas
}

// The committed hash of seeded_run(), taken from the program's own output (as in
// determinism_test.cpp): it changes whenever the periodic physics, the integration or
// summation order, the affine map or the random start changes, or an optimisation changes a
// rounding. Regenerate deliberately: run
//   dem_test --gtest_filter=PeriodicDeterminism.MatchesCommittedHash
// and copy the printed value (say why in the commit). Release and ASan+UBSan builds agree.
constexpr std::uint64_t kCommittedHash = 0xf73dc65ff8c81e93ull;

TEST(PeriodicDeterminism, MatchesCommittedHash) {
  const std::uint64_t h = state_hash(seeded_run());
  EXPECT_EQ(h, kCommittedHash) << "actual: 0x" << std::hex << h << "ull";
}

/// A world rebuilt from what a snapshot holds: particles (with forces), side, config (with
/// the drag in force), springs, step count.
PeriodicWorld rebuilt(const PeriodicWorld& w) {
  PeriodicWorld r(w.config(), w.particles(), w.side(), /*forces_valid=*/true);
  r.restore_springs(w.contacts());
  r.set_steps(w.steps());
  return r;
}

TEST(PeriodicDeterminism, ResumeMidCompressionIsBitExact) {
  PeriodicWorld base = test::dilute_periodic(128, 21);
  change_phi(base, 0.78, 0.05);
  // Cuts while compressing through jamming (contacts forming, grains pushed, springs loaded).
  for (const double cut : {0.80, 0.83, 0.845}) {
    PeriodicWorld original = base;
    change_phi(original, cut, 0.05);
    PeriodicWorld resumed = rebuilt(original);
    expect_bit_identical(original, resumed);
    change_phi(original, 0.86, 0.05);
    change_phi(resumed, 0.86, 0.05);
    expect_bit_identical(original, resumed);
  }
}

TEST(PeriodicDeterminism, ResumeMidRelaxationIsBitExact) {
  PeriodicWorld original = test::dilute_periodic(128, 22);
  change_phi(original, 0.86, 0.05);
  original.set_drag(1.0);
  for (int s = 0; s < 3000; ++s) original.step();
  PeriodicWorld resumed = rebuilt(original);
  EXPECT_EQ(resumed.config().drag, 1.0);
  for (int s = 0; s < 5000; ++s) {
    original.step();
    resumed.step();
  }
  expect_bit_identical(original, resumed);
  // And a relaxation to the end from there gives the same outcome.
  const RelaxOutcome a = relax(original, RelaxParams{}), b = relax(resumed, RelaxParams{});
  EXPECT_EQ(a.steps, b.steps);
  expect_bit_identical(original, resumed);
}

}  // namespace
}  // namespace gn::dem
