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
  // True if a disk of radius r at (x, y) overlaps no disk placed so far.
  const auto fits = [&](double x, double y, double r) {
    const auto b = static_cast<std::size_t>(y / row);
    for (std::size_t k_row = (b == 0 ? 0 : b - 1); k_row <= b + 1 && k_row < rows.size(); ++k_row)
      for (const std::size_t k : rows[k_row]) {
        const double dx = x - p.x[k], dy = y - p.y[k], reach = r + p.r[k];
        if (dx * dx + dy * dy < reach * reach) return false;
      }
    return true;
  };
  const long max_attempts = 1000L * q.n;
  long attempts = 0;
  while (p.size() < static_cast<std::size_t>(q.n)) {
    // A grain's radius is drawn once, before its placement attempts (so placement does not
    // bias the sizes); monosized grains draw nothing.
    const double r =
        q.polydispersity > 0.0 ? rng.uniform(q.radius * (1.0 - q.polydispersity), r_max) : q.radius;
    double x = 0.0, y = 0.0;
    do {
      if (++attempts > max_attempts)
        runtime_error("could not place {} grains without overlap in a {} x {} column", q.n, q.width,
                      height);
      x = rng.uniform(r, q.width - r);
      y = rng.uniform(r, height - r);
    } while (!fits(x, y, r));
    rows[static_cast<std::size_t>(y / row)].push_back(p.size());
    p.add(x, y, r, kUnitDensity);
  }
  return p;
}

}  // namespace gn::dem
