// Tests of the CSR contact graph: construction, regions, walls, periodic images, filtering.
#include "gn/network/graph.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "gn/core/error.hpp"
#include "test_packings.hpp"

namespace gn::network {
namespace {

using test::graph_of;
using test::packing_of;
using test::square_grid;

TEST(Graph, CsrOfSquareGridHasOneHalfEdgePerEndpointAndConsistentTwins) {
  // 3 x 2 grid: E = 2*(3-1) horizontal + 3*(2-1) vertical = 7; corner degree 2, middle 3.
  const Graph g = Graph::from_packing(packing_of(square_grid(3, 2), 0.5, 1.01));
  ASSERT_EQ(g.n_nodes(), 6);
  ASSERT_EQ(g.n_edges(), 7);
  EXPECT_DOUBLE_EQ(g.mean_degree(), 14.0 / 6.0);
  EXPECT_EQ(g.degree(0), 2);
  EXPECT_EQ(g.degree(1), 3);
  for (int v = 0; v < g.n_nodes(); ++v) {
    for (int h = g.offsets()[v]; h < g.offsets()[v + 1]; ++h) {
      const int t = g.twin(h);
      EXPECT_EQ(g.twin(t), h);
      EXPECT_EQ(g.neighbour(t), v);
      EXPECT_EQ(g.edge_of(t), g.edge_of(h));
      EXPECT_TRUE(g.half_edge_vector(h).isApprox(-g.half_edge_vector(t)));
    }
  }
}

TEST(Graph, HalfEdgesAreSortedCounterClockwiseByAngle) {
  // Centre 0 with neighbours at angles 90, -90, 180, 0 degrees (listed out of order).
  const Graph g =
      graph_of({{0, 0}, {0, 1}, {0, -1}, {-1, 0}, {1, 0}}, {{0, 1}, {0, 2}, {0, 3}, {0, 4}});
  // atan2 order: -90 (node 2), 0 (node 4), 90 (node 1), 180 (node 3).
  ASSERT_EQ(g.degree(0), 4);
  EXPECT_EQ(g.neighbour(0), 2);
  EXPECT_EQ(g.neighbour(1), 4);
  EXPECT_EQ(g.neighbour(2), 1);
  EXPECT_EQ(g.neighbour(3), 3);
}

TEST(Graph, WallContactsAreNotEdgesAndRegionKeepsInternalEdges) {
  // Chain of 4 grains along y = 0, 1, 2, 3, plus a wall contact on grain 0.
  Packing p = packing_of({{0, 0}, {0, 1}, {0, 2}, {0, 3}}, 0.5, 1.01);
  p.contacts.push_back({0, -1, 5.0, 0.0, std::nullopt});
  const Graph whole = Graph::from_packing(p);
  EXPECT_EQ(whole.n_nodes(), 4);
  EXPECT_EQ(whole.n_edges(), 3);
  // Slab 0.5 <= y <= 3: grains 1, 2, 3 and the two edges between them.
  const Graph slab = Graph::from_packing(p, Region::slab(0.5, 3.0));
  EXPECT_EQ(slab.n_nodes(), 3);
  EXPECT_EQ(slab.n_edges(), 2);
  EXPECT_EQ(slab.grain(0), 1);
  EXPECT_EQ(slab.grain(2), 3);
  // Bounds that keep x in [-1, 1] and y in [0, 1]: grains 0, 1; one edge.
  const Graph box = Graph::from_packing(p, Region::bounds(-1, 1, 0, 1));
  EXPECT_EQ(box.n_nodes(), 2);
  EXPECT_EQ(box.n_edges(), 1);
}

TEST(Graph, PeriodicEdgesUseTheMinimumImage) {
  // Grains at x = 0.2 and x = 9.8 in a 10-wide box are 0.4 apart through the boundary.
  const Graph g = Graph::from_packing(test::two_grains(0.2, 9.8, Vec2(10.0, 10.0)));
  ASSERT_EQ(g.n_edges(), 1);
  EXPECT_NEAR(g.edge(0).dx, -0.4, 1e-12);
  EXPECT_NEAR(g.edge(0).dy, 0.0, 1e-12);
}

TEST(Graph, TooSmallPeriodicBoxIsRejected) {
  // The minimum image is unambiguous for sides >= 2 (r_i + r_j) = 2.
  EXPECT_NO_THROW(Graph::from_packing(test::two_grains(0.0, 1.0, Vec2(3.0, 3.0))));
  EXPECT_THROW(Graph::from_packing(test::two_grains(0.0, 1.0, Vec2(1.9, 3.0))), UsageError);
}

TEST(Graph, DuplicateAndSelfContactsAreRejected) {
  Packing p = packing_of({{0, 0}, {1, 0}}, 0.5, 1.01);
  p.contacts.push_back({1, 0, 2.0, 0.0, std::nullopt});
  EXPECT_THROW(Graph::from_packing(p), UsageError);
  EXPECT_EQ(canonicalize_contacts(p), 1U);
  EXPECT_NO_THROW(Graph::from_packing(p));
  p.contacts.push_back({1, 1, 2.0, 0.0, std::nullopt});
  EXPECT_THROW(Graph::from_packing(p), UsageError);
}

TEST(Graph, CanonicalizeKeepsTheLargestForceAndDistinctWalls) {
  Packing p = packing_of({{0, 0}, {1, 0}}, 0.5, 1.01);
  p.contacts = {{0, 1, 2.0, 0.5, std::nullopt},  {1, 0, 3.0, 0.25, std::nullopt},
                {0, 1, 1.0, 0.0, std::nullopt},  {0, -1, 1.0, 0.0, std::nullopt},
                {0, -2, 1.5, 0.0, std::nullopt}, {0, -1, 0.5, 0.0, std::nullopt}};
  EXPECT_EQ(canonicalize_contacts(p), 3U);
  ASSERT_EQ(p.contacts.size(), 3U);
  // The pair keeps the record with F_n = 3 (not the sum 6), with its own F_t.
  EXPECT_EQ(p.contacts[0].fn, 3.0);
  EXPECT_EQ(p.contacts[0].ft, 0.25);
  EXPECT_EQ(p.contacts[1].j, -1);
  EXPECT_EQ(p.contacts[1].fn, 1.0);
  EXPECT_EQ(p.contacts[2].j, -2);
}

TEST(Graph, FilteredKeepsNodesAndAngularOrder) {
  const Graph g = graph_of({{0, 0}, {0, 1}, {0, -1}, {-1, 0}, {1, 0}},
                           {{0, 1}, {0, 2}, {0, 3}, {0, 4}}, {1.0, 2.0, 3.0, 4.0});
  const std::vector<std::uint8_t> keep = {1, 0, 1, 1};
  const Graph f = g.filtered(keep);
  EXPECT_EQ(f.n_nodes(), 5);
  ASSERT_EQ(f.n_edges(), 3);
  ASSERT_EQ(f.degree(0), 3);
  EXPECT_EQ(f.neighbour(0), 4);  // 0 degrees
  EXPECT_EQ(f.neighbour(1), 1);  // 90
  EXPECT_EQ(f.neighbour(2), 3);  // 180
  EXPECT_EQ(f.edge(f.edge_of(2)).fn, 3.0);
  EXPECT_EQ(f.degree(2), 0);
}

TEST(Graph, InvalidPackingsAreRejected) {
  Packing p = packing_of({{0, 0}, {1, 0}}, 0.5, 1.01);
  p.r[1] = 0.0;
  EXPECT_THROW(Graph::from_packing(p), UsageError);
  p.r[1] = 0.5;
  p.contacts[0].fn = -1.0;
  EXPECT_THROW(Graph::from_packing(p), UsageError);
  p.contacts[0] = {0, 7, 1.0, 0.0, std::nullopt};
  EXPECT_THROW(Graph::from_packing(p), UsageError);
}

}  // namespace
}  // namespace gn::network
