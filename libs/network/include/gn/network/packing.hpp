// Input of the network analyses: grains (centres, radii) and their contacts with forces.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "gn/core/vec.hpp"

namespace gn::network {

/// One contact of a Packing, as a simulator stores it (the network layer's own type: the DEM's is
/// dem::ContactRecord, the database's store::ContactRow). Grains are referred to by their index
/// in Packing.
struct PackingContact {
  int i = 0;        ///< grain index (0 .. n-1)
  int j = 0;        ///< other grain index, or negative for a wall (never an edge)
  double fn = 0.0;  ///< normal force magnitude on i, F_n >= 0 (force units)
  double ft = 0.0;  ///< tangential force on i along t = (-n_y, n_x), n from j to i
  /// Contact point, if the simulator stores it. Needed for wall contacts in the force moment
  /// tensor (their normal cannot be computed from two centres); optional for grain pairs.
  std::optional<Vec2> point;
};

/// A packing: one array per grain property plus the contact list (STYLE §3).
///
/// Invariants (checked by validate()): x, y, r have the same length; r > 0; all values finite;
/// contact indices in range; no self-contacts; F_n >= 0. A *canonical* packing additionally lists
/// each grain pair and each (grain, wall) pair at most once; canonicalize_contacts() makes it so.
struct Packing {
  std::vector<double> x, y, r;
  std::vector<PackingContact> contacts;
  /// Periodic box (Lx, Ly) for packings made in a periodic cell: edge vectors use the minimum
  /// image. Absent for walled boxes.
  std::optional<Vec2> periodic_box;

  int size() const { return static_cast<int>(x.size()); }
};

/// Throws gn::UsageError naming the first offending grain or contact if an invariant of Packing
/// does not hold.
void validate(const Packing& packing);

/// Merges duplicate contacts: (i, j) listed twice, or as (i, j) and (j, i), or the same wall twice
/// for one grain. Policy: the record with the largest F_n is kept whole (its F_t and point too);
/// forces are not summed, because a duplicate is the same contact listed twice (e.g. a full
/// neighbour list that writes each pair from both sides), not a second contact. F_t needs no sign
/// change when a record is seen from the other grain: n and t both flip, so the scalar is the same.
/// Keeps the first-listed order of the surviving records. Returns the number of records removed.
std::size_t canonicalize_contacts(Packing& packing);

/// Vector from the centre of grain a to the centre of grain b (minimum image if periodic).
Vec2 centre_separation(const Packing& packing, int a, int b);

/// Vector from the centre of grain i to the contact point of grains i and j when the simulator
/// gives none: on the line of centres, in the middle of the overlap delta, at distance
/// r_i - delta/2 from centre i (and r_j - delta/2 from centre j).
Vec2 pair_contact_offset(const Packing& packing, int i, int j);

}  // namespace gn::network
