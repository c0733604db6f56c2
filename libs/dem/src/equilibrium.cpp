// Contact-set signature of the load-bearing grains and the speed test.
#include "gn/dem/equilibrium.hpp"

#include <algorithm>
#include <cmath>

namespace gn::dem {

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

  // The contact set as keys (i << 32) + (j + 8), in the order of World::contacts(), and each
  // grain's contacts, from one walk over the live contacts (no contact records built).
  const std::size_t n = world.particles().size();
  count_.assign(n, 0);
  on_floor_.assign(n, 0);
  fresh_.clear();
  world.for_each_contact([this](std::int32_t i, std::int32_t j) {
    fresh_.push_back((static_cast<std::int64_t>(i) << 32) + (j + 8));
    ++count_[static_cast<std::size_t>(i)];
    if (j >= 0) ++count_[static_cast<std::size_t>(j)];
    if (j == static_cast<std::int32_t>(Wall::Floor)) on_floor_[static_cast<std::size_t>(i)] = 1;
  });
  const std::vector<int>& count = count_;
  const std::vector<char>& on_floor = on_floor_;
  rattlers_ = 0;
  for (std::size_t k = 0; k < n; ++k) rattlers_ += (count[k] == 1 && on_floor[k]) ? 1 : 0;
  const bool all_touch = std::find(count.begin(), count.end(), 0) == count.end();

  if (!have_signature_ || fresh_ != signature_) {
    signature_.swap(fresh_);
    have_signature_ = true;
    stable_since_ = step;
    return false;
  }
  if (!all_touch || step - stable_since_ < p_.stable_steps) return false;

  const Particles& p = world.particles();
  const double v2 = p_.v_tol * p_.v_tol;
  for (std::size_t k = 0; k < p.size(); ++k) {
    if (count[k] == 1 && on_floor[k]) continue;  // free roller
    const double spin = p.r[k] * p.omega[k];
    if (p.vx[k] * p.vx[k] + p.vy[k] * p.vy[k] > v2 || spin * spin > v2) return false;
  }
  return true;
}

}  // namespace gn::dem
