// Neighbour search: the cell list and the brute-force reference must give the same pair sets as
// an independent O(N^2) test written here, on awkward inputs; the world's live contacts must be
// exactly the overlapping pairs (and walls), whatever the rebuild history.
#include "gn/dem/cell_list.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "gn/core/rng.hpp"
#include "gn/dem/world.hpp"
#include "test_support.hpp"

namespace gn::dem {
namespace {

// The definition, written independently: i < j with |r_i - r_j| < R_i + R_j + skin, sorted.
std::vector<IndexPair> reference_pairs(const Particles& p, double skin) {
  std::vector<IndexPair> out;
  for (std::uint32_t i = 0; i < p.size(); ++i)
    for (std::uint32_t j = i + 1; j < p.size(); ++j) {
      const double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i];
      const double reach = p.r[i] + p.r[j] + skin;
      if (dx * dx + dy * dy < reach * reach) out.emplace_back(i, j);
    }
  return out;
}

// Polydisperse disks (radii in [0.3, 0.7]) scattered in a 13 x 30 column, overlaps allowed,
// plus `far` particles flung far away (up to 1e6 above, and to the sides).
Particles random_scatter(std::uint64_t seed, int n, int far) {
  Rng rng(seed);
  Particles p;
  for (int k = 0; k < n; ++k)
    p.add(rng.uniform(0.0, 13.0), rng.uniform(0.0, 30.0), rng.uniform(0.3, 0.7), kUnitDensity);
  const double far_y[] = {1e3, 1e6, -2e2, 5e4};
  for (int k = 0; k < far; ++k)
    p.add(rng.uniform(-50.0, 60.0), far_y[k % 4], rng.uniform(0.3, 0.7), kUnitDensity);
  // A pair of far-flung particles that touch each other, so the far cells are not all empty.
  if (far > 0) {
    p.add(7.0, 1e6 + 0.5, 0.5, kUnitDensity);
    p.add(7.0, 1e6 - 0.4, 0.5, kUnitDensity);
  }
  return p;
}

using PairFinder = std::vector<IndexPair> (*)(const Particles&, double);

class PairSearch : public ::testing::TestWithParam<PairFinder> {};

TEST_P(PairSearch, MatchesTheDefinitionOnRandomPolydisperseScatters) {
  const PairFinder find = GetParam();
  for (const std::uint64_t seed : {1u, 2u, 3u, 17u, 12345u}) {
    for (const int far : {0, 5}) {
      const Particles p = random_scatter(seed, 400, far);
      for (const double skin : {0.0, 0.1, 0.7}) {
        const auto expected = reference_pairs(p, skin);
        ASSERT_FALSE(expected.empty());
        EXPECT_EQ(find(p, skin), expected) << "seed " << seed << " far " << far << " skin " << skin;
      }
    }
  }
}

TEST_P(PairSearch, LargeSkinPairsEverything) {
  // With a skin larger than the whole column every pair qualifies: N (N - 1) / 2 of them.
  const Particles p = random_scatter(5, 60, 0);
  const auto pairs = GetParam()(p, 100.0);
  EXPECT_EQ(pairs.size(), 60u * 59u / 2u);
  EXPECT_EQ(pairs, reference_pairs(p, 100.0));
}

TEST_P(PairSearch, TinySystems) {
  const PairFinder find = GetParam();
  Particles none;
  EXPECT_TRUE(find(none, 0.1).empty());
  Particles one;
  one.add(1.0, 1.0, 0.5, kUnitDensity);
  EXPECT_TRUE(find(one, 0.1).empty());
  Particles two;
  two.add(1.0, 1.0, 0.5, kUnitDensity);
  two.add(2.05, 1.0, 0.5, kUnitDensity);  // gap 0.05
  EXPECT_TRUE(find(two, 0.04).empty());
  EXPECT_EQ(find(two, 0.06), (std::vector<IndexPair>{{0, 1}}));
  // Same centre (duplicates) and the pair order i < j whatever the storage order.
  Particles dup;
  dup.add(3.0, 3.0, 0.5, kUnitDensity);
  dup.add(0.0, 0.0, 0.5, kUnitDensity);
  dup.add(3.0, 3.0, 0.4, kUnitDensity);
  EXPECT_EQ(find(dup, 0.0), (std::vector<IndexPair>{{0, 2}}));
}

TEST_P(PairSearch, AllParticlesInOneRowOrColumn) {
  // Degenerate extents: zero height (one row of cells) and zero width.
  Particles row, column;
  for (int k = 0; k < 50; ++k) {
    row.add(0.9 * k, 2.0, 0.5, kUnitDensity);
    column.add(2.0, 0.9 * k, 0.5, kUnitDensity);
  }
  EXPECT_EQ(GetParam()(row, 0.1), reference_pairs(row, 0.1));
  EXPECT_EQ(GetParam()(column, 0.1), reference_pairs(column, 0.1));
  // Spacing 0.9 < reach 1.1 < 1.8: nearest neighbours only.
  EXPECT_EQ(GetParam()(row, 0.1).size(), 49u);
}

INSTANTIATE_TEST_SUITE_P(CellListAndBruteForce, PairSearch,
                         ::testing::Values(&cell_list_pairs, &brute_force_pairs),
                         [](const auto& param) {
                           return std::string(param.index == 0 ? "CellList" : "BruteForce");
                         });

// World contacts vs. an independent overlap test. Key (i, j) with j < 0 for walls.
using Key = std::pair<std::int32_t, std::int32_t>;

std::set<Key> overlapping(const World& w) {
  const Particles& p = w.particles();
  std::set<Key> out;
  const auto n = static_cast<std::int32_t>(p.size());
  for (std::int32_t i = 0; i < n; ++i) {
    const auto a = static_cast<std::size_t>(i);
    for (std::int32_t j = i + 1; j < n; ++j) {
      const auto b = static_cast<std::size_t>(j);
      const double dx = p.x[a] - p.x[b], dy = p.y[a] - p.y[b];
      const double reach = p.r[a] + p.r[b];
      if (dx * dx + dy * dy < reach * reach) out.emplace(i, j);
    }
    if (p.r[a] - (p.y[a] - w.box().y) > 0.0) out.emplace(i, test::code(Wall::Floor));
    if (p.r[a] - p.x[a] > 0.0) out.emplace(i, test::code(Wall::Left));
    if (p.r[a] - (w.config().width - p.x[a]) > 0.0) out.emplace(i, test::code(Wall::Right));
  }
  return out;
}

TEST(WorldContacts, AreExactlyTheOverlapsWhateverTheRebuildHistory) {
  for (const double skin : {0.02, 0.1, 0.5}) {
    // 120 polydisperse grains on a jittered grid (7 per row) in a 10-wide box, thrown down at
    // ~3 so that they pile up within two time units.
    Rng rng(99);
    Particles p;
    for (int k = 0; k < 120; ++k) {
      const double r = rng.uniform(0.35, 0.65);
      p.add(0.8 + 1.4 * (k % 7) + rng.uniform(-0.05, 0.05), 0.7 + 1.35 * (k / 7), r, kUnitDensity);
      p.vx.back() = rng.uniform(-1.0, 1.0);
      p.vy.back() = rng.uniform(-4.0, -2.0);
    }
    WorldConfig c = test::paper_config(10.0);
    c.skin = skin;
    World w(c, p);
    std::size_t checked_contacts = 0;
    for (int s = 1; s <= 20000; ++s) {
      w.step(BoxState{});
      if (s % 500 != 0) continue;
      std::set<Key> live;
      std::vector<int> counts(w.particles().size(), 0);
      for (const ContactRecord& cr : w.contacts()) {
        EXPECT_TRUE(live.emplace(cr.i, cr.j).second) << "duplicate contact";
        ++counts[static_cast<std::size_t>(cr.i)];
        if (cr.j >= 0) ++counts[static_cast<std::size_t>(cr.j)];
      }
      EXPECT_EQ(live, overlapping(w)) << "skin " << skin << " step " << s;
      EXPECT_EQ(w.contact_counts(), counts);
      checked_contacts += live.size();
    }
    EXPECT_GT(checked_contacts, 500u);  // the piles did form: the comparison was not vacuous
    // Small skins force many rebuilds, so the spring carry-over across rebuilds was exercised.
    if (skin < 0.05) {
      EXPECT_GT(w.rebuilds(), 20u);
    }
  }
}

TEST(WorldContacts, RecordsTheContactPointInTheMiddleOfTheOverlap) {
  // Two grains of radii 0.5 and 0.3 overlapping by 0.01 along a tilted line, gravity off. The
  // point is on the line of centres at R_i - delta/2 from i (exact geometry; 1e-12 is rounding).
  Particles p;
  p.add(3.0, 3.0, 0.5, kUnitDensity);
  const double d = 0.79, ux = 0.6, uy = 0.8;
  p.add(3.0 + d * ux, 3.0 + d * uy, 0.3, kUnitDensity);
  World w(test::paper_config(13.39, 0.0), p);
  const auto cs = w.contacts();
  ASSERT_EQ(cs.size(), 1u);
  const double along = 0.5 - 0.5 * (0.8 - d);
  EXPECT_NEAR(cs[0].cx, 3.0 + along * ux, 1e-12);
  EXPECT_NEAR(cs[0].cy, 3.0 + along * uy, 1e-12);
  // At rest: fn = kn delta on i, along n (from j to i), so no tangential part.
  EXPECT_NEAR(cs[0].fn, 1e5 * (0.8 - d), 1e-12 * 1e5);
  EXPECT_EQ(cs[0].ft, 0.0);
  EXPECT_NEAR(w.particles().fx[0], -cs[0].fn * ux, 1e-9);
  EXPECT_NEAR(w.particles().fy[0], -cs[0].fn * uy, 1e-9);
}

}  // namespace
}  // namespace gn::dem
