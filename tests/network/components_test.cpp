// Tests of connected components, giant component and cluster counts.
#include "gn/network/components.hpp"

#include <gtest/gtest.h>

#include "test_packings.hpp"

namespace gn::network {
namespace {

using test::graph_of;

TEST(Components, CountsIsolatedNodesAndFindsTheGiant) {
  // Nodes 0-1-2 (path), 3-4 (edge), 5 and 6 isolated: 4 components, sizes 3, 2, 1, 1.
  std::vector<Vec2> p;
  for (int k = 0; k < 7; ++k) p.emplace_back(k, k % 2);
  const Graph g = graph_of(p, {{0, 1}, {1, 2}, {3, 4}});
  Components c(g);
  c.run();
  EXPECT_EQ(c.n_components(), 4);
  EXPECT_EQ(c.giant_size(), 3);
  EXPECT_EQ(c.n_components_of_size_at_least(2), 2);
  EXPECT_EQ(c.label(0), c.label(2));
  EXPECT_NE(c.label(2), c.label(3));
  EXPECT_EQ(c.sizes()[static_cast<std::size_t>(c.label(4))], 2);
  EXPECT_EQ(c.bfs_order().size(), 7U);
}

TEST(Components, EmptyGraphHasNoGiant) {
  const Graph g(0, {});
  Components c(g);
  c.run();
  EXPECT_EQ(c.n_components(), 0);
  EXPECT_EQ(c.giant_size(), 0);
}

TEST(Components, RandomGraphLabelsAreConsistentWithEdges) {
  // Every edge joins nodes of one label, and the sizes add up to N.
  const Graph g = test::random_graph(7, 200, 0.006);
  Components c(g);
  c.run();
  for (const Edge& e : g.edges()) EXPECT_EQ(c.label(e.u), c.label(e.v));
  int total = 0;
  for (const int s : c.sizes()) total += s;
  EXPECT_EQ(total, 200);
  EXPECT_GT(c.n_components(), 1);
}

}  // namespace
}  // namespace gn::network
