// fixed_work: the work of the gn_bench benchmarks in fixed amounts, for instruction counts.
// Timings on a shared machine move by tens of percent; callgrind's instruction counts do not:
//
//   valgrind --tool=callgrind --toggle-collect='*measure_*' build/bench/fixed_work MODE
//
// MODE: `step` (BM_Step512: 2000 steps of the settled bed at rest), `tap` (BM_TapCycle512: one
// Gamma = 4 tap and relaxation of the settled bed), `compress` (BM_CompressStep1024: 2000
// compressing steps of the bench's periodic packing). Only the measure_* functions are counted
// (not the settling or the compression that makes the start). Prints the first grain's final x
// with all digits, so two builds can be checked to compute the same trajectory.
#include <cstdint>
#include <cstdio>
#include <numbers>
#include <string_view>

#include "gn/dem/equilibrium.hpp"
#include "gn/dem/periodic_world.hpp"
#include "gn/dem/tap_protocol.hpp"
#include "gn/dem/world.hpp"
#include "settled_bed.hpp"

namespace {

namespace dem = gn::dem;

constexpr int kSteps = 2000;

[[gnu::noinline]] void measure_step(dem::World& world) {
  for (int s = 0; s < kSteps; ++s) world.step(dem::BoxState{});
}

[[gnu::noinline]] std::uint64_t measure_tap(dem::World& world) {
  dem::TapParams tap;
  tap.gamma = 4.0;
  tap.nu = dem::kLiteralPaperNu;  // the tap of lammps/in.tap (3183 steps of motion)
  dem::EquilibriumDetector detector(dem::EquilibriumParams{});
  return dem::tap(world, tap, detector).steps;
}

[[gnu::noinline]] void measure_compress(dem::PeriodicWorld& world) {
  const double shrink = 1.0 - 1e-3 * world.config().dt;  // as BM_CompressStep1024
  for (int s = 0; s < kSteps; ++s) world.step(world.side() * shrink);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string_view mode = argc > 1 ? argv[1] : "";
  if (mode == "compress") {
    dem::PeriodicWorld world = gn::bench::compressed_packing();
    measure_compress(world);
    std::printf("compress: %d steps, x[0] %.17g\n", kSteps, world.particles().x[0]);
    return 0;
  }
  dem::World world = gn::bench::settled_bed();
  if (mode == "step") {
    measure_step(world);
    std::printf("step: %d steps, x[0] %.17g\n", kSteps, world.particles().x[0]);
  } else if (mode == "tap") {
    const std::uint64_t steps = measure_tap(world);
    std::printf("tap: %llu steps, x[0] %.17g\n", static_cast<unsigned long long>(steps),
                world.particles().x[0]);
  } else {
    std::fprintf(stderr, "usage: fixed_work step|tap|compress\n");
    return 2;
  }
  return 0;
}
