// psi6 per grain from its near neighbours; a region's mean psi6 and crystalline fraction.
#include "gn/network/hexatic_order.hpp"

#include <cmath>

#include "gn/core/error.hpp"
#include "gn/network/near_neighbours.hpp"

namespace gn::network {

void HexaticOrder::run() {
  const int n = packing_.size();
  const NearNeighbours near = near_neighbours(packing_, cutoff_);
  psi6_.assign(n, 0.0);
  n_neighbours_.assign(n, 0);
  for (int i = 0; i < n; ++i) {
    double re = 0.0, im = 0.0;
    for (const int j : near.of(i)) {
      const Vec2 d = centre_separation(packing_, i, j);
      const double angle = 6.0 * std::atan2(d.y(), d.x());
      re += std::cos(angle);
      im += std::sin(angle);
    }
    n_neighbours_[i] = near.count(i);
    if (n_neighbours_[i] > 0) psi6_[i] = std::hypot(re, im) / n_neighbours_[i];
  }
}

RegionOrder HexaticOrder::over(const Region& region) const {
  GN_ASSERT(static_cast<int>(psi6_.size()) == packing_.size());  // run() first
  RegionOrder o;
  double sum = 0.0;
  for (int i = 0; i < packing_.size(); ++i) {
    if (n_neighbours_[i] == 0 || !region.contains(packing_.x[i], packing_.y[i])) continue;
    ++o.n_grains;
    sum += psi6_[i];
    if (crystalline(i)) ++o.n_crystalline;
  }
  if (o.n_grains > 0) {
    o.mean_psi6 = sum / o.n_grains;
    o.crystalline_fraction = static_cast<double>(o.n_crystalline) / o.n_grains;
  }
  return o;
}

}  // namespace gn::network
