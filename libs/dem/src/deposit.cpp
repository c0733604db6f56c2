// Random sequential addition of disks into a column (grid-accelerated overlap test).
#include "gn/dem/deposit.hpp"

#include <cmath>
#include <numbers>
#include <vector>

#include "gn/core/error.hpp"
#include "gn/core/rng.hpp"

namespace gn::dem {

Particles random_column(const DepositParams& q) {
  if (q.n <= 0) usage_error("number of grains must be positive, got {}", q.n);
  if (!(q.radius > 0.0)) usage_error("grain radius must be positive, got {}", q.radius);
  if (!(q.polydispersity >= 0.0 && q.polydispersity < 0.5))
    usage_error("polydispersity must be in [0, 0.5), got {}", q.polydispersity);
  const double r_max = q.radius * (1.0 + q.polydispersity);
  if (!(q.width > 2.0 * r_max))
    usage_error("box width {} is narrower than a grain (diameter {})", q.width, 2.0 * r_max);
  const double area = q.n * std::numbers::pi * q.radius * q.radius;
  const double height = area / (q.area_fraction * q.width) + 2.0 * r_max;
  Rng rng(q.seed);
  Particles p;
  // Buckets of rows 2 r_max high: a new disk can only overlap disks in its own or adjacent rows.
  const double row = 2.0 * r_max;
  std::vector<std::vector<std::size_t>> rows(static_cast<std::size_t>(height / row) + 2);
  const long max_attempts = 1000L * q.n;
  long attempts = 0;
  double r = q.radius;
  bool drawn = false;  // the radius of the next grain is drawn once, before its first attempt
  while (p.size() < static_cast<std::size_t>(q.n)) {
    if (++attempts > max_attempts)
      runtime_error("could not place {} grains without overlap in a {} x {} column", q.n, q.width,
                    height);
    if (q.polydispersity > 0.0 && !drawn) {
      r = rng.uniform(q.radius * (1.0 - q.polydispersity), r_max);
      drawn = true;
    }
    const double x = rng.uniform(r, q.width - r);
    const double y = rng.uniform(r, height - r);
    const auto b = static_cast<std::size_t>(y / row);
    bool free = true;
    for (std::size_t k_row = (b == 0 ? 0 : b - 1); free && k_row <= b + 1 && k_row < rows.size();
         ++k_row) {
      for (const std::size_t k : rows[k_row]) {
        const double dx = x - p.x[k], dy = y - p.y[k], reach = r + p.r[k];
        if (dx * dx + dy * dy < reach * reach) {
          free = false;
          break;
        }
      }
    }
    if (!free) continue;
    rows[b].push_back(p.size());
    p.add(x, y, r, kUnitDensity);
    drawn = false;
  }
  return p;
}

}  // namespace gn::dem
