// Tests of f* grids, <F_n>, threshold strictness and the force-network metrics.
#include "gn/network/force_networks.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "gn/core/error.hpp"
#include "test_packings.hpp"

namespace gn::network {
namespace {

using test::cycle_edges;
using test::graph_of;

TEST(FstarSpec, DefaultGridIsExactDecimals) {
  // 0:3:0.1 is 31 values k/10; k*0.1 would give 0.30000000000000004 for k = 3 and accumulation
  // 2.9999999999999996 at the end.
  const std::vector<double> g = default_fstar_grid();
  ASSERT_EQ(g.size(), 31U);
  EXPECT_EQ(g[0], 0.0);
  EXPECT_EQ(g[3], 0.3);
  EXPECT_EQ(g[7], 0.7);
  EXPECT_EQ(g[30], 3.0);
}

TEST(FstarSpec, RangesAndLists) {
  EXPECT_EQ(parse_fstar_spec("0,0.5,1"), (std::vector<double>{0.0, 0.5, 1.0}));
  EXPECT_EQ(parse_fstar_spec("1.5"), (std::vector<double>{1.5}));
  EXPECT_EQ(parse_fstar_spec("0.25:1:0.25"), (std::vector<double>{0.25, 0.5, 0.75, 1.0}));
  // Stop not on the grid: the last value is below it.
  EXPECT_EQ(parse_fstar_spec("0:1:0.3"), (std::vector<double>{0.0, 0.3, 0.6, 0.9}));
  // Exponent notation falls back to start + k*step.
  EXPECT_EQ(parse_fstar_spec("0:2:5e-1").size(), 5U);
}

TEST(FstarSpec, BadSpecsAreUsageErrors) {
  for (const char* bad :
       {"", "a", "0:1", "0:1:0", "1:0:0.1", "-1", "0,,1", "0:1:-0.1", "nan", "1:2:3:4"}) {
    EXPECT_THROW(parse_fstar_spec(bad), UsageError) << bad;
  }
}

TEST(ForceNetworks, ThresholdIsStrict) {
  // Path 0-1-2-3 with F_n 1, 2, 3: <F_n> = 2. At f* = 1 the threshold is exactly 2, so the edge
  // with F_n = 2 is dropped: only 2-3 remains. At f* = 0.5 (threshold 1) edges 1-2, 2-3 remain.
  const Graph g =
      graph_of({{0, 0}, {1, 0}, {2, 0}, {3, 0}}, {{0, 1}, {1, 2}, {2, 3}}, {1.0, 2.0, 3.0});
  ASSERT_EQ(mean_normal_force(g), 2.0);
  const ForceNetworkRow r1 = analyze_force_network(g, 1.0, 2.0);
  EXPECT_EQ(r1.threshold, 2.0);
  EXPECT_EQ(r1.n_edges, 1);
  EXPECT_EQ(r1.n_nodes, 2);
  EXPECT_EQ(r1.giant_size, 2);
  EXPECT_EQ(r1.n_clusters, 1);
  EXPECT_EQ(r1.paths.diameter, 1);
  const ForceNetworkRow r05 = analyze_force_network(g, 0.5, 2.0);
  EXPECT_EQ(r05.n_edges, 2);
  EXPECT_EQ(r05.giant_size, 3);
  EXPECT_EQ(r05.paths.sum_dist, 4U);  // pairs at 1, 1, 2
}

TEST(ForceNetworks, ClustersGiantAndPolygonsAcrossTheSweep) {
  // Two squares far apart: square A with F_n = 4 on every edge, square B with F_n = 1 except
  // one edge at 3. <F_n> = (16 + 6)/8 = 2.75.
  //   f* = 0   : all 8 edges; 2 clusters of 4; giant 4; 2 squares.
  //   f* = 1   : threshold 2.75: square A (4 edges) and B's edge at 3: clusters 2, giant 4,
  //              one square; sum_dist = square (4*1 + 2*2 = 8) + edge (1) = 9.
  //   f* = 1.5 : threshold 4.125: nothing; giant 0, no clusters.
  std::vector<Vec2> pts = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {5, 0}, {6, 0}, {6, 1}, {5, 1}};
  std::vector<std::pair<int, int>> e = cycle_edges(0, 4);
  for (const auto& [u, v] : cycle_edges(0, 4)) e.emplace_back(u + 4, v + 4);
  const Graph g = graph_of(pts, e, {4, 4, 4, 4, 1, 3, 1, 1});
  ForceNetworkSweep sweep(g, {0.0, 1.0, 1.5});
  sweep.run();
  EXPECT_DOUBLE_EQ(sweep.mean_fn(), 2.75);
  const auto& rows = sweep.rows();
  ASSERT_EQ(rows.size(), 3U);
  EXPECT_EQ(rows[0].n_edges, 8);
  EXPECT_EQ(rows[0].n_clusters, 2);
  EXPECT_EQ(rows[0].giant_size, 4);
  EXPECT_EQ(rows[0].polygons.of_class(4).count, 2);
  EXPECT_DOUBLE_EQ(rows[0].polygons.of_class(4).mean_fn, (4.0 + 1.5) / 2.0);
  EXPECT_EQ(rows[1].n_edges, 5);
  EXPECT_EQ(rows[1].n_nodes, 6);
  EXPECT_EQ(rows[1].n_clusters, 2);
  EXPECT_EQ(rows[1].giant_size, 4);
  EXPECT_EQ(rows[1].polygons.of_class(4).count, 1);
  EXPECT_EQ(rows[1].paths.sum_dist, 9U);
  EXPECT_EQ(rows[2].n_edges, 0);
  EXPECT_EQ(rows[2].giant_size, 0);
  EXPECT_EQ(rows[2].n_clusters, 0);
  EXPECT_EQ(rows[2].paths.mean_path(), 0.0);
}

TEST(ForceNetworks, SweepRowsEqualSingleThresholdAnalyses) {
  // The sweep reuses a row when the kept edge count does not change; every row must still equal
  // the analysis of its own threshold. Forces are rounded to 0.25 so that many thresholds tie.
  Packing p = test::random_planar_packing(9, 14.0, 14.0, 4000);
  for (PackingContact& c : p.contacts) c.fn = std::round(c.fn * 4.0) / 4.0;
  const Graph g = Graph::from_packing(p);
  ForceNetworkSweep sweep(g, default_fstar_grid());
  sweep.run();
  for (const ForceNetworkRow& row : sweep.rows()) {
    const ForceNetworkRow direct = analyze_force_network(g, row.fstar, sweep.mean_fn());
    EXPECT_EQ(row.n_edges, direct.n_edges) << row.fstar;
    EXPECT_EQ(row.giant_size, direct.giant_size) << row.fstar;
    EXPECT_EQ(row.n_clusters, direct.n_clusters) << row.fstar;
    EXPECT_EQ(row.paths, direct.paths) << row.fstar;
    EXPECT_EQ(row.polygons.total, direct.polygons.total) << row.fstar;
  }
}

TEST(ForceNetworks, ZeroForceContactsAreNotInTheFstarZeroNetwork) {
  // F_n > 0 * <F_n> = 0 is strict too: a contact carrying no force is dropped at f* = 0.
  const Graph g = graph_of({{0, 0}, {1, 0}, {2, 0}}, {{0, 1}, {1, 2}}, {0.0, 1.0});
  EXPECT_EQ(analyze_force_network(g, 0.0, mean_normal_force(g)).n_edges, 1);
}

}  // namespace
}  // namespace gn::network
