// The force moment tensor Sigma = -sum_c r_c (x) F_c over the grains of a region (compression
// positive).
#pragma once

#include "gn/core/vec.hpp"
#include "gn/network/packing.hpp"
#include "gn/network/region.hpp"

namespace gn::network {

/// Sigma_ab = - sum over grains g in the region, over the contacts c of g, of r_a F_b, with r
/// the vector from the centre of g to the contact point and F the contact force ON g.
///
/// Sign: compression positive (docs/network.md). A repulsive contact pushes g away from the
/// contact point, so r and F are anti-parallel and r_a F_b alone is negative; the minus makes a
/// compressed packing's trace positive (Sigma = p A I for an isotropic pressure p on area A),
/// the sign of dem::Stress. For a grain pair the two terms add to l_a F_b with l = x_i - x_j and
/// F the force on i.
///
/// Geometry: for a grain pair, n is the unit vector from j to i (minimum image), t = (-n_y, n_x),
/// the force on i is F_n n + F_t t and on j its opposite; the contact point is the record's
/// `point` if given, else the point at distance r_i - delta/2 from centre i along -n (delta the
/// overlap), which is at r_j - delta/2 from centre j. A grain pair contributes once for each of its
/// grains that lies in the region, whatever the region of the other. A wall contact needs its
/// `point` (its normal is then the unit vector from the point to the centre); without one it is
/// skipped and counted in n_wall_skipped().
///
/// The packing must be canonical (each contact listed once, see canonicalize_contacts()).
class ForceMomentTensor {
 public:
  ForceMomentTensor(const Packing& packing, const Region& region)
      : packing_(packing), region_(region) {}
  ForceMomentTensor(const Packing&&, const Region&) = delete;  // no temporaries
  void run();

  /// Row index = component of r, column index = component of F: (0,1) is xy = sum r_x F_y.
  const Mat2& sigma() const { return sigma_; }
  double trace() const { return sigma_.trace(); }
  /// Contacts (grain pairs and walls) that contributed at least once.
  int n_contacts() const { return n_contacts_; }
  int n_wall_skipped() const { return n_wall_skipped_; }

 private:
  const Packing& packing_;
  Region region_;
  Mat2 sigma_ = Mat2::Zero();
  int n_contacts_ = 0;
  int n_wall_skipped_ = 0;
};

}  // namespace gn::network
