// Geometric neighbours of every grain (centres closer than a multiple of r_i + r_j), found with a
// cell list.
#pragma once

#include <span>
#include <vector>

#include "gn/network/packing.hpp"

namespace gn::network {

/// The grains near each grain, in CSR form (STYLE §3): the neighbours of grain i are
/// neighbours[offsets[i] .. offsets[i + 1]), in ascending index order. Symmetric: j is listed
/// for i exactly when i is listed for j.
struct NearNeighbours {
  std::vector<int> offsets{0};
  std::vector<int> neighbours;

  int count(int i) const { return offsets[i + 1] - offsets[i]; }
  std::span<const int> of(int i) const {
    return std::span<const int>(neighbours).subspan(offsets[i], count(i));
  }
};

/// For every grain i the grains j != i with |x_j - x_i| < cutoff (r_i + r_j), the separation
/// taken as centre_separation does (minimum image in a periodic box, so a pair counts once
/// however small the box). Geometry only: contacts play no part. cutoff > 0.
///
/// Centres are binned into square cells at least cutoff * 2 r_max wide, so a grain's neighbours
/// lie in the 3 x 3 cells around its own (wrapped around a periodic box): O(N) for a packing of
/// similar grains. The grid of an open box spans the centres and has at most 1024 cells a side,
/// so a grain far from the others only widens the cells. Rejected: gn::dem's cell list, which
/// works on the DEM's particles and a square periodic box (this library knows nothing of the
/// DEM, and its packings may come from any simulator, in a rectangular box).
NearNeighbours near_neighbours(const Packing& packing, double cutoff);

}  // namespace gn::network
