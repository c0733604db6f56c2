// Random sequential placement of bidisperse disks in a periodic square.
#include "gn/dem/random_periodic.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <utility>
#include <vector>

#include "gn/core/error.hpp"
#include "gn/core/rng.hpp"
#include "separation.hpp"

namespace gn::dem {

PeriodicState random_periodic(const BidisperseParams& q) {
  if (q.n < 2) usage_error("number of grains must be at least 2, got {}", q.n);
  if (!(q.ratio >= 1.0)) usage_error("diameter ratio must be >= 1, got {}", q.ratio);
  // Random sequential addition jams near 0.55 (monodisperse disks); well below that it is fast.
  if (!(q.phi_start > 0.0 && q.phi_start <= 0.5))
    usage_error("starting packing fraction must be in (0, 0.5], got {}", q.phi_start);
  const auto n = static_cast<std::size_t>(q.n);
  const double r_small = 0.5, r_large = 0.5 * q.ratio;

  // Sizes by index: n/2 small, the rest large, in a random order (Fisher-Yates).
  Rng rng(q.seed);
  std::vector<double> radius(n, r_large);
  std::fill(radius.begin(), radius.begin() + static_cast<std::ptrdiff_t>(n / 2), r_small);
  for (std::size_t k = n - 1; k > 0; --k) {
    const auto m =
        std::min(k, static_cast<std::size_t>(rng.uniform() * static_cast<double>(k + 1)));
    std::swap(radius[k], radius[m]);
  }
  double area = 0.0;
  for (const double r : radius) area += std::numbers::pi * r * r;
  const double side = std::sqrt(area / q.phi_start);

  // Placement: large grains first, each at a uniform random point until it overlaps no
  // placed grain (minimum image). Placed grains are binned in cells at least 2 r_large wide,
  // so only the 3x3 wrapped block around a point can hold an overlapping grain.
  const int nc = std::max(1, static_cast<int>(std::floor(side / (2.0 * r_large))));
  const double w = side / nc;
  std::vector<std::vector<std::size_t>> cell(static_cast<std::size_t>(nc) * nc);
  const auto cell_index = [&](double x, double y) {
    const int cx = std::min(nc - 1, static_cast<int>(x / w));
    const int cy = std::min(nc - 1, static_cast<int>(y / w));
    return std::pair{cx, cy};
  };
  std::vector<double> px(n), py(n);
  const detail::MinimumImage image(side);
  const auto free_at = [&](double x, double y, double r) {
    const auto [cx, cy] = cell_index(x, y);
    const int reach = nc < 3 ? 0 : 1;  // with fewer than 3 cells, cell 0 is the whole box
    for (int oy = -reach; oy <= reach; ++oy) {
      for (int ox = -reach; ox <= reach; ++ox) {
        const int gx = nc < 3 ? 0 : (cx + ox + nc) % nc, gy = nc < 3 ? 0 : (cy + oy + nc) % nc;
        for (const std::size_t k : cell[static_cast<std::size_t>(gy * nc + gx)]) {
          double dx = x - px[k], dy = y - py[k];
          image(dx, dy);
          const double reach_r = r + radius[k];
          if (dx * dx + dy * dy < reach_r * reach_r) return false;
        }
      }
    }
    return true;
  };
  std::vector<std::size_t> order(n);
  for (std::size_t k = 0; k < n; ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return radius[a] > radius[b]; });
  const long max_attempts = 100000L * q.n;
  long attempts = 0;
  for (const std::size_t k : order) {
    while (true) {
      if (++attempts > max_attempts)
        runtime_error("could not place {} grains without overlap at packing fraction {}", q.n,
                      q.phi_start);
      const double x = rng.uniform(0.0, side), y = rng.uniform(0.0, side);
      if (!free_at(x, y, radius[k])) continue;
      px[k] = x;
      py[k] = y;
      const auto [cx, cy] = cell_index(x, y);
      cell[static_cast<std::size_t>(nc < 3 ? 0 : cy * nc + cx)].push_back(k);
      break;
    }
  }
  PeriodicState state;
  state.side = side;
  for (std::size_t k = 0; k < n; ++k) state.particles.add(px[k], py[k], radius[k], kUnitDensity);
  return state;
}

}  // namespace gn::dem
