// The tracked pairs of a world: the candidate pairs of the neighbour search, each carrying its
// contact's history (tangential spring) and last force. Shared by World and PeriodicWorld.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "gn/dem/cell_list.hpp"

namespace gn::dem {

/// The candidate pairs i < j and the state of their contacts, one array per field: pair k is
/// (i[k], j[k]) with the tangential spring xi[k], the last force fn[k], ft[k] (along n and t)
/// and touching[k]. A pair that is not touching holds zeros. Kept sorted by (i, j): that order
/// is the force summation order.
///
/// Separate arrays rather than one record per pair: the SIMD force kernel loads the indices,
/// springs and flags of four consecutive pairs as vectors and stores them back the same way.
struct PairList {
  std::vector<std::uint32_t> i, j;
  std::vector<double> xi, fn, ft;
  std::vector<std::uint8_t> touching;

  [[nodiscard]] std::size_t size() const { return i.size(); }
  /// Appends the pair (a, b) with the given contact state.
  void push_back(std::uint32_t a, std::uint32_t b, double spring, double normal, double tangential,
                 bool touch);
};

/// The tracked pairs for the new candidate set `fresh` (sorted by (i, j)): every pair that
/// survives keeps its spring, new pairs start untouched. A pair that drops out must not be
/// touching (the skin guarantees it; asserted).
PairList carry_springs(const PairList& old, const std::vector<IndexPair>& fresh);

/// The position of pair (i, j) in a sorted list, if it is there.
std::optional<std::size_t> find_pair(const PairList& pairs, std::uint32_t i, std::uint32_t j);

/// Adds 1 to count[i] and count[j] for every touching pair.
void add_contact_counts(const PairList& pairs, std::vector<int>& count);

}  // namespace gn::dem
