// The tracked pairs of a world: the candidate pairs of the neighbour search, each carrying its
// contact's history (tangential spring) and last force. Shared by World and PeriodicWorld.
#pragma once

#include <cstdint>
#include <vector>

#include "gn/dem/cell_list.hpp"

namespace gn::dem {

/// A candidate pair i < j and the state of its contact. Lists of them are kept sorted by
/// (i, j): that order is the force summation order.
struct TrackedPair {
  std::uint32_t i, j;
  double xi;  ///< tangential spring, 0 while not touching
  double fn, ft;
  bool touching;
};

/// The tracked pairs for the new candidate set `fresh` (sorted by (i, j)): every pair that
/// survives keeps its spring, new pairs start untouched. A pair that drops out must not be
/// touching (the skin guarantees it; asserted).
std::vector<TrackedPair> carry_springs(const std::vector<TrackedPair>& old,
                                       const std::vector<IndexPair>& fresh);

/// The tracked pair (i, j) of a sorted list, or nullptr.
TrackedPair* find_pair(std::vector<TrackedPair>& pairs, std::uint32_t i, std::uint32_t j);

/// Adds 1 to count[i] and count[j] for every touching pair.
void add_contact_counts(const std::vector<TrackedPair>& pairs, std::vector<int>& count);

}  // namespace gn::dem
