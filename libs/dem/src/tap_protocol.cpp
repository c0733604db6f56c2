// Half-sine tap and relaxation loop.
#include "gn/dem/tap_protocol.hpp"

#include <algorithm>
#include <cmath>

#include "gn/core/error.hpp"

namespace gn::dem {

RelaxResult relax(World& world, EquilibriumDetector& detector) {
  const auto& eq = detector.params();
  const double dt = world.config().dt;
  const auto max_steps = static_cast<std::uint64_t>(std::ceil(eq.max_relax / dt));
  const std::uint64_t start = world.steps();
  detector.reset(start);
  RelaxResult result;
  while (true) {
    if (detector.update(world)) break;
    const std::uint64_t done = world.steps() - start;
    if (done >= max_steps) {
      result.capped = true;
      break;
    }
    // Until the detector's next check (or the cap) nothing looks at the world: one run of
    // steps. The detector's update() between its checks does nothing.
    const std::uint64_t run = std::min(detector.steps_to_check(world.steps()), max_steps - done);
    world.advance([run](const auto& step) {
      for (std::uint64_t k = 0; k < run; ++k) step(BoxState{0.0, 0.0});
    });
  }
  result.relax_time = static_cast<double>(world.steps() - start) * dt;
  // Of the state the relaxation ends in: a capped one ends between two checks, so the
  // detector's count (of its last check) may be of an earlier state.
  result.rattlers = count_free_rollers(world);
  result.steps = world.steps() - start;
  return result;
}

RelaxResult tap(World& world, const TapParams& tap, EquilibriumDetector& detector) {
  if (!(tap.gamma >= 0.0)) usage_error("tap intensity Gamma must be >= 0, got {}", tap.gamma);
  const std::uint64_t start = world.steps();
  world.advance([&tap, &world](const auto& step) {
    for_each_tap_step(tap, world.config().dt, world.config().gravity, step);
  });
  RelaxResult result = relax(world, detector);
  result.steps = world.steps() - start;
  return result;
}

}  // namespace gn::dem
