// Candidate pairs for the contact loop: a cell-list search and the O(N^2) reference.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "gn/dem/particles.hpp"

namespace gn::dem {

/// Pair of particle indices with i < j.
using IndexPair = std::pair<std::uint32_t, std::uint32_t>;

/// All pairs i < j with |r_i - r_j| < R_i + R_j + skin, sorted by (i, j), found by binning
/// the centres into square cells of side 2 R_max + skin (so only the 3x3 neighbouring cells
/// can hold partners). Cost O(N) for a dense bed.
std::vector<IndexPair> cell_list_pairs(const Particles& p, double skin);

/// The same set by testing every pair: the reference for tests only.
std::vector<IndexPair> brute_force_pairs(const Particles& p, double skin);

}  // namespace gn::dem
