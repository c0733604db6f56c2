#include "settled_bed.hpp"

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

Bed make_bed() {
  const dem::DepositParams dep = bed_deposit_params();
  dem::WorldConfig config;  // the paper's contact law, dt, gravity
  config.width = dep.width;
  dem::World world(config, dem::random_column(dep));
  dem::EquilibriumDetector detector(dem::EquilibriumParams{});
  const dem::RelaxResult relax = dem::relax(world, detector);
  return Bed{std::move(world), relax};
}
}  // namespace

const dem::World& settled_bed(dem::RelaxResult* relax) {
  static const Bed bed = make_bed();  // thread-safe one-time initialisation
  if (relax != nullptr) *relax = bed.relax;
  return bed.world;
}

}  // namespace gn::bench
