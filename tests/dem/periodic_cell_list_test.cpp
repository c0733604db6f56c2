// Periodic neighbour search: the periodic cell list and its brute-force reference must give the
// pair set of an independent definition written here (nine explicit images), for boxes from
// barely legal (fewer than 4 cells per side: brute-force fallback) to many cells, with grains
// on and near the edges and corners.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "gn/core/rng.hpp"
#include "gn/dem/cell_list.hpp"

namespace gn::dem {
namespace {

// i < j within R_i + R_j + skin for some image j + (a, b) side, a, b in {-1, 0, 1}: the
// definition of the torus distance by enumeration (no minimum-image arithmetic).
std::vector<IndexPair> reference_pairs(const Particles& p, double side, double skin) {
  std::vector<IndexPair> out;
  for (std::uint32_t i = 0; i < p.size(); ++i) {
    for (std::uint32_t j = i + 1; j < p.size(); ++j) {
      const double reach = p.r[i] + p.r[j] + skin;
      bool near = false;
      for (int a = -1; a <= 1; ++a)
        for (int b = -1; b <= 1; ++b) {
          const double dx = p.x[j] + a * side - p.x[i], dy = p.y[j] + b * side - p.y[i];
          near = near || dx * dx + dy * dy < reach * reach;
        }
      if (near) out.emplace_back(i, j);
    }
  }
  return out;
}

// n disks of radius 0.5 or 0.7 uniformly in [0, side)^2 (overlaps allowed), plus grains
// pinned to the edges and corners: x or y exactly 0, and a hair below side.
Particles scatter(std::uint64_t seed, int n, double side) {
  Rng rng(seed);
  Particles p;
  for (int k = 0; k < n; ++k)
    p.add(rng.uniform(0.0, side), rng.uniform(0.0, side), k % 2 ? 0.7 : 0.5, kUnitDensity);
  const double top = side * (1.0 - 1e-15);
  for (const auto& [x, y] : std::vector<std::pair<double, double>>{
           {0.0, 0.0}, {top, top}, {0.0, top}, {top, 0.0}, {0.0, 0.3 * side}, {top, 0.31 * side}})
    p.add(x, y, 0.5, kUnitDensity);
  return p;
}

using PeriodicFinder = std::vector<IndexPair> (*)(const Particles&, double, double);

class PeriodicPairSearch : public ::testing::TestWithParam<PeriodicFinder> {};

TEST_P(PeriodicPairSearch, MatchesNineImageDefinition) {
  const PeriodicFinder find = GetParam();
  // Cells are 2 R_max + skin = 1.4 + skin wide. The sides give from 2 (fallback) to ~21 cells;
  // the smallest legal side is 2 (1.4 + skin): 3.0 for skin 0.1.
  for (const double side : {3.01, 4.4, 5.9, 6.5, 12.0, 31.7}) {
    for (const std::uint64_t seed : {1u, 7u, 42u}) {
      const int n = static_cast<int>(0.8 * side * side);
      const Particles p = scatter(seed, n, side);
      for (const double skin : {0.0, 0.1}) {
        const auto expected = reference_pairs(p, side, skin);
        ASSERT_FALSE(expected.empty());
        EXPECT_EQ(find(p, side, skin), expected) << "side " << side << " seed " << seed;
      }
    }
  }
}

TEST_P(PeriodicPairSearch, FindsPairsOnlyAcrossTheEdge) {
  // Two grains 0.9 apart through the x edge (0.45 and side - 0.45) and 1.9 apart inside:
  // only the image pair is in reach; the same through the corner.
  const double side = 20.0;
  Particles p;
  p.add(0.45, 10.0, 0.5, kUnitDensity);
  p.add(side - 0.45, 10.0, 0.5, kUnitDensity);
  p.add(side - 0.3, side - 0.3, 0.5, kUnitDensity);
  p.add(0.3, 0.3, 0.5, kUnitDensity);  // 0.6 sqrt 2 = 0.85 from grain 2 through the corner
  EXPECT_EQ(GetParam()(p, side, 0.05), (std::vector<IndexPair>{{0, 1}, {2, 3}}));
  EXPECT_EQ(GetParam()(p, side, 0.05), reference_pairs(p, side, 0.05));
}

INSTANTIATE_TEST_SUITE_P(CellListAndBruteForce, PeriodicPairSearch,
                         ::testing::Values(&periodic_cell_list_pairs, &periodic_brute_force_pairs),
                         [](const auto& param) {
                           return std::string(param.index == 0 ? "CellList" : "BruteForce");
                         });

}  // namespace
}  // namespace gn::dem
