// Speed of the grain-grain force loop alone (libs/dem/src/pair_forces.hpp), per kernel:
//
//   BM_PairForces512/K  one force evaluation of the settled 512-grain bed's tracked pairs (the
//                       pairs within the skin of its lists now, with the bed's springs), K = 0
//                       scalar, 1 AVX2, 2 AVX-512; skipped where the CPU lacks the kernel.
//
// ns_per_pair is the time of one evaluation over the number of tracked pairs. The grains do not
// move between iterations, so every iteration finds the same touching pairs and does the same
// work (the springs advance and the forces add up; the kernels' selects do not branch on them).
// The kernels give bit-identical results (tests/dem/pair_forces_test.cpp).
#include <benchmark/benchmark.h>

#include <cstddef>
#include <vector>

#include "gn/dem/cell_list.hpp"
#include "gn/dem/contact_law.hpp"
#include "gn/dem/pair_list.hpp"
#include "gn/dem/world.hpp"
#include "pair_forces.hpp"
#include "settled_bed.hpp"

namespace {

namespace dem = gn::dem;
using dem::detail::PairKernel;

void BM_PairForces512(benchmark::State& state) {
  const auto kernel = static_cast<PairKernel>(state.range(0));
  if (!dem::detail::cpu_runs(kernel)) {
    state.SkipWithError("this CPU does not run the kernel");
    return;
  }
  const dem::World& bed = gn::bench::settled_bed();
  dem::Particles p = bed.particles();
  const dem::PairList start =
      dem::detail::tracked_pairs(dem::cell_list_pairs(p, bed.skin()), bed.contacts());
  const dem::ContactLaw law{bed.config().contact};
  const double dt = bed.config().dt;
  dem::PairList pairs = start;
  std::vector<double> scratch;
  for (auto _ : state) {
    dem::detail::add_pair_forces(pairs, p, law, dt, dem::detail::PlainSeparation{}, scratch,
                                 kernel);
    benchmark::DoNotOptimize(p.fx.data());
  }
  state.counters["pairs"] = static_cast<double>(start.size());
  state.counters["ns_per_pair"] = benchmark::Counter(
      static_cast<double>(start.size()),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_PairForces512)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);

}  // namespace
