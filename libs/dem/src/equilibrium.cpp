// Contact-set signature of the load-bearing grains and the speed test.
#include "gn/dem/equilibrium.hpp"

#include <algorithm>
#include <cmath>

namespace gn::dem {
namespace {

/// Per grain: 1 if it is a free roller, its only contact being the floor. `count` is the
/// number of contacts of each grain (walls included), `contacts` the live contacts.
std::vector<char> free_rollers(const std::vector<ContactRecord>& contacts,
                               const std::vector<int>& count) {
  std::vector<char> on_floor(count.size(), 0);
  for (const ContactRecord& c : contacts)
    if (c.j == static_cast<std::int32_t>(Wall::Floor)) on_floor[static_cast<std::size_t>(c.i)] = 1;
  for (std::size_t k = 0; k < count.size(); ++k) on_floor[k] = on_floor[k] && count[k] == 1;
  return on_floor;
}

int count_of(const std::vector<char>& flags) {
  return static_cast<int>(std::count(flags.begin(), flags.end(), 1));
}

}  // namespace

int count_free_rollers(const World& world) {
  return count_of(free_rollers(world.contacts(), world.contact_counts()));
}

void EquilibriumDetector::reset(std::uint64_t step) {
  start_ = step;
  stable_since_ = step;
  signature_.clear();
  have_signature_ = false;
  rattlers_ = 0;
}

bool EquilibriumDetector::update(const World& world) {
  const std::uint64_t step = world.steps();
  if ((step - start_) % p_.check_every != 0) return false;

  const std::vector<ContactRecord> contacts = world.contacts();
  const std::vector<int> count = world.contact_counts();
  const std::vector<char> roller = free_rollers(contacts, count);
  std::vector<std::int64_t> signature;
  signature.reserve(contacts.size());
  for (const ContactRecord& c : contacts)
    signature.push_back((static_cast<std::int64_t>(c.i) << 32) + (c.j + 8));
  rattlers_ = count_of(roller);
  const bool all_touch = std::find(count.begin(), count.end(), 0) == count.end();

  if (!have_signature_ || signature != signature_) {
    signature_ = std::move(signature);
    have_signature_ = true;
    stable_since_ = step;
    return false;
  }
  if (!all_touch || step - stable_since_ < p_.stable_steps) return false;

  const Particles& p = world.particles();
  const double v2 = p_.v_tol * p_.v_tol;
  for (std::size_t k = 0; k < p.size(); ++k) {
    if (roller[k]) continue;  // free roller
    const double spin = p.r[k] * p.omega[k];
    if (p.vx[k] * p.vx[k] + p.vy[k] * p.vy[k] > v2 || spin * spin > v2) return false;
  }
  return true;
}

}  // namespace gn::dem
