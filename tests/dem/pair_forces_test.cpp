// The pair-force kernels (libs/dem/src/pair_forces.hpp): the AVX2 and AVX-512 kernels give the
// scalar loop's results bit for bit, on real packings (a tapped bed in flight and landing, a
// compressed periodic packing) with touching, new, separating and sliding contacts. Each test
// compares every SIMD kernel this CPU runs, and is skipped where it runs none.
#include "pair_forces.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "gn/dem/cell_list.hpp"
#include "gn/dem/compression.hpp"
#include "gn/dem/deposit.hpp"
#include "gn/dem/equilibrium.hpp"
#include "gn/dem/pair_list.hpp"
#include "gn/dem/world.hpp"
#include "test_support.hpp"

namespace gn::dem {
namespace {

using detail::PairKernel;
using test::same_bits;

/// The SIMD kernels this CPU runs.
std::vector<PairKernel> simd_kernels() {
  std::vector<PairKernel> kernels;
  for (const PairKernel k : {PairKernel::Avx2, PairKernel::Avx512})
    if (detail::cpu_runs(k)) kernels.push_back(k);
  return kernels;
}

#define SKIP_WITHOUT_SIMD() \
  if (simd_kernels().empty()) GTEST_SKIP() << "this CPU runs no SIMD kernel"

/// What the compared evaluations covered, summed over all of them.
struct Coverage {
  int evaluations = 0;
  int tails = 0;       ///< evaluations with a pair count not a multiple of 4 (the scalar tail)
  int long_tails = 0;  ///< ... with 4 to 7 pairs past a multiple of 8 (AVX-512's tail only)
  std::size_t touching = 0, created = 0, separated = 0, sliding = 0, clipped = 0;
};

bool same_bits(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
  return a == b;
}

/// Runs the scalar loop and every SIMD kernel on copies of (p, pairs) and expects
/// bit-identical forces, torques and pair records; tallies what the evaluation covered.
template <typename Separation>
void expect_kernels_agree(const Particles& p, const PairList& pairs, const ContactLaw& law,
                          double dt, const Separation separation, Coverage& cov) {
  Particles ps = p;
  PairList cs = pairs;
  std::vector<double> scratch;
  detail::add_pair_forces(cs, ps, law, dt, separation, scratch, PairKernel::Scalar);
  for (const PairKernel kernel : simd_kernels()) {
    SCOPED_TRACE(kernel == PairKernel::Avx2 ? "AVX2" : "AVX-512");
    Particles pv = p;
    PairList cv = pairs;
    detail::add_pair_forces(cv, pv, law, dt, separation, scratch, kernel);
    EXPECT_TRUE(same_bits(ps.fx, pv.fx));
    EXPECT_TRUE(same_bits(ps.fy, pv.fy));
    EXPECT_TRUE(same_bits(ps.torque, pv.torque));
    EXPECT_TRUE(same_bits(cs.xi, cv.xi));
    EXPECT_TRUE(same_bits(cs.fn, cv.fn));
    EXPECT_TRUE(same_bits(cs.ft, cv.ft));
    EXPECT_TRUE(same_bits(cs.touching, cv.touching));
  }
  ++cov.evaluations;
  cov.tails += pairs.size() % 4 != 0 ? 1 : 0;
  cov.long_tails += pairs.size() % 8 >= 4 ? 1 : 0;
  for (std::size_t k = 0; k < cs.size(); ++k) {
    const bool before = pairs.touching[k] != 0, after = cs.touching[k] != 0;
    cov.touching += after ? 1 : 0;
    cov.created += !before && after ? 1 : 0;
    cov.separated += before && !after ? 1 : 0;
    cov.clipped += after && cs.fn[k] == 0.0 ? 1 : 0;
    cov.sliding += after && cs.fn[k] > 0.0 && std::fabs(cs.ft[k]) == law.p.mu * cs.fn[k] ? 1 : 0;
  }
}

/// The state a few steps ahead without forces (x += s dt v): contacts form and break, as in
/// the next steps' force evaluations.
Particles drifted(Particles p, double by) {
  for (std::size_t k = 0; k < p.size(); ++k) {
    p.x[k] += by * p.vx[k];
    p.y[k] += by * p.vy[k];
  }
  return p;
}

/// Expects every count of `got` above the one of `floor`.
void expect_covers(const Coverage& got, const Coverage& floor) {
  EXPECT_GT(got.tails, floor.tails);
  EXPECT_GT(got.long_tails, floor.long_tails);
  EXPECT_GT(got.touching, floor.touching);
  EXPECT_GT(got.created, floor.created);
  EXPECT_GT(got.separated, floor.separated);
  EXPECT_GT(got.sliding, floor.sliding);
  EXPECT_GT(got.clipped, floor.clipped);
}

TEST(PairKernels, SimdMatchesScalarBitForBitOnATappedBed) {
  SKIP_WITHOUT_SIMD();
  DepositParams d;
  d.n = 150;
  d.width = 8.0;
  d.seed = 3;
  WorldConfig config;
  config.width = d.width;
  World world(config, random_column(d));
  EquilibriumParams settle;
  settle.max_relax = 6.0;
  EquilibriumDetector detector(settle);
  relax(world, detector);
  const double dt = config.dt;
  Coverage cov;
  // Through the tap (box rising and falling, grains in flight, colliding and landing) and the
  // first part of the relaxation, every 40 steps: the state of the next force evaluation and
  // one 20 steps further on.
  for (std::uint64_t k = 1; k <= 6000; ++k) {
    world.step(test::tap_box(k, dt));
    if (k % 40 != 0) continue;
    const Particles& p = world.particles();
    const PairList pairs = detail::tracked_pairs(cell_list_pairs(p, config.skin), world.contacts());
    const ContactLaw law{config.contact};
    expect_kernels_agree(drifted(p, dt), pairs, law, dt, detail::PlainSeparation{}, cov);
    expect_kernels_agree(drifted(p, 20.0 * dt), pairs, law, dt, detail::PlainSeparation{}, cov);
  }
  // Coverage (measured: 31461 touching, 484 created, 559 separated, 7402 sliding, 1853 with
  // fn clipped at 0; 230 of 300 evaluations with a scalar tail).
  EXPECT_EQ(cov.evaluations, 300);
  expect_covers(cov, {.tails = 0,
                      .touching = 20000,
                      .created = 200,
                      .separated = 200,
                      .sliding = 3000,
                      .clipped = 500});
}

TEST(PairKernels, SimdMatchesScalarBitForBitOnACompressedPeriodicPacking) {
  SKIP_WITHOUT_SIMD();
  PeriodicWorld world = test::dilute_periodic(200, 7);
  change_phi(world, 0.84, 0.05);
  const double dt = world.config().dt;
  Coverage cov;
  std::size_t across = 0;  // touching pairs whose minimum image crosses the box edge
  for (int round = 0; round < 40; ++round) {
    for (int s = 0; s < 50; ++s) world.step(world.side() * (1.0 - 0.05 * dt));
    const Particles& p = world.particles();
    const double side = world.side();
    const PairList pairs = detail::tracked_pairs(
        periodic_cell_list_pairs(p, side, world.config().skin), world.contacts());
    for (std::size_t k = 0; k < pairs.size(); ++k)
      across += pairs.touching[k] && std::fabs(p.x[pairs.i[k]] - p.x[pairs.j[k]]) > 0.5 * side;
    // Drifted states are not wrapped back into the box: the minimum image takes either.
    const ContactLaw law{world.config().contact};
    const detail::MinimumImage image(side);
    expect_kernels_agree(drifted(p, dt), pairs, law, dt, image, cov);
    expect_kernels_agree(drifted(p, 500.0 * dt), pairs, law, dt, image, cov);
    expect_kernels_agree(p, pairs, law, 0.0, image, cov);  // dt 0: PeriodicWorld::set_side
  }
  // Coverage (measured: 729 touching across the edge, 47387 touching, 122 created, 258
  // separated, 1312 sliding, 45 clipped; 27 of 120 evaluations with a scalar tail).
  EXPECT_GT(across, 300u);
  expect_covers(cov, {.tails = 0,
                      .touching = 20000,
                      .created = 50,
                      .separated = 100,
                      .sliding = 500,
                      .clipped = 10});
}

// Hand-made pairs at the edges of every branch of the loop, with the scalar loop's decisions
// checked too: a pair exactly at contact distance (d2 == reach^2: not touching), a separated
// pair that was touching (reset), an approaching one, one separating fast (fn < 0 clipped to
// 0), and sliding in both directions (|ft| capped at mu fn, the spring reset). The 7 pairs come
// twice, 14 in all, so that each case is in a vector group of both kernels (AVX2: pairs 0-11,
// AVX-512: 0-7) and the scalar tails run too (12-13 and 8-13).
TEST(PairKernels, SimdMatchesScalarBitForBitOnEdgeCases) {
  SKIP_WITHOUT_SIMD();
  Particles p;
  PairList pairs;
  const double gap[7] = {1.0, 1.2, 0.99, 0.999, 0.99, 0.99, 0.995};  // centre distances
  for (std::uint32_t copy = 0; copy < 2; ++copy) {
    // Grains 2k and 2k + 1 form pair k, along x, far from the other pairs.
    const std::uint32_t first = 14 * copy;  // first grain of the copy
    for (int k = 0; k < 7; ++k) {
      p.add(10.0 * (7 * copy + k), 0.0, 0.5, kUnitDensity);
      p.add(10.0 * (7 * copy + k) + gap[k], 0.0, 0.5, kUnitDensity);
    }
    // n = (-1, 0) for every pair (i left of j), t = (0, -1).
    p.vx[first + 5] = -1.0;      // pair 2 approaching: vn = (v_i - v_j).n = -1
    p.vx[first + 7] = 50.0;      // pair 3 separating fast: vn = 50, fn = kn delta - gamma_n vn < 0
    p.vy[first + 9] = 30.0;      // pair 4 sliding: vt = 30, ft far below -mu fn
    p.vy[first + 11] = -30.0;    // pair 5 sliding the other way
    p.omega[first + 12] = 20.0;  // pair 6 spinning: vt = -R w
  }
  std::vector<IndexPair> candidates;
  for (std::uint32_t k = 0; k < 14; ++k) candidates.emplace_back(2 * k, 2 * k + 1);
  pairs = carry_springs(PairList{}, candidates);
  for (const std::size_t first : {0u, 7u}) {  // first pair of each copy
    pairs.touching[first + 1] = 1;            // pair 1 was touching and is now apart: reset
    pairs.xi[first + 1] = 1e-3;
    pairs.fn[first + 1] = 5.0;
    pairs.ft[first + 1] = -1.0;
    pairs.touching[first + 4] = 1;  // pair 4 has a spring beyond the Coulomb limit
    pairs.xi[first + 4] = 5e-3;
  }
  const ContactLaw law{};
  Coverage cov;
  expect_kernels_agree(p, pairs, law, 1e-4, detail::PlainSeparation{}, cov);
  // The scalar loop's decisions (first copy), which the comparison above extends to the SIMD
  // kernels.
  Particles q = p;
  std::vector<double> scratch;
  detail::add_pair_forces(pairs, q, law, 1e-4, detail::PlainSeparation{}, scratch,
                          PairKernel::Scalar);
  EXPECT_EQ(pairs.touching, (std::vector<std::uint8_t>{0, 0, 1, 1, 1, 1, 1, 0, 0, 1, 1, 1, 1, 1}));
  EXPECT_EQ(pairs.xi[1], 0.0);
  EXPECT_EQ(pairs.fn[1], 0.0);
  EXPECT_EQ(pairs.ft[1], 0.0);
  EXPECT_EQ(pairs.fn[3], 0.0);  // clipped
  for (const std::size_t k : {4u, 5u}) {
    EXPECT_GT(pairs.fn[k], 0.0);
    EXPECT_EQ(std::fabs(pairs.ft[k]), law.p.mu * pairs.fn[k]);  // sliding
    EXPECT_EQ(pairs.xi[k], -pairs.ft[k] / law.p.ks);
  }
  EXPECT_LT(pairs.ft[4] * pairs.ft[5], 0.0);  // opposite directions
}

TEST(PairKernels, EveryKernelRejectsCoincidentCentres) {
  Particles p;
  for (int k = 0; k < 9; ++k) p.add(0.9 * k, 0.0, 0.5, kUnitDensity);  // a touching chain
  p.x[6] = p.x[5];  // grains 5 and 6 on one centre
  std::vector<IndexPair> candidates;
  for (std::uint32_t k = 0; k + 1 < 9; ++k) candidates.emplace_back(k, k + 1);
  for (const PairKernel kernel : {PairKernel::Scalar, PairKernel::Avx2, PairKernel::Avx512}) {
    if (!detail::cpu_runs(kernel)) continue;
    Particles q = p;
    PairList pairs = carry_springs(PairList{}, candidates);
    std::vector<double> scratch;
    EXPECT_THROW(detail::add_pair_forces(pairs, q, ContactLaw{}, 1e-4, detail::PlainSeparation{},
                                         scratch, kernel),
                 RuntimeError);
  }
}

}  // namespace
}  // namespace gn::dem
