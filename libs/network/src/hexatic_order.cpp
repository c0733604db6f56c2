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
      // exp(6 i theta) = (z / |z|)^6 for the bond z = dx + i dy: z^2 = a + i b, z^6 = (a + i b)^3,
      // over |z|^6. Rejected: atan2, cos and sin, the definition written out, with which the
      // order took half as long again (BM_HexaticOrder512); both round to a few 1e-16.
      const Vec2 d = centre_separation(packing_, i, j);
      const double a = d.x() * d.x() - d.y() * d.y(), b = 2.0 * d.x() * d.y();
      const double r2 = d.x() * d.x() + d.y() * d.y(), r6 = r2 * r2 * r2;
      re += (a * a * a - 3.0 * a * b * b) / r6;
      im += (3.0 * a * a * b - b * b * b) / r6;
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
