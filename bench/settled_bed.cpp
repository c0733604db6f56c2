#include "settled_bed.hpp"

#include <map>

#include "gn/dem/compression.hpp"
#include "gn/dem/equilibrium.hpp"

namespace gn::bench {

dem::DepositParams bed_deposit_params() {
  dem::DepositParams p;  // n 512, radius 0.5, width 13.39 (the paper's bed)
  p.seed = kBedSeed;
  return p;
}

namespace {
struct Bed {
  dem::World world;
  dem::RelaxResult relax;
};

Bed make_bed(const dem::DepositParams& dep) {
  dem::WorldConfig config;  // the paper's contact law, dt, gravity
  config.width = dep.width;
  dem::World world(config, dem::random_column(dep));
  dem::EquilibriumDetector detector(dem::EquilibriumParams{});
  const dem::RelaxResult relax = dem::relax(world, detector);
  return Bed{std::move(world), relax};
}
}  // namespace

const dem::World& settled_bed(dem::RelaxResult* relax) {
  static const Bed bed = make_bed(bed_deposit_params());  // thread-safe one-time initialisation
  if (relax != nullptr) *relax = bed.relax;
  return bed.world;
}

const dem::World& settled_bed_of(int n) {
  const dem::DepositParams paper = bed_deposit_params();
  if (n == paper.n) return settled_bed();
  // Benchmarks run on one thread. A std::map never moves its elements, so references stay valid.
  static std::map<int, const Bed> beds;
  auto found = beds.find(n);
  if (found == beds.end()) {
    dem::DepositParams dep = paper;
    dep.n = n;
    dep.width = paper.width * n / paper.n;
    found = beds.emplace(n, make_bed(dep)).first;
  }
  return found->second.world;
}

const dem::PeriodicWorld& compressed_packing() {
  static const dem::PeriodicWorld packing = [] {
    dem::BidisperseParams grains;  // n 1024, ratio 1.4, seed 1
    grains.phi_start = 0.5;
    const dem::PeriodicState start = dem::random_periodic(grains);
    dem::PeriodicWorld world(dem::PeriodicConfig{}, start.particles, start.side);
    dem::change_phi(world, 0.83, 2e-2);
    dem::change_phi(world, 0.84, 1e-3);
    return world;
  }();
  return packing;
}

}  // namespace gn::bench
