// Candidate pairs for the contact loop: cell-list searches (open and periodic box) and the
// O(N^2) references.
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

/// All pairs i < j whose minimum-image distance on the periodic square [0, side)^2 is below
/// R_i + R_j + skin, sorted by (i, j). Centres must lie in [0, side), and side must exceed
/// 2 (2 R_max + skin), so that a pair has at most one image within reach. Square cells at
/// least 2 R_max + skin wide span the box and the 3x3 block around a cell wraps around the
/// edges; with 3 or fewer cells per side (the block would be the whole box, or meet a cell
/// twice) every pair is tested instead.
std::vector<IndexPair> periodic_cell_list_pairs(const Particles& p, double side, double skin);

/// The same set by testing every pair (minimum image): the reference for tests only.
std::vector<IndexPair> periodic_brute_force_pairs(const Particles& p, double side, double skin);

}  // namespace gn::dem
