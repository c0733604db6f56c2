// Tests of the hexatic order: lattices whose psi6 is known (triangular 1, square 0, in any
// orientation), a jittered lattice, the skipped grains without neighbours, and the cell list
// against every pair tested (open, periodic, a box of fewer than three cells, a grain far away)
// and against psi6 written by its definition.
#include "gn/network/hexatic_order.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <ostream>
#include <span>
#include <string>
#include <vector>

#include "gn/core/rng.hpp"
#include "gn/network/near_neighbours.hpp"
#include "gn/network/snapshot_analysis.hpp"
#include "hexatic_reference.hpp"
#include "test_packings.hpp"

namespace gn::network {
namespace {

using test::kRowHeight;

/// Grains of radius 1/2 (touching at spacing 1) at `points`, no contacts: the order is geometric.
Packing grains_at(const std::vector<Vec2>& points, std::optional<Vec2> box = std::nullopt) {
  Packing p;
  p.periodic_box = box;
  for (const Vec2& q : points) {
    p.x.push_back(q.x());
    p.y.push_back(q.y());
    p.r.push_back(0.5);
  }
  return p;
}

HexaticOrder measured(const Packing& p, double cutoff = kHexaticCutoff) {
  HexaticOrder order(p, cutoff);
  order.run();
  return order;
}

/// The points turned by `angle` about (3, 2) and shifted by (0.25, -7).
std::vector<Vec2> turned(const std::vector<Vec2>& points, double angle) {
  const Vec2 centre(3.0, 2.0), shift(0.25, -7.0);
  std::vector<Vec2> out;
  for (const Vec2& q : points) {
    const Vec2 d = q - centre;
    out.emplace_back(centre.x() + shift.x() + std::cos(angle) * d.x() - std::sin(angle) * d.y(),
                     centre.y() + shift.y() + std::sin(angle) * d.x() + std::cos(angle) * d.y());
  }
  return out;
}

// A 10 x 12 patch of the triangular lattice: rows of 10 grains, row j shifted by j/2.
constexpr int kColumns = 10, kRows = 12;
// Every row but the first and the last (rows 1 .. 10).
const Region kInnerRows = Region::slab(0.5 * kRowHeight, (kRows - 1.5) * kRowHeight);

// Round-off: the lattice coordinates (rows sqrt 3 / 2 apart) and the sixth power of a bond round
// each term exp(6 i theta) by a few 1e-16, so psi6 is off by less than 1e-14; 1e-12 leaves room
// and still catches any real error (a bond counted wrongly moves psi6 by 0.1 or more).
constexpr double kRoundOff = 1e-12;

TEST(HexaticOrder, ATriangularLatticeHasPsi6OneAndItsInnerGrainsAreCrystalline) {
  const Packing p = grains_at(test::triangular_grid(kColumns, kRows));
  const HexaticOrder order = measured(p);
  // Every bond is at a multiple of 60 degrees, so every term is exp(2 pi i k) = 1: psi6 = 1 for
  // every grain, the edges' too (they have fewer, but still parallel, bonds).
  for (int i = 0; i < p.size(); ++i) EXPECT_NEAR(order.psi6()[i], 1.0, kRoundOff) << i;
  // An inner grain has its six lattice neighbours at 1 (< 1.2); the second shell, at sqrt 3,
  // is beyond the cutoff.
  EXPECT_EQ(order.neighbour_counts()[3 + 5 * kColumns], 6);
  EXPECT_EQ(order.neighbour_counts()[0], 2);  // the corner at 60 degrees: right and up
  // In the inner rows the first and last grain of a row have 4 neighbours, the other 8 all six:
  // 8 of 10 crystalline.
  const RegionOrder rows = order.over(kInnerRows);
  EXPECT_EQ(rows.n_grains, 10 * (kRows - 2));
  EXPECT_EQ(rows.n_crystalline, 8 * (kRows - 2));
  EXPECT_EQ(rows.crystalline_fraction, 0.8);
  EXPECT_NEAR(*rows.mean_psi6, 1.0, kRoundOff);
  // Without the first and last grain of each row, every grain is crystalline. Grain i of row j is
  // at x = i + j/2, so the patch is a parallelogram: take the grains 1 .. 8 row by row.
  int inner = 0;
  for (int j = 1; j < kRows - 1; ++j) {
    const double y = j * kRowHeight;
    const RegionOrder row = order.over(Region::bounds(0.5 * j + 0.5, 0.5 * j + 8.5, y, y));
    EXPECT_EQ(row.n_crystalline, 8) << j;
    EXPECT_EQ(row.crystalline_fraction, 1.0) << j;
    inner += row.n_grains;
  }
  EXPECT_EQ(inner, 8 * (kRows - 2));
}

TEST(HexaticOrder, ASquareLatticeHasPsi6ZeroInside) {
  const Packing p = grains_at(test::square_grid(kColumns, kRows));
  const HexaticOrder order = measured(p);
  // Inner grains: bonds at 0, 90, 180, 270 degrees (the diagonals, at sqrt 2, are beyond the
  // cutoff), exp(6 i theta) = 1, -1, 1, -1: psi6 = 0. Side grains: three bonds, |1 - 1 + 1| / 3
  // or |-1 + 1 - 1| / 3 = 1/3; 2 of 10 per row.
  EXPECT_EQ(order.neighbour_counts()[3 + 5 * kColumns], 4);
  EXPECT_NEAR(order.psi6()[3 + 5 * kColumns], 0.0, kRoundOff);
  EXPECT_NEAR(order.psi6()[5 * kColumns], 1.0 / 3.0, kRoundOff);
  const RegionOrder rows = order.over(Region::slab(0.5, kRows - 1.5));
  EXPECT_EQ(rows.n_grains, 10 * (kRows - 2));
  EXPECT_NEAR(*rows.mean_psi6, (8 * 0.0 + 2 * (1.0 / 3.0)) / 10, kRoundOff);
  EXPECT_EQ(rows.n_crystalline, 0);
  EXPECT_EQ(rows.crystalline_fraction, 0.0);
}

TEST(HexaticOrder, ATurnedLatticeHasTheSameOrder) {
  // psi6 is |sum exp(6 i theta)|: turning every bond by a multiplies the sum by exp(6 i a).
  // 0.7 rad is no symmetry of either lattice (their angles are multiples of 60 or 90 degrees).
  for (const auto& points :
       {test::triangular_grid(kColumns, kRows), test::square_grid(kColumns, kRows)}) {
    const Packing straight = grains_at(points), tilted = grains_at(turned(points, 0.7));
    const HexaticOrder a = measured(straight), b = measured(tilted);
    for (int i = 0; i < straight.size(); ++i) {
      EXPECT_EQ(a.neighbour_counts()[i], b.neighbour_counts()[i]) << i;
      // The turned coordinates (up to 15 from the centre) round to about 2e-15, so the phases
      // move by about 1e-14 (see kRoundOff).
      EXPECT_NEAR(a.psi6()[i], b.psi6()[i], kRoundOff) << i;
    }
    const RegionOrder wa = a.over(Region::whole()), wb = b.over(Region::whole());
    EXPECT_EQ(wa.n_grains, wb.n_grains);
    EXPECT_EQ(wa.n_crystalline, wb.n_crystalline);  // psi6 is 1, 1/3 or 0: far from 0.8
    EXPECT_NEAR(*wa.mean_psi6, *wb.mean_psi6, kRoundOff);
  }
}

TEST(HexaticOrder, AJitteredTriangularLatticeHasPsi6BelowOne) {
  // Each coordinate moved by up to 0.05: a centre by up to 0.05 sqrt 2, a bond by up to
  // e = 0.1 sqrt 2 = 0.141. The first shell stays within 1.141 < 1.2 and the second beyond
  // sqrt 3 - 0.141 = 1.59 > 1.2, so every grain keeps its lattice neighbours; a bond turns by at
  // most asin(e) = 0.142 rad, so each term exp(6 i theta) is within 6 * 0.142 = 0.851 rad of 1
  // and psi6 >= cos(0.851) = 0.659.
  const std::vector<Vec2> lattice = test::triangular_grid(kColumns, kRows);
  Rng rng(11);
  std::vector<Vec2> moved;
  for (const Vec2& q : lattice)
    moved.emplace_back(q.x() + rng.uniform(-0.05, 0.05), q.y() + rng.uniform(-0.05, 0.05));
  const Packing perfect = grains_at(lattice), shaken = grains_at(moved);
  const HexaticOrder exact = measured(perfect), jittered = measured(shaken);
  const double floor = std::cos(6.0 * std::asin(0.1 * std::sqrt(2.0)));
  for (std::size_t i = 0; i < lattice.size(); ++i) {
    EXPECT_EQ(jittered.neighbour_counts()[i], exact.neighbour_counts()[i]) << i;
    EXPECT_GE(jittered.psi6()[i], floor) << i;
    EXPECT_LT(jittered.psi6()[i], 1.0) << i;
  }
  // The bond angles spread by about 0.04 rad (6 theta by 0.25 rad), which lowers psi6 by a few
  // percent on average: below 1 by far more than the round-off of a perfect lattice.
  const RegionOrder all = jittered.over(Region::whole());
  EXPECT_LT(*all.mean_psi6, 0.99);
  EXPECT_GT(*all.mean_psi6, floor);
}

TEST(HexaticOrder, AGrainWithoutNeighboursIsSkippedAndNeighboursOutsideTheRegionCount) {
  // Three touching grains (a triangle: each sees the other two 60 degrees apart, psi6 = 1) and
  // one grain far from them.
  const Packing p = grains_at({Vec2(0, 0), Vec2(1, 0), Vec2(0.5, kRowHeight), Vec2(10, 0)});
  const HexaticOrder order = measured(p);
  EXPECT_EQ(order.neighbour_counts()[3], 0);
  EXPECT_EQ(order.psi6()[3], 0.0);
  const RegionOrder all = order.over(Region::whole());
  EXPECT_EQ(all.n_grains, 3);                   // not 4: the lone grain has no psi6
  EXPECT_NEAR(*all.mean_psi6, 1.0, kRoundOff);  // not 3/4
  EXPECT_EQ(all.crystalline_fraction, 0.0);     // two neighbours each, not six
  // A region holding only the lone grain (or nothing) has no order at all: empty, not 0.
  for (const Region& r : {Region::bounds(9, 11, -1, 1), Region::slab(50, 60)}) {
    const RegionOrder none = order.over(r);
    EXPECT_EQ(none.n_grains, 0);
    EXPECT_FALSE(none.mean_psi6.has_value());
    EXPECT_FALSE(none.crystalline_fraction.has_value());
  }
  // One inner grain of the triangular patch alone in its region: its six neighbours lie outside
  // the region and still count.
  const Packing lattice = grains_at(test::triangular_grid(kColumns, kRows));
  const Vec2 inner(3 + 0.5 * 5, 5 * kRowHeight);
  const RegionOrder one = measured(lattice).over(
      Region::bounds(inner.x() - 0.1, inner.x() + 0.1, inner.y() - 0.1, inner.y() + 0.1));
  EXPECT_EQ(one.n_grains, 1);
  EXPECT_EQ(one.crystalline_fraction, 1.0);
}

TEST(HexaticOrder, ATriangularTorusIsCrystallineEverywhere) {
  // 6 x 6 and 4 x 4 sites wrapped on their boxes: every grain has its six lattice neighbours
  // through the minimum image. The 4 x 4 box (4 x 3.46) has 3 x 2 cells of side >= 1.2: its
  // wrapped 3 x 3 block meets the cells of a column twice, and each is searched once.
  for (const int sites : {6, 4}) {
    const Packing p =
        grains_at(test::triangular_grid(sites, sites, true), Vec2(sites, sites * kRowHeight));
    const HexaticOrder order = measured(p);
    for (int i = 0; i < p.size(); ++i) EXPECT_EQ(order.neighbour_counts()[i], 6) << sites;
    const RegionOrder all = order.over(Region::whole());
    EXPECT_EQ(all.crystalline_fraction, 1.0) << sites;
    EXPECT_NEAR(*all.mean_psi6, 1.0, kRoundOff) << sites;
  }
}

TEST(HexaticOrder, SnapshotAnalysisReportsTheOrderRegionAndTheWholePacking) {
  const Packing p = test::packing_of(test::triangular_grid(kColumns, kRows), 0.5, 1.01);
  AnalysisConfig config;
  config.order_region = kInnerRows;
  SnapshotAnalysis analysis(p, config);
  analysis.run();
  const HexaticOrder order = measured(p);
  EXPECT_EQ(analysis.report().order, order.over(kInnerRows));
  EXPECT_EQ(analysis.report().order_whole, order.over(Region::whole()));
  EXPECT_EQ(analysis.report().order.crystalline_fraction, 0.8);
}

// --- the cell list against every pair ----------------------------------------------------------

/// A triangular patch of `columns` x `rows` sites (a torus if periodic; rows even) with a tenth
/// of the sites left empty, every centre moved by up to 0.15 along each axis (in a periodic box
/// some leave it: the search must wrap them) and radii 0.45 .. 0.55: centre distances of 0.7 ..
/// 1.3 against reaches of 0.95 .. 1.65, so every cutoff tested has pairs on both sides.
Packing shaken_lattice(std::uint64_t seed, int columns, int rows, bool periodic) {
  Rng rng(seed);
  Packing p;
  if (periodic) p.periodic_box = Vec2(columns, rows * kRowHeight);
  for (const Vec2& q : test::triangular_grid(columns, rows, periodic)) {
    if (rng.uniform() < 0.1) continue;
    p.x.push_back(q.x() + rng.uniform(-0.15, 0.15));
    p.y.push_back(q.y() + rng.uniform(-0.15, 0.15));
    p.r.push_back(rng.uniform(0.45, 0.55));
  }
  return p;
}

gn::test::Disks disks_of(const Packing& p) {
  gn::test::Disks d{p.x, p.y, p.r, std::nullopt, std::nullopt};
  if (p.periodic_box) {
    d.box_x = p.periodic_box->x();
    d.box_y = p.periodic_box->y();
  }
  return d;
}

struct SearchCase {
  std::string name;
  Packing packing;
};

void PrintTo(const SearchCase& c, std::ostream* os) { *os << c.name; }

class CellListAgainstAllPairs : public ::testing::TestWithParam<SearchCase> {};

// The reference writes exp(6 i theta) by its definition (atan2, cos, sin), the library as the
// sixth power of the unit bond: each term rounds by a few 1e-16 either way, so psi6 (a mean of at
// most a dozen terms) agrees to well within 1e-13.
constexpr double kTwoFormulas = 1e-13;

TEST_P(CellListAgainstAllPairs, TheSameNeighboursAndPsi6) {
  const Packing& p = GetParam().packing;
  for (const double cutoff : {1.05, 1.2, 1.5}) {
    const gn::test::ReferenceOrder want = gn::test::hexatic_by_all_pairs(disks_of(p), cutoff);
    const NearNeighbours near = near_neighbours(p, cutoff);
    const HexaticOrder got = measured(p, cutoff);
    int bonds = 0;
    for (int i = 0; i < p.size(); ++i) {
      const std::span<const int> found = near.of(i);
      EXPECT_EQ(std::vector<int>(found.begin(), found.end()), want.neighbours[i])
          << "grain " << i << ", cutoff " << cutoff;
      EXPECT_EQ(got.neighbour_counts()[i], static_cast<int>(want.neighbours[i].size())) << i;
      EXPECT_NEAR(got.psi6()[i], want.psi6[i], kTwoFormulas)
          << "grain " << i << ", cutoff " << cutoff;
      // Then the crystal rule decides alike (checked: no psi6 lies that close to 0.8).
      EXPECT_GT(std::abs(want.psi6[i] - kCrystalPsi6), kTwoFormulas) << i;
      bonds += near.count(i);
    }
    EXPECT_GT(bonds, p.size()) << "a case without neighbours tests nothing";
    const auto region = gn::test::reference_region(want, [](int) { return true; });
    const RegionOrder all = got.over(Region::whole());
    ASSERT_TRUE(region.has_value());
    EXPECT_NEAR(*all.mean_psi6, region->mean_psi6, kTwoFormulas);
    EXPECT_EQ(*all.crystalline_fraction, region->crystalline);
  }
}

Packing with_a_far_grain() {
  Packing p = shaken_lattice(5, 8, 8, false);
  p.x.push_back(1e6);  // the open grid spans it with at most 1024 cells a side
  p.y.push_back(-3e5);
  p.r.push_back(0.5);
  return p;
}

INSTANTIATE_TEST_SUITE_P(
    Packings, CellListAgainstAllPairs,
    ::testing::Values(SearchCase{"open", shaken_lattice(7, 14, 24, false)},
                      SearchCase{"periodic", shaken_lattice(8, 12, 12, true)},
                      // 2 sites wide: one cell across, and reaches beyond half the box
                      SearchCase{"periodic_narrow", shaken_lattice(9, 2, 10, true)},
                      SearchCase{"far_grain", with_a_far_grain()}),
    [](const ::testing::TestParamInfo<SearchCase>& c) { return c.param.name; });

}  // namespace
}  // namespace gn::network
