// The local hexatic bond order psi6 of every grain, and how ordered a region is: its mean psi6
// and the fraction of its grains that sit in a crystal.
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "gn/network/packing.hpp"
#include "gn/network/region.hpp"

namespace gn::network {

/// Neighbours of the hexatic order: centres closer than kHexaticCutoff (r_i + r_j). Beyond the
/// first shell of a triangular lattice (at 1) by 20% of a diameter, well short of the second (at
/// sqrt 3). Geometric, not contacts: docs/network.md, "Hexatic order", says why.
inline constexpr double kHexaticCutoff = 1.2;
/// A grain is crystalline when it has exactly kCrystalNeighbours neighbours and psi6 above
/// kCrystalPsi6.
inline constexpr int kCrystalNeighbours = 6;
inline constexpr double kCrystalPsi6 = 0.8;

/// How ordered the grains of a region are. Only the grains with at least one neighbour count: a
/// grain with none has no bond, so no psi6 (not a psi6 of 0).
struct RegionOrder {
  int n_grains = 0;       ///< grains of the region with a neighbour: the ones averaged over
  int n_crystalline = 0;  ///< of those, the crystalline ones
  std::optional<double> mean_psi6;             ///< over the n_grains; empty when n_grains = 0
  std::optional<double> crystalline_fraction;  ///< n_crystalline / n_grains; empty likewise
  bool operator==(const RegionOrder&) const = default;
};

/// The local bond order of every grain i over its n_i neighbours j (near_neighbours with
/// `cutoff`, minimum image in a periodic box):
///
///     psi6_i = | (1 / n_i) sum_j exp(6 i theta_ij) |,
///
/// theta_ij the angle of the vector from i to j. 1 at the centre of a perfect hexagon of
/// neighbours, whatever its orientation; 0 for four neighbours at right angles (a square
/// lattice); about 0.3-0.5 in an amorphous packing of disks. The terms are summed in ascending j,
/// the grains of a region in ascending i: the numbers depend on nothing else. A grain without
/// neighbours has psi6 0 and n_i 0 here, and is skipped by over().
///
/// The packing must be valid (validate()); SnapshotAnalysis runs this after its graphs, which
/// check it.
class HexaticOrder {
 public:
  explicit HexaticOrder(const Packing& packing, double cutoff = kHexaticCutoff)
      : packing_(packing), cutoff_(cutoff) {}
  HexaticOrder(const Packing&&, double = kHexaticCutoff) = delete;  // no temporaries
  void run();

  /// Per grain (index as in the Packing).
  std::span<const double> psi6() const { return psi6_; }
  std::span<const int> neighbour_counts() const { return n_neighbours_; }
  bool crystalline(int i) const {
    return n_neighbours_[i] == kCrystalNeighbours && psi6_[i] > kCrystalPsi6;
  }
  /// Over the grains whose centres lie in `region` (their neighbours may lie outside it).
  RegionOrder over(const Region& region) const;

 private:
  const Packing& packing_;
  double cutoff_;
  std::vector<double> psi6_;
  std::vector<int> n_neighbours_;
};

}  // namespace gn::network
