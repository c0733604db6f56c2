// How the separation r_i - r_j of two centres is taken: in an open box as it is, on a periodic
// square as the minimum image. Shared by the neighbour search and the force loops.
#pragma once

namespace gn::dem::detail {

/// Separation of an open box: r_i - r_j as it is.
struct PlainSeparation {
  void operator()(double& /*dx*/, double& /*dy*/) const {}
};

/// Separation on the periodic square of side `side`, for centres in [0, side): the minimum
/// image, r_i - r_j shifted by -side, 0 or +side per axis. The difference lies in
/// (-side, side), so one shift suffices, and the shift is exact (Sterbenz: |dx| > side/2).
struct MinimumImage {
  double side;
  double half;
  explicit MinimumImage(double s) : side(s), half(0.5 * s) {}
  void operator()(double& dx, double& dy) const {
    if (dx > half) {
      dx -= side;
    } else if (dx < -half) {
      dx += side;
    }
    if (dy > half) {
      dy -= side;
    } else if (dy < -half) {
      dy += side;
    }
  }
};

}  // namespace gn::dem::detail
