// Circular-segment areas and the slab packing fraction.
#include "gn/dem/packing_fraction.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "gn/core/error.hpp"

namespace gn::dem {
namespace {

/// Area of a disk of radius r lying below a line at signed height s above its centre.
double area_below(double s, double r) {
  if (s <= -r) return 0.0;
  if (s >= r) return std::numbers::pi * r * r;
  return r * r * std::acos(-s / r) + s * std::sqrt(r * r - s * s);
}

}  // namespace

double disk_area_in_band(double yc, double r, double lo, double hi) {
  if (hi <= lo) return 0.0;
  return area_below(hi - yc, r) - area_below(lo - yc, r);
}

double packing_fraction_in_band(const Particles& p, double width, double lo, double hi) {
  GN_ASSERT(hi > lo && width > 0.0);
  double area = 0.0;
  for (std::size_t k = 0; k < p.size(); ++k) area += disk_area_in_band(p.y[k], p.r[k], lo, hi);
  return area / (width * (hi - lo));
}

SlabFraction slab_packing_fraction(const Particles& p, double width, double floor_y) {
  GN_ASSERT(p.size() > 0);
  double top = -1e300, mass = 0.0, moment = 0.0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    top = std::max(top, p.y[k] + p.r[k]);
    const double m = 1.0 / p.inv_mass[k];
    mass += m;
    moment += m * p.y[k];
  }
  const double height = top - floor_y;
  const double cm = moment / mass;
  const double lo = cm - 0.25 * height, hi = cm + 0.25 * height;
  return {packing_fraction_in_band(p, width, lo, hi), height, lo, hi};
}

}  // namespace gn::dem
