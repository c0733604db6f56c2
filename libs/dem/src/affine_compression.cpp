// change_phi: the box side shrinks or grows step by step and lands exactly on the target phi.
#include "gn/dem/affine_compression.hpp"

#include <cmath>
#include <cstdint>

#include "gn/core/error.hpp"

namespace gn::dem {
namespace {

/// Steps between calls of a PhiProgress.
constexpr std::uint64_t kProgressEvery = 10000;

}  // namespace

void change_phi(PeriodicWorld& world, double phi_target, double rate, const PhiProgress& progress) {
  if (!(phi_target > 0.0 && phi_target < 1.0))
    usage_error("target packing fraction must be in (0, 1), got {}", phi_target);
  const double dt = world.config().dt;
  if (!(rate > 0.0 && rate * dt < 0.5))
    usage_error("compression rate must be in (0, {}), got {}", 0.5 / dt, rate);
  // phi = A / L^2 with A the grains' area: the side that gives phi_target.
  const double area = world.phi() * world.side() * world.side();
  const double target = std::sqrt(area / phi_target);
  const bool shrink = target < world.side();
  const double factor = shrink ? 1.0 - rate * dt : 1.0 + rate * dt;
  while (world.side() != target) {
    double next = world.side() * factor;
    if (shrink ? next < target : next > target) next = target;  // the last step lands on it
    world.step(next);
    if (progress && world.steps() % kProgressEvery == 0) progress(world.phi());
  }
}

}  // namespace gn::dem
