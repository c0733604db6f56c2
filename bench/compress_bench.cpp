// Speed of the periodic world under compression: particle-steps per second.
//
//   BM_CompressStep1024  1024 bidisperse grains (50:50, ratio 1.4, mu 0.5) near phi = 0.84,
//                        stepped while the box shrinks at the compress default rate 1e-3
//                        (PeriodicWorld::step(side_next)): what compress does between probes.
//
// Counters as BM_Step512 (tap_bench.cpp): items_per_second = particle-steps per second,
// ns_per_particle_step its inverse in ns (wall clock, timed work only). The packing
// (gn::bench::compressed_packing, settled_bed.hpp) is made once per process (not timed, a few
// seconds): random start at phi 0.5, compressed at rate 2e-2 to 0.83, then at 1e-3 to 0.84 so
// that its contacts are those of a slow compression. The world goes on compressing across
// iterations (1000 steps each shrink phi by only 2e-4 relative).
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdint>

#include "gn/dem/periodic_world.hpp"
#include "settled_bed.hpp"

namespace {

namespace dem = gn::dem;
using Clock = std::chrono::steady_clock;

void BM_CompressStep1024(benchmark::State& state) {
  dem::PeriodicWorld world = gn::bench::compressed_packing();
  const auto n = static_cast<double>(world.particles().size());
  const auto steps_per_iteration = static_cast<std::uint64_t>(state.range(0));
  const double shrink = 1.0 - 1e-3 * world.config().dt;  // true strain rate 1e-3
  const std::uint64_t rebuilds0 = world.rebuilds();
  double elapsed_ns = 0.0;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    for (std::uint64_t s = 0; s < steps_per_iteration; ++s) world.step(world.side() * shrink);
    benchmark::DoNotOptimize(world.particles().x.data());
    elapsed_ns += std::chrono::duration<double, std::nano>(Clock::now() - t0).count();
  }
  const double steps =
      static_cast<double>(state.iterations()) * static_cast<double>(steps_per_iteration);
  state.SetItemsProcessed(static_cast<std::int64_t>(steps * n));
  state.counters["ns_per_particle_step"] = elapsed_ns / (steps * n);
  state.counters["phi"] = world.phi();
  state.counters["contacts"] = static_cast<double>(world.contacts().size());
  state.counters["rebuilds_per_1000_steps"] =
      1000.0 * static_cast<double>(world.rebuilds() - rebuilds0) / steps;
}
BENCHMARK(BM_CompressStep1024)
    ->Arg(1000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(1.0);

}  // namespace
