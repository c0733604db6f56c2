// Speed of the simulator on the paper's bed: particle-steps per second.
//
//   BM_TapCycle512  one full Gamma = 4 tap (half-sine box motion at the paper's literal
//                   nu = pi/2, the tap of bench/lammps/in.tap) and relaxation to equilibrium with
//                   the default detector, from the settled 512-grain deposit: the fixed work that
//                   bench/compare-lammps times LAMMPS on, not the presets' tap (BM_TapScaling).
//   BM_Step512      the settled bed stepped at rest, in runs as dem::relax steps it: the bare
//                   cost of a step.
//   BM_TapScaling/N one Gamma = 4 tap as the presets tap (nu = kPaperNu) of a bed of N = 512,
//                   2048, 8192 grains in a box widened with N (same height): the cost per
//                   particle-step should not grow with N (cell lists, per-grain work).
//   BM_StepScaling/N the same beds stepped at rest.
//
// items_per_second = particle-steps per second (steps * 512); ns_per_particle_step is its
// inverse in ns (wall clock, measured around the timed work only). Both use wall-clock time
// (UseRealTime). The bed is settled once per process
// (settled_bed(), a few seconds, not timed); each TapCycle iteration taps a fresh copy of it, so
// every iteration does bit-identical work.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <numbers>

#include "gn/dem/equilibrium.hpp"
#include "gn/dem/tap_protocol.hpp"
#include "gn/dem/world.hpp"
#include "settled_bed.hpp"

namespace {

using gn::bench::settled_bed;
using gn::bench::settled_bed_of;
namespace dem = gn::dem;

using Clock = std::chrono::steady_clock;

/// Wall-clock nanoseconds between two instants.
double ns_between(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::nano>(b - a).count();
}

/// Steps of the tap during which the box moves: k = 1, 2, ... while k dt < 1/(2 nu), as in
/// dem::tap (3183 for the paper's nu and dt); the motion's last step, with the box at rest,
/// is not counted.
std::uint64_t motion_steps(const dem::TapParams& tap, double dt, double g) {
  std::uint64_t steps = 0;
  dem::for_each_tap_step(tap, dt, g, [&steps](const dem::BoxState&) { ++steps; });
  return steps - 1;
}

/// Each iteration taps a fresh copy of `bed` once (dem::tap, the default detector) and times
/// the tap; counters: ns per particle-step and, per tap, steps, motion steps, relaxation time,
/// rebuilds, contacts at the end and capped relaxations (identical in every iteration).
void time_taps(benchmark::State& state, const dem::World& bed, const dem::TapParams& tap) {
  const auto n = static_cast<double>(bed.particles().size());
  const dem::EquilibriumParams eq{};  // the detector defaults, as tapsim uses them

  std::uint64_t steps = 0;
  std::uint64_t rebuilds = 0;
  double relax_time = 0.0;
  double capped = 0.0;
  double contacts = 0.0;
  double elapsed_ns = 0.0;  // the timed part only, measured here for ns_per_particle_step
  for (auto _ : state) {
    state.PauseTiming();
    dem::World world = bed;
    dem::EquilibriumDetector detector(eq);
    const std::uint64_t rebuilds0 = world.rebuilds();
    state.ResumeTiming();

    const auto t0 = Clock::now();
    const dem::RelaxResult r = dem::tap(world, tap, detector);
    benchmark::DoNotOptimize(world.particles().x.data());
    const auto t1 = Clock::now();

    state.PauseTiming();
    elapsed_ns += ns_between(t0, t1);
    steps += r.steps;
    rebuilds += world.rebuilds() - rebuilds0;
    relax_time += r.relax_time;
    capped += r.capped ? 1.0 : 0.0;
    contacts += static_cast<double>(world.contacts().size());
    state.ResumeTiming();
  }
  const double particle_steps = static_cast<double>(steps) * n;
  state.SetItemsProcessed(static_cast<std::int64_t>(particle_steps));
  state.counters["ns_per_particle_step"] = elapsed_ns / particle_steps;
  // Per tap (averaged over iterations; identical in every iteration).
  const auto avg = benchmark::Counter::kAvgIterations;
  state.counters["tap_steps"] = benchmark::Counter(static_cast<double>(steps), avg);
  state.counters["motion_steps"] =
      static_cast<double>(motion_steps(tap, bed.config().dt, bed.config().gravity));
  state.counters["relax_time"] = benchmark::Counter(relax_time, avg);
  state.counters["rebuilds"] = benchmark::Counter(static_cast<double>(rebuilds), avg);
  state.counters["contacts"] = benchmark::Counter(contacts, avg);
  state.counters["capped"] = benchmark::Counter(capped, avg);
}

/// Steps `world` with the box at rest, `steps_per_iteration` steps per iteration;
/// counter: ns per particle-step.
void time_steps_at_rest(benchmark::State& state, dem::World world,
                        std::uint64_t steps_per_iteration) {
  const auto n = static_cast<double>(world.particles().size());
  const dem::BoxState rest{};
  const std::uint64_t kRun = dem::EquilibriumParams{}.check_every;
  double elapsed_ns = 0.0;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    // In runs of the detector's check interval, as dem::relax steps a bed at rest.
    for (std::uint64_t s = 0; s < steps_per_iteration; s += kRun)
      world.advance([&](const auto& step) {
        for (std::uint64_t k = s; k < std::min(s + kRun, steps_per_iteration); ++k) step(rest);
      });
    benchmark::DoNotOptimize(world.particles().x.data());
    elapsed_ns += ns_between(t0, Clock::now());
  }
  const double particle_steps =
      static_cast<double>(state.iterations()) * static_cast<double>(steps_per_iteration) * n;
  state.SetItemsProcessed(static_cast<std::int64_t>(particle_steps));
  state.counters["ns_per_particle_step"] = elapsed_ns / particle_steps;
}

void BM_TapCycle512(benchmark::State& state) {
  dem::TapParams tap;
  tap.gamma = 4.0;
  tap.nu = dem::kLiteralPaperNu;  // the tap of lammps/in.tap (3183 steps of motion)
  time_taps(state, settled_bed(), tap);
}
// One tap is ~1e5 steps (about a second or more): three iterations, reported in ms.
BENCHMARK(BM_TapCycle512)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

void BM_Step512(benchmark::State& state) {
  time_steps_at_rest(state, settled_bed(), static_cast<std::uint64_t>(state.range(0)));
}
BENCHMARK(BM_Step512)->Arg(1000)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(1.0);

void BM_TapScaling(benchmark::State& state) {
  const dem::World& bed = settled_bed_of(static_cast<int>(state.range(0)));
  dem::TapParams tap;  // nu = dem::kPaperNu, as tapsim and the presets tap
  tap.gamma = 4.0;
  time_taps(state, bed, tap);
  state.counters["width"] = bed.config().width;
}
// One tap of 8192 grains is ~2e5 steps (tens of seconds): one iteration each.
BENCHMARK(BM_TapScaling)
    ->Arg(512)
    ->Arg(2048)
    ->Arg(8192)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);

void BM_StepScaling(benchmark::State& state) {
  time_steps_at_rest(state, settled_bed_of(static_cast<int>(state.range(0))), 1000);
}
BENCHMARK(BM_StepScaling)
    ->Arg(512)
    ->Arg(2048)
    ->Arg(8192)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(1.0);

}  // namespace
