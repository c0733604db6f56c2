// The local hexatic order written out from its definition over every pair of grains: the
// reference that gn::network's cell list and what netan analyze stores are checked against.
// O(N^2), tests only; it uses nothing of gn::network, and writes exp(6 i theta) with atan2, cos
// and sin where the library takes the sixth power of the unit bond.
#pragma once

#include <cmath>
#include <functional>
#include <optional>
#include <vector>

namespace gn::test {

/// Grains as a test has them: centres and radii, and the sides of a periodic box if any.
struct Disks {
  std::vector<double> x, y, r;
  std::optional<double> box_x, box_y;
};

/// Per grain: its neighbours (ascending) and psi6 (0 without neighbours).
struct ReferenceOrder {
  std::vector<std::vector<int>> neighbours;
  std::vector<double> psi6;
};

/// Neighbours: |x_j - x_i| < cutoff (r_i + r_j), the nearest image in a periodic box; psi6_i =
/// |(1/n_i) sum_j exp(6 i theta_ij)|.
inline ReferenceOrder hexatic_by_all_pairs(const Disks& d, double cutoff) {
  const auto nearest = [](double v, const std::optional<double>& side) {
    return side ? v - *side * std::nearbyint(v / *side) : v;
  };
  const std::size_t n = d.x.size();
  ReferenceOrder out{std::vector<std::vector<int>>(n), std::vector<double>(n, 0.0)};
  for (std::size_t i = 0; i < n; ++i) {
    double re = 0.0, im = 0.0;
    for (std::size_t j = 0; j < n; ++j) {
      const double dx = nearest(d.x[j] - d.x[i], d.box_x);
      const double dy = nearest(d.y[j] - d.y[i], d.box_y);
      const double reach = cutoff * (d.r[i] + d.r[j]);
      if (j == i || dx * dx + dy * dy >= reach * reach) continue;
      out.neighbours[i].push_back(static_cast<int>(j));
      re += std::cos(6.0 * std::atan2(dy, dx));
      im += std::sin(6.0 * std::atan2(dy, dx));
    }
    if (!out.neighbours[i].empty())
      out.psi6[i] = std::hypot(re, im) / static_cast<double>(out.neighbours[i].size());
  }
  return out;
}

/// Mean psi6 and crystalline share (6 neighbours and psi6 > 0.8) over the grains i with
/// keep(i) that have a neighbour; empty when there is none.
struct ReferenceRegion {
  double mean_psi6 = 0.0;
  double crystalline = 0.0;
};
inline std::optional<ReferenceRegion> reference_region(const ReferenceOrder& o,
                                                       const std::function<bool(int)>& keep) {
  double sum = 0.0;
  int counted = 0, crystal = 0;
  for (std::size_t i = 0; i < o.psi6.size(); ++i) {
    if (o.neighbours[i].empty() || !keep(static_cast<int>(i))) continue;
    sum += o.psi6[i];
    ++counted;
    if (o.neighbours[i].size() == 6 && o.psi6[i] > 0.8) ++crystal;
  }
  if (counted == 0) return std::nullopt;
  return ReferenceRegion{sum / counted, static_cast<double>(crystal) / counted};
}

}  // namespace gn::test
