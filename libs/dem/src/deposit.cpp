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
  if (!(q.width > 2.0 * q.radius))
    usage_error("box width {} is narrower than a grain (diameter {})", q.width, 2.0 * q.radius);
  const double area = q.n * std::numbers::pi * q.radius * q.radius;
  const double height = area / (q.area_fraction * q.width) + 2.0 * q.radius;
  Rng rng(q.seed);
  Particles p;
  // Buckets of rows 2r high: a new disk can only overlap disks in its own or adjacent rows.
  const double row = 2.0 * q.radius;
  std::vector<std::vector<std::size_t>> rows(static_cast<std::size_t>(height / row) + 2);
  const long max_attempts = 1000L * q.n;
  long attempts = 0;
  while (p.size() < static_cast<std::size_t>(q.n)) {
    if (++attempts > max_attempts)
      runtime_error("could not place {} grains without overlap in a {} x {} column", q.n, q.width,
                    height);
    const double x = rng.uniform(q.radius, q.width - q.radius);
    const double y = rng.uniform(q.radius, height - q.radius);
    const auto b = static_cast<std::size_t>(y / row);
    bool free = true;
    for (std::size_t r = (b == 0 ? 0 : b - 1); free && r <= b + 1 && r < rows.size(); ++r) {
      for (const std::size_t k : rows[r]) {
        const double dx = x - p.x[k], dy = y - p.y[k];
        if (dx * dx + dy * dy < 4.0 * q.radius * q.radius) {
          free = false;
          break;
        }
      }
    }
    if (!free) continue;
    rows[b].push_back(p.size());
    p.add(x, y, q.radius, kUnitDensity);
  }
  return p;
}

}  // namespace gn::dem
