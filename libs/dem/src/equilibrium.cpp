// Contact-set signature of the load-bearing grains and the speed test.
#include "gn/dem/equilibrium.hpp"

#include <algorithm>
#include <cmath>

namespace gn::dem {
namespace {

/// One walk over the live contacts (World::for_each_contact: no forces, contact points or
/// records are computed): per grain its number of contacts, walls included (`count`), and
/// whether it is a free roller, its only contact being the floor (`roller`); and, if given,
/// the contact set's signature, one key per contact in the order of World::contacts().
void scan_contacts(const World& world, std::vector<int>& count, std::vector<char>& roller,
                   std::vector<std::int64_t>* signature) {
  const std::size_t n = world.particles().size();
  count.assign(n, 0);
  roller.assign(n, 0);  // first: touches the floor
  if (signature != nullptr) signature->clear();
  constexpr auto kFloor = static_cast<std::int32_t>(Wall::Floor);
  world.for_each_contact([&](std::int32_t i, std::int32_t j) {
    if (signature != nullptr) signature->push_back((static_cast<std::int64_t>(i) << 32) + (j + 8));
    ++count[static_cast<std::size_t>(i)];
    if (j >= 0)
      ++count[static_cast<std::size_t>(j)];
    else if (j == kFloor)
      roller[static_cast<std::size_t>(i)] = 1;
  });
  for (std::size_t k = 0; k < n; ++k) roller[k] = roller[k] && count[k] == 1;
}

int count_of(const std::vector<char>& flags) {
  return static_cast<int>(std::count(flags.begin(), flags.end(), 1));
}

}  // namespace

int count_free_rollers(const World& world) {
  std::vector<int> count;
  std::vector<char> roller;
  scan_contacts(world, count, roller, nullptr);
  return count_of(roller);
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

  // The scratch vectors keep their capacity from check to check: no allocation per check.
  scan_contacts(world, count_, roller_, &next_signature_);
  rattlers_ = count_of(roller_);
  const bool all_touch = std::find(count_.begin(), count_.end(), 0) == count_.end();

  if (!have_signature_ || next_signature_ != signature_) {
    std::swap(signature_, next_signature_);
    have_signature_ = true;
    stable_since_ = step;
    return false;
  }
  if (!all_touch || step - stable_since_ < p_.stable_steps) return false;

  const Particles& p = world.particles();
  const double v2 = p_.v_tol * p_.v_tol;
  for (std::size_t k = 0; k < p.size(); ++k) {
    if (roller_[k]) continue;  // free roller
    const double spin = p.r[k] * p.omega[k];
    if (p.vx[k] * p.vx[k] + p.vy[k] * p.vy[k] > v2 || spin * spin > v2) return false;
  }
  return true;
}

}  // namespace gn::dem
