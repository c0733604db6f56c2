// The relaxation loop of a periodic packing: drag on, contact-set and speed test, drag off.
#include "gn/dem/drag_relaxation.hpp"

#include <cmath>
#include <utility>

#include "gn/core/error.hpp"
#include "gn/dem/contact_summary.hpp"

namespace gn::dem {
namespace {

void check_relax_params(const RelaxParams& q) {
  if (!(q.drag > 0.0)) usage_error("relaxation drag must be positive, got {}", q.drag);
  if (q.check_every == 0) usage_error("relaxation check_every must be positive");
  if (!(q.v_tol > 0.0)) usage_error("relaxation v_tol must be positive, got {}", q.v_tol);
  if (!(q.max_relax > 0.0)) usage_error("max_relax must be positive, got {}", q.max_relax);
}

}  // namespace

RelaxOutcome relax(PeriodicWorld& world, const RelaxParams& q) {
  check_relax_params(q);
  const double drag_before = world.config().drag;
  world.set_drag(q.drag);
  const double dt = world.config().dt;
  const auto max_steps = static_cast<std::uint64_t>(std::ceil(q.max_relax / dt));
  const std::uint64_t start = world.steps();
  std::uint64_t stable_since = start;
  ContactSet signature = contact_set(world.contacts());
  RelaxOutcome out;
  while (true) {
    const std::uint64_t done = world.steps() - start;
    if (done > 0 && done % q.check_every == 0) {
      ContactSet now = contact_set(world.contacts());
      if (now != signature) {
        signature = std::move(now);
        stable_since = world.steps();
      } else if (world.steps() - stable_since >= q.stable_steps && world.max_speed() < q.v_tol) {
        break;
      }
    }
    if (done >= max_steps) {
      out.capped = true;
      break;
    }
    world.step();
  }
  world.set_drag(drag_before);
  out.steps = world.steps() - start;
  out.relax_time = static_cast<double>(out.steps) * dt;
  return out;
}

}  // namespace gn::dem
