// The part of a packing an analysis looks at: grains whose centres lie in it.
#pragma once

#include <limits>

namespace gn::network {

/// An axis-aligned region, bounds inclusive. A region keeps the grains whose centres lie in it
/// and the contacts between two such grains; a grain's contacts with grains outside are dropped.
struct Region {
  double x0 = -std::numeric_limits<double>::infinity();
  double x1 = std::numeric_limits<double>::infinity();
  double y0 = -std::numeric_limits<double>::infinity();
  double y1 = std::numeric_limits<double>::infinity();

  /// Every grain.
  static Region whole() { return {}; }
  /// A horizontal slab y0 <= y <= y1, any x.
  static Region slab(double y_lo, double y_hi) {
    Region r;
    r.y0 = y_lo;
    r.y1 = y_hi;
    return r;
  }
  /// The rectangle [x0, x1] x [y0, y1].
  static Region bounds(double x_lo, double x_hi, double y_lo, double y_hi) {
    return {x_lo, x_hi, y_lo, y_hi};
  }

  bool operator==(const Region&) const = default;

  bool contains(double x, double y) const { return x >= x0 && x <= x1 && y >= y0 && y <= y1; }
};

}  // namespace gn::network
